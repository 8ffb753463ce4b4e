"""The damped quantities of a sweep, batched over its points: damping ratios and the FRF peak.

Both take stacks (P, n, n) of the matrices of :class:`vibcli.analysis.sweep.Evaluator`.
"""

from __future__ import annotations

import numpy as np

from ..errors import ModelError
from .batched import mass_scaled

__all__ = ["damping_ratios", "frf_peaks", "receptance"]

#: Golden-section steps refining each peak: the bracket (half a half-bandwidth) shrinks by
#: 0.618⁴⁰ ≈ 4e-9, so the peak, flat at its top, is found to rounding (an error ~ 1e-17 relative).
_GOLDEN_STEPS = 40
#: Local maxima of the samples refined: those within this fraction of the highest sample (a sample
#: spacing of a quarter half-bandwidth misses a peak's top by far less).
_CANDIDATE = 0.7
#: Samples across ±4 half-bandwidths of each pole, and of the coarse logarithmic grid.
_POLE_SAMPLES, _LOG_SAMPLES = 17, 80
_CHUNK = 20_000  # frequency-point pairs per batched solve


def _state_matrices(A: np.ndarray, Ct: np.ndarray) -> np.ndarray:
    P, n, _ = A.shape
    S = np.zeros((P, 2 * n, 2 * n))
    S[:, :n, n:] = np.eye(n)
    S[:, n:, :n] = -A
    S[:, n:, n:] = -Ct
    return S


def damping_ratios(psi: np.ndarray, lam: np.ndarray, Linv: np.ndarray, C: np.ndarray | None) -> np.ndarray:
    """ζ of each undamped mode at each point, shape (P, n) (NaN for a rigid-body mode).

    ``psi`` (P, n, n): the modes' mass-normalised eigenvectors (columns, in the sweep's order),
    ``lam`` (P, n) their ω².  With classical damping (ΨᵀC̃Ψ diagonal within rounding) ζⱼ =
    (ΨᵀC̃Ψ)ⱼⱼ/(2ωⱼ); otherwise each mode is paired with the two state-space eigenvalues whose
    displacement parts resemble it most (MAC, Hungarian assignment), and ωₙ² = λ₁λ₂, 2ζωₙ = −(λ₁+λ₂).
    """
    P, n = lam.shape
    omega = np.sqrt(np.clip(lam, 0.0, None))
    if C is None:
        return np.zeros((P, n))
    Ct = Linv @ C @ np.swapaxes(Linv, 1, 2)
    modal = np.swapaxes(psi, 1, 2) @ Ct @ psi
    diagonal = np.diagonal(modal, axis1=1, axis2=2)
    off = modal - diagonal[:, :, None] * np.eye(n)
    scale = np.max(np.abs(diagonal), axis=1) + 1e-300
    with np.errstate(divide="ignore", invalid="ignore"):
        if np.all(np.max(np.abs(off), axis=(1, 2)) <= 1e-10 * scale):
            zeta = diagonal / (2 * omega)
        else:
            zeta = _state_space_ratios(psi, lam, Linv, Ct)
    return np.where(omega > 0, zeta, np.nan)


def _state_space_ratios(psi: np.ndarray, lam: np.ndarray, Linv: np.ndarray, Ct: np.ndarray) -> np.ndarray:
    from scipy.optimize import linear_sum_assignment

    P, n = lam.shape
    A = psi @ (lam[:, :, None] * np.swapaxes(psi, 1, 2))
    roots, vectors = np.linalg.eig(_state_matrices(A, Ct))
    u = vectors[:, :n, :]  # displacement parts, mass-scaled coordinates
    mac = np.abs(np.swapaxes(psi, 1, 2) @ u) ** 2 / np.sum(np.abs(u) ** 2, axis=1)[:, None, :]
    zeta = np.empty((P, n))
    for p in range(P):
        rows, cols = linear_sum_assignment(-np.vstack([mac[p], mac[p]]))
        pair = np.empty((n, 2), dtype=complex)
        pair[rows[:n] % n, 0] = roots[p, cols[:n]]
        pair[rows[n:] % n, 1] = roots[p, cols[n:]]
        wn2 = (pair[:, 0] * pair[:, 1]).real
        zeta[p] = -(pair[:, 0] + pair[:, 1]).real / (2 * np.sqrt(np.clip(wn2, 0.0, None)))
    return zeta


def receptance(A: np.ndarray, Ct: np.ndarray, b: np.ndarray, c: np.ndarray, w: np.ndarray) -> np.ndarray:
    """H = cᵀ(A − ω²I + iωC̃)⁻¹b at frequencies ``w`` (P, G) rad/s; A, C̃ (P, n, n), b, c (P, n)."""
    P, G = w.shape
    n = A.shape[1]
    out = np.empty((P, G), dtype=complex)
    step = max(1, _CHUNK // max(G, 1))
    eye = np.eye(n)
    for s in range(0, P, step):
        ww = w[s:s + step, :, None, None]
        D = A[s:s + step, None] - ww ** 2 * eye + 1j * ww * Ct[s:s + step, None]
        rhs = np.broadcast_to(b[s:s + step, None, :, None], (*D.shape[:3], 1))
        x = np.linalg.solve(D, rhs)[..., 0]
        out[s:s + step] = np.einsum("pgn,pn->pg", x, c[s:s + step])
    return out


def _golden(A: np.ndarray, Ct: np.ndarray, b: np.ndarray, c: np.ndarray, lo: np.ndarray, hi: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray]:
    """(largest |H|, its ω) in each bracket [lo, hi] (P, R), by golden-section search."""
    g = (np.sqrt(5.0) - 1) / 2
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f1, f2 = np.abs(receptance(A, Ct, b, c, x1)), np.abs(receptance(A, Ct, b, c, x2))
    for _ in range(_GOLDEN_STEPS):
        right = f2 > f1  # the maximum is in [x1, hi]
        lo = np.where(right, x1, lo)
        hi = np.where(right, hi, x2)
        x1n = np.where(right, x2, hi - g * (hi - lo))
        x2n = np.where(right, lo + g * (hi - lo), x1)
        fnew = np.abs(receptance(A, Ct, b, c, np.where(right, x2n, x1n)))
        f1, f2 = np.where(right, f2, fnew), np.where(right, fnew, f1)
        x1, x2 = x1n, x2n
    return np.maximum(f1, f2), np.where(f1 > f2, x1, x2)


def frf_peaks(M: np.ndarray, K: np.ndarray, C: np.ndarray | None, i_in: int, i_out: int
              ) -> tuple[np.ndarray, np.ndarray]:
    """(largest |H|, its ω in rad/s) of the receptance from DOF ``i_in`` to ``i_out``, each (P,).

    Each point's frequencies are sampled across ±4 half-bandwidths of each state-space pole and on
    a logarithmic grid (ω = 0 included); the bracket of each local maximum of the samples is
    refined by golden-section search on the exact H (a linear solve per frequency), and the
    highest kept (those within 70 % of the highest sample).
    """
    if C is None or not np.any(C):
        raise ModelError("the system is undamped: |H| is infinite at its natural frequencies; the FRF peak "
                         "needs damping (dampers, damping or damping_matrix)")
    A, Linv = mass_scaled(M, K)
    lam = np.linalg.eigvalsh(A)
    if np.any(lam[:, 0] <= 1e-10 * np.abs(lam[:, -1])):
        raise ModelError("the system has a rigid-body mode: |H| grows without bound as the frequency "
                         "goes to 0")
    Ct = Linv @ C @ np.swapaxes(Linv, 1, 2)
    b, c = Linv[:, :, i_in], Linv[:, :, i_out]  # H = (L⁻¹e_out)ᵀ(A − ω² + iωC̃)⁻¹(L⁻¹e_in)
    poles = np.linalg.eigvals(_state_matrices(A, Ct))
    top = np.sqrt(lam[:, -1])
    u = np.linspace(-4.0, 4.0, _POLE_SAMPLES)
    # the n poles of largest imaginary part: one of each conjugate pair (and real ones, about ω = 0)
    poles = np.take_along_axis(poles, np.argsort(-poles.imag, axis=1)[:, :A.shape[1]], axis=1)
    half = np.maximum(np.abs(poles.real), 1e-9 * np.abs(poles))
    near = np.abs(poles.imag)[:, :, None] + half[:, :, None] * u
    coarse = np.geomspace(1e-3, 3.0, _LOG_SAMPLES)[None, :] * top[:, None]
    w = np.concatenate([np.zeros((len(A), 1)), coarse, near.reshape(len(A), -1)], axis=1)
    w = np.sort(np.clip(w, 0.0, None), axis=1)
    h = np.abs(receptance(A, Ct, b, c, w))
    # every local maximum of the samples near the highest is refined: two peaks of nearly equal
    # height (a tuned absorber) are sampled unequally well, and the higher sample need not be on
    # the higher peak
    left = np.concatenate([np.full((len(A), 1), -np.inf), h[:, :-1]], axis=1)
    right = np.concatenate([h[:, 1:], np.full((len(A), 1), -np.inf)], axis=1)
    local = (h >= left) & (h >= right) & (h >= _CANDIDATE * np.max(h, axis=1, keepdims=True))
    local = np.where(local, h, -np.inf)
    count = int(np.max(np.sum(np.isfinite(local), axis=1)))
    k = np.argsort(-local, axis=1)[:, :count]  # (P, R); a row with fewer maxima repeats its best
    rows = np.arange(len(A))[:, None]
    k = np.where(np.isfinite(local[rows, k]), k, k[:, :1])
    at = w[rows, k]  # the brackets: the nearest distinct samples either side (poles repeat)
    lo = np.take_along_axis(w, np.maximum(np.sum(w[:, None, :] < at[:, :, None], axis=2) - 1, 0), axis=1)
    hi = np.take_along_axis(w, np.minimum(np.sum(w[:, None, :] <= at[:, :, None], axis=2), w.shape[1] - 1),
                            axis=1)
    f_at, best_at = _golden(A, Ct, b, c, lo, hi)
    sampled = h[rows, k]
    f_at, best_at = np.where(sampled > f_at, sampled, f_at), np.where(sampled > f_at, at, best_at)
    pick = np.argmax(f_at, axis=1)
    r = np.arange(len(A))
    peak, best = f_at[r, pick], best_at[r, pick]
    if not np.all(np.isfinite(peak)):
        raise ModelError("the FRF peak is not finite: a mode is undamped")
    return peak, best
