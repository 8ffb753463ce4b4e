"""The geometry of a system of rigid bodies or a structure: what is drawn and checked — its bodies,
each rank-one term of K and C (:class:`Contribution`) — and its coupling to a rigid motion of the
ground (:class:`Geometry`, a :class:`~vibcli.model.system.System`'s ``geometry``; a network has
none).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Contribution", "Geometry"]


@dataclass(frozen=True, eq=False)
class Contribution:
    """One rank-one term value·g gᵀ of K or C of a system of rigid bodies (what ``vib check`` shows).

    Attributes
    ----------
    element, section : str
        The spring's (damper's) name and section (``springs``, ``dampers``).
    label : str
        The term within its element: ``""``, an axis of a three-axis mount (``"x"``), a rotation.
    matrix : str
        ``"stiffness"`` or ``"damping"``.
    rate : float
        k (N/m, N·m/rad) or c (N·s/m, N·m·s/rad) of the term.
    g : ndarray, shape (n,)
        The elongation (relative rotation) per unit of each DOF along the unit direction: δ = g·q.
    bodies : (str, str)
        The two ends (a body or ``"ground"``).
    points : (point or None, point or None)
        The attachment points (global, m, 3 components); None for a rotation.
    direction : (float, float, float)
        The unit line of action (the axis of a rotation), global.
    drawing : str
        How its element is drawn (the element's ``drawing``: ``"spring"``, ``"damper"``).
    """

    element: str
    section: str
    label: str
    matrix: str
    rate: float
    g: np.ndarray
    bodies: tuple[str, str]
    points: tuple
    direction: tuple[float, float, float]
    drawing: str = "spring"


@dataclass(frozen=True, eq=False)
class Geometry:
    """The drawing of a system of rigid bodies: its bodies, each term of K and C, the ground coupling.

    Attributes
    ----------
    bodies : tuple of RigidBody
        In file order (their DOFs are the system's, in that order).
    planar : bool
        Every coordinate is one of x, y, rz (motion in the x–y plane).
    contributions : tuple of Contribution
    ground_stiffness, ground_damping : ndarray, shape (n, 6)
        K_qg and C_qg: the coupling of the DOFs to a rigid motion w = (x, y, z, rx, ry, rz) of the
        ground about the origin (N/m, N, N·m/rad ...), so that ground motion w(t) loads the system
        with f = −K_qg w − C_qg ẇ.
    ground_mass : ndarray, shape (n, 6), or None
        M_qg, the consistent mass of finite elements coupling the DOFs to held coordinates (the
        load −M_qg ẅ of an accelerating support); None where no element couples them.
    poses : dict of str to ndarray (6, n), or None
        With bodies on pivots (:mod:`vibcli.model.joints`): each body's ∂(x, y, z, rx, ry, rz)/∂q,
        the motion of its reference point over the DOFs; None when every body's coordinates are
        its own.
    gravity_stiffness : ndarray, shape (n,), or None
        What gravity adds to K's diagonal through the pins (N·m/rad on the angles, 0 elsewhere:
        K_g of :mod:`vibcli.model.joints`); None without pins or gravity.
    """

    bodies: tuple
    planar: bool
    contributions: tuple[Contribution, ...]
    ground_stiffness: np.ndarray
    ground_damping: np.ndarray
    ground_mass: np.ndarray | None = None
    poses: dict[str, np.ndarray] | None = None
    gravity_stiffness: np.ndarray | None = None

    def base_vectors(self, axis: str) -> tuple[np.ndarray, np.ndarray]:
        """(k_g, c_g), each (n,): the loads −K_qg w and −C_qg w of a unit rigid translation of the
        ground along ``axis`` (``"x"``, ``"y"`` or ``"z"``): f = (k_g + iΩc_g)·Y for ground motion Y."""
        w = np.zeros(6)
        w["xyz".index(axis)] = 1.0
        return -(self.ground_stiffness @ w), -(self.ground_damping @ w)
