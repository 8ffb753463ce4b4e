"""Modal parameters from an FRF by peak picking: each mode's frequency, damping ratio and shape.

The peak-picking (half-power) method of the textbooks: on the sum of the channels' |H|² (so that a
mode seen by any channel is found) each local maximum inside the band that is the highest sample of
its own half-power band is a mode, and its half-power points ω₁ < ω₂, where |H|² falls to half its
peak (a straight line fitted in ω² to the samples around each crossing), give its natural frequency
and damping ratio — exactly for a single mode of the FRF's type (the classical
ζ ≈ (ω₂ − ω₁)/(2ωₙ) is their first-order form):

* receptance X/F: with xᵢ = ωᵢ², s = (x₂ − x₁)/(x₂ + x₁), ζ² = (1 − 1/√(1 + s²))/2 and
  ωₙ² = (x₁ + x₂)/(2(1 − 2ζ²)) (the half-power points are ωₙ²(1 − 2ζ² ± 2ζ√(1 − ζ²)));
* mobility V/F: ωₙ = √(ω₁ω₂), ζ = (ω₂ − ω₁)/(2ωₙ);
* accelerance A/F: the receptance's with 1/ωᵢ² in place of ωᵢ² (its |H| is the receptance's with
  ω → ωₙ²/ω).  Each channel's shape component is the imaginary part
of its H at the peak (the quadrature response), normalised to the largest 1.  Closely spaced or
heavily damped modes need a curve fit (circle fit, LSCF), not this method: it says nothing then;
the other modes' tails bias even well-separated ones (1.1e-3 in frequency and 3 % in ζ on the
tests' three-mode FRF at 5, 12 and 27 Hz).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, VibError

__all__ = ["FittedModes", "peak_pick", "without_window", "KINDS", "frequency_band", "curve_fit_band",
           "reconstruct", "normalised_shapes"]


@dataclass(frozen=True, eq=False)
class FittedModes:
    """Modes fitted to an FRF.

    Attributes
    ----------
    f_hz : ndarray, shape (K,)
        Natural frequencies (Hz), ascending.
    damping_ratio : ndarray, shape (K,)
    mode_shapes : ndarray, shape (c, K)
        Column k: each channel's component of mode k (the imaginary part of H at the peak),
        the largest 1.
    peak_magnitude : ndarray, shape (c, K)
        |H| of each channel at the peak's sample.
    method : str
        ``"peak"``, ``"lscf"`` or ``"circle"``.
    modal_constants : ndarray of complex, shape (c, K), or None
        The curve fits' C_r per channel: the receptance of mode r is C_r/(ωₙ² − ω² + 2iζωₙω) for a
        real mode (units of the receptance times (rad/s)²; None for peak picking).
    upper_residual, lower_residual : ndarray of complex, shape (c,), or None
        LSFD's residuals (receptance U − L/ω²): the modes above and below the band.
    poles : ndarray of complex, shape (K,), or None
        s_r = −ζωₙ + iωₙ√(1 − ζ²) (rad/s).
    """

    f_hz: np.ndarray
    damping_ratio: np.ndarray
    mode_shapes: np.ndarray
    peak_magnitude: np.ndarray
    method: str = "peak"
    modal_constants: np.ndarray | None = None
    upper_residual: np.ndarray | None = None
    lower_residual: np.ndarray | None = None
    poles: np.ndarray | None = None


def _half_power(w2: np.ndarray, p: np.ndarray, i: int, half: float) -> tuple[float, float] | None:
    """(ω₁², ω₂²): where p falls to ``half`` on each side of the sample i, linearly interpolated in ω²;
    None when a sample on the way is higher than p[i] (i is not its band's peak: a bump of noise on
    a mode's flank, or another mode) or p does not fall so far inside the band."""
    top = p[i]
    lo = i
    while lo > 0 and p[lo] > half:
        lo -= 1
        if p[lo] > top:
            return None
    hi = i
    while hi < len(p) - 1 and p[hi] > half:
        hi += 1
        if p[hi] > top:
            return None
    if p[lo] > half or p[hi] > half:
        return None
    return _crossing(w2, p, lo, half, lo, i), _crossing(w2, p, hi - 1, half, i, hi)


#: Samples on each side of a half-power crossing fitted by one straight line (noise averages out).
CROSSING_SAMPLES = 4


def _crossing(w2: np.ndarray, p: np.ndarray, j: int, half: float, first: int, last: int) -> float:
    """Where p crosses ``half`` between samples j and j + 1: the straight line fitted by least squares
    to the samples j − m + 1 … j + m (within first … last: this flank only), m = CROSSING_SAMPLES;
    two samples are the chord."""
    a, b = max(first, j - CROSSING_SAMPLES + 1), min(last, j + CROSSING_SAMPLES)
    x, y = w2[a:b + 1], p[a:b + 1]
    if len(x) < 3:
        return float(w2[j] + (half - p[j]) * (w2[j + 1] - w2[j]) / (p[j + 1] - p[j]))
    slope, intercept = np.polyfit(x - w2[j], y, 1)
    return float(w2[j] + (half - intercept) / slope)


def frequency_band(f: np.ndarray, H: np.ndarray, f_min: float | None, f_max: float | None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """The frequencies f_min ≤ f ≤ f_max and their rows of H (ParameterError: fewer than 3)."""
    keep = np.ones(len(f), dtype=bool)
    if f_min is not None:
        keep &= f >= f_min
    if f_max is not None:
        keep &= f <= f_max
    if keep.sum() < 3:
        raise ParameterError("f_min", "fewer than 3 frequencies between --f-min and --f-max")
    return f[keep], H[keep]


def _natural(points: tuple[float, float], kind: str) -> tuple[float, float]:
    """(ωₙ², ζ) of one mode from its half-power points (ω₁², ω₂²), for an FRF of type ``kind``."""
    x1, x2 = points
    if kind == "mobility":
        omega_sq = float(np.sqrt(x1 * x2))
        return omega_sq, float((np.sqrt(x2) - np.sqrt(x1)) / (2 * np.sqrt(omega_sq)))
    if kind == "accelerance":
        x1, x2 = 1 / x2, 1 / x1
    s = (x2 - x1) / (x2 + x1)
    zeta_sq = (1 - 1 / np.sqrt(1 + s * s)) / 2
    omega_sq = (x1 + x2) / (2 * (1 - 2 * zeta_sq))
    return (float(1 / omega_sq) if kind == "accelerance" else float(omega_sq)), float(np.sqrt(zeta_sq))


def curve_fit_band(f: np.ndarray, H: np.ndarray, f_min: float | None, f_max: float | None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """The band a curve fit uses: :func:`frequency_band` without f = 0, where a receptance's lower
    residual −L/ω² and a mobility's from an accelerance, H/(iω), are infinite (a measured FRF's first
    line is often 0 Hz)."""
    f, H = frequency_band(f, H, f_min, f_max)
    keep = f > 0
    if keep.sum() < 3:
        raise ParameterError("f_min", "fewer than 3 frequencies above 0 Hz between --f-min and --f-max")
    return f[keep], H[keep]


#: The FRF types whose half-power points peak_pick reads exactly.
KINDS = ("receptance", "mobility", "accelerance")


def peak_pick(f_hz, frf, f_min: float | None = None, f_max: float | None = None,
              count: int | None = None, kind: str = "receptance") -> FittedModes:
    """The modes of an FRF by peak picking (see the module docstring).

    Parameters
    ----------
    f_hz : array_like, shape (N,)
        Frequencies (Hz), strictly increasing.
    frf : array_like of complex, shape (N,) or (N, c)
        H of each channel (any type: receptance, mobility, accelerance).
    f_min, f_max : float, optional
        The band searched (Hz).
    count : int, optional
        The ``count`` highest peaks only (default every peak whose half-power points lie in the band).
    kind : {"receptance", "mobility", "accelerance"}
        The FRF's type: how its half-power points give ωₙ and ζ.

    Returns
    -------
    FittedModes

    Examples
    --------
    >>> import numpy as np
    >>> f = np.linspace(1, 20, 20001)
    >>> w, wn, z = 2 * np.pi * f, 2 * np.pi * 10, 0.02
    >>> fit = peak_pick(f, 1 / (wn**2 - w**2 + 2j * z * wn * w))
    >>> bool(abs(fit.f_hz[0] / 10 - 1) < 1e-5 and abs(fit.damping_ratio[0] / 0.02 - 1) < 1e-5)
    True
    """
    f = np.asarray(f_hz, dtype=float)
    H = np.asarray(frf, dtype=complex)
    if H.ndim == 1:
        H = H[:, None]
    if f.ndim != 1 or H.shape[0] != len(f) or len(f) < 3:
        raise ParameterError("frf", f"needs at least 3 frequencies and one value per frequency per channel, "
                             f"got {len(f)} frequencies and shape {H.shape}")
    if kind not in KINDS:
        raise ParameterError("kind", f"must be one of {', '.join(KINDS)}, got {kind!r}")
    if count is not None and count < 1:
        raise ParameterError("count", f"must be at least 1, got {count}")
    f, H = frequency_band(f, H, f_min, f_max)
    w2 = (2 * np.pi * f) ** 2
    p = np.sum(np.abs(H) ** 2, axis=1)
    peaks = [i for i in range(1, len(p) - 1) if p[i] > p[i - 1] and p[i] >= p[i + 1]]
    found = []
    for i in peaks:
        points = _half_power(w2, p, i, p[i] / 2)
        if points is not None:
            found.append((p[i], *_natural(points, kind), i))
    if count is not None:
        found = sorted(found, reverse=True)[:count]
    found.sort(key=lambda item: item[1])
    f_r = np.sqrt([item[1] for item in found]) / (2 * np.pi)
    zeta = np.array([item[2] for item in found])
    at = [item[3] for item in found]
    shapes = normalised_shapes(H[at].imag.T if at else np.zeros((H.shape[1], 0)))
    return FittedModes(np.asarray(f_r, dtype=float), zeta, shapes, np.abs(H[at]).T if at else shapes.copy())


def normalised_shapes(vectors) -> np.ndarray:
    """Each column divided by its largest component (by modulus): real, the largest +1 (the real
    part of a complex mode so scaled); a zero column stays zero.  Shape (c, K) in, (c, K) out."""
    V = np.asarray(vectors)
    out = np.zeros(V.shape)
    for k in range(V.shape[1]):
        j = int(np.argmax(np.abs(V[:, k])))
        if V[j, k] != 0:
            out[:, k] = (V[:, k] / V[j, k]).real
    return out


def reconstruct(fit: FittedModes, f_hz, kind: str = "receptance") -> np.ndarray:
    """The FRF of a curve fit's modes and residuals at ``f_hz`` (shape (N,) in, (N, c) out):
    (iω)^p [Σ_r A_r/(iω − s_r) + Ā_r/(iω − s̄_r) + U − L/ω²], A_r = C_r/(2iω_d).

    Raises
    ------
    ParameterError
        For a fit without modal constants (peak picking).
    """
    if fit.modal_constants is None or fit.poles is None:
        raise ParameterError("method", "peak picking finds no modal constants to rebuild the FRF from: "
                             "a curve fit (lscf, circle) does")
    f = np.asarray(f_hz, dtype=float)
    jw = 2j * np.pi * f
    s = fit.poles
    A = fit.modal_constants / (2j * s.imag)[None, :]  # (c, K)
    H = (1 / (jw[:, None] - s[None, :])) @ A.T + (1 / (jw[:, None] - s.conj()[None, :])) @ A.conj().T
    if fit.upper_residual is not None:
        H = H + fit.upper_residual[None, :]
    if fit.lower_residual is not None:
        H = H - fit.lower_residual[None, :] / (2 * np.pi * f[:, None]) ** 2
    return H * (jw ** KINDS.index(kind))[:, None]


def without_window(fit: FittedModes, tau: float) -> FittedModes:
    """The modes of the structure from those fitted to an FRF measured with the exponential window
    e^(−t/τ) (a hammer test's): the window multiplies each mode's impulse response e^(st) by e^(−t/τ),
    so that every pole s = −ζωₙ + iω_d moves to s − 1/τ with its residue unchanged.  Taken off
    exactly: σ = ζ'ωₙ' − 1/τ, ω_d = ωₙ'√(1 − ζ'²) (unchanged), ωₙ = √(σ² + ω_d²), ζ = σ/ωₙ; the
    shapes and the modal constants C = 2iω_d·R stay.  (To first order Δζ = 1/(ωₙτ).)

    >>> import numpy as np
    >>> f = FittedModes(np.array([10.0]), np.array([0.05]), np.ones((1, 1)), np.ones((1, 1)))
    >>> g = without_window(f, 1 / (0.03 * 2 * np.pi * 10.0))   # 1/τ = 0.03·ωₙ': ζ'ωₙ' − 1/τ = 0.02·ωₙ'
    >>> round(float(g.damping_ratio[0]), 6), round(float(g.f_hz[0]), 6)
    (0.020021, 9.989494)

    Raises
    ------
    VibError
        τ not positive and finite, or a mode whose fitted decay rate ζ'ωₙ' is not above 1/τ (the window
        would leave it undamped or growing: τ is not the one the FRF was measured with).
    """
    if not (np.isfinite(tau) and tau > 0):
        raise ParameterError("window_tau", f"must be positive and finite, got {tau!r}")
    wn = 2 * np.pi * np.asarray(fit.f_hz, dtype=float)
    zeta = np.asarray(fit.damping_ratio, dtype=float)
    sigma = zeta * wn - 1.0 / tau
    if np.any(sigma <= 0):
        k = int(np.flatnonzero(sigma <= 0)[0])
        raise VibError(f"mode {k + 1} ({fit.f_hz[k]:.6g} Hz) decays at ζωₙ = {zeta[k] * wn[k]:.4g} 1/s, "
                       f"not faster than the window's 1/τ = {1 / tau:.4g} 1/s: it is not the τ the FRF was "
                       "measured with")
    wd = wn * np.sqrt(1.0 - zeta**2)
    wn_true = np.hypot(sigma, wd)
    poles = None if fit.poles is None else np.asarray(fit.poles) + 1.0 / tau
    return dataclasses.replace(fit, f_hz=wn_true / (2 * np.pi), damping_ratio=sigma / wn_true, poles=poles)
