"""Undamped modal analysis: natural frequencies and mode shapes of a System.

Solves K φ = ω² M φ by reducing it to a symmetric standard eigenproblem
(M = L Lᵀ, C = L⁻¹ K L⁻ᵀ) and ``numpy.linalg.eigh`` — no SciPy import, so
the ``vib modes`` path starts fast.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property

import numpy as np

from ..errors import ParameterError, VibError
from ..model.exact import exact_residuals, rayleigh_ritz_exact
from ..model.matrices import Dense, Sparse
from ..model.system import EXACT_MAX_DOF, ExactMatrix, System
from .charpoly import exact_characteristic_polynomial, numeric_characteristic_polynomial
from .numerics import symmetric_eigen

__all__ = [
    "NORMALIZATIONS", "RESIDUAL_TOL", "ACCURACY_TOL", "DENSE_MAX", "ModalResult", "modes", "modal_analysis",
    "normalize_shapes",
]

NORMALIZATIONS = ("last", "max", "mass")
#: Relative residual ‖Kφ − ω²Mφ‖∞ / ((‖K‖∞ + ω²‖M‖∞)‖φ‖∞) above which a mode is flagged.
RESIDUAL_TOL = 1e-8
# A component counts as zero (a node) below this fraction of the largest one.
_NODE_TOL = 1e-9
# Components below this fraction of the largest are rounding noise and set to exactly 0.
_ROUNDING_NODE = 1e-12


@dataclass(frozen=True, eq=False)
class ModalResult:
    """Natural frequencies and mode shapes, modes in ascending frequency.

    ``m`` is the number of modes computed: all ``n`` by default, fewer with ``count``.

    Attributes
    ----------
    system : System
    omega_n : ndarray, shape (m,)
        Natural frequencies in rad/s; rigid-body modes are exactly 0.0.
    mode_shapes : ndarray, shape (n, m)
        Column j is the shape of mode j (components in ``system.dofs`` order).
    normalization : str
        ``"last"``, ``"max"`` or ``"mass"``.
    reference_dof : ndarray of int, shape (m,)
        For ``last``/``max``: the DOF scaled to 1 in each mode (for ``mass``:
        the DOF whose sign is made positive).
    rigid_body_modes : int
        How many leading modes are rigid-body modes (ω = 0).
    residuals : ndarray, shape (m,)
        ‖Kφ − ω²Mφ‖∞ / ((‖K‖∞ + ω²‖M‖∞)‖φ‖∞) per mode.
    accuracy : ndarray, shape (m,)
        Estimated relative error of each ω² (0 for rigid-body modes known from
        the topology): (min(‖r‖, 2‖r‖²/gap) + 4eps·‖S + ω²|M||φ|‖) / ω² in the
        M⁻¹-norm (gap: to the nearest other computed ω²) plus
        4eps·|φ|ᵀ|M||φ| (φ mass-normalized, r = Kφ − ω²Mφ, S the rounding scale
        of Kφ: Σ kₛ|φ_a − φ_b| per node for networks, |K||φ| for matrices).
    characteristic_polynomial : tuple of (Fraction or float), or None
        Coefficients of det(K/k − λM/m) in descending powers of λ = (ω/ω₀)²;
        Fractions when exact, None for n > 12 or a partial set of modes.
    method : str
        ``"dense"`` (LAPACK, all modes) or ``"sparse"`` (ARPACK shift-invert).
    notes, warnings : tuple of str
        Remarks on the result (warnings: results that may be inaccurate).
    """

    system: System
    omega_n: np.ndarray
    mode_shapes: np.ndarray
    normalization: str
    reference_dof: np.ndarray
    rigid_body_modes: int
    residuals: np.ndarray
    accuracy: np.ndarray
    characteristic_polynomial: tuple[Fraction | float, ...] | None
    method: str = "dense"
    notes: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()

    @property
    def f_hz(self) -> np.ndarray:
        """Natural frequencies in Hz, shape (m,)."""
        return self.omega_n / (2 * np.pi)

    @property
    def period_s(self) -> np.ndarray:
        """Periods in s, shape (m,); ``inf`` for rigid-body modes."""
        with np.errstate(divide="ignore"):
            return 2 * np.pi / self.omega_n

    @property
    def ratio(self) -> np.ndarray:
        """ω/ω₀, shape (m,)."""
        return self.omega_n / self.system.omega0

    @cached_property
    def modal_mass(self) -> np.ndarray:
        """φⱼᵀ M φⱼ per mode, shape (m,), in kg (kg·m²) for the chosen normalization (one M·Φ for all)."""
        phi = self.mode_shapes
        return np.einsum("ij,ij->j", phi, self.system.mass_times(phi))

    @cached_property
    def energy_fraction(self) -> np.ndarray:
        """The share of each mode's kinetic energy in each coordinate, φᵢ(Mφ)ᵢ / φᵀMφ, shape (n, m):
        each column sums to 1, a decoupled mode has 1 in one coordinate (an entry may be negative
        where M couples coordinates, as a product of inertia does)."""
        phi = self.mode_shapes
        system = self.system
        diagonal = system.mass_diagonal if system.mass_diagonal is not None else (
            system.mass.matrix.diagonal() if isinstance(system.mass, Sparse) else np.diag(system.mass_matrix))
        e_phi = np.frexp(np.abs(phi).max(axis=0, initial=0.0))[1]  # each mode's
        e_m = math.frexp(float(np.abs(diagonal).max(initial=0.0)))[1]
        if abs(e_m) > 250 or (np.abs(e_phi) > 250).any():  # φᵢ(Mφ)ᵢ near the edge of double range (M
            phi = np.ldexp(phi, -e_phi)  # of 1e308 kg): the ratio is free of the scales of each mode and
            m_phi = system.mass_times(np.ldexp(phi, -e_m))  # of M, each brought to about 1 exactly
        else:
            m_phi = system.mass_times(phi)
        return phi * m_phi / np.einsum("ij,ij->j", phi, m_phi)


#: Largest system solved densely by default; larger ones get the lowest DEFAULT_COUNT modes.
DENSE_MAX = 3000
DEFAULT_COUNT = 20
#: Most values (doubles) a modal solution may hold: 2·count·n Lanczos vectors, or n² dense (0.8 GB).
MAX_MODE_VALUES = 100_000_000
#: Estimated relative error of ω² above which a mode is flagged.
ACCURACY_TOL = 1e-6


def _mass_for_normalizing(system: System):
    """M's diagonal (n,) when M is diagonal, else M (n, n): what normalize_shapes takes (a large
    model's scipy.sparse M as it is: never densified, 3.2 GB at 20,000 DOF)."""
    diagonal = system.mass_diagonal
    if diagonal is not None:
        return diagonal
    return system.mass.matrix if isinstance(system.mass, Sparse) else system.mass_matrix


def _eigen_dense(system: System) -> tuple[np.ndarray, np.ndarray]:
    """All eigenvalues ω² (ascending) and M-orthonormal eigenvectors (columns), from K̂ = L⁻¹KL⁻ᵀ
    formed as the damped analyses form it (:class:`~vibcli.analysis.core.Core`), so that its
    eigen-solve is theirs too (:func:`~vibcli.analysis.numerics.symmetric_eigen`)."""
    K = system.stiffness_matrix
    if system.mass_diagonal is not None:
        s = 1.0 / np.sqrt(system.mass_diagonal)  # L⁻¹ = diag(s)
        scaled = (K * s[:, None]) * s[None, :]
        lam, v = symmetric_eigen(scaled / 2 + scaled.T / 2)  # (the same bits as sym's (a + aᵀ)/2 in range)
        return lam, v * s[:, None]
    L = np.linalg.cholesky(system.mass_matrix)
    Linv = np.linalg.inv(L)
    scaled = Linv @ K @ Linv.T
    lam, v = symmetric_eigen(scaled / 2 + scaled.T / 2)  # (halves first: no overflow of the sum)
    return lam, Linv.T @ v


def _eigen_sparse(system: System, count: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``count`` lowest eigenpairs by shift-invert Lanczos (scipy's ARPACK)."""
    from scipy.sparse.linalg import eigsh

    n = system.n
    K = system.stiffness.sparse()
    M = system.mass.sparse()
    ratio = K.diagonal() / M.diagonal()
    free = system.rigid_modes > 0
    sigma = -1e-9 * float(ratio.max()) if free else 0.0
    rng = np.random.default_rng(0)  # a fixed start vector: the same answer every run
    lam, v = eigsh(K, k=count, M=M, sigma=sigma, which="LM", v0=rng.standard_normal(n))
    order = np.argsort(lam)
    lam, v = lam[order], v[:, order]
    # Rayleigh quotients on the original problem: error quadratic in the vector's; in extended
    # precision for assembled matrices (a fine beam mesh's products cancel to 1e-16 of their terms)
    extended = _extended_products(system, v)
    if extended is not None:
        k_v, m_v = extended
        lam = (np.einsum("ij,ij->j", v, k_v) / np.einsum("ij,ij->j", v, m_v)).astype(float)
    else:
        lam = (np.einsum("ij,ij->j", v, system.stiffness_times(v))
               / np.einsum("ij,ij->j", v, system.mass_times(v)))
    order = np.argsort(lam)
    return lam[order], v[:, order]


#: Where numpy's long double is wider than double (80-bit x87 on x86-64 Linux: ε = 1.1e-19), the
#: residuals of a large assembled model are computed in it; elsewhere it is double and nothing changes.
_EPS_EXTENDED = float(np.finfo(np.longdouble).eps)


def _extended_products(system: System, v: np.ndarray):
    """(K·v, M·v) in long double for a model of assembled sparse matrices (a structure's mesh), else
    None (a network's K·v is formed from its springs' differences: already accurate)."""
    stiffness, mass = system.stiffness, system.mass
    if _EPS_EXTENDED >= _EPS or not (isinstance(stiffness, Sparse) and isinstance(mass, Sparse)):
        return None
    wide = np.asarray(v, dtype=np.longdouble)
    return stiffness.matrix.astype(np.longdouble) @ wide, mass.matrix.astype(np.longdouble) @ wide


def normalize_shapes(
    shapes: np.ndarray, mass: np.ndarray, normalization: str = "last"
) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """Scale mode-shape columns.

    Parameters
    ----------
    shapes : ndarray, shape (n, m)
        Mode shapes as columns.
    mass : ndarray, shape (n,) or (n, n), or a scipy.sparse (n, n) matrix
        The mass matrix, or its diagonal.
    normalization : {"last", "max", "mass"}
        ``last``: the last DOF is 1 (the amplitude ratios of the lecture notes);
        where the last DOF sits at a node the largest component is used instead.
        ``max``: the component of largest magnitude is +1.
        ``mass``: φᵀMφ = 1, with the ``last`` reference component positive.
        Components below 1e-12 of the largest are rounding noise at a node and
        are set to exactly 0.

    Returns
    -------
    shapes : ndarray, shape (n, m)
    reference_dof : ndarray of int, shape (m,)
    fallback_modes : list of int
        0-based modes where ``last`` fell back to the largest component.
    """
    if normalization not in NORMALIZATIONS:
        raise VibError(f"unknown normalization '{normalization}' (valid: {', '.join(NORMALIZATIONS)})")
    phi = np.array(shapes, dtype=float, copy=True)
    n, m = phi.shape
    mags = np.abs(phi)
    peak = mags.max(axis=0)
    # First component within rounding of the largest: deterministic under ties.
    largest = np.argmax(mags >= peak * (1 - 1e-9), axis=0)
    ref = largest.copy()
    fallback: list[int] = []
    if normalization in ("last", "mass"):
        at_node = mags[-1] <= _NODE_TOL * peak
        ref = np.where(at_node, largest, n - 1)
        if normalization == "last":
            fallback = [int(j) for j in np.flatnonzero(at_node)]
    scale = phi[ref, np.arange(m)]
    if normalization == "mass":
        m_phi = (mass * phi.T).T if mass.ndim == 1 else mass @ phi
        scale = np.sign(scale) * np.sqrt(np.einsum("ij,ij->j", phi, m_phi))
    # Components that are zero to rounding are nodes: print them as 0, not 1e-16.
    phi[mags <= _ROUNDING_NODE * peak] = 0.0
    return phi / scale + 0.0, ref, fallback  # + 0.0 turns -0.0 into 0.0


def _scaled_norm(y: np.ndarray) -> np.ndarray:
    """Euclidean norm of each column without overflow or underflow of the squares."""
    peak = np.abs(y).max(axis=0)
    safe = np.where(peak > 0, peak, 1.0)
    return peak * np.sqrt(np.einsum("ij,ij->j", y / safe, y / safe))


def _inverse_mass_norm(system: System, r: np.ndarray) -> np.ndarray:
    """‖rⱼ‖ in the M⁻¹-norm, √(rⱼᵀM⁻¹rⱼ), per column."""
    return _inverse_mass_norms(system)(r)


def _inverse_mass_norms(system: System):
    """r ↦ ‖rⱼ‖ in the M⁻¹-norm per column, M factored once: its diagonal; a sparse M by scipy's
    sparse LU (a 6000-DOF beam mesh: 0.02 s, against 26 s for three dense Cholesky factorizations and
    general solves of its 6000 × 6000 M); a small dense M by Cholesky."""
    if system.mass_diagonal is not None:
        root = np.sqrt(system.mass_diagonal)[:, None]
        return lambda r: _scaled_norm(r / root)
    if isinstance(system.mass, Sparse):
        from scipy.sparse.linalg import splu  # a large model's: scipy is loaded already

        lu = splu(system.mass.matrix.tocsc())

        def sparse_norms(r: np.ndarray) -> np.ndarray:
            peak = np.abs(r).max(axis=0)
            y = r / np.where(peak > 0, peak, 1.0)
            return peak * np.sqrt(np.maximum(np.einsum("ij,ij->j", y, lu.solve(y)), 0.0))

        return sparse_norms
    L = np.linalg.cholesky(system.mass_matrix)
    return lambda r: _scaled_norm(np.linalg.solve(L, r))


def _checks(system: System, omega_sq: np.ndarray, phi: np.ndarray, k_phi: np.ndarray,
            m_phi: np.ndarray, extended=None, following: float | None = None
            ) -> tuple[np.ndarray, np.ndarray]:
    """Normwise residuals and estimated relative errors of ω², per mode (see ModalResult).

    ``k_phi`` and ``m_phi`` are K·phi and M·phi.  The error estimate adds the
    residual bound |Δω²| ≤ min(‖r‖, 2‖r‖²/gap) in the M⁻¹-norm, the rounding of r itself
    (eps·‖(S + ω²|M||φ|)‖_{M⁻¹}, S from ``System.stiffness_rounding_scale``) and the
    cancellation in φᵀMφ
    (eps·|φ|ᵀ|M||φ| / φᵀMφ, large when M is nearly singular).
    """
    quad_m = np.einsum("ij,ij->j", phi, m_phi)
    inv = 1.0 / np.sqrt(quad_m)
    unit = phi * inv
    r = (k_phi - m_phi * omega_sq) * inv
    rounding_eps = _ROUNDING
    if extended is not None:  # r = Kφ − ω²Mφ in long double: its own rounding 2000× smaller
        k_wide, m_wide = extended
        r = ((k_wide - m_wide * np.asarray(omega_sq, dtype=np.longdouble)) * inv).astype(float)
        rounding_eps = 4 * _EPS_EXTENDED
    ones = np.ones((system.n, 1))
    k_norm = float(system.abs_stiffness_times(ones).max())
    abs_m = system.abs_mass_times
    m_norm = float(abs_m(ones).max())
    abs_unit = np.abs(unit)
    denom = (k_norm + omega_sq * m_norm) * abs_unit.max(axis=0)
    residuals = np.abs(r).max(axis=0) / np.where(denom > 0, denom, 1.0)
    m_abs = abs_m(abs_unit)
    cancel_m = np.einsum("ij,ij->j", abs_unit, m_abs)  # φᵀMφ = 1 for unit
    mass_norms = _inverse_mass_norms(system)  # M factored once for the three norms
    residual = mass_norms(r)
    # |Δω²| ≤ ‖r‖ always, and ≤ ‖r‖²/gap for a Rayleigh quotient (Kato–Temple), the gap
    # being the distance to the nearest other computed ω² (unknown above the last one
    # of a partial set, where the linear bound is kept).
    gap = np.full(len(omega_sq), np.inf)
    if len(omega_sq) > 1:
        d = np.diff(omega_sq)
        gap[:-1] = d
        gap[1:] = np.minimum(gap[1:], d)
    if len(omega_sq) < system.n:
        gap[-1] = 0.0 if following is None else min(gap[-1], abs(following - float(omega_sq[-1])))
    # Relative terms, each divided by ω² analytically so that extreme scales do not overflow:
    # ‖S + ω²|M||φ|‖/ω² ≤ ‖S‖/ω² + ‖|M||φ|‖.
    with np.errstate(divide="ignore", invalid="ignore"):
        shrink = np.where(gap > 0, np.minimum(1.0, residual / (0.5 * gap)), 1.0)
        rounding = mass_norms(system.stiffness_rounding_scale(unit))
        error = (residual * shrink + rounding_eps * rounding) / omega_sq \
            + _ROUNDING * (mass_norms(m_abs) + cancel_m)
        if extended is not None and np.any(error > ACCURACY_TOL):  # (a factorization: only when needed)
            sharper = _shifted_estimate(system, omega_sq, unit, r, rounding_eps * rounding, following)
            if sharper is not None:
                error = np.minimum(error, sharper + _ROUNDING * (mass_norms(m_abs) + cancel_m))
        accuracy = np.where(omega_sq > 0, error, np.where(residual + rounding > 0, np.inf, 0.0))
    return residuals, accuracy


def _shifted_estimate(system: System, omega_sq: np.ndarray, unit: np.ndarray, r: np.ndarray,
                      r_rounding: np.ndarray, following: float | None = None) -> np.ndarray | None:
    """A large assembled model's relative error of ω² from its residuals in the (K − σM)⁻¹-norm, and
    the Rayleigh quotient's own rounding estimated as rounding errors add (at random), per mode;
    None where it cannot be formed.

    The M⁻¹-norm of Kato–Temple's bound weighs the residual's high-frequency part (the rounding of
    the shape, amplified by a fine mesh's stiff elements) as if it were a neighbouring mode's: it
    overstates ω₁²'s error of a 2000-element cantilever 5·10⁴ times.  With φ = φᵢ + Σ cⱼφⱼ
    (M-normalised) and θ its Rayleigh quotient, r = Kφ − θMφ = Σ cⱼ(λⱼ − θ)Mφⱼ, so that
    rᵀ(K − σM)⁻¹r = Σ cⱼ²(λⱼ − θ)²/(λⱼ − σ) for any shift σ below the spectrum, while
    θ − λᵢ = Σ cⱼ²(λⱼ − θ): hence |θ − λᵢ| ≤ rᵀ(K − σM)⁻¹r / minⱼ(|λⱼ − θ|/(λⱼ − σ)), the minimum
    at the computed neighbours (the gap of Kato–Temple's bound; above the last mode of a partial set
    the next ω², ``following``, computed for it).  The residual's own rounding ``r_rounding`` (its
    M⁻¹-norm, per mode) is added to √(rᵀ(K − σM)⁻¹r) through λ_min(K − σM, M) ≥ (θ₁ − σ)/2.  The
    rounding of θ = φᵀKφ (in long double) is estimated by probabilistic rounding-error analysis
    (Higham & Mary 2019: errors of independent roundings add as a root sum of squares) as
    4u·√(Σᵢⱼ (Kᵢⱼφᵢφⱼ)²)/θ, not the worst case u·|φ|ᵀ|K||φ|/θ, which on a fine mesh is 10³ times
    larger than the errors seen (tests/model/test_structures.py).  Formed only where the cheaper
    estimate exceeds ``ACCURACY_TOL`` (its factorization of K − σM doubles the time of a 20,000-DOF
    space frame's modes, whose estimates are 3e-12 without it).
    """
    from scipy.sparse.linalg import splu  # a large model's: scipy is loaded already

    m = len(omega_sq)
    if m < 2 or not np.all(omega_sq[1:] > 0):
        return None
    stiffness, mass = system.stiffness, system.mass
    if not (isinstance(stiffness, Sparse) and isinstance(mass, Sparse)):
        return None
    K, M = stiffness.matrix, mass.matrix
    sigma = -1e-9 * float((K.diagonal() / M.diagonal()).max()) if system.rigid_modes else 0.0
    try:
        lu = splu((K - sigma * M).tocsc())
    except RuntimeError:  # singular: no bound from it
        return None
    q = np.maximum(np.einsum("ij,ij->j", r, lu.solve(r)), 0.0)
    low = 0.5 * (float(omega_sq[min(system.rigid_modes, m - 1)]) - sigma)
    spread = (np.sqrt(q) + r_rounding / np.sqrt(low)) ** 2
    theta = omega_sq
    near = np.full(m, np.inf)
    step = np.abs(np.diff(theta))
    near[:-1] = np.minimum(near[:-1], step / (theta[1:] - sigma))
    near[1:] = np.minimum(near[1:], step / (theta[:-1] - sigma))
    if m < system.n:
        near[-1] = 0.0 if following is None else min(near[-1],
                                                      abs(following - theta[-1]) / (following - sigma))
    squares = unit * unit
    with np.errstate(divide="ignore", invalid="ignore"):
        rounding = _ROUNDING_EXTENDED * np.sqrt(np.einsum("ij,ij->j", squares, K.multiply(K) @ squares))
        return np.where(near > 0, spread / near, np.inf) / theta + rounding / theta


_EPS = float(np.finfo(float).eps)
_ROUNDING = 4 * _EPS  # a few roundings per product
_ROUNDING_EXTENDED = 4 * _EPS_EXTENDED
#: Largest matrix-form system whose ill-resolved modes are refined in exact arithmetic.
EXACT_REFINE_MAX = 200


def _refine_exactly(system: System, lam: np.ndarray, shapes: np.ndarray, ref: np.ndarray,
                    residuals: np.ndarray, accuracy: np.ndarray, which: np.ndarray,
                    normalization: str) -> tuple[np.ndarray, ...]:
    """Refine the modes ``which`` (boolean, shape (m,)) of a matrix-form system exactly.

    A mode far below the rounding level of ‖K‖ (ω² = 0.5 beside 2e13) has an eigh eigenvalue
    that is all rounding, while its shape is accurate (its error is eps·‖K‖/gap).  A Rayleigh–Ritz
    step on the span of those shapes with K and M projected in exact rational arithmetic (on the
    exact input ratios K/k and M/m where the file's values were exact, else on the doubles) gives
    ω² to the accuracy of the shapes; the residual, also formed exactly, bounds the error.
    """
    K: ExactMatrix | np.ndarray
    M: ExactMatrix | np.ndarray
    exact = system.exact_stiffness_ratio is not None and system.exact_mass_ratio is not None
    if system.exact_stiffness_ratio is not None and system.exact_mass_ratio is not None:
        K, M = system.exact_stiffness_ratio, system.exact_mass_ratio
    else:
        K, M = system.stiffness_matrix, system.mass_matrix
    unit = system.reference.stiffness / system.reference.mass if exact else 1.0
    cols = np.flatnonzero(which)
    try:
        with np.errstate(all="raise"):
            ritz, vectors = rayleigh_ritz_exact(K, M, shapes[:, cols])
            r = exact_residuals(K, M, ritz, vectors) * (system.reference.stiffness if exact else 1.0)
            ritz = np.maximum(ritz, 0.0) * unit
    except (OverflowError, ZeroDivisionError, FloatingPointError, np.linalg.LinAlgError):
        return lam, shapes, ref, residuals, accuracy  # beyond double range: keep the estimate
    if not (np.isfinite(ritz).all() and np.isfinite(r).all() and np.isfinite(vectors).all()):
        return lam, shapes, ref, residuals, accuracy
    lam, shapes, ref, residuals, accuracy = (a.copy() for a in (lam, shapes, ref, residuals, accuracy))
    new, new_ref, _ = normalize_shapes(vectors, _mass_for_normalizing(system), normalization)
    lam[cols], shapes[:, cols], ref[cols] = ritz, new, new_ref
    k_norm = float(np.abs(system.stiffness_matrix).sum(axis=1).max())
    m_norm = float(np.abs(system.mass_matrix).sum(axis=1).max())
    residuals[cols] = np.abs(r).max(axis=0) / ((k_norm + ritz * m_norm) * np.abs(vectors).max(axis=0))
    bound = _inverse_mass_norm(system, r)
    others = np.delete(lam, cols)
    for i, j in enumerate(cols):
        near = np.concatenate([others, np.delete(ritz, i)])
        gap = float(np.abs(near - ritz[i]).min()) if near.size else np.inf
        err = min(bound[i], bound[i] ** 2 / gap) if gap > 0 else bound[i]
        accuracy[j] = err / ritz[i] + _ROUNDING if ritz[i] > 0 else np.inf
    return lam, shapes, ref, residuals, accuracy


def modal_analysis(system: System, normalization: str = "last", count: int | None = None) -> ModalResult:
    """Natural frequencies and mode shapes of an undamped system.

    Parameters
    ----------
    system : System
    normalization : {"last", "max", "mass"}
        See :func:`normalize_shapes`.
    count : int, optional
        Compute only the ``count`` lowest modes (sparse shift-invert Lanczos for
        large systems).  Default: all modes up to 3000 DOF, the lowest 20 above.

    Returns
    -------
    ModalResult
        Modes ascend by frequency.  Rigid-body modes get ω = 0.0 exactly; for
        spring networks their shapes are the rigid translations (rotations) of
        each free sub-system.  Repeated frequencies get M-orthogonal shapes.
        Modes whose residual exceeds 1e-8, or whose ω² is estimated to be
        accurate to worse than 1e-6 relative, are listed in ``warnings``.
    """
    if normalization not in NORMALIZATIONS:
        raise VibError(f"unknown normalization '{normalization}' (valid: {', '.join(NORMALIZATIONS)})")
    notes: list[str] = []
    count, sparse = _plan(system, count, notes)
    following = None  # the next ω² above a partial set: the gap its last mode's error bound needs
    if sparse and count is not None:
        lam, phi = _eigen_sparse(system, count + 1)
        following = float(lam[count])
    else:
        lam, phi = _eigen_dense(system)
    if count is not None:
        lam, phi = lam[:count], phi[:, :count]
    r = min(system.rigid_modes, len(lam))
    lam, phi = _with_rigid_shapes(system, lam, phi, r)
    lam, noise, warnings = _below_resolution(system, lam)
    if r:
        notes.append(f"{r} rigid-body mode{'s' if r > 1 else ''} (ω = 0): the system is not fully restrained")
    shapes, ref, fallback = normalize_shapes(phi, _mass_for_normalizing(system), normalization)
    notes += [f"mode {j + 1}: {system.dofs[-1]} sits at a node; normalized to its largest component "
              f"{system.dofs[ref[j]]} = 1" for j in fallback]
    with np.errstate(all="ignore"):  # extreme scales may overflow; non-finite results are refused later
        k_shapes, m_shapes = system.stiffness_times(shapes), system.mass_times(shapes)
    if not sparse:
        lam, shapes, ref, k_shapes, m_shapes, noise = _rayleigh_quotients(lam, shapes, ref, k_shapes,
                                                                          m_shapes,
                                                                          noise, r)
    with np.errstate(all="ignore"):  # extreme scales: the estimate may overflow; it is then inf
        residuals, accuracy = _checks(system, lam, shapes, k_shapes, m_shapes,
                                      _extended_products(system, shapes) if sparse else None, following)
    accuracy[:r] = 0.0  # rigid shapes from the topology or the exact null space
    unresolved = (np.arange(len(lam)) >= r) & (accuracy > ACCURACY_TOL) & ~noise
    if unresolved.any() and isinstance(system.stiffness, Dense) and system.n <= EXACT_REFINE_MAX:
        lam, shapes, ref, residuals, accuracy = _refine_exactly(
            system, lam, shapes, ref, residuals, accuracy, unresolved, normalization)
        order = np.argsort(lam, kind="stable")
        lam, shapes, ref, residuals, accuracy = (a[..., order] for a in (lam, shapes, ref, residuals,
                                                                         accuracy))
        noise = noise[order]
    warnings += _accuracy_warnings(residuals, accuracy, noise)
    return ModalResult(system=system, omega_n=np.sqrt(lam), mode_shapes=shapes, normalization=normalization,
                       reference_dof=ref, rigid_body_modes=r, residuals=residuals, accuracy=accuracy,
                       characteristic_polynomial=_polynomial(system, lam),
                       method="sparse" if sparse else "dense", notes=tuple(notes), warnings=tuple(warnings))


def _plan(system: System, count: int | None, notes: list[str]) -> tuple[int | None, bool]:
    """The number of modes to compute and whether the sparse solver does it."""
    n = system.n
    if count is not None and (isinstance(count, bool) or not isinstance(count, (int, np.integer))
                              or not 1 <= count <= n):
        raise ParameterError("count", f"must be a whole number between 1 and {n} (the number of DOFs), "
                             f"got {count!r}")
    if count is None and n > DENSE_MAX:
        count = DEFAULT_COUNT
        notes.append(f"{n} DOF: only the lowest {count} modes were computed (ask for more with count)")
    sparse = count is not None and n > 200 and count < n // 2
    held = 2 * count * n if sparse and count is not None else n * n  # Lanczos vectors, or the dense matrices
    if held > MAX_MODE_VALUES:  # before the solver allocates them
        what = (f"{count:,} modes of {n:,} DOFs hold {held:.3g} values (Lanczos vectors)" if sparse else
                f"{count or n:,} of {n:,} modes are found densely, from {n:,}² = {held:.3g} values")
        raise ParameterError("count", f"{what}; at most {MAX_MODE_VALUES:.0e}: ask for fewer modes",
                             depends_on_input=True)
    return count, sparse


def _with_rigid_shapes(system: System, lam: np.ndarray, phi: np.ndarray, r: int) -> tuple[np.ndarray,
                                                                                          np.ndarray]:
    """The r leading modes replaced by the exact rigid-body shapes (ω² = 0) and the elastic shapes
    made exactly M-orthogonal to them (eigh leaves O(eps·‖K‖/ω²) of them in low modes)."""
    lam = lam.copy()
    if r:
        rigid = system.rigid_body_shapes[:, :r]
        m_rigid = system.mass_times(rigid)
        phi = phi.copy()
        phi[:, r:] -= rigid @ ((m_rigid.T @ phi[:, r:]) / np.einsum("ij,ij->j", rigid, m_rigid)[:, None])
        phi[:, :r] = rigid
        lam[:r] = 0.0
    return lam, phi


def _below_resolution(system: System, lam: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Negative ω² of elastic modes (rounding below resolution) set to 0, with a warning; an
    indefinite K (beyond rounding) refused."""
    noise = lam < 0
    warnings: list[str] = []
    if noise.any():
        scale = max(float(np.abs(lam).max()), np.finfo(float).tiny)
        worst = float(lam.min())
        if worst < -1e3 * system.n * _EPS * scale:
            raise VibError(f"the stiffness matrix is indefinite (ω² = {worst:.3g})")
        lam = np.where(noise, 0.0, lam)
        warnings.append(
            f"{int(noise.sum())} mode(s) have ω² below the numerical resolution of this system "
            f"(|ω²| < {-worst:.2g}); K is not singular there, so each is a real mode with ω between 0 "
            f"and {math.sqrt(-worst):.2g} rad/s, reported as 0")
    return lam, noise, warnings


def _rayleigh_quotients(lam, shapes, ref, k_shapes, m_shapes, noise, r):
    """ω² from the Rayleigh quotients (second-order accurate in the shapes' error), re-sorted."""
    with np.errstate(all="ignore"):
        rq = np.einsum("ij,ij->j", shapes, k_shapes) / np.einsum("ij,ij->j", shapes, m_shapes)
    m = len(lam)
    lam = np.where((np.arange(m) >= r) & ~noise, np.maximum(rq, 0.0), lam)
    order = np.argsort(lam, kind="stable")
    if np.any(order != np.arange(m)):
        return lam[order], shapes[:, order], ref[order], k_shapes[:, order], m_shapes[:, order], noise[order]
    return lam, shapes, ref, k_shapes, m_shapes, noise


def _accuracy_warnings(residuals: np.ndarray, accuracy: np.ndarray, noise: np.ndarray) -> list[str]:
    out = []
    for j in range(len(residuals)):
        if residuals[j] > RESIDUAL_TOL:
            out.append(f"mode {j + 1}: residual {residuals[j]:.1e} exceeds {RESIDUAL_TOL:.0e}; "
                       "this mode may be inaccurate")
        elif accuracy[j] > ACCURACY_TOL and not noise[j]:
            out.append(f"mode {j + 1}: ω² is uncertain to about {min(accuracy[j], 1):.0e} relative; the "
                       "system is too ill-conditioned for double precision (values spanning many orders of "
                       "magnitude, "
                       "or a nearly singular mass matrix)")
    return out


def _polynomial(system: System, lam: np.ndarray) -> tuple[Fraction | float, ...] | None:
    """det(K/k − λM/m) coefficients: exact when the inputs were, else from the eigenvalues (n ≤ 12)."""
    if system.exact_mass_ratio is not None and system.exact_stiffness_ratio is not None:
        return exact_characteristic_polynomial(system.exact_mass_ratio, system.exact_stiffness_ratio)
    if system.n <= EXACT_MAX_DOF and len(lam) == system.n:
        with np.errstate(all="ignore"):
            poly = numeric_characteristic_polynomial(lam / system.omega0**2,
                                                     system.mass_matrix / system.reference.mass)
        # values spanning beyond double range (a body of 1e308 kg beside one of 5): det(M/m) and the
        # products of the λᵢ overflow or underflow; None (the frequencies are computed all the same)
        return poly if all(math.isfinite(c) for c in poly) else None
    return None


def modes(system: System, count: int | None = None, normalize: str = "last") -> ModalResult:
    """Natural frequencies and mode shapes of ``system`` (its damping, if any, ignored).

    Parameters
    ----------
    system : System
        From :func:`vibcli.load`, :func:`vibcli.loads` or a builder.
    count : int, optional
        Only the ``count`` lowest modes (a sparse solver for large systems).  Default: all modes
        up to 3000 DOF, the lowest 20 above.
    normalize : {"last", "max", "mass"}
        Mode-shape scaling: the last DOF is 1 (the amplitude ratios A_i/A_n of the lecture notes;
        the largest component where the last DOF sits at a node), the largest component is +1,
        or unit modal mass φᵀMφ = 1.

    Returns
    -------
    ModalResult
        ``omega_n`` (rad/s, ascending, shape (m,)), ``mode_shapes`` (n_dof × m), ``f_hz``,
        ``period_s``, ``ratio`` (ω/ω₀), ``modal_mass``, ``residuals``, ``accuracy``,
        ``characteristic_polynomial``, ``notes`` and ``warnings``.

    Examples
    --------
    >>> import vibcli
    >>> r = vibcli.modes(vibcli.default_system())
    >>> [round(float(w), 3) for w in r.omega_n]
    [0.618, 1.618]
    """
    system.require_linear("the modal analysis")
    return modal_analysis(system, normalization=normalize, count=count)
