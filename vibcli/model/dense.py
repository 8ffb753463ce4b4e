"""Systems with dense M and K: the matrix form, and rigid bodies assembled from their drawing.

:func:`matrix_system` takes M and K whole.  :func:`body_system` builds a system of rigid bodies
from what its elements contributed to the :class:`~vibcli.model.build.Assembler`: M from the
bodies' mass blocks, K and C as Σ value·g gᵀ over the terms of the springs and dampers at points,
formed in exact rational arithmetic (a double is an exact binary fraction), so that the number of
rigid-body modes is the exact nullity of K as given (:mod:`vibcli.model.exact`), as for the
matrix form.  Geometry models are small: dense is fine.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, cast

import numpy as np

from ..errors import ModelError
from . import checks, joints
from .assembly import Assembler, initial_state, resolve_reference
from .dampers import DamperSet
from .elements import Number, length_scale, unit_vector
from .exact import EXACT_RANK_MAX, exact_inverse, exact_nullity, rayleigh_ritz_exact
from .geometry import Contribution, Geometry
from .matrices import Dense
from .pendulum import large_angle_forces
from .system import EXACT_MAX_DOF, MATRIX, PLANAR, SPATIAL, Initial, Reference, System

if TYPE_CHECKING:
    from .system import ExactMatrix

__all__ = ["matrix_system", "body_system", "dense_rigid_shapes", "contributions", "stiffness_of_flexibility"]


def _exact_null_space(given_m, given_k, M: np.ndarray, K: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    """The null space of K within ``candidates`` (eigenvectors whose eigenvalues are too small to be
    told from 0 numerically), decided for the values as given: exact Fractions where the input
    was exact, else the doubles.

    Its dimension is the exact nullity of K; where fewer than all candidates are null, the null
    vectors are the lowest Ritz vectors of the candidates' span with the projections formed
    exactly.  Beyond ``EXACT_RANK_MAX`` DOF every candidate is kept (numerical decision).
    """
    if len(K) > EXACT_RANK_MAX:
        return candidates
    exact = all(isinstance(v, Fraction) for row in [*given_k, *given_m] for v in row)
    Kx = [list(r) for r in given_k] if exact else K
    Mx = [list(r) for r in given_m] if exact else M
    rigid = exact_nullity(Kx)
    if rigid >= candidates.shape[1]:
        return candidates
    if rigid == 0:
        return candidates[:, :0]
    _, vectors = rayleigh_ritz_exact(Kx, Mx, candidates)
    return vectors[:, :rigid]


def dense_rigid_shapes(given_m: Sequence[Sequence[Number]], given_k: Sequence[Sequence[Number]],
                       M: np.ndarray, K: np.ndarray, key: str = "stiffness_matrix") -> np.ndarray:
    """The rigid-body shapes (the null space of K), M-orthogonal, shape (n, r).

    Definiteness and the null space are judged on the mass-scaled D^-½ K D^-½ (D = diag M), so
    that a large mass or stiffness entry does not make a restrained coordinate look free.
    Eigenvalues below the rounding level of the largest cannot be told from 0 in floating point:
    the number of rigid-body modes is then the exact nullity of K as given (``given_k``, exact
    Fractions where the input was exact; a real mode is never reported as rigid).

    Parameters
    ----------
    given_m, given_k : (n, n) nested sequences
        M and K as given (Fractions, or floats).
    M, K : ndarray, shape (n, n)
        The same as symmetric float matrices.
    key : str
        The input key an indefinite K is reported at.
    """
    n = len(K)
    d = 1.0 / np.sqrt(np.diag(M))
    k_eigs, k_vecs = np.linalg.eigh(K * np.outer(d, d))
    if k_eigs[0] < -1e-10 * max(abs(k_eigs[-1]), 1e-300):
        lowest = np.linalg.eigvalsh(K)[0]
        raise ModelError(f"must be positive semi-definite (has eigenvalue {lowest:.6g})", key)
    resolution = 1e3 * n * np.finfo(float).eps * max(abs(k_eigs[-1]), 1e-300)
    small = int(np.count_nonzero(k_eigs <= resolution))
    null = d[:, None] * k_vecs[:, :small]
    if small:
        null = _exact_null_space(given_m, given_k, M, K, null)
    if null.shape[1]:  # M-orthogonal
        gram = null.T @ M @ null
        _, u = np.linalg.eigh(gram / 2 + gram.T / 2)
        null = null @ u
    return null


def stiffness_of_flexibility(flexibility: Sequence[Sequence[Number]], n: int,
                             key: str = "flexibility_matrix") -> list[list[Number]]:
    """K = F⁻¹ of a flexibility (influence-coefficient) matrix F, shape (n, n): aᵢⱼ is the
    displacement of coordinate i under a unit force at j (m/N; rad/(N·m) for a moment).

    Exact (Fractions) when every entry is exact (a file of at most EXACT_MAX_DOF coordinates),
    else in floating point.  Refused (naming ``key``): not a symmetric n×n matrix, not positive
    definite (a flexibility exists only where the supports hold every rigid motion).

    >>> from fractions import Fraction as Fr
    >>> stiffness_of_flexibility([[Fr(2), Fr(1)], [Fr(1), Fr(1)]], 2)
    [[Fraction(1, 1), Fraction(-1, 1)], [Fraction(-1, 1), Fraction(2, 1)]]
    """
    F = checks.symmetric(flexibility, n=n, key=key)
    try:
        checks.positive_definite(F, key=key)
    except ModelError:
        raise ModelError("must be positive definite: a flexibility matrix exists only for a structure "
                         "its supports hold (give stiffness_matrix for one that can move rigidly)",
                         key) from None
    if all(isinstance(v, Fraction) for row in flexibility for v in row):
        return cast("list[list[Number]]", exact_inverse(flexibility))
    K = np.linalg.inv(F)
    return (K / 2 + K.T / 2).tolist()


def matrix_system(name: str, dofs: Sequence[str], mass_matrix: Sequence[Sequence[Number]],
                  stiffness_matrix: Sequence[Sequence[Number]], *, reference: Reference | None = None,
                  initial: Initial | None = None, description: str = "",
                  stiffness_key: str = "stiffness_matrix") -> System:
    """A system given by its matrices (coupled coordinates, e.g. bounce and pitch).

    Parameters
    ----------
    name : str
        The system's name.
    dofs : sequence of str, length n
    mass_matrix : (n, n) nested sequence
        Symmetric positive definite.
    stiffness_matrix : (n, n) nested sequence
        Symmetric positive semi-definite.
    reference : Reference, optional
        The symbols m and k; a value left None is the first diagonal entry of M (of K, the first
        positive one).
    initial : Initial, optional
        Per-DOF initial conditions (m and m/s, or rad and rad/s).
    description : str
        Free text about the system.
    stiffness_key : str
        The key errors about K name (``flexibility_matrix`` when K is its inverse).

    Raises
    ------
    ModelError
        Wrong shapes, non-symmetric, M not positive definite, K indefinite.
    """
    dofs = tuple(dofs)
    n = len(dofs)
    if n == 0:
        raise ModelError("the system has no degrees of freedom", "dofs")
    if len(set(dofs)) != n:
        dup = next(d for d in dofs if dofs.count(d) > 1)
        raise ModelError(f"DOF '{dup}' is listed twice", "dofs")
    M = checks.symmetric(mass_matrix, n=n, key="mass_matrix")
    K = checks.symmetric(stiffness_matrix, n=n, key=stiffness_key)
    checks.positive_definite(M, key="mass_matrix")
    checks.scale(M, K, dofs, stiffness_key)
    null = dense_rigid_shapes(mass_matrix, stiffness_matrix, M, K, stiffness_key)
    positive = [stiffness_matrix[i][i] for i in range(n) if float(stiffness_matrix[i][i]) > 0]
    m_ref, k_ref, resolved = resolve_reference(reference, mass_matrix[0][0], positive[0] if positive else
                                               Fraction(1),
                                               "first diagonal entries of mass_matrix and "
                                               + ("stiffness_matrix" if stiffness_key == "stiffness_matrix"
                                                  else "K = flexibility_matrix⁻¹"))
    key = "reference" if reference is not None and reference.mass is not None else "mass_matrix"
    checks.ratio(resolved.stiffness, resolved.mass, key, "ω₀² = k/m")
    exact_m = exact_k = None
    flat = [v for rows in (mass_matrix, stiffness_matrix) for row in rows for v in row]
    if n <= EXACT_MAX_DOF and all(isinstance(v, Fraction) for v in (*flat, m_ref, k_ref)):
        m_ref, k_ref = Fraction(m_ref), Fraction(k_ref)
        exact_m = tuple(tuple(mass_matrix[i][j] / m_ref for j in range(n)) for i in range(n))
        exact_k = tuple(tuple(stiffness_matrix[i][j] / k_ref for j in range(n)) for i in range(n))
        if any(exact_m[i][j] != exact_m[j][i] or exact_k[i][j] != exact_k[j][i]
               for i in range(n) for j in range(n)):
            exact_m = exact_k = None  # symmetric only to rounding: no exact form
    return System(name=name, units=MATRIX, dofs=dofs, mass=Dense(M), stiffness=Dense(K), reference=resolved,
                  rigid_body_shapes=null, initial=initial_state(initial, dofs),
                  exact_mass_ratio=cast("ExactMatrix | None", exact_m),  # Fractions: every entry is one
                  exact_stiffness_ratio=cast("ExactMatrix | None", exact_k), description=description)


def _exact(v: Number) -> Fraction:
    return v if isinstance(v, Fraction) else Fraction(v)


def _is_exact(v: object) -> bool:
    return isinstance(v, (Fraction, int)) and not isinstance(v, bool)


Exact = list[list[Fraction]]


def _matrices(assembly, n: int) -> tuple[dict[str, Exact], dict[str, Exact], bool]:
    """M, K, C (n×n) and the ground couplings K_qg, C_qg (n×6), exactly, and whether every value
    was an exact input (no float anywhere)."""
    zero = Fraction(0)
    square = {m: [[zero] * n for _ in range(n)] for m in ("mass", "stiffness", "damping")}
    ground = {m: [[zero] * 6 for _ in range(n)] for m in ("stiffness", "damping")}
    for start, block in assembly.mass_blocks:
        for i, row in enumerate(block):
            for j, v in enumerate(row):
                square["mass"][start + i][start + j] = _exact(v)
    _add_pinned_mass(assembly, square["mass"])
    for term in assembly.terms:
        matrix, indices, ground_row = term.matrix, term.indices, term.ground
        value = _exact(term.value)
        gq = [_exact(v) for v in term.g]
        target = square[matrix]
        for a, ga in zip(indices, gq):
            if not ga:
                continue
            va = value * ga
            row = target[a]
            for b, gb in zip(indices, gq):
                row[b] += va * gb
            if ground_row is not None:
                for c, gc in enumerate(ground_row):
                    ground[matrix][a][c] += va * _exact(gc)
    return square, ground, _exact_inputs(assembly)


def _add_pinned_mass(assembly, mass: Exact) -> None:
    """Bodies on pins: Σ J_bᵀ M_b J_b over their poses (:mod:`vibcli.model.joints`), exactly."""
    kin = assembly.kinematics() if assembly.pivoted else {}
    for body in assembly.pivoted:
        for (i, j), v in joints.mass_entries(body, kin[body.name]).items():
            mass[i][j] += v


def _exact_inputs(assembly) -> bool:
    """Whether every number the bodies and the terms were given is exact (no float)."""
    for body, _ in assembly.bodies.values():
        inertia = [v for row in body.inertia or () for v in row]
        pin = () if getattr(body, "pivot", None) is None else tuple(body.pivot.at)
        if not all(_is_exact(v) for v in (body.mass, *inertia, *body.position, *pin)):
            return False
    for term in assembly.terms:
        line = term.line
        points = [c for p in (line.start, line.end) if p is not None for c in p]
        if not all(_is_exact(v) for v in (line.value, *line.direction, *points)):
            return False
    return True


def _floats(assembly, exact: Exact, matrix: str) -> np.ndarray:
    """An exact matrix in doubles; one beyond double range names the first element at fault."""
    try:
        return np.array([[float(v) for v in row] for row in exact], dtype=float).reshape(len(exact), -1)
    except OverflowError:
        pass
    key = {"mass": "bodies", "stiffness": "springs", "damping": "dampers"}[matrix]
    for t in assembly.terms:  # the first term whose own entries overflow
        if t.matrix == matrix:
            try:
                float(_exact(t.value) * max((abs(_exact(v)) for v in t.g), default=0) ** 2)
            except OverflowError:
                key = f"{t.element.section}.{t.element.name}"
                break
    raise ModelError(f"the {matrix} matrix overflows double precision (positions or values too large: "
                     "rescale the units)", key)


def contributions(assembly: Assembler, n: int) -> tuple[Contribution, ...]:
    out = []
    for term in assembly.terms:
        matrix, element, indices, g, line = term.matrix, term.element, term.indices, term.g, term.line
        scale, length = length_scale(line.direction)  # |d| = scale·length, in range for any d
        full = np.zeros(n)
        for i, v in zip(indices, g):
            full[i] += float(_exact(v) / scale) / length
        points = (None, None) if line.rotation else \
            tuple(tuple(float(c) for c in p) for p in (line.start, line.end))
        ux, uy, uz = unit_vector(line.direction)  # a line's direction has 3 components
        out.append(Contribution(element.name, element.section, line.label, matrix, float(line.value), full,
                                tuple(element.bodies), points, (ux, uy, uz), element.drawing))
    return tuple(out)


def _check_attached(assembly, gravity: Sequence[float] | None) -> None:
    for e, _, _ in (*assembly.links["stiffness"], *assembly.links["damping"]):
        raise ModelError(f"a {e.what} between bodies needs its geometry: 'at' (a mount), or 'from' and 'to'",
                         f"{e.section}.{e.name}")
    attached = {b for t in assembly.terms for b in t.element.bodies}
    attached |= {b.name for b in assembly.pivoted} | {b.pivot.on for b in assembly.pivoted}
    for name in assembly.bodies:
        if name not in attached:
            raise ModelError(f"'{name}' is attached to no spring or damper", f"bodies.{name}")
    if any(t.matrix == "stiffness" for t in assembly.terms):
        return
    if assembly.pivoted and gravity is None:
        body = assembly.pivoted[0]
        raise ModelError(f"'{body.name}' turns freely on its pivot: no spring and no gravity holds it (a "
                         "mechanism); give 'gravity' or a spring", f"bodies.{body.name}.pivot")
    if not assembly.pivoted:
        raise ModelError("the system has no springs", "springs")


def _add_gravity_stiffness(assembly, square: dict[str, Exact], gravity: Sequence[float] | None
                           ) -> np.ndarray | None:
    """K_g of the pins (:func:`vibcli.model.joints.gravity_stiffness`) added to K exactly; its
    diagonal (n,) in doubles, or None without pins or gravity."""
    if gravity is None or not assembly.pivoted:
        return None
    bodies = [b for b, _ in assembly.bodies.values()]
    added = joints.gravity_stiffness(bodies, assembly.kinematics(), gravity)
    diagonal = np.zeros(len(assembly.dofs))
    for j, v in added.items():
        square["stiffness"][j][j] += v
        diagonal[j] = float(v)
    return diagonal


def _check_stable(assembly, K: np.ndarray, M: np.ndarray, added: np.ndarray | None) -> None:
    """An indefinite K that gravity made so: an inverted pendulum, unstable (one line)."""
    if added is None or not (added < 0).any():
        return
    d = 1.0 / np.sqrt(np.diag(M))
    lowest = float(np.linalg.eigvalsh(K * np.outer(d, d))[0])
    if lowest >= -1e-10 * float(np.abs(K * np.outer(d, d)).max()):
        return
    j = int(np.argmin(added))
    name = assembly.dofs[j].rsplit(".", 1)[0]
    raise ModelError(f"gravity's stiffness of {assembly.dofs[j]} is {added[j]:.6g} N·m/rad (< 0: the weight "
                     f"stands above its pivot, an inverted pendulum) and the springs do not hold it: the "
                     f"system is unstable (K is indefinite)", f"bodies.{name}.pivot")


def body_system(name: str, assembly: Assembler, elements: Sequence, *, reference: Reference | None = None,
                initial: Initial | None = None, description: str = "",
                gravity: Sequence[float] | None = None) -> System:
    """The system of rigid bodies an :class:`~vibcli.model.build.Assembler` collected.

    Parameters
    ----------
    name : str
        The system's name.
    assembly : Assembler
        After every element contributed: the bodies' mass blocks and the rank-one terms.
    elements : sequence of elements
        The elements (kept in the system).
    reference : Reference, optional
        The symbols m and k; a value left None is the first body's mass and the first spring's
        largest rate.
    initial : Initial, optional
        Per-DOF initial conditions (m and m/s, rad and rad/s), by DOF name (``car.y``).
    description : str
        Free text about the system.
    gravity : (gx, gy, gz), optional
        m/s²: the system's gravity; on bodies on pivots it adds its stiffness K_g
        (:mod:`vibcli.model.joints`) to K.

    Raises
    ------
    ModelError
        A 1-D spring between bodies, a body attached to nothing, no springs (and no pendulum
        under gravity), an inverted pendulum the springs do not hold.
    """
    _check_attached(assembly, gravity)
    dofs = tuple(assembly.dofs)
    n = len(dofs)
    square, ground, exact = _matrices(assembly, n)
    added = _add_gravity_stiffness(assembly, square, gravity)
    M, K, C = (_floats(assembly, square[m], m) for m in ("mass", "stiffness", "damping"))
    checks.positive_definite(M, key="bodies")
    checks.scale(M, K, dofs, "bodies")  # before any eigen-solve: an ω² beyond double range is the input's
    _check_stable(assembly, K, M, added)
    null = dense_rigid_shapes(square["mass"], square["stiffness"], M, K, key="springs")
    body = next(iter(assembly.bodies.values()))[0]
    spring = next((t.element for t in assembly.terms if t.matrix == "stiffness"), None)
    if spring is None:  # pendulums held by gravity alone: the first one's J about its pivot and m·g·d
        body = assembly.pivoted[0]
        theta = assembly.bodies[body.name][1]["rz"]
        mass, rate = square["mass"][theta][theta], square["stiffness"][theta][theta]
        source = f"first pendulum {body.name}: its inertia about the pivot and gravity's stiffness"
    else:
        lines = [line for line in spring.lines if not line.rotation] or list(spring.lines)
        mass = body.mass
        rate = max((line.value for line in lines), key=float)  # a mount's largest rate, not a tiny one
        source = f"first body {body.name} and first spring {spring.name}"
    m_ref, k_ref, resolved = resolve_reference(reference, mass, rate, source)
    key = "reference" if reference is not None and reference.mass is not None else "bodies"
    checks.ratio(resolved.stiffness, resolved.mass, key, "ω₀² = k/m")
    exact_m = exact_k = None
    if n <= EXACT_MAX_DOF and exact and _is_exact(m_ref) and _is_exact(k_ref):
        m_ref, k_ref = Fraction(m_ref), Fraction(k_ref)
        exact_m = tuple(tuple(v / m_ref for v in row) for row in square["mass"])
        exact_k = tuple(tuple(v / k_ref for v in row) for row in square["stiffness"])
    damping = None
    if any(t.matrix == "damping" for t in assembly.terms):
        damping = DamperSet(Dense(C))
    bodies = tuple(b for b, _ in assembly.bodies.values())
    planar = all(c in ("x", "y", "rz") for b in bodies for c in b.dofs)
    to_ground = {m: _floats(assembly, ground[m], m) for m in ground}
    poses = None
    if assembly.pivoted:
        poses = {b: _pose_matrix(rows, n) for b, rows in
                 ((b, joints.pose_rows(k)) for b, k in assembly.kinematics().items())}
    geometry = Geometry(bodies, planar, contributions(assembly, n), to_ground["stiffness"],
                        to_ground["damping"], poses=poses, gravity_stiffness=added)
    return System(name=name, units=PLANAR if planar else SPATIAL, dofs=dofs, mass=Dense(M),
                  stiffness=Dense(K), reference=resolved, rigid_body_shapes=null, damping=damping,
                  initial=initial_state(initial, dofs),
                  exact_mass_ratio=exact_m, exact_stiffness_ratio=exact_k, elements=tuple(elements),
                  description=description, geometry=geometry, warnings=tuple(assembly.warnings),
                  gravity=None if gravity is None else tuple(float(c) for c in gravity),
                  nonlinear=large_angle_forces(assembly, gravity))


def _pose_matrix(rows: dict[str, dict[int, Fraction]], n: int) -> np.ndarray:
    """∂(x, y, z, rx, ry, rz)/∂q of a body's reference point (6, n), from its rows x, y, rz."""
    out = np.zeros((6, n))
    for c, row in rows.items():
        for i, v in row.items():
            out[("x", "y", "z", "rx", "ry", "rz").index(c), i] = float(v)
    return out
