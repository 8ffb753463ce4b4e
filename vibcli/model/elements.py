"""Elements: what a system is assembled from, each contributing to M, K or C.

Every element has a ``name`` and a ``contribute(assembly)`` method (the one protocol, see
:class:`~vibcli.model.protocols.Element`); :func:`vibcli.model.forms.assemble` calls it on every
element and turns what the :class:`~vibcli.model.protocols.Assembly` collected into the system's
operators.  A new kind of element is a class (with its contribution) and a parser in
:mod:`vibcli.io.schema`.  Every element class is importable from here: the network elements
(:class:`Mass`, :class:`Disc`, :class:`Spring`, :class:`Shaft`, :class:`Damper`) and the
protocol's defaults (:class:`BaseElement`) are defined in :mod:`vibcli.model.network_elements`,
all a network such as the default system needs; the elements placed in space are defined here.

Geometry (rigid bodies and point masses in the plane and in space): a :class:`RigidBody` has the
coordinates ``x, y, z`` (small translations of its reference point, its centre of mass, m) and
``rx, ry, rz`` (small right-handed rotations about the global axes, rad), any subset of them.  A
:class:`PointSpring` (:class:`PointDamper`) is a sum of :class:`Line` terms, each adding
value·g gᵀ to K (C), where g is the row of the term's elongation
δ = n·(u_B + θ_B × (r_B − p_B)) − n·(u_A + θ_A × (r_A − p_A)) over the DOFs (coordinates a body
does not have are held at zero: they drop out), or δ = n·(θ_B − θ_A) for a rotation term.  No
pre-load and no geometric stiffness: the springs are linear about the drawn configuration.  Values
are SI, and may be :class:`fractions.Fraction`: the geometry is computed in exact arithmetic.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError
from .joints import Pivot
from .network_elements import BaseElement, Damper, Disc, Mass, Number, Parameter, Shaft, Spring
from .system import COORDINATES

if TYPE_CHECKING:
    from .protocols import Assembly

__all__ = ["Number", "Vector", "vector", "ORIGIN", "Parameter", "BaseElement", "Mass", "Disc", "Spring",
           "Shaft", "Damper", "COORDINATES", "Pivot", "RigidBody", "Line", "PointSpring", "PointDamper",
           "body_row", "rotation_row", "support_row", "support_vector", "exact", "length_scale",
           "unit_vector"]

Vector = tuple[Number, Number, Number]

#: The coordinates of a rigid body: translations (m) and rotations about the global axes (rad).
ROTATIONS = COORDINATES[3:]


# -- geometry: rigid bodies, springs and dampers at points ---------------------------------------

def vector(value: Sequence[Number], key: str, what: str) -> Vector:
    """A point or direction of 2 (z = 0) or 3 finite numbers."""
    v = tuple(value)
    if len(v) not in (2, 3):
        raise ModelError(f"{what} must have 2 or 3 components, got {len(v)}", key)
    if not all(math.isfinite(float(c)) for c in v):
        raise ModelError(f"{what} must be finite", key)
    return (v[0], v[1], v[2] if len(v) == 3 else Fraction(0))


def exact(v: Number) -> Fraction:
    """``v`` as a Fraction, exactly (a double is a binary fraction): the geometry is computed in
    exact arithmetic, so that rigid motions stay exactly in the null space of K."""
    return v if isinstance(v, Fraction) else Fraction(v)


def _sub(a: Sequence[Number], b: Sequence[Number]) -> Vector:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a: Sequence[Number], b: Sequence[Number]) -> Vector:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def length_scale(direction: Sequence[Number]) -> tuple[Fraction, float]:
    """(s, ℓ) of a non-zero vector: its largest |component| s (exact) and the length ℓ of
    direction/s (1 ≤ ℓ ≤ √3), so that |direction| = s·ℓ.  Neither is out of double range for
    any finite components: [0, 1e200] (whose |d|² overflows) and [0, 1e-320] (whose |d|² is 0) are
    the direction y."""
    d = [exact(c) for c in direction]
    s = max(abs(c) for c in d)
    return s, math.sqrt(sum(float(c / s) ** 2 for c in d))


def unit_vector(direction: Sequence[Number]) -> tuple[float, ...]:
    """direction/|direction| in doubles, for a non-zero vector of any finite components
    (:func:`length_scale`)."""
    s, length = length_scale(direction)
    return tuple(float(exact(c) / s) / length for c in direction)


def _dot(a: Sequence[Number], b: Sequence[Number]) -> Number:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


ORIGIN: Vector = (Fraction(0), Fraction(0), Fraction(0))


def body_row(position: Sequence[Number], point: Sequence[Number], direction: Sequence[Number]
             ) -> tuple[Number, ...]:
    """∂(n·u(r))/∂(x, y, z, rx, ry, rz) of a rigid body with reference point ``position`` (m): the
    displacement of its point r is u + θ × (r − p), so the row is (n, (r − p) × n), shape (6,),
    in exact arithmetic (Fractions)."""
    n = tuple(exact(c) for c in direction)
    return (*n, *_cross(_sub(tuple(exact(c) for c in point), tuple(exact(c) for c in position)), n))


def rotation_row(axis: Sequence[Number]) -> tuple[Number, ...]:
    """∂(a·θ)/∂(x, y, z, rx, ry, rz): a rotation about ``axis``, shape (6,)."""
    return (0, 0, 0, *(exact(c) for c in axis))


def support_row(point: Sequence[Number], coordinate: str) -> tuple[Number, ...]:
    """∂(coordinate of a point held by the support)/∂(x, y, z, rx, ry, rz) of a rigid motion of the
    ground about the origin, shape (6,): a translation along e moves by e·t + θ·(p × e), a
    rotation about e by e·θ (exact)."""
    e = [Fraction(0)] * 3
    e["xyz".index(coordinate[-1])] = Fraction(1)
    if coordinate.startswith("r"):
        return (Fraction(0), Fraction(0), Fraction(0), *e)
    p = tuple(exact(c) for c in point)
    return (*e, *_cross(p, (e[0], e[1], e[2])))


def support_vector(point: Sequence[Number] | np.ndarray, coordinate: str) -> np.ndarray:
    """:func:`support_row` in floating point (a rigid motion of the ground
    about the origin moves a held translation along e by e·t + θ·(p × e), a rotation by e·θ), shape
    (6,): some 60 times faster than the exact one, for meshes of thousands of nodes."""
    axis = "xyz".index(coordinate[-1])
    row = np.zeros(6)
    if coordinate.startswith("r"):
        row[3 + axis] = 1.0
        return row
    row[axis] = 1.0
    x, y, z = (float(c) for c in point)
    row[3:] = ((0.0, z, -y), (-z, 0.0, x), (y, -x, 0.0))[axis]  # p × e, e the unit vector along axis
    return row


def _added(a: list[Number] | None, b: list[Number]) -> list[Number]:
    return list(b) if a is None else [x + y for x, y in zip(a, b)]


@dataclass(frozen=True, eq=False)
class RigidBody(BaseElement):
    """A rigid body (or a point mass: no ``inertia``, no rotations) moving by small motions of its
    reference point, its centre of mass.

    Parameters
    ----------
    name : str
        The body's name; its DOFs are named ``name.coordinate`` (``car.y``).
    mass : number
        kg, positive.
    inertia : number, 3 numbers or 3×3 nested sequence, optional
        About the centre of mass, kg·m²: a number is the moment about z (a body in the x–y plane);
        ``[Ixx, Iyy, Izz]`` principal moments along the global axes; a 3×3 list the full tensor
        (symmetric).  Needed for each rotation DOF (positive definite over them).
    position : 2 or 3 numbers
        The reference point (m, global; z = 0 when 2 are given).  Default the origin.
    dofs : sequence of str
        A subset of ``x, y, z, rx, ry, rz``, in the order the DOFs are numbered; the others are
        held at zero.  With a ``pivot``: ``("rz",)``, the absolute rotation about the pivot.
    pivot : Pivot, optional
        A pin about z in the x–y plane to ground or to another body (:mod:`vibcli.model.joints`):
        the body turns about it (a pendulum); a point mass (no inertia) may hang on one.
    large_angle : bool
        On a ground pivot, under gravity: its weight's exact moment m g d sin θ, a nonlinear force
        (:mod:`vibcli.model.pendulum`); its time response is integrated.
    """

    name: str
    mass: Number
    inertia: Any = None  # a number, 3 numbers or 3×3 as given; the 3×3 tensor (or None) after __post_init__
    position: Sequence[Number] = ORIGIN
    dofs: Sequence[str] = ("x", "y", "z")
    pivot: Pivot | None = None
    large_angle: bool = False
    section = "bodies"
    what = "body"
    drawing = "body"
    declares_dof = True

    def describe(self) -> list[dict[str, Any]]:
        values: dict[str, Any] = {"m": float(self.mass)}
        if self.inertia is not None:
            values["inertia"] = [[float(v) for v in row] for row in self.inertia]
        out = {"name": self.name, "kind": self.what, "section": self.section, "bodies": [self.name],
               "position": [float(c) for c in self.position], "dofs": list(self.dofs), "values": values}
        if self.pivot is not None:
            out["pivot"] = {"on": self.pivot.on, "at": [float(c) for c in self.pivot.at]}
        return [out]

    def __post_init__(self) -> None:
        key = f"{self.section}.{self.name}"
        object.__setattr__(self, "position", vector(self.position, f"{key}.position", "position"))
        object.__setattr__(self, "dofs", tuple(self.dofs))
        object.__setattr__(self, "inertia", _inertia(self.inertia, f"{key}.inertia"))
        for i, c in enumerate(self.dofs):
            if c not in COORDINATES:
                raise ModelError(f"unknown coordinate '{c}' (valid: {', '.join(COORDINATES)})",
                                 f"{key}.dofs.{i}")
            if c in self.dofs[:i]:
                raise ModelError(f"coordinate '{c}' is listed twice", f"{key}.dofs.{i}")
        if not self.dofs:
            raise ModelError("a body needs at least one coordinate", f"{key}.dofs")
        if self.pivot is not None:
            self._check_pivot(key)
        elif self.large_angle:
            raise ModelError("large_angle is a pendulum's: the body needs a 'pivot'", f"{key}.large_angle")
        rotations = [c for c in self.dofs if c in ROTATIONS]
        if rotations and self.inertia is None and self.pivot is None:
            raise ModelError(f"'{rotations[0]}' is a rotation; a point mass (no inertia) moves only along "
                             "x, y, z: give 'inertia' or drop the rotation", f"{key}.dofs")
        m = float(self.mass)
        if not (math.isfinite(m) and m > 0):
            raise ModelError(f"mass must be positive and finite, got {m:g}", f"{key}.mass")

    def _check_pivot(self, key: str) -> None:
        """A pivot is a pin about z in the x–y plane, and the body's one coordinate is rz."""
        assert self.pivot is not None
        at = vector(self.pivot.at, f"{key}.pivot.at", "the pivot")
        object.__setattr__(self, "pivot", Pivot(self.pivot.on, at))
        if self.dofs != ("rz",):
            raise ModelError(f"a body on a pivot turns about it: its one coordinate is rz, got dofs "
                             f"[{', '.join(self.dofs)}]", f"{key}.dofs")
        if at[2] != 0 or self.position[2] != 0:
            raise ModelError("a pivot is a pin about z in the x–y plane: its point and the body's position "
                             "have z = 0", f"{key}.pivot.at")
        if self.inertia is not None and any(v for i, r in enumerate(self.inertia) for j, v in enumerate(r)
                                            if (i, j) != (2, 2)):
            raise ModelError("a body on a pivot turns about z: its inertia is a number (Izz)",
                             f"{key}.inertia")
        if self.inertia is None and all(exact(a) == exact(b) for a, b in zip(at, self.position)):
            raise ModelError("a point mass at its own pivot does not turn: place it off the pivot or give "
                             "'inertia'", f"{key}.pivot.at")

    @property
    def labels(self) -> tuple[str, ...]:
        """The DOF names ``name.coordinate``, in the order of ``dofs``."""
        return tuple(f"{self.name}.{c}" for c in self.dofs)

    def mass_block(self) -> tuple[tuple[Number, ...], ...]:
        """The body's M over its ``dofs`` (kg; kg·m² for rotations about the centre of mass; the
        reference point is the centre of mass, so translations and rotations do not couple)."""
        out = []
        for a in self.dofs:
            row = []
            for b in self.dofs:
                if a in ROTATIONS and b in ROTATIONS:
                    row.append(self.inertia[ROTATIONS.index(a)][ROTATIONS.index(b)])
                else:
                    row.append(self.mass if a == b else Fraction(0))
            out.append(tuple(row))
        return tuple(out)

    def contribute(self, assembly: Assembly) -> None:
        if self.pivot is not None:  # its mass is J_bᵀ M_b J_b over its pose (model/joints.py)
            assembly.add_body(self, self.dofs, ((Fraction(0),),))
            return
        block = self.mass_block()
        rot = [i for i, c in enumerate(self.dofs) if c in ROTATIONS]
        if rot:
            sub = np.array([[float(block[i][j]) for j in rot] for i in rot])
            if not (np.isfinite(sub).all() and np.all(np.linalg.eigvalsh(sub) > 0)):
                axes = ", ".join(self.dofs[i][1] for i in rot)
                raise ModelError(f"the inertia about {axes} must be positive definite (the body rotates "
                                 f"about {'them' if len(rot) > 1 else 'it'})",
                                 f"{self.section}.{self.name}.inertia")
        assembly.add_body(self, self.dofs, block)


def _number(v: object) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


def _inertia(value: Any, key: str) -> tuple[tuple[Number, ...], ...] | None:
    """The inertia tensor (3×3, kg·m²) from a number (Izz), 3 principal moments or a 3×3 list
    (symmetric to rounding: 1e-12 of its largest entry; made exactly symmetric)."""
    if value is None:
        return None
    zero = Fraction(0)
    if _number(value):
        return ((zero, zero, zero), (zero, zero, zero), (zero, zero, value))
    try:
        rows = [list(r) if hasattr(r, "__len__") and not isinstance(r, str) else r for r in value]
    except TypeError:
        rows = []
    if len(rows) == 3 and all(_number(r) for r in rows):
        rows = [[rows[0], zero, zero], [zero, rows[1], zero], [zero, zero, rows[2]]]
    elif not (len(rows) == 3 and all(isinstance(r, list) and len(r) == 3 for r in rows)):
        raise ModelError("must be a number (about z), [Ixx, Iyy, Izz] or a 3×3 list", key)
    if not all(_number(v) and math.isfinite(float(v)) for r in rows for v in r):
        raise ModelError("entries must be finite numbers", key)
    scale = max(abs(float(v)) for r in rows for v in r)
    for i in range(3):
        for j in range(i + 1, 3):
            v, w = rows[i][j], rows[j][i]
            if abs(float(v) - float(w)) > 1e-12 * scale:
                raise ModelError(f"must be symmetric: [{i}][{j}] = {float(v):g} but [{j}][{i}] = "
                                 f"{float(w):g}", key)
            if v != w:
                rows[i][j] = rows[j][i] = (exact(v) + exact(w)) / 2
        if rows[i][i] < 0:
            raise ModelError(f"moments of inertia must be non-negative, got {float(rows[i][i]):g}", key)
    return tuple(tuple(r) for r in rows)


@dataclass(frozen=True)
class Line:
    """One rank-one term of a :class:`PointSpring` or :class:`PointDamper`.

    Parameters
    ----------
    value : number
        The rate along the line: N/m (N·s/m), or N·m/rad (N·m·s/rad) for a rotation; > 0.
    direction : 2 or 3 numbers
        The line of action (any length, not zero), global; for a rotation its axis.
    start : 2 or 3 numbers, optional
        The attachment point on the first body, global (m); not used by a rotation.
    end : 2 or 3 numbers, optional
        The attachment point on the second body; default ``start`` (a mount: both ends at one
        point).
    rotation : bool
        A rotational spring (damper) on the relative rotation about ``direction``.
    label : str
        Which term of its element this is (``"x"`` of a three-axis mount), for the report.
    """

    value: Number
    direction: Sequence[Number]
    start: Sequence[Number] | None = None
    end: Sequence[Number] | None = None
    rotation: bool = False
    label: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "direction", vector(self.direction, "direction", "direction"))
        for name in ("start", "end"):
            point = getattr(self, name)
            if point is not None:
                object.__setattr__(self, name, vector(point, name, f"point '{name}'"))
        if self.end is None:
            object.__setattr__(self, "end", self.start)

    @property
    def length_squared(self) -> Number:
        """|direction|², exactly (the rank-one term is value/|d|²·g gᵀ with g built on d)."""
        d = tuple(exact(c) for c in self.direction)
        return _dot(d, d)


@dataclass(frozen=True, eq=False)
class PointSpring(BaseElement):
    """A linear spring between two bodies (or a body and ``"ground"``) at points, as one or more
    :class:`Line` terms: along a line of action, along each global axis (a three-axis isolator
    mount), or on a relative rotation (``kr``).

    Parameters
    ----------
    name : str
    bodies : (str, str)
        The two ends: body names or ``"ground"`` (fixed, at the origin's frame).
    lines : sequence of Line
        Its terms; each adds value·g gᵀ to K.
    """

    name: str
    bodies: tuple[str, str]
    lines: Sequence[Line]
    section = "springs"
    what = "spring"
    drawing = "spring"
    matrix = "stiffness"
    field = "k"

    def describe(self) -> list[dict[str, Any]]:
        """One record per :class:`Line` term (``label``: which term, ``"x"`` of a three-axis mount)."""
        out = []
        for line in self.lines:
            points = None if line.start is None or line.end is None else \
                [[float(c) for c in p] for p in (line.start, line.end)]
            out.append({"name": self.name, "label": line.label, "kind": self.what,
                        "section": self.section, "bodies": list(self.bodies), "points": points,
                        "direction": [float(c) for c in line.direction], "rotation": line.rotation,
                        "values": {f"{self.field}r" if line.rotation else self.field: float(line.value)}})
        return out

    def contribute(self, assembly: Assembly) -> None:
        key = f"{self.section}.{self.name}"
        if self.bodies[0] == self.bodies[1]:
            raise ModelError(f"a {self.what} cannot join '{self.bodies[0]}' to itself", f"{key}.between")
        ends = [assembly.coordinates(b, f"{key}.between") for b in self.bodies]
        for line in self.lines:
            _check_line(line, key, self.field)
            if not line.rotation and line.start is None:
                line = self._placed(line, ends, key)
            indices: list[int] = []
            g: list[Number] = []
            ground: list[Number] | None = None
            for (body, index), point, sign in zip(ends, (line.start, line.end), (-1, 1)):
                if line.rotation:
                    row = rotation_row(line.direction)
                else:
                    if point is None:
                        raise ModelError(f"{self.what} '{self.name}' needs the point where it is attached",
                                         f"{key}.at")
                    row = body_row(ORIGIN if body is None else body.position, point, line.direction)
                if body is None:
                    ground = _added(ground, [sign * r for r in row])
                    continue
                if getattr(body, "pivot", None) is not None:  # its point moves with the pins above it
                    _pinned(assembly.motion(body.name, f"{key}.between")[1], row, sign, indices, g)
                else:
                    ground = _own(body, index, row, sign, indices, g, ground)
            rate = exact(line.value) / line.length_squared
            assembly.add_rank_one(self.matrix, self, indices, g, rate, ground, line)


    def _placed(self, line: Line, ends: list, key: str) -> Line:
        """``line`` attached at its bodies' own positions (a ground end at the other body's): where a
        line acts on a body without rotations does not change its row, so on point masses none is
        needed.  On a body that rotates it does: ModelError."""
        import dataclasses

        for body, index in ends:
            turning = [c for c in ROTATIONS if c in index]
            if body is not None and turning:
                raise ModelError(f"{self.what} '{self.name}' needs 'at' (the attachment point) or 'from' and "
                                 f"'to': '{body.name}' rotates ({', '.join(turning)}), so the point matters "
                                 "(only between point masses is a 'direction' alone enough)", key)
        a, b = (body.position if body is not None else None for body, _ in ends)
        return dataclasses.replace(line, start=a if a is not None else b, end=b if b is not None else a)


def _own(body: Any, index: dict[str, int], row: Sequence[Number], sign: int, indices: list[int],
         g: list[Number], ground: list[Number] | None) -> list[Number] | None:
    """The terms of a row over (x, y, z, rx, ry, rz) of a body on its own coordinates (``index``:
    coordinate → DOF, −1 held by the support, whose motion goes to the ``ground`` row, returned)."""
    for c, r in zip(COORDINATES, row):
        i = index.get(c)
        if i is None:
            continue
        if i < 0:  # a coordinate the support holds moves with the ground
            if r:
                ground = _added(ground, [sign * r * v for v in support_row(body.position, c)])
            continue
        indices.append(i)
        g.append(sign * r)
    return ground


def _pinned(rows: Mapping[str, Mapping[int, Number]], row: Sequence[Number], sign: int, indices: list[int],
            g: list[Number]) -> None:
    """The terms of a row over (x, y, z, rx, ry, rz) of a body on a pin, through its motion ``rows``
    (coordinate → {DOF index: coefficient}), appended to ``indices`` and ``g``."""
    for c, r in zip(COORDINATES, row):
        for i, v in rows.get(c, {}).items() if r else ():
            indices.append(i)
            g.append(sign * r * v)


def _check_line(line: Line, key: str, field: str) -> None:
    v = float(line.value)
    name = f"{field}r" if line.rotation else field
    if not math.isfinite(v) or v <= 0:
        raise ModelError(f"{name} must be positive and finite, got {v:g}", f"{key}.{name}")
    if line.length_squared == 0:
        raise ModelError("the direction has zero length", f"{key}.{'axis' if line.rotation else 'direction'}")


@dataclass(frozen=True, eq=False)
class PointDamper(PointSpring):
    """A viscous damper at points, like :class:`PointSpring`: each :class:`Line` adds value·g gᵀ
    to C (N·s/m along a line, N·m·s/rad on a rotation)."""

    section = "dampers"
    what = "damper"
    drawing = "damper"
    matrix = "damping"
    field = "c"
