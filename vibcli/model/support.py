"""Support motion: the ground moving under a network, as a displacement or an acceleration.

:class:`BaseMotion` (harmonic), :class:`BaseDisplacement` and :class:`BaseAcceleration` (of a signal of
:mod:`vibcli.model.signals`) are loads of the protocol of :mod:`vibcli.model.loads`; they act through
the springs and dampers attached to ground (:func:`ground_connections`), and :class:`GroundMotion`
says how the coordinates solved for relate to the absolute and relative ones, with the influence
vector r of :func:`influence`.  Units: displacements in m (rad), accelerations in m/s² (rad/s²).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ModelError
from ..text import g6
from . import checks
from .loads import LoadBase, SignalLoad
from .matrices import Links, components
from .primitives import WindowedSine
from .signals import Impulse, Periodic, Table

if TYPE_CHECKING:
    from .protocols import Signal

__all__ = ["GroundMotion", "influence", "rigid_influence", "rigid_inertia", "ground_connections",
           "BaseMotion", "BaseDisplacement", "BaseAcceleration", "ground_motion", "SUPPORT_DIRECTIONS"]

#: The directions the ground of a model of bodies or a structure moves along (a translation).
SUPPORT_DIRECTIONS = ("x", "y", "z")
#: A unit rigid motion along (x, y, z) or about (rx, ry, rz) a global axis through the origin.
_RIGID = ("x", "y", "z", "rx", "ry", "rz")


@dataclass(frozen=True, eq=False)
class GroundMotion:
    """How support motion relates the coordinates solved for to the absolute and relative ones.

    ``influence`` (n,): the static displacement of each DOF when ground moves by 1 (1 on DOFs
    tied to ground through springs or dampers, 0 on free sub-networks: :func:`influence`);
    ``signal``: the support's displacement (``kind`` "displacement", m) or acceleration (``kind``
    "acceleration", m/s²).  With displacement the solution is absolute (x), with acceleration
    relative (u = x − r·y).
    """

    kind: str
    influence: np.ndarray
    signal: Signal

    @property
    def solves_relative(self) -> bool:
        return self.kind == "acceleration"

    def motion(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The support's y, ẏ, ÿ at times ``t`` (N,), impulses not counted; each (N,)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        zero = np.zeros_like(t)
        if self.kind == "acceleration":
            y, v, a = zero.copy(), zero.copy(), zero.copy()
            for p in self.signal.pieces():
                i1, i2 = p.integral_values(t)
                y, v, a = y + i2, v + i1, a + p.value(t)
            return y, v, a
        y = self.signal.value(t)
        v, a = zero.copy(), zero.copy()
        for p in self.signal.pieces():
            for d in p.derivative():
                v = v + d.value(t)
                if isinstance(d, WindowedSine):
                    a = a + d.derivative()[0].value(t)
        for c, w in self.signal.harmonics():
            e = np.where(t >= 0, c * np.exp(1j * w * t), 0.0)
            v, a = v + (w * e).real, a - (w * w * e).imag
        return y, v, a


def rigid_influence(system, direction: str) -> np.ndarray:
    """r (n,) of a model of bodies or a structure (``system.geometry``): the DOFs' motion when the
    whole model moves rigidly by a unit translation along (``x``, ``y``, ``z``) or rotation about
    (``rx``, ``ry``, ``rz``) a global axis through the origin — a body's point p by w_t + w_r × p,
    its rotations by w_r."""
    if direction not in _RIGID:
        raise ModelError(f"unknown direction '{direction}' (valid: {', '.join(_RIGID)})", "base.direction")
    if system.geometry.poses is not None:
        raise ModelError("a rigid motion of the ground under bodies on pivots (pendulums: base motion, "
                         "participation along an axis) is not modelled: it moves the pins, not the angles",
                         "base")
    w = np.zeros(6)
    w[_RIGID.index(direction)] = 1.0
    translation, rotation = w[:3], w[3:]
    r = np.zeros(system.n)
    index = {name: i for i, name in enumerate(system.dofs)}
    for body in system.geometry.bodies:
        p = np.array([float(c) for c in body.position], dtype=float)
        u = translation + np.cross(rotation, p)
        for coordinate, label in zip(body.dofs, body.labels):
            axis = "xyz".index(coordinate[-1])
            r[index[label]] = rotation[axis] if coordinate.startswith("r") else u[axis]
    return r


def _direction(system) -> str:
    """The direction a model of bodies' or a structure's support moves along: its support load's
    ``direction``, else the first axis along which some DOF moves with the ground."""
    given = next((getattr(load, "direction", None) for load in system.loads
                  if getattr(load, "support", False)), None)
    if given is not None:
        return given
    return next((d for d in SUPPORT_DIRECTIONS if np.any(rigid_influence(system, d) != 0)), "x")


def influence(system) -> np.ndarray:
    """r (n,): the DOFs' motion when the ground moves by 1.

    A network: 1 on the DOFs tied to ground through springs or dampers, 0 on free sub-networks (a
    sub-network held to ground by dampers only follows the ground too, as t → ∞ under a support
    displacement that settles): with r = 1 there, K·r = k_g and, for dampers, C·r = c_g, so the
    relative motion x − r·y obeys M ü + C u̇ + K u = −M r ÿ exactly.  A model of bodies or a
    structure: the rigid motion along its support's direction (:func:`rigid_influence`; the
    supports and the springs to ground move with the ground, so K·r is what a support
    displacement loads the DOFs with).
    """
    if system.geometry is not None:
        return rigid_influence(system, _direction(system))
    shapes = system.rigid_body_shapes
    if shapes is None or shapes.shape[1] == 0:
        return np.ones(system.n)
    r = np.where(np.abs(shapes).max(axis=1) > 0, 0.0, 1.0)
    damping = system.damping
    links = getattr(damping, "links", None)
    if isinstance(system.stiffness, Links) and isinstance(links, Links) and not damping.on_deformation:
        roots = components(system.n, np.vstack([system.stiffness.nodes, links.nodes]))
        r = (roots[:-1] == roots[-1]).astype(float)
    return r


def _check_base(system, direction: str | None = None) -> None:
    if system.geometry is not None:
        if direction is not None and direction not in SUPPORT_DIRECTIONS:
            raise ModelError(f"direction must be one of {', '.join(SUPPORT_DIRECTIONS)} (the ground's "
                             f"translation), got '{direction}'", "base.direction")
        r = influence(system)
        if not r.any():
            raise ModelError(f"no DOF moves along {_direction(system)} with the ground: give the direction "
                             "of a translation the model has (base: {..., direction: y})", "base.direction")
        if not np.any(system.stiffness_times(r[:, None])):
            raise ModelError("base motion moves ground, but nothing is attached to ground", "base")
        return
    if direction is not None:
        raise ModelError("a network moves along its one axis with the ground: 'direction' is for a model of "
                         "bodies or a structure", "base.direction")
    if not system.is_network:
        raise ModelError("base motion needs the network form (springs to ground), a model of bodies or a "
                         "structure", "base")
    damping = system.damping
    dashpots = damping is not None and not damping.on_deformation
    if not (system.ground_stiffness().any() or (dashpots and damping.to_ground().any())):
        raise ModelError("base motion moves ground, but nothing is attached to ground", "base")


def rigid_inertia(system, w: np.ndarray) -> np.ndarray:
    """M·r + M_qg·w (n,): the inertia force per unit acceleration of a rigid motion w (6,) of the
    whole model, ground and supports included (a structure's consistent mass couples its DOFs to
    the held coordinates: :attr:`~vibcli.model.geometry.Geometry.ground_mass`)."""
    w = np.asarray(w, dtype=float)
    r = np.zeros(system.n)
    for k, axis in enumerate(_RIGID):
        if w[k]:
            r = r + w[k] * rigid_influence(system, axis)
    out = system.mass_times(r[:, None])[:, 0]
    coupling = system.geometry.ground_mass
    if coupling is not None:
        out = out + coupling @ w
    return out


def _ground_stiffness(system) -> np.ndarray:
    """k_g (n,): what a unit support displacement loads the DOFs with, K·r (a network's springs to
    ground; a model of bodies' or a structure's supports and springs to ground)."""
    if system.geometry is None:
        return system.ground_stiffness()
    return system.stiffness_times(influence(system)[:, None])[:, 0]


@dataclass(frozen=True, eq=False)
class BaseMotion(LoadBase):
    """Support ("ground") displacement Y·sin(Ωt + phase): ``amplitude`` m (rad), ``omega`` rad/s.

    It acts through the springs and dampers attached to ground: f = (k_g + iΩc_g)·Y·e^{i·phase}
    (:func:`ground_connections`: with modal or Rayleigh damping c_g = C·r).
    """

    amplitude: float
    omega: float
    phase: float = 0.0
    direction: str | None = None
    name = "base"
    section = "base"
    support = True

    def formula(self) -> str:
        shift = f" + {self.phase:g}" if self.phase else ""
        return f"{self.amplitude:g}·sin({self.omega:g}·t{shift})"

    @property
    def frequencies(self) -> tuple[float, ...]:
        return (self.omega,)

    def validate(self, system) -> None:
        checks.finite_number(self.amplitude, "base.amplitude", "amplitude")
        checks.positive_number(self.omega, "base.frequency_hz", "base frequency")
        _check_base(system, self.direction)

    def harmonic_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, float]]:
        k_g, c_g = ground_connections(system, C)
        return [((k_g + 1j * self.omega * c_g) * self.amplitude * np.exp(1j * self.phase), self.omega)]

    def ground(self, system) -> GroundMotion:
        return GroundMotion("displacement", influence(system),
                            Periodic(self.omega, series=((0.0,), (self.amplitude * math.sin(self.phase),
                                                                   self.amplitude * math.cos(self.phase)))))

    def force_at(self, system, t: float) -> np.ndarray:
        return _ground_stiffness(system) * self.amplitude * math.sin(self.omega * t + self.phase)

    def held_force(self, system) -> None:
        return None

    def describe(self) -> dict:
        return {"amplitude": self.amplitude, "omega_rad_s": self.omega, "phase_rad": self.phase,
                "kind": "displacement",
                "text": f"displacement {g6(self.amplitude)}·sin({g6(self.omega)}t + {g6(self.phase)})"}


@dataclass(frozen=True, eq=False)
class BaseDisplacement(SignalLoad):
    """Support displacement ``signal`` (m, rad): f = k_g·y(t) + c_g·ẏ(t) (:func:`ground_connections`);
    the solution is absolute."""

    signal: Signal
    direction: str | None = None
    name = "base"
    section = "base"
    support = True
    key = "base.displacement"

    def __post_init__(self) -> None:
        # a support cannot jump: a displacement table holds its last value (the ground stays there)
        if isinstance(self.signal, Table) and not self.signal.hold:
            object.__setattr__(self, "signal", dataclasses.replace(self.signal, hold=True))

    def unit(self, system) -> str:
        return "rad" if system.units.kind == "torsional" else "m"

    def validate(self, system) -> None:
        if isinstance(self.signal, Impulse):
            raise ModelError("an impulse of displacement is not a motion; give an impulse of "
                             "'acceleration' (a jump of the support's velocity, m/s)", "base.displacement")
        self.signal.check("base.displacement")
        _check_base(system, self.direction)

    def harmonic_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, float]]:
        k_g, c_g = ground_connections(system, C)
        return [((k_g + 1j * w * c_g) * c, w) for c, w in self.signal.harmonics()]

    def time_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, object]]:
        k_g, c_g = ground_connections(system, C)
        out: list[tuple[np.ndarray, object]] = [(k_g, p) for p in self.signal.pieces()]
        if c_g.any():
            out += [(c_g, d) for p in self.signal.pieces() for d in p.derivative()]
        return out

    def ground(self, system) -> GroundMotion:
        return GroundMotion("displacement", influence(system), self.signal)

    def force_at(self, system, t: float) -> np.ndarray:
        return _ground_stiffness(system) * float(self.signal.value([t])[0])

    def held_force(self, system) -> np.ndarray | None:
        held = self.signal.held()
        return None if held is None else _ground_stiffness(system) * held

    def describe(self) -> dict:
        return {**self.signal.describe(), "motion": "displacement"}


@dataclass(frozen=True, eq=False)
class BaseAcceleration(SignalLoad):
    """Support acceleration ``signal`` (m/s², rad/s²), from rest: the relative motion
    u = x − r·y obeys M ü + C u̇ + K u = −M r a(t) (C acting on the motion relative to ground)."""

    signal: Signal
    direction: str | None = None
    name = "base"
    section = "base"
    support = True
    key = "base.acceleration"

    def unit(self, system) -> str:
        return "rad/s²" if system.units.kind == "torsional" else "m/s²"

    def validate(self, system) -> None:
        if not self.signal.integrable:
            raise ModelError("support acceleration takes a step, impulse, ramp, pulse or table (its "
                             "displacement is their exact double integral)", "base.acceleration")
        self.signal.check("base.acceleration")
        _check_base(system, self.direction)

    static_note = "support acceleration enters as -M r a: the deflection is relative to ground"

    def _vector(self, system) -> np.ndarray:
        if system.geometry is None:
            return -system.mass_times(influence(system))
        w = np.zeros(6)
        w[_RIGID.index(_direction(system))] = 1.0
        return -rigid_inertia(system, w)

    def time_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, object]]:
        vec = self._vector(system)
        return [(vec, p) for p in self.signal.pieces()]

    def ground(self, system) -> GroundMotion:
        return GroundMotion("acceleration", influence(system), self.signal)

    def force_at(self, system, t: float) -> np.ndarray:
        return self._vector(system) * float(self.signal.value([t])[0])

    def held_force(self, system) -> np.ndarray | None:
        held = self.signal.held()
        return None if held is None else self._vector(system) * held

    def describe(self) -> dict:
        return {**self.signal.describe(), "motion": "acceleration"}


# -- what the analyses ask of all loads at once ----------------------------------------------------

def ground_connections(system, C: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """How a network's DOFs are coupled to a moving ground: (k_g, c_g), each shape (n,), so that the
    support displacement y(t) loads them with k_g·y + c_g·ẏ.

    k_g is the total spring constant from each DOF to ground (N/m), which is K·r.  c_g (N·s/m) is
    the total constant of the dampers to ground; with a damping matrix, modal or Rayleigh damping,
    which act on the deformation x − r·y (:mod:`vibcli.model.damping`), it is C·r: the same motion
    relative to the ground as under the support acceleration ÿ (M ü + C u̇ + K u = −M r ÿ).

    Parameters
    ----------
    system : System
    C : ndarray, shape (n, n), optional
        The damping matrix (N·s/m); needed when the damping acts on the deformation.
    """
    damping = system.damping
    if damping is None:
        c_g = np.zeros(system.n)
    elif damping.on_deformation:
        if C is None:
            raise ModelError(f"support motion with {damping.kind} damping needs its damping matrix C "
                             "(C acts on the motion relative to the ground)")
        c_g = np.asarray(C, dtype=float) @ influence(system)
    else:
        c_g = damping.to_ground() if system.geometry is None else \
            damping.links.dense() @ influence(system)  # a model's dashpots at points, as C
    return _ground_stiffness(system), c_g


def ground_motion(system) -> GroundMotion | None:
    """The support motion of the system's loads, or None."""
    return next((g for g in (load.ground(system) for load in system.loads) if g is not None), None)
