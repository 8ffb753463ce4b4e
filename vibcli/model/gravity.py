"""Gravity: the weights of a system, a static load.

A system's ``gravity`` (:attr:`~vibcli.model.system.System.gravity`) is the acceleration of gravity
g (m/s²): a vector (gx, gy, gz) for a model of bodies or a structure, a number along the DOFs for a
network of masses (a chain hanging along its one axis).  The weights are W = M·r_g, r_g the rigid
motion of the model by g (Σ gₖ rₖ, rₖ the rigid translation along axis k: a body's weight off its
reference point also gives its moment), with the consistent mass that couples a structure's
DOFs to its supports (:func:`~vibcli.model.support.rigid_inertia`).  For a member of consistent
mass, M·r_g over its elements is exactly the consistent nodal load of its distributed weight
q = ρA·g, so that its end forces take q's fixed-end forces (:func:`member_weight`).  Gravity is a
static preload: the deflection under it is :func:`vibcli.static`'s; the free and forced vibration
is the motion about it, in which the weights do not appear (the springs' forces at equilibrium
balance them).

Bodies on pivots (pendulums, :mod:`vibcli.model.joints`) are the exception: there gravity is also
a *stiffness*, the Hessian K_g of the weights' potential through the pins, which the system's K
holds (:func:`vibcli.model.joints.gravity_stiffness_of`), and the weights' load is −∂V/∂q through the pins.
"""

from __future__ import annotations

import numpy as np

from ..errors import ModelError
from .support import rigid_inertia

__all__ = ["STANDARD_GRAVITY", "weights", "turned_weights", "pin_weights", "member_weight", "gravity_text"]

#: Standard gravity (m/s², exact by definition).
STANDARD_GRAVITY = 9.80665


def weights(system) -> np.ndarray:
    """W = M·r_g (n,), N (N·m for a body's moment of its weight): the load of gravity.

    Raises
    ------
    ModelError
        A torsional system (it carries no weight), or the matrix form (it does not say which
        coordinates translate).
    """
    g = system.gravity
    if g is None:
        return np.zeros(system.n)
    if system.units.kind == "torsional":
        raise ModelError("a torsional system carries no weight: gravity has nothing to load", "gravity")
    if system.geometry is not None and system.geometry.poses is not None:  # pins: −∂V/∂q
        return pin_weights(system, g)
    if system.geometry is None:
        if system.units.kind == "matrix":
            raise ModelError("the matrix form does not say which coordinates translate or which way is down: "
                             "give the gravity load as forces", "gravity")
        return system.mass_times(float(g[0]) * np.ones((system.n, 1)))[:, 0]
    return rigid_inertia(system, np.array([*(float(c) for c in g), 0.0, 0.0, 0.0]))


def turned_weights(system) -> np.ndarray | None:
    """Σ m_b J_bᵀ (g⃗⊥, 0) (n,), g⃗⊥ = ẑ × g⃗ (gravity turned by +90° in the plane), for bodies on pivots
    with gravity: the load whose static deflection is Rayleigh's trial shape for pendulums (their
    weights do not deflect a pendulum hanging at rest); None otherwise."""
    geometry, g = system.geometry, system.gravity
    if geometry is None or geometry.poses is None or g is None:
        return None
    return pin_weights(system, (-float(g[1]), float(g[0]), 0.0))


def pin_weights(system, g) -> np.ndarray:
    """−∂V/∂q = Σ m_b J_bᵀ (g⃗, 0) (n,) of bodies on pivots (``system.geometry.poses``) under the
    acceleration ``g`` (3,), m/s²: N on translations, N·m on the angles."""
    geometry = system.geometry
    out = np.zeros(system.n)
    for body in geometry.bodies:
        out += float(body.mass) * (np.array([float(c) for c in g]) @ geometry.poses[body.name][:3])
    return out


def member_weight(system, element) -> np.ndarray:
    """The distributed weight of a member's element, q = ρA·g (3,), N/m, global axes (zeros without
    gravity, or for a shaft: it has no translational mass)."""
    g = system.gravity
    if g is None or element.section == "shafts":
        return np.zeros(3)
    if element.mass != "consistent":
        raise ModelError("gravity on a member of lumped mass: its weights at the nodes would miss the "
                         "distributed weight's fixed-end moments; give mass: consistent",
                         f"{element.section}.{element.member or element.name}.mass")
    return float(element.rho) * float(element.A) * np.array([float(c) for c in g], dtype=float)


def gravity_text(system) -> str:
    """The gravity of ``system`` as a phrase: ``g = (0, −9.807, 0) m/s²`` (``along the DOFs``)."""
    g = system.gravity
    if g is None:
        return "no gravity"
    if system.geometry is None:
        return f"g = {float(g[0]):.6g} m/s² along the DOFs"
    return "g = (" + ", ".join(f"{float(c):.6g}" for c in g) + ") m/s²"

