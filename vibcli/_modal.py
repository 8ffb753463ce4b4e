"""Undamped modal analysis: natural frequencies and mode shapes of a System.

Solves K φ = ω² M φ by reducing it to a symmetric standard eigenproblem
(M = L Lᵀ, C = L⁻¹ K L⁻ᵀ) and ``numpy.linalg.eigh`` — no SciPy import, so
the ``vib modes`` path starts fast.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ._charpoly import exact_characteristic_polynomial, numeric_characteristic_polynomial
from ._errors import VibError
from ._model import EXACT_MAX_DOF, System

__all__ = ["NORMALIZATIONS", "RESIDUAL_TOL", "ModalResult", "modal_analysis", "normalize_shapes"]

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

    Attributes
    ----------
    system : System
    omega_n : ndarray, shape (n,)
        Natural frequencies in rad/s; rigid-body modes are exactly 0.0.
    mode_shapes : ndarray, shape (n, n)
        Column j is the shape of mode j (components in ``system.dofs`` order).
    normalization : str
        ``"last"``, ``"max"`` or ``"mass"``.
    reference_dof : ndarray of int, shape (n,)
        For ``last``/``max``: the DOF scaled to 1 in each mode (for ``mass``:
        the DOF whose sign is made positive).
    rigid_body_modes : int
        How many leading modes are rigid-body modes (ω = 0).
    residuals : ndarray, shape (n,)
        ‖Kφ − ω²Mφ‖∞ / ((‖K‖∞ + ω²‖M‖∞)‖φ‖∞) per mode.
    characteristic_polynomial : tuple of (Fraction or float), or None
        Coefficients of det(K/k − λM/m) in descending powers of λ = (ω/ω₀)²;
        Fractions when exact, None for n > 12.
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
    characteristic_polynomial: tuple[Fraction | float, ...] | None
    notes: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()

    @property
    def f_hz(self) -> np.ndarray:
        """Natural frequencies in Hz, shape (n,)."""
        return self.omega_n / (2 * np.pi)

    @property
    def period_s(self) -> np.ndarray:
        """Periods in s, shape (n,); ``inf`` for rigid-body modes."""
        with np.errstate(divide="ignore"):
            return 2 * np.pi / self.omega_n

    @property
    def ratio(self) -> np.ndarray:
        """ω/ω₀, shape (n,)."""
        return self.omega_n / self.system.omega0

    @property
    def modal_mass(self) -> np.ndarray:
        """φⱼᵀ M φⱼ per mode, shape (n,), in kg (kg·m²) for the chosen normalization."""
        phi = self.mode_shapes
        return np.einsum("ij,ij->j", phi, self.system.mass_matrix @ phi)


def _eigen(system: System) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues ω² (ascending) and M-orthonormal eigenvectors (columns)."""
    M, K = system.mass_matrix, system.stiffness_matrix
    diag = np.diag(M)
    if np.count_nonzero(M - np.diag(diag)) == 0:
        d = np.sqrt(diag)
        lam, v = np.linalg.eigh(K / np.outer(d, d))
        return lam, v / d[:, None]
    L = np.linalg.cholesky(M)
    Linv = np.linalg.inv(L)
    C = Linv @ K @ Linv.T
    lam, v = np.linalg.eigh((C + C.T) / 2)
    return lam, Linv.T @ v


def normalize_shapes(
    shapes: np.ndarray, mass_matrix: np.ndarray, normalization: str = "last"
) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """Scale mode-shape columns.

    Parameters
    ----------
    shapes : ndarray, shape (n, m)
        Mode shapes as columns.
    mass_matrix : ndarray, shape (n, n)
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
        modal = np.einsum("ij,ij->j", phi, mass_matrix @ phi)
        scale = np.sign(scale) * np.sqrt(modal)
    # Components that are zero to rounding are nodes: print them as 0, not 1e-16.
    phi[mags <= _ROUNDING_NODE * peak] = 0.0
    return phi / scale + 0.0, ref, fallback  # + 0.0 turns -0.0 into 0.0


def _residuals(system: System, omega_sq: np.ndarray, phi: np.ndarray) -> np.ndarray:
    M, K = system.mass_matrix, system.stiffness_matrix
    r = K @ phi - (M @ phi) * omega_sq
    k_norm = np.abs(K).sum(axis=1).max()
    m_norm = np.abs(M).sum(axis=1).max()
    denom = (k_norm + omega_sq * m_norm) * np.abs(phi).max(axis=0)
    return np.abs(r).max(axis=0) / np.where(denom > 0, denom, 1.0)


def modal_analysis(system: System, normalization: str = "last") -> ModalResult:
    """Natural frequencies and mode shapes of an undamped system.

    Parameters
    ----------
    system : System
    normalization : {"last", "max", "mass"}
        See :func:`normalize_shapes`.

    Returns
    -------
    ModalResult
        Modes ascend by frequency.  Rigid-body modes get ω = 0.0 exactly; for
        spring networks their shapes are the rigid translations (rotations) of
        each free sub-system.  Repeated frequencies get M-orthogonal shapes.
    """
    if normalization not in NORMALIZATIONS:
        raise VibError(f"unknown normalization '{normalization}' (valid: {', '.join(NORMALIZATIONS)})")
    lam, phi = _eigen(system)
    n = system.n
    scale = max(float(np.abs(lam).max()), np.finfo(float).tiny)
    notes: list[str] = []
    warnings: list[str] = []
    if system.rigid_body_shapes is not None:
        r = system.rigid_body_shapes.shape[1]
        if r:
            # The rigid shapes are known exactly; make the elastic shapes exactly
            # M-orthogonal to them (eigh leaves O(eps·‖K‖/ω²) of them in low modes).
            rigid = system.rigid_body_shapes
            m_rigid = system.mass_matrix @ rigid
            phi = phi.copy()
            phi[:, r:] -= rigid @ ((m_rigid.T @ phi[:, r:]) / np.einsum("ij,ij->j", rigid, m_rigid)[:, None])
            phi[:, :r] = rigid
    else:
        r = int(np.count_nonzero(lam <= 1e3 * n * np.finfo(float).eps * scale))
    lam = lam.copy()
    lam[:r] = 0.0
    if r < n and lam[r] < 0:
        raise VibError("the stiffness matrix is indefinite (negative ω²)")
    omega = np.sqrt(lam)
    if r:
        notes.append(
            f"{r} rigid-body mode{'s' if r > 1 else ''} (ω = 0): the system is not fully restrained"
        )

    shapes, ref, fallback = normalize_shapes(phi, system.mass_matrix, normalization)
    for j in fallback:
        notes.append(
            f"mode {j + 1}: {system.dofs[-1]} sits at a node; normalized to its largest "
            f"component {system.dofs[ref[j]]} = 1"
        )
    residuals = _residuals(system, lam, shapes)
    bad = np.flatnonzero(residuals > RESIDUAL_TOL)
    for j in bad:
        warnings.append(
            f"mode {j + 1}: residual {residuals[j]:.1e} exceeds {RESIDUAL_TOL:.0e}; "
            "the system is ill-conditioned and this mode may be inaccurate"
        )

    poly: tuple[Fraction | float, ...] | None = None
    if system.exact_mass_ratio is not None and system.exact_stiffness_ratio is not None:
        poly = exact_characteristic_polynomial(system.exact_mass_ratio, system.exact_stiffness_ratio)
    elif n <= EXACT_MAX_DOF:
        poly = numeric_characteristic_polynomial(
            lam / system.omega0**2, system.mass_matrix / system.reference_mass
        )
    return ModalResult(
        system=system,
        omega_n=omega,
        mode_shapes=shapes,
        normalization=normalization,
        reference_dof=ref,
        rigid_body_modes=r,
        residuals=residuals,
        characteristic_polynomial=poly,
        notes=tuple(notes),
        warnings=tuple(warnings),
    )
