"""Nodes and members: the finite elements of beams, bars, shafts and frames.

A :class:`Node` is a point of the structure with coordinates (planar ``x, y, rz``; in space any of
``x, y, z, rx, ry, rz``), some of them held by the support; it has no mass of its own.  A member
joins two nodes and contributes its element matrices (:mod:`vibcli.model.finite_elements`) in
global axes as dense blocks on the nodes' DOFs, consistent or lumped:

* :class:`Beam`, a planar frame element (axial and bending in the x–y plane);
* :class:`SpaceBeam`, a frame element in space (axial, torsion, bending about both section axes);
* :class:`Bar`, axial only, on the nodes' translations (planar or in space);
* :class:`ShaftMember`, torsion only, on the rotation about its axis (a global axis).

A beam is Euler–Bernoulli (``theory="euler-bernoulli"``: cubic Hermite elements, no rotary
inertia) or Timoshenko (``"timoshenko"``: shear deformation, with the shear coefficient κ, and
rotary inertia; the interdependent-interpolation element).  A :class:`NodeBody` is a mass with
rotary inertia carried by a node.  A held coordinate contributes to the coupling with the
support's motion instead of a DOF.  :func:`mechanism` finds the coordinates a supported structure
moves freely in.

Units: m, kg, Pa (E, G), m² (A), m⁴ (I, J), kg/m³ (ρ).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError
from . import finite_elements as fe
from .elements import COORDINATES, ORIGIN, ROTATIONS, BaseElement, Number, support_vector, vector

if TYPE_CHECKING:
    from .protocols import Assembly

__all__ = ["Node", "Beam", "SpaceBeam", "Bar", "ShaftMember", "NodeBody", "mechanism", "PLANAR_COORDINATES",
           "SPACE_COORDINATES", "THEORIES", "EULER_BERNOULLI", "TIMOSHENKO"]

PLANAR_COORDINATES = ("x", "y", "rz")
SPACE_COORDINATES = COORDINATES
EULER_BERNOULLI = "euler-bernoulli"
TIMOSHENKO = "timoshenko"
#: The beam theories.
THEORIES = (EULER_BERNOULLI, TIMOSHENKO)


@dataclass(frozen=True, eq=False)
class Node(BaseElement):
    """A node: a massless point of a structure with its coordinates.

    Parameters
    ----------
    name : str
        Its DOFs are ``name.coordinate`` (``B.y``).
    position : 2 or 3 numbers
        Where it is (m, global).
    dofs : sequence of str
        Its coordinates, a subset of x, y, z, rx, ry, rz (default the plane's x, y, rz).  After
        construction ``dofs`` is those the support leaves free, its DOFs (in the order given), and
        :attr:`coordinates` all of them.
    held : sequence of str
        Those of them the support holds (``clamped``: all of them): no DOF.
    """

    name: str
    position: Sequence[Number] = ORIGIN
    dofs: Sequence[str] = PLANAR_COORDINATES
    held: Sequence[str] = ()
    section = "nodes"
    what = "node"
    drawing = "node"
    declares_dof = True
    mass = 0.0
    inertia = None
    coordinates: tuple[str, ...] = dataclasses.field(init=False, repr=False, default=())

    def __post_init__(self) -> None:
        key = f"{self.section}.{self.name}"
        object.__setattr__(self, "position", vector(self.position, f"{key}", "a node's position"))
        object.__setattr__(self, "dofs", tuple(self.dofs))
        object.__setattr__(self, "held", tuple(self.held))
        for c in (*self.dofs, *self.held):
            if c not in COORDINATES:
                raise ModelError(f"unknown coordinate '{c}' (valid: {', '.join(COORDINATES)})", key)
        for c in self.held:
            if c not in self.dofs:
                raise ModelError(f"'{c}' is held but is not one of its coordinates", key)
        object.__setattr__(self, "coordinates", self.dofs)
        object.__setattr__(self, "dofs", tuple(c for c in self.dofs if c not in self.held))

    @property
    def free(self) -> tuple[str, ...]:
        """The coordinates that are DOFs (``dofs``)."""
        return tuple(self.dofs)

    @property
    def labels(self) -> tuple[str, ...]:
        """The DOF names ``name.coordinate``, in the order of ``dofs``."""
        return tuple(f"{self.name}.{c}" for c in self.dofs)

    def contribute(self, assembly: Assembly) -> None:
        free = self.free
        zero = [[0.0] * len(free) for _ in free]
        assembly.add_body(self, free, zero, held=self.held)

    def describe(self) -> list[dict[str, Any]]:
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": [self.name],
                 "position": [float(c) for c in self.position], "dofs": list(self.dofs),
                 "held": list(self.held), "values": {}}]


def _positive(element: BaseElement, *fields: str) -> None:
    key = f"{element.section}.{element.name}"
    for field in fields:
        v = float(getattr(element, field))
        if not (math.isfinite(v) and v > 0):
            raise ModelError(f"{field} must be positive and finite, got {v:g}", f"{key}.{field}")


def _check_member(element: Any) -> None:
    """The checks every member shares: its mass kind and its two distinct nodes."""
    key = f"{element.section}.{element.name}"
    if element.mass not in (fe.CONSISTENT, fe.LUMPED):
        raise ModelError(f"mass must be consistent or lumped, got {element.mass!r}", f"{key}.mass")
    if element.nodes[0] == element.nodes[1]:
        raise ModelError(f"a {element.what} cannot join '{element.nodes[0]}' to itself", key)


def _check_theory(element: Any, kappas: Sequence[str]) -> None:
    key = f"{element.section}.{element.name}"
    if element.theory not in THEORIES:
        raise ModelError(f"theory must be {' or '.join(THEORIES)}, got {element.theory!r}", f"{key}.theory")
    if element.theory == TIMOSHENKO:
        for field in ("G", *kappas):
            if getattr(element, field) is None:
                raise ModelError(f"a Timoshenko beam needs {field}", key)
        _positive(element, "G", *kappas)
        for field in kappas:
            if float(getattr(element, field)) > 1:
                raise ModelError(f"a shear coefficient is at most 1, got {float(getattr(element, field)):g}",
                                 f"{key}.{field}")


def _ends(element: Any, assembly: Assembly, coordinates: Sequence[str]
          ) -> tuple[list[int], np.ndarray, np.ndarray]:
    """(indices, ground rows (2k, 6), the axis node 1 → node 2 (3,)) of a member over
    ``coordinates`` at each of its nodes; ModelError for a ground end, a missing coordinate or a
    zero length."""
    key = f"{element.section}.{element.name}"
    indices: list[int] = []
    rows = []
    points = []
    for name in element.nodes:
        node, index = assembly.coordinates(name, key)
        if node is None:
            raise ModelError(f"a {element.what} joins two nodes, not the ground (hold a node's coordinates "
                             "instead)", key)
        point = np.array([float(v) for v in node.position])
        for c in coordinates:
            if c not in index:
                raise ModelError(f"node '{node.name}' has no coordinate {c}: this {element.what} needs "
                                 f"{', '.join(coordinates)} at both ends", key)
            indices.append(index[c])
            rows.append(support_vector(point, c))
        points.append(point)
    d = points[1] - points[0]
    if not float(np.linalg.norm(d)) > 0:
        raise ModelError("has zero length (its nodes are at one point)", key)
    return indices, np.array(rows), d


def _add(element: Any, assembly: Assembly, indices: Sequence[int], ground: np.ndarray,
         K: np.ndarray, M: np.ndarray) -> None:
    assembly.add_block("stiffness", element, indices, K, ground)
    assembly.add_block("mass", element, indices, M, ground)


def _pair(block: np.ndarray, outer: np.ndarray) -> np.ndarray:
    """A two-node matrix over one line: block (2, 2) ⊗ outer (k, k), shape (2k, 2k)."""
    return np.kron(block, outer)


@dataclass(frozen=True, eq=False)
class Beam(BaseElement):
    """A two-node beam in the x–y plane (axial and bending): a planar frame element.

    Parameters
    ----------
    name : str
    nodes : (str, str)
        The nodes it joins (their coordinates x, y, rz).
    E : float
        Young's modulus (Pa).
    A : float
        Cross-section area (m²).
    I : float
        Second moment of area about the axis normal to the plane (m⁴).
    rho : float
        Density (kg/m³).
    mass : {"consistent", "lumped"}
        The consistent mass of the shape functions or Rao's lumped ρAL/2 per node (no rotary
        inertia: the rotations need a body's inertia at every node).
    theory : {"euler-bernoulli", "timoshenko"}
        Timoshenko adds shear deformation (Φ = 12EI/(κGAL²)) and rotary inertia ρI.
    G : float, optional
        Shear modulus (Pa), for Timoshenko.
    kappa : float, optional
        The shear coefficient κ in (0, 1], for Timoshenko.
    """

    name: str
    nodes: tuple[str, str]
    E: float
    A: float
    I: float  # noqa: E741 - the second moment of area
    rho: float
    mass: str = fe.CONSISTENT
    theory: str = EULER_BERNOULLI
    G: float | None = None
    kappa: float | None = None
    section = "beams"
    what = "beam"
    drawing = "beam"

    def __post_init__(self) -> None:
        _positive(self, "E", "A", "I", "rho")
        _check_member(self)
        _check_theory(self, ("kappa",))

    @property
    def bodies(self) -> tuple[str, str]:
        """The two nodes (as the other elements name what they join)."""
        return self.nodes

    def local_matrices(self, length: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, M) over (u₁, v₁, θ₁, u₂, v₂, θ₂) in the element's axes, shape (6, 6) each."""
        timoshenko = self.theory == TIMOSHENKO
        phi = fe.shear_parameter(self.E, self.I, self.G, self.A, self.kappa, length) if timoshenko else 0.0
        K = fe.planar_frame_stiffness(self.E, self.A, self.I, length, phi)
        M = fe.planar_frame_mass(self.rho * self.A, length, phi, self.rho * self.I if timoshenko else 0.0,
                                 mass=self.mass)
        return K, M

    def contribute(self, assembly: Assembly) -> None:
        key = f"{self.section}.{self.name}"
        indices, ground, d = _ends(self, assembly, PLANAR_COORDINATES)
        if abs(d[2]) > 0:
            raise ModelError("a planar beam lies in the x–y plane (its nodes have z = 0)", key)
        length = float(np.hypot(d[0], d[1]))
        T = fe.planar_rotation(d[0], d[1])
        K, M = self.local_matrices(length)
        _add(self, assembly, indices, ground, fe.global_matrix(K, T), fe.global_matrix(M, T))

    def describe(self) -> list[dict[str, Any]]:
        values = {"E": float(self.E), "A": float(self.A), "I": float(self.I), "rho": float(self.rho)}
        if self.theory == TIMOSHENKO:
            values.update(G=float(self.G or 0.0), kappa=float(self.kappa or 0.0))
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": list(self.nodes),
                 "values": values, "mass": self.mass, "theory": self.theory}]


@dataclass(frozen=True, eq=False)
class SpaceBeam(BaseElement):
    """A two-node frame element in space: axial, torsion and bending about both section axes.

    Parameters
    ----------
    name : str
    nodes : (str, str)
        The nodes it joins (their coordinates x, y, z, rx, ry, rz).
    E, G : float
        Young's and shear moduli (Pa).
    A : float
        Cross-section area (m²).
    Iy, Iz : float
        Second moments of area about the section's local y and z axes (m⁴): Iz resists bending
        in the local x–y plane.
    J : float
        Torsion constant (m⁴): the torsional stiffness is GJ/L.
    rho : float
        Density (kg/m³).
    mass : {"consistent", "lumped"}
    theory : {"euler-bernoulli", "timoshenko"}
    kappa : float, optional
        The shear coefficient (both directions), for Timoshenko.
    orientation : 3 numbers, optional
        The section's local y axis (made perpendicular to the member); default the global y axis,
        or the global z axis for a member along y (:func:`~vibcli.model.finite_elements.space_rotation`).
    polar : float, optional
        The polar moment of area (m⁴) of the torsional inertia ρ·polar per length; default Iy + Iz.
    """

    name: str
    nodes: tuple[str, str]
    E: float
    G: float
    A: float
    Iy: float
    Iz: float
    J: float
    rho: float
    mass: str = fe.CONSISTENT
    theory: str = EULER_BERNOULLI
    kappa: float | None = None
    orientation: Sequence[float] | None = None
    polar: float | None = None
    section = "beams"
    what = "beam"
    drawing = "beam"

    def __post_init__(self) -> None:
        _positive(self, "E", "G", "A", "Iy", "Iz", "J", "rho")
        if self.polar is not None:
            _positive(self, "polar")
        _check_member(self)
        _check_theory(self, ("kappa",))
        if self.orientation is not None:
            v = np.asarray([float(c) for c in self.orientation])
            if v.shape != (3,) or not np.isfinite(v).all() or not np.any(v):
                raise ModelError("orientation must be a vector of 3 finite numbers, not zero",
                                 f"{self.section}.{self.name}.orientation")

    @property
    def bodies(self) -> tuple[str, str]:
        return self.nodes

    def local_matrices(self, length: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, M) over (u, v, w, θx, θy, θz) at each node in the element's axes, shape (12, 12)."""
        timoshenko = self.theory == TIMOSHENKO
        phi_y = fe.shear_parameter(self.E, self.Iz, self.G, self.A, self.kappa, length) if timoshenko else 0.0
        phi_z = fe.shear_parameter(self.E, self.Iy, self.G, self.A, self.kappa, length) if timoshenko else 0.0
        K = fe.space_frame_stiffness(self.E, self.G, self.A, self.Iy, self.Iz, self.J, length, phi_y, phi_z)
        M = fe.space_frame_mass(self.rho, self.A, self.Iy, self.Iz, length, phi_y, phi_z, rotary=timoshenko,
                                mass=self.mass, polar=self.polar)
        return K, M

    def contribute(self, assembly: Assembly) -> None:
        key = f"{self.section}.{self.name}"
        indices, ground, d = _ends(self, assembly, SPACE_COORDINATES)
        try:
            R = fe.space_rotation([float(c) for c in d], self.orientation)
        except ModelError as e:
            raise ModelError(str(e).partition(": ")[2] or str(e), f"{key}.orientation") from None
        K, M = self.local_matrices(float(np.linalg.norm(d)))
        _add(self, assembly, indices, ground, fe.global_matrix(K, R), fe.global_matrix(M, R))

    def describe(self) -> list[dict[str, Any]]:
        values = {f: float(getattr(self, f)) for f in ("E", "G", "A", "Iy", "Iz", "J", "rho")}
        if self.theory == TIMOSHENKO:
            values["kappa"] = float(self.kappa or 0.0)
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": list(self.nodes),
                 "values": values, "mass": self.mass, "theory": self.theory}]


def _translations(assembly: Assembly, nodes: Sequence[str], key: str) -> tuple[str, ...]:
    """The translations both nodes have (x, y in the plane; x, y, z in space)."""
    have = [set(assembly.coordinates(n, key)[1]) if n != "ground" else set() for n in nodes]
    return tuple(c for c in ("x", "y", "z") if all(c in h for h in have))


@dataclass(frozen=True, eq=False)
class Bar(BaseElement):
    """A two-node bar: axial stiffness EA/L along its axis, on the nodes' translations (x, y in
    the plane, x, y, z in space); its mass moves with the translations in every direction.

    Parameters
    ----------
    name : str
    nodes : (str, str)
    E : float
        Young's modulus (Pa).
    A : float
        Cross-section area (m²).
    rho : float
        Density (kg/m³).
    mass : {"consistent", "lumped"}
        ρAL/6·[[2, 1], [1, 2]] per direction, or ρAL/2 at each node.
    """

    name: str
    nodes: tuple[str, str]
    E: float
    A: float
    rho: float
    mass: str = fe.CONSISTENT
    section = "bars"
    what = "bar"
    drawing = "beam"

    def __post_init__(self) -> None:
        _positive(self, "E", "A", "rho")
        _check_member(self)

    @property
    def bodies(self) -> tuple[str, str]:
        return self.nodes

    def contribute(self, assembly: Assembly) -> None:
        key = f"{self.section}.{self.name}"
        coordinates = _translations(assembly, self.nodes, key) or ("x", "y")
        indices, ground, d = _ends(self, assembly, coordinates)
        used = ["xyz".index(c) for c in coordinates]
        if np.any(np.delete(d, used)):
            raise ModelError(f"lies out of its nodes' coordinates ({', '.join(coordinates)})", key)
        length = float(np.linalg.norm(d))
        n = d[used] / length
        K = _pair(fe.bar_stiffness(self.E, self.A, length), np.outer(n, n))
        M = _pair(fe.bar_mass(self.rho * self.A, length, self.mass), np.eye(len(used)))
        _add(self, assembly, indices, ground, K, M)

    def describe(self) -> list[dict[str, Any]]:
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": list(self.nodes),
                 "values": {"E": float(self.E), "A": float(self.A), "rho": float(self.rho)},
                 "mass": self.mass}]


@dataclass(frozen=True, eq=False)
class ShaftMember(BaseElement):
    """A two-node shaft in torsion: GJ/L on the rotation about its axis, which is a global axis
    (x, y or z: the nodes' coordinate rx, ry or rz).

    Parameters
    ----------
    name : str
    nodes : (str, str)
    G : float
        Shear modulus (Pa).
    J : float
        Torsion constant (m⁴).
    rho : float
        Density (kg/m³).
    polar : float
        The polar moment of area (m⁴): the inertia per length is ρ·polar (= J for a circle).
    mass : {"consistent", "lumped"}
    """

    name: str
    nodes: tuple[str, str]
    G: float
    J: float
    rho: float
    polar: float
    mass: str = fe.CONSISTENT
    section = "shafts"
    what = "shaft"
    drawing = "beam"

    def __post_init__(self) -> None:
        _positive(self, "G", "J", "rho", "polar")
        _check_member(self)

    @property
    def bodies(self) -> tuple[str, str]:
        return self.nodes

    @staticmethod
    def axis_coordinate(d: Sequence[float]) -> str | None:
        """rx, ry or rz: the rotation about the global axis ``d`` lies along; None off the axes."""
        along = [i for i, c in enumerate(d) if c]
        return "r" + "xyz"[along[0]] if len(along) == 1 else None

    def contribute(self, assembly: Assembly) -> None:
        key = f"{self.section}.{self.name}"
        a, b = (assembly.coordinates(n, key)[0] for n in self.nodes)
        if a is None or b is None:
            raise ModelError("a shaft joins two nodes, not the ground (hold a node's coordinates "
                             "instead)", key)
        d = [float(q) - float(p) for p, q in zip(a.position, b.position)]
        coordinate = self.axis_coordinate(d)
        if coordinate is None:
            if not any(d):
                raise ModelError("has zero length (its nodes are at one point)", key)
            raise ModelError("a shaft lies along a global axis (x, y or z): its torsion is the rotation "
                             "about that axis (use a beam in space for another direction)", key)
        indices, ground, _ = _ends(self, assembly, (coordinate,))
        length = math.sqrt(sum(c * c for c in d))
        K = fe.bar_stiffness(self.G, self.J, length)
        M = fe.bar_mass(self.rho * self.polar, length, self.mass)
        _add(self, assembly, indices, ground, K, M)

    def describe(self) -> list[dict[str, Any]]:
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": list(self.nodes),
                 "values": {"G": float(self.G), "J": float(self.J), "rho": float(self.rho),
                            "polar": float(self.polar)}, "mass": self.mass}]


@dataclass(frozen=True, eq=False)
class NodeBody(BaseElement):
    """A mass with rotary inertia carried by a node (at the node: its centre of mass).

    Parameters
    ----------
    name : str
    node : str
        The node that carries it.
    mass : float
        kg, on the node's translations.
    inertia : 3×3 nested sequence, optional
        About the node (kg·m², global axes), on the node's rotations (none: nothing on them).
    """

    name: str
    node: str
    mass: float
    inertia: Sequence[Sequence[float]] | None = None
    section = "bodies"
    what = "body"
    drawing = ""

    def __post_init__(self) -> None:
        key = f"{self.section}.{self.name}"
        m = float(self.mass)
        if not (math.isfinite(m) and m > 0):
            raise ModelError(f"mass must be positive and finite, got {m:g}", f"{key}.mass")
        if self.inertia is not None:
            tensor = np.array([[float(v) for v in row] for row in self.inertia])
            if tensor.shape != (3, 3) or not np.isfinite(tensor).all() or np.abs(tensor - tensor.T).max() > \
                    1e-12 * np.abs(tensor).max() or np.linalg.eigvalsh(tensor).min() < 0:
                raise ModelError("inertia must be a symmetric 3×3 tensor, positive semi-definite",
                                 f"{key}.inertia")

    @property
    def bodies(self) -> tuple[str]:
        return (self.node,)

    def contribute(self, assembly: Assembly) -> None:
        key = f"{self.section}.{self.name}"
        node, index = assembly.coordinates(self.node, f"{key}.at")
        if node is None:
            raise ModelError("a body is carried by a node, not by the ground", f"{key}.at")
        coordinates = [c for c in node.dofs if index.get(c, -1) >= 0]
        block = np.zeros((len(coordinates), len(coordinates)))
        for i, a in enumerate(coordinates):
            for j, b in enumerate(coordinates):
                if a in ROTATIONS and b in ROTATIONS:
                    if self.inertia is not None:
                        block[i, j] = float(self.inertia[ROTATIONS.index(a)][ROTATIONS.index(b)])
                elif a == b:
                    block[i, j] = float(self.mass)
        assembly.add_block("mass", self, [index[c] for c in coordinates], block)

    def describe(self) -> list[dict[str, Any]]:
        values: dict[str, Any] = {"m": float(self.mass)}
        if self.inertia is not None:
            values["inertia"] = [[float(v) for v in row] for row in self.inertia]
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": [self.node],
                 "values": values}]


def mechanism(stiffness: np.ndarray, dofs: Sequence[str], rtol: float | None = None) -> list[str]:
    """The coordinates that move in a mechanism of a structure: those of K's null space.

    Parameters
    ----------
    stiffness : ndarray, shape (n, n)
        K (symmetric), dense.
    dofs : sequence of str
        The DOF names.
    rtol : float, optional
        An eigenvalue of the diagonally scaled K (unit diagonal) below ``rtol`` is zero; default
        100·n·ε, the rounding of the eigenvalues (a sound mesh's smallest is of the order of
        (h/L)⁴: 3e-10 with 200 elements, against 1.3e-11 at n = 600).

    Returns
    -------
    list of str
        The DOFs with a component over 1e-3 of the largest in some null vector, in order; empty
        when K is positive definite (the supports hold the structure).
    """
    K = np.asarray(stiffness, dtype=float)
    d = np.diag(K).copy()
    free = d <= 0
    scale = np.where(free, 1.0, 1.0 / np.sqrt(np.where(free, 1.0, d)))
    S = K * scale[:, None] * scale[None, :]
    S[free, :] = 0.0
    S[:, free] = 0.0
    values, vectors = np.linalg.eigh((S + S.T) / 2)
    tol = 100 * len(d) * np.finfo(float).eps if rtol is None else rtol
    null = vectors[:, values < tol * max(1.0, float(values.max(initial=0.0)))]
    moving = free.copy()
    for v in null.T:
        moving |= np.abs(v) > 1e-3 * np.abs(v).max()
    return [dof for dof, m in zip(dofs, moving) if m]
