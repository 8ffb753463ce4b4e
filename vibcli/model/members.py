"""Nodes and members: the finite elements of beams, bars and frames.

A :class:`Node` is a point of the structure with coordinates (planar ``x, y, rz``; in space any of
``x, y, z, rx, ry, rz``), some of them held by the support; it has no mass of its own.  A
:class:`Beam` joins two nodes and contributes its element matrices
(:mod:`vibcli.model.finite_elements`) in global axes as dense blocks on the nodes' DOFs: K and M
of a planar Euler–Bernoulli frame element (axial and bending), consistent or lumped.  A held
coordinate contributes to the coupling with the support's motion instead of a DOF.

Units: m, kg, Pa (E), m² (A), m⁴ (I), kg/m³ (ρ).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError
from . import finite_elements as fe
from .elements import COORDINATES, ORIGIN, BaseElement, Number, support_row, vector

if TYPE_CHECKING:
    from .protocols import Assembly

__all__ = ["Node", "Beam", "PLANAR_COORDINATES"]

PLANAR_COORDINATES = ("x", "y", "rz")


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
        Its coordinates, a subset of x, y, z, rx, ry, rz (default the plane's x, y, rz).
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

    @property
    def free(self) -> tuple[str, ...]:
        """The coordinates that are DOFs."""
        return tuple(c for c in self.dofs if c not in self.held)

    def contribute(self, assembly: Assembly) -> None:
        free = self.free
        zero = [[0.0] * len(free) for _ in free]
        assembly.add_body(self, free, zero, held=self.held)

    def describe(self) -> list[dict[str, Any]]:
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": [self.name],
                 "position": [float(c) for c in self.position], "dofs": list(self.dofs),
                 "held": list(self.held), "values": {}}]


@dataclass(frozen=True, eq=False)
class Beam(BaseElement):
    """A two-node Euler–Bernoulli beam in the x–y plane (axial and bending; prototype of the
    beam elements).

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
        The consistent mass of the Hermite shape functions or Rao's lumped ρAL/2 per node.
    """

    name: str
    nodes: tuple[str, str]
    E: float
    A: float
    I: float  # noqa: E741 - the second moment of area
    rho: float
    mass: str = fe.CONSISTENT
    section = "beams"
    what = "beam"
    drawing = "beam"

    def __post_init__(self) -> None:
        key = f"{self.section}.{self.name}"
        for field in ("E", "A", "I", "rho"):
            v = float(getattr(self, field))
            if not (math.isfinite(v) and v > 0):
                raise ModelError(f"{field} must be positive and finite, got {v:g}", f"{key}.{field}")
        if self.mass not in (fe.CONSISTENT, fe.LUMPED):
            raise ModelError(f"mass must be consistent or lumped, got {self.mass!r}", f"{key}.mass")
        if self.nodes[0] == self.nodes[1]:
            raise ModelError(f"a beam cannot join '{self.nodes[0]}' to itself", key)

    @property
    def bodies(self) -> tuple[str, str]:
        """The two nodes (as the other elements name what they join)."""
        return self.nodes

    def local_matrices(self, length: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, M) over (u₁, v₁, θ₁, u₂, v₂, θ₂) in the element's axes, shape (6, 6) each."""
        K = fe.planar_frame_stiffness(self.E, self.A, self.I, length)
        M = fe.planar_frame_mass(self.rho * self.A, length, mass=self.mass)
        return K, M

    def contribute(self, assembly: Assembly) -> None:
        key = f"{self.section}.{self.name}"
        ends = [assembly.coordinates(n, key) for n in self.nodes]
        points = []
        indices: list[int] = []
        rows = []
        for node, index in ends:
            if node is None:
                raise ModelError("a beam joins two nodes, not the ground (hold a node's coordinates "
                                 "instead)", key)
            for c in PLANAR_COORDINATES:
                if c not in index:
                    raise ModelError(f"node '{node.name}' has no coordinate {c}: a planar beam needs x, y "
                                     "and rz at both ends", key)
                indices.append(index[c])
                rows.append([float(v) for v in support_row(node.position, c)])
            points.append(np.array([float(v) for v in node.position]))
        d = points[1] - points[0]
        if abs(d[2]) > 0:
            raise ModelError("a planar beam lies in the x–y plane (its nodes have z = 0)", key)
        length = float(np.hypot(d[0], d[1]))
        if not length > 0:
            raise ModelError("has zero length (its nodes are at one point)", key)
        T = fe.planar_rotation(d[0], d[1])
        K, M = self.local_matrices(length)
        ground = np.array(rows)
        assembly.add_block("stiffness", self, indices, fe.global_matrix(K, T), ground)
        assembly.add_block("mass", self, indices, fe.global_matrix(M, T), ground)

    def describe(self) -> list[dict[str, Any]]:
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": list(self.nodes),
                 "values": {"E": float(self.E), "A": float(self.A), "I": float(self.I),
                            "rho": float(self.rho)}, "mass": self.mass}]
