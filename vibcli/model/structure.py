"""Structures: bodies, nodes and finite elements assembled in floating point, dense or sparse.

An assembly with dense blocks (finite elements), gyroscopic blocks or nonlinear forces is built
here: M, K and C are summed from triplets (each body's mass block, each block's rows and columns
at its free DOFs, each rank-one term value·g gᵀ) into a :class:`~vibcli.model.matrices.Dense`
matrix for a small model and a :class:`~vibcli.model.matrices.Sparse` one (scipy.sparse) for a
large one.  A coordinate the support holds has no DOF: what a block couples to it is the
structure's coupling to a rigid motion of the ground (``Geometry.ground_stiffness``,
``ground_damping`` and ``ground_mass``, each (n, 6)), so that support motion loads it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ModelError
from . import checks
from .assembly import Assembler, initial_state, resolve_reference
from .dampers import DamperSet
from .dense import contributions
from .geometry import Geometry
from .matrices import Dense, Operator, Sparse
from .system import PLANAR, SPATIAL, Initial, Reference, System

__all__ = ["structure_system", "rigid_motions", "DENSE_MAX"]

#: Models with at most this many DOFs are assembled densely (LAPACK); larger ones sparse.
DENSE_MAX = 600


class _Triplets:
    """Blocks of one matrix at their indices, summed when the matrix is formed: the blocks are
    kept as they come and their rows, columns and values made at once per block size (a mesh's
    thousands of equal-sized element blocks in a few array operations, not one each)."""

    def __init__(self) -> None:
        self.indices: dict[int, list[Sequence[int]]] = {}
        self.blocks: dict[int, list[np.ndarray]] = {}

    def add(self, indices: Sequence[int], block: np.ndarray) -> None:
        k = len(indices)
        self.indices.setdefault(k, []).append(indices)
        self.blocks.setdefault(k, []).append(block)

    @property
    def empty(self) -> bool:
        return not any(np.any(b) for blocks in self.blocks.values() for b in blocks)

    def triplets(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(rows, columns, values) of every block's entries at DOFs (a held coordinate, index < 0,
        dropped)."""
        rows, cols, values = [], [], []
        for k, indices in self.indices.items():
            index = np.asarray(indices, dtype=np.intp).reshape(len(indices), k)   # (B, k)
            block = np.asarray(self.blocks[k], dtype=float).reshape(len(indices), k, k)
            r = np.broadcast_to(index[:, :, None], block.shape)
            c = np.broadcast_to(index[:, None, :], block.shape)
            keep = (r >= 0) & (c >= 0)
            rows.append(r[keep])
            cols.append(c[keep])
            values.append(block[keep])
        if not rows:
            return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp), np.zeros(0)
        return np.concatenate(rows), np.concatenate(cols), np.concatenate(values)

    def operator(self, n: int, sparse: bool) -> Operator:
        rows, cols, values = self.triplets()
        if sparse:
            import scipy.sparse as sp

            return Sparse(sp.coo_matrix((values, (rows, cols)), shape=(n, n)).tocsr())
        out = np.zeros((n, n))
        np.add.at(out, (rows, cols), values)
        return Dense(out)


def _ground_coupling(block: np.ndarray, indices: Sequence[int], ground: np.ndarray | None,
                     target: np.ndarray) -> None:
    """Add block[free, held] @ ground[held] to the rows of ``target`` (n, 6) at the free DOFs."""
    if ground is None:
        return
    index = np.asarray(indices)
    free, held = np.flatnonzero(index >= 0), np.flatnonzero(index < 0)
    if len(free) and len(held):
        np.add.at(target, index[free], block[np.ix_(free, held)] @ ground[held])


def structure_system(name: str, assembly: Assembler, elements: Sequence, *,
                     reference: Reference | None = None, initial: Initial | None = None,
                     description: str = "") -> System:
    """The system of a structure an :class:`~vibcli.model.assembly.Assembler` collected.

    Parameters
    ----------
    name : str
        The system's name.
    assembly : Assembler
        After every element contributed (bodies and nodes, blocks, rank-one terms, gyroscopic
        blocks, nonlinear forces).
    elements : sequence of elements
        The elements (kept in the system).
    reference : Reference, optional
        The symbols m and k; a value left None is M[0][0] and K[0][0], the first DOF's.
    initial : Initial, optional
        Per-DOF initial conditions, by DOF name (``B.y``).
    description : str
        Free text about the system.

    Raises
    ------
    ModelError
        Links of a network between bodies (they need points), a coordinate with no mass, an
        ω² beyond double range, an indefinite M or K.
    """
    for e, _, _ in (*assembly.links["stiffness"], *assembly.links["damping"]):
        raise ModelError(f"a {e.what} between bodies or nodes needs its geometry: 'at' (a mount), or 'from' "
                         "and 'to'", f"{e.section}.{e.name}")
    dofs = tuple(assembly.dofs)
    n = len(dofs)
    sparse = n > DENSE_MAX
    matrices = {m: _Triplets() for m in ("mass", "stiffness", "damping")}
    ground = {m: np.zeros((n, 6)) for m in ("mass", "stiffness", "damping")}
    for start, mass_block in assembly.mass_blocks:
        if len(mass_block):
            values = np.array([[float(v) for v in row] for row in mass_block], dtype=float)
            matrices["mass"].add(range(start, start + len(values)), values)
    for term in assembly.terms:
        g = np.array([float(v) for v in term.g])
        value = float(term.value)
        matrices[term.matrix].add(term.indices, value * np.outer(g, g))
        if term.ground is not None:
            np.add.at(ground[term.matrix], np.asarray(term.indices, dtype=np.intp),
                      value * g[:, None] * np.array([float(v) for v in term.ground])[None, :])
    for block in assembly.blocks:
        matrices[block.matrix].add(block.indices, block.values)
        _ground_coupling(block.values, block.indices, block.ground, ground[block.matrix])
    M = matrices["mass"].operator(n, sparse)
    K = matrices["stiffness"].operator(n, sparse)
    _check_masses(M, K, dofs)
    if isinstance(M, Dense):
        checks.positive_definite(M.dense(), key="bodies")
    rigid = _rigid_shapes(M, K, rigid_motions(assembly))
    damping = None
    if not matrices["damping"].empty:
        damping = DamperSet(matrices["damping"].operator(n, sparse))
    gyroscopic = None
    if assembly.gyroscopic:
        G = _Triplets()
        for block in assembly.gyroscopic:
            G.add(block.indices, block.values)
        gyroscopic = G.operator(n, sparse)
    diagonal_m, diagonal_k = M.diagonal(), K.diagonal()
    positive = np.flatnonzero(diagonal_k > 0)
    _, _, resolved = resolve_reference(reference, float(diagonal_m[0]),
                                       float(diagonal_k[positive[0]]) if len(positive) else 1.0,
                                       "the first DOF's mass and stiffness")
    key = "reference" if reference is not None and reference.mass is not None else _key(dofs[0])
    checks.ratio(resolved.stiffness, resolved.mass, key, "ω₀² = k/m")
    bodies = tuple(b for b, _ in assembly.bodies.values())
    planar = all(c in ("x", "y", "rz") for b in bodies for c in b.dofs)
    geometry = Geometry(bodies, planar, contributions(assembly, n), ground["stiffness"], ground["damping"],
                        ground["mass"])
    return System(name=name, units=PLANAR if planar else SPATIAL, dofs=dofs, mass=M, stiffness=K,
                  reference=resolved, rigid_body_shapes=rigid, damping=damping,
                  initial=initial_state(initial, dofs), elements=tuple(elements), description=description,
                  geometry=geometry, warnings=tuple(assembly.warnings), gyroscopic=gyroscopic,
                  nonlinear=tuple(assembly.nonlinear))


def _key(dof: str) -> str:
    """The input key of a DOF's body or node (``nodes.B`` for ``B.y``)."""
    return dof.rpartition(".")[0] or dof


def _check_masses(M: Operator, K: Operator, dofs: Sequence[str]) -> None:
    """Every DOF has mass, and its ω² (Σ|K_i·| / M_ii) is within double range."""
    m = M.diagonal()
    for i in np.flatnonzero(~(m > 0))[:1]:
        raise ModelError(f"the coordinate {dofs[i]} has no mass (a node that only massless elements "
                         "reach, or a lumped mass with no rotary inertia)", _key(dofs[i]))
    k = K.abs_times(np.ones(len(dofs)))
    for i in np.flatnonzero(k > 0).tolist():
        if not np.finfo(float).tiny <= k[i] / m[i] < np.inf:
            checks.ratio(float(k[i]), float(m[i]), _key(dofs[i]), f"Σ|K[{dofs[i]}]| / M[{dofs[i]}]")


def rigid_motions(assembly: Assembler) -> np.ndarray:
    """The six rigid motions of every body and node (x, y, z, rx, ry, rz of all of them together
    about the origin) at the DOFs, shape (n, 6): row i is how DOF i moves per unit rigid motion."""
    rows, points, axes = [], [], []
    for body, index in assembly.bodies.values():
        point = None
        for c, i in index.items():
            if i >= 0:
                if point is None:
                    point = [float(v) for v in body.position]
                rows.append(i)
                points.append(point)
                axes.append("xyz".index(c[-1]) + (3 if c.startswith("r") else 0))
    R = np.zeros((len(assembly.dofs), 6))
    if not rows:
        return R
    # a rotation moves by e·θ; a translation along e by e·t + θ·(p × e) (support_vector's rows, at once)
    at, p, a = np.asarray(rows), np.asarray(points, dtype=float).reshape(-1, 3), np.asarray(axes)
    R[at, a] = 1.0
    e = np.zeros((len(at), 3))
    moved = a < 3
    e[np.flatnonzero(moved), a[moved]] = 1.0
    R[at[moved], 3:] = np.cross(p[moved], e[moved])
    return R


def _rigid_shapes(M: Operator, K: Operator, R: np.ndarray) -> np.ndarray:
    """The rigid-body modes: the combinations of the rigid motions ``R`` (n, 6) that K annihilates,
    M-orthogonal, shape (n, r).

    A rigid motion that moves a held coordinate or stretches a spring to ground is resisted at
    those DOFs: K·r there is of the order of |K|·|r|, while an admissible one leaves only the
    rounding of the element matrices (each is exact on rigid motions to rounding).  (Deciding it
    from K's eigenvalues fails on a fine mesh: its condition number exceeds 1/ε.)
    """
    keep = np.flatnonzero(np.abs(R).max(axis=0) > 0)
    R = R[:, keep]
    if not R.shape[1]:
        return np.zeros((R.shape[0], 0))
    residual = K.times(R)
    scale = K.abs_times(np.abs(R)).max(axis=1)
    rows = scale > 0
    if not rows.any():
        null = R
    else:
        W = residual[rows] / scale[rows, None]
        # V only (k × k, k ≤ 6): the full U of a fine mesh's rows would be n × n
        _, sigma, vt = np.linalg.svd(W, full_matrices=W.shape[0] < W.shape[1])
        sigma = np.concatenate([sigma, np.zeros(vt.shape[0] - len(sigma))])
        null = R @ vt[sigma <= 1e3 * np.finfo(float).eps * np.sqrt(R.shape[0])].T
    if null.shape[1]:
        gram = null.T @ M.times(null)
        w, u = np.linalg.eigh((gram + gram.T) / 2)
        # a combination of the rigid motions that moves no DOF (a rotor off the origin: the turn
        # about its axis less the translations it makes there) is no mode: its M-norm is rounding
        scale = float(np.einsum("ij,ij->j", R, M.times(R)).max())  # the rigid motions' own M-norms
        null = null @ u[:, w > 1e-12 * scale]
    return null
