"""Pin joints in the plane: bodies on pivots (pendulums), their mass matrix and gravity's stiffness.

A :class:`~vibcli.model.elements.RigidBody` with a :class:`Pivot` turns about a pin at the point
``at``: to ground (``on: ground``), or to another body (``on: upper``), a tree of pins rooted at
ground or at bodies that move freely (a pendulum hanging from a cart on a spring).  A pivoted
body's one coordinate is its *absolute* rotation θ (``bob.rz``, rad, about +z); its reference
point c is still its centre of mass.

Kinematics
----------
Every body's pose is (u, φ): the translation u of its reference point c and its rotation φ.  For
a free body they are its own coordinates (those it does not have held at 0).  For a body b pinned
at the point a to a parent P (pose u_P, φ_P, reference point c_P), exactly, at any angles,

    r_b(q) = c_P + u_P + R(φ_P)(a − c_P) + R(θ_b)(c_b − a),    φ_b = θ_b,

with R(φ) the rotation by φ about z (a ground pivot: the first three terms are a).  Recursively,
the position of every body is

    r_b(q) = const + T_b·q + Σⱼ R(φⱼ)·v_bj,                                               (1)

T_b the translations it takes from the free bodies above it (a constant matrix) and v_bj the *arm*
of the angle φⱼ: the vector from the pin (or free body's centre) that φⱼ turns to the next pin on
the way down to c_b (arms of one angle add, since R(φ) is linear in its vector).  So the pose is
linear in the translations, and each angle enters through one R(φⱼ)v alone.

Mass matrix
-----------
With dR/dφ = R(φ)·E at φ = 0, E = [[0, −1], [1, 0]] (E v = ẑ × v), the linear Jacobian of (1) at
the drawn configuration q = 0 is ∂r_b/∂q = T_b + Σⱼ (E v_bj) eⱼᵀ and ∂φ_b/∂q = e_b; the kinetic
energy ½ Σ_b (m_b |ṙ_b|² + J_b φ̇_b²) is ½ q̇ᵀ M q̇ to second order with

    M = Σ_b J_bᵀ diag(m_b, m_b, J_b) J_b,    J_b = ∂(u_b, φ_b)/∂q  (3 × n),

J_b about the centre of mass.  A body on a ground pivot alone: M = J + m d², d = |c − a|.

Gravity's stiffness
-------------------
The potential of the weights is V(q) = −Σ_b m_b g⃗·r_b(q).  Its gradient at q = 0 is the load of
the weights, −∂V/∂q = Σ_b m_b J_bᵀ (g⃗, 0) (:func:`weights`).  Its Hessian is the joints'
second-order term: T_b q is linear, and d²/dφ² R(φ)v = −R(φ)v, which is −v at φ = 0, with no cross
term between two angles (each R(φⱼ)v_bj holds one angle), so

    K_g = ∂²V/∂q² = diag over the angles φⱼ of Σ_b m_b g⃗·v_bj,                              (2)

zero on the translations.  One bob below its pivot (v = c − a = (0, −l), g⃗ = (0, −g)): m g l > 0,
V ≈ ½ m g l θ² (the exact V = m g l (1 − cos θ)); above it: −m g l, an inverted pendulum, unstable.
The double pendulum of two equal point masses m on lengths l: the upper angle's arms are (0, −l)
to both masses, the lower's (0, −l) to the lower one, so K_g = m g l·diag(2, 1), and with
M = m l² [[2, 1], [1, 1]], ω² = (g/l)(2 ∓ √2).

K_g is added to the springs' K (:func:`vibcli.model.dense.body_system`): the motion is about the
drawn configuration, which for a pendulum must be its equilibrium under gravity (the weights'
load (the gradient) is the static preload, :func:`vibcli.model.gravity.weights`).  A pre-loaded
spring's own geometric stiffness is not modelled (as everywhere in vib), nor the gravity
stiffness of a free body's weight about its own centre (zero: it is the reference point).

Only the plane: a pin about z in the x–y plane (in space a pin's axis and the non-commuting
rotations would need more than (2)).  Pins form a tree (a closed chain of pins has fewer degrees
of freedom than bodies: it is refused).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Any, NamedTuple

from ..errors import ModelError
from .system import GROUND

__all__ = ["Pivot", "Kinematics", "kinematics", "pose_rows", "mass_entries", "gravity_stiffness",
           "weights", "gravity_stiffness_of", "gravity_stiffness_text"]

Number = Any  # float | Fraction


class Pivot(NamedTuple):  # (a named tuple: a frozen dataclass costs vib modes' start-up 1.5 ms to create)
    """A pin about z at the point ``at`` (global, m) joining a body to ``on`` (a body's name, or
    ``"ground"``)."""

    on: str
    at: Sequence[Number]


def _f(v: Number) -> Fraction:
    return v if isinstance(v, Fraction) else Fraction(v)


def _decimal(v: float) -> Fraction:
    """A gravity component as the shortest decimal that reads back as its double (9.81 → 981/100):
    the value as written, so that the exact characteristic polynomial shows it."""
    return Fraction(repr(float(v)))


class Kinematics(NamedTuple):
    """The linear and second-order kinematics (1) of one body's reference point.

    Attributes
    ----------
    translation : dict of int to (Fraction, Fraction)
        T_b by columns: DOF index → (∂x/∂q, ∂y/∂q) of a free body's translation it follows.
    arms : dict of int to (Fraction, Fraction)
        DOF index of an angle φⱼ → its arm v_bj (m), exact.
    rotation : int or None
        The DOF index of the body's own rotation (a pivoted body's θ, a free body's rz), or None.
    """

    translation: dict[int, tuple[Fraction, Fraction]]
    arms: dict[int, tuple[Fraction, Fraction]]
    rotation: int | None

    def at_point(self, centre: Sequence[Number], point: Sequence[Number]) -> Kinematics:
        """The kinematics of ``point`` of this body (its reference point ``centre``): the body's
        rotation adds the arm point − centre."""
        arms = dict(self.arms)
        if self.rotation is not None:
            d = (_f(point[0]) - _f(centre[0]), _f(point[1]) - _f(centre[1]))
            old = arms.get(self.rotation, (Fraction(0), Fraction(0)))
            arms[self.rotation] = (old[0] + d[0], old[1] + d[1])
        return Kinematics(dict(self.translation), arms, None)


def _free(index: Mapping[str, int]) -> Kinematics:
    translation: dict[int, tuple[Fraction, Fraction]] = {}
    for c, unit in (("x", (Fraction(1), Fraction(0))), ("y", (Fraction(0), Fraction(1)))):
        if index.get(c, -1) >= 0:
            translation[index[c]] = unit
    rz = index.get("rz", -1)
    return Kinematics(translation, {}, rz if rz >= 0 else None)


def kinematics(bodies: Mapping[str, tuple[Any, Mapping[str, int]]]) -> dict[str, Kinematics]:
    """The kinematics (1) of every body, by name (``bodies``: name → (RigidBody, {coordinate: DOF
    index}), as the assembler holds them).

    Raises
    ------
    ModelError
        A pivot on an unknown body, or pins that form a loop (at ``bodies.NAME.pivot.on``).
    """
    out: dict[str, Kinematics] = {}

    def resolve(name: str, path: tuple[str, ...]) -> Kinematics:
        if name in out:
            return out[name]
        body, index = bodies[name]
        pivot = getattr(body, "pivot", None)
        if pivot is None:
            out[name] = _free(index)
            return out[name]
        key = f"{body.section}.{name}.pivot.on"
        if pivot.on in path or pivot.on == name:
            loop = " → ".join([*path[path.index(pivot.on):], name, pivot.on] if pivot.on in path
                              else [name, name])
            raise ModelError(f"the pins form a loop ({loop}): a closed chain of pins is not modelled "
                             "(pins must form a tree from ground or a free body)", key)
        if pivot.on == GROUND:
            pin = Kinematics({}, {}, None)
        elif pivot.on in bodies:
            parent, _ = bodies[pivot.on]
            pin = resolve(pivot.on, (*path, name)).at_point(parent.position, pivot.at)
        else:
            valid = ", ".join([GROUND, *(b for b in bodies if b != name)])
            raise ModelError(f"unknown body '{pivot.on}' (valid: {valid})", key)
        theta = index["rz"]
        own = Kinematics(pin.translation, pin.arms, theta).at_point(pivot.at, body.position)
        out[name] = Kinematics(own.translation, own.arms, theta)
        return out[name]

    for name in bodies:
        resolve(name, ())
    return out


def pose_rows(kin: Kinematics) -> dict[str, dict[int, Fraction]]:
    """∂(x, y, rz)/∂q of the body's reference point at q = 0: coordinate → {DOF index: value}
    (``x``: Tₓ + Σ −v_y, ``y``: T_y + Σ v_x over the arms, ``rz``: the body's own rotation)."""
    rows: dict[str, dict[int, Fraction]] = {"x": {}, "y": {}, "rz": {}}
    for i, (tx, ty) in kin.translation.items():
        for c, t in (("x", tx), ("y", ty)):
            if t:
                rows[c][i] = rows[c].get(i, Fraction(0)) + t
    for j, (vx, vy) in kin.arms.items():
        for c, t in (("x", -vy), ("y", vx)):
            if t:
                rows[c][j] = rows[c].get(j, Fraction(0)) + t
    if kin.rotation is not None:
        rows["rz"][kin.rotation] = Fraction(1)
    return rows


def mass_entries(body: Any, kin: Kinematics) -> dict[tuple[int, int], Fraction]:
    """J_bᵀ diag(m, m, J) J_b of one body, exactly: (i, j) → kg (kg·m, kg·m²)."""
    rows = pose_rows(kin)
    inertia = _f(body.inertia[2][2]) if body.inertia is not None else Fraction(0)
    out: dict[tuple[int, int], Fraction] = {}
    for c, weight in (("x", _f(body.mass)), ("y", _f(body.mass)), ("rz", inertia)):
        row = rows[c]
        if not weight:
            continue
        for i, a in row.items():
            for j, b in row.items():
                out[(i, j)] = out.get((i, j), Fraction(0)) + weight * a * b
    return out


def gravity_stiffness(bodies: Sequence[Any], kin: Mapping[str, Kinematics], g: Sequence[float]
                      ) -> dict[int, Fraction]:
    """K_g of (2): the angle's DOF index → Σ_b m_b g⃗·v_bj (N·m/rad), exact (g as its decimal,
    :func:`_decimal`)."""
    gx, gy = _decimal(g[0]), _decimal(g[1])
    out: dict[int, Fraction] = {}
    for body in bodies:
        m = _f(body.mass)
        for j, (vx, vy) in kin[body.name].arms.items():
            out[j] = out.get(j, Fraction(0)) + m * (gx * vx + gy * vy)
    return out


def weights(bodies: Sequence[Any], kin: Mapping[str, Kinematics], g: Sequence[float], n: int
            ) -> list[Fraction]:
    """−∂V/∂q = Σ_b m_b J_bᵀ (g⃗, 0) (n,), N (N·m on the angles): the load of the weights."""
    gx, gy = _decimal(g[0]), _decimal(g[1])
    out = [Fraction(0)] * n
    for body in bodies:
        m = _f(body.mass)
        rows = pose_rows(kin[body.name])
        for c, gc in (("x", gx), ("y", gy)):
            for i, v in rows[c].items():
                out[i] += m * gc * v
    return out


def gravity_stiffness_of(system) -> dict[str, float]:
    """What gravity adds to K through the pins, by DOF (N·m/rad; K_g of
    :mod:`vibcli.model.joints`, the angles only); {} without pins or gravity."""
    geometry = system.geometry
    added = None if geometry is None else geometry.gravity_stiffness
    if added is None:
        return {}
    return {d: float(v) for d, v in zip(system.dofs, added) if v}


def gravity_stiffness_text(system) -> str | None:
    """A line of what gravity's stiffness adds to K (``bob.rz +9.807 N·m/rad``), or None."""
    added = gravity_stiffness_of(system)
    if not added:
        return None
    terms = ", ".join(f"{d} {v:+.6g}" for d, v in added.items())
    g = ", ".join(f"{float(c):.6g}" for c in system.gravity)
    return (f"Gravity's stiffness through the pins, in K: K_g = ∂²V/∂q², V = −Σ m·g⃗·r (g = ({g}) m/s²): "
            f"{terms} N·m/rad")
