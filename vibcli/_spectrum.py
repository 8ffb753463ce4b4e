"""One-sided amplitude spectrum of sampled responses and its peaks.

Scaling: a sinusoid A·sin(2πf t + φ) whose frequency falls on a bin shows a
peak of height A, whatever the window (the spectrum is divided by the
window's sum, i.e. corrected for its coherent gain).  Between bins each peak
is refined: without zero padding by the exact two-bin estimator of the window
(for a pure tone it recovers frequency and height), with zero padding by a
parabola through the log-amplitudes of the three top bins.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._errors import VibError

__all__ = ["WINDOWS", "Spectrum", "Peak", "amplitude_spectrum", "find_peaks"]

#: ``hann`` is the default: its side lobes fall off fast (-31 dB, then 18 dB/octave),
#: so close modes stay apart and weak modes are not buried in leakage.
WINDOWS = ("hann", "rect")


@dataclass(frozen=True, eq=False)
class Spectrum:
    """Amplitude spectrum of each DOF.

    Attributes
    ----------
    f_hz : ndarray, shape (nf,)
        Bin frequencies in Hz, 0 … fs/2.
    amplitude : ndarray, shape (nf, n)
        One-sided amplitude, in the unit of the signal (m or rad).
    window : str
    samples : int
        Number of time samples used.
    fft_length : int
        Length after zero padding.
    dt : float
        Sampling interval in s.
    """

    f_hz: np.ndarray
    amplitude: np.ndarray
    window: str
    samples: int
    fft_length: int
    dt: float

    @property
    def omega_rad_s(self) -> np.ndarray:
        """Bin frequencies in rad/s, shape (nf,)."""
        return 2 * np.pi * self.f_hz

    @property
    def resolution_hz(self) -> float:
        """Bin spacing in Hz."""
        return 1.0 / (self.fft_length * self.dt)


@dataclass(frozen=True)
class Peak:
    """A refined spectral peak of one DOF, matched to the nearest natural frequency.

    ``relative_difference`` is (ω_peak − ωₙ)/ωₙ.
    """

    dof: str
    f_hz: float
    omega_rad_s: float
    amplitude: float
    mode: int
    omega_n: float
    relative_difference: float


def _window(name: str, n: int) -> np.ndarray:
    if name == "rect":
        return np.ones(n)
    if name == "hann":  # periodic Hann: the two-bin estimator below is exact for it
        return 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)
    raise VibError(f"unknown window '{name}' (valid: {', '.join(WINDOWS)})")


def amplitude_spectrum(x: np.ndarray, dt: float, window: str = "hann", pad: int = 1) -> Spectrum:
    """One-sided amplitude spectrum of each column of ``x``.

    Parameters
    ----------
    x : ndarray, shape (N,) or (N, n)
        Uniform samples, N ≥ 4.
    dt : float
        Sampling interval in s.
    window : {"hann", "rect"}
    pad : int
        Zero-padding factor ≥ 1: the FFT length is ``pad * N``.
    """
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    n = x.shape[0]
    if n < 4:
        raise VibError(f"a spectrum needs at least 4 samples, got {n}")
    if pad < 1:
        raise VibError(f"--pad must be at least 1, got {pad}")
    w = _window(window, n)
    length = n * pad
    X = np.fft.rfft(x * w[:, None], n=length, axis=0)
    amp = np.abs(X) / w.sum()
    amp[1:] *= 2
    if length % 2 == 0:
        amp[-1] /= 2  # the Nyquist bin has no mirror image
    f = np.fft.rfftfreq(length, dt)
    return Spectrum(f, amp, window, n, length, dt)


def _refine(a: np.ndarray, k: int, window: str, pad: int) -> tuple[float, float]:
    """Bin offset δ and peak height at local maximum ``k`` of amplitudes ``a``."""
    left, right = a[k - 1], a[k + 1]
    if pad == 1:
        side = 1 if right >= left else -1
        r = (right if side > 0 else left) / a[k]
        delta = (2 * r - 1) / (1 + r) if window == "hann" else r / (1 + r)
        delta = min(max(delta, 0.0), 0.5)
        if delta == 0.0:
            return 0.0, float(a[k])
        shape = math.sin(math.pi * delta) / (math.pi * delta)
        if window == "hann":
            shape /= 1 - delta * delta
        return side * delta, float(a[k] / shape)
    la, lb, lc = (math.log(max(v, 1e-300)) for v in (left, a[k], right))
    denom = la - 2 * lb + lc
    delta = 0.0 if denom == 0 else 0.5 * (la - lc) / denom
    return delta, float(math.exp(lb - 0.25 * (la - lc) * delta))


def _leakage(window: str, height: float, d: float) -> float:
    """Upper bound of a tone's leakage ``d`` natural bins away from its peak."""
    d = abs(d)
    if window == "hann":
        return height if d <= 2 else height / (math.pi * d * (d * d - 1))
    return height if d <= 1 else height / (math.pi * (d - 0.5))


def find_peaks(spectrum: Spectrum, dofs: tuple[str, ...], omega_n: np.ndarray,
               min_height: float = 0.05) -> list[Peak]:
    """Peaks of each DOF's spectrum, refined and matched to the natural frequencies.

    A peak is a local maximum above ``min_height`` × the DOF's largest amplitude
    that stands at least twice above the window leakage of the larger peaks
    already found (so side lobes are not reported as modes).  Each is refined
    between bins and matched to the nearest non-zero natural frequency in
    ``omega_n`` (rad/s).  The DC bin and its neighbour are never peaks.
    Peaks are listed per DOF in ascending frequency.
    """
    pad = spectrum.fft_length // spectrum.samples
    elastic = np.flatnonzero(omega_n > 0)
    peaks: list[Peak] = []
    df = spectrum.resolution_hz
    natural_bin = 1.0 / (spectrum.samples * spectrum.dt)
    for col, dof in enumerate(dofs):
        a = spectrum.amplitude[:, col]
        if a.size < 4:
            continue
        top = a[1:].max()
        if top <= 0:
            continue
        inner = a[1:-1]
        is_max = (inner > a[:-2]) & (inner >= a[2:]) & (inner >= min_height * top)
        candidates = []
        for k in np.flatnonzero(is_max) + 1:
            if k * df < 2 * natural_bin:
                continue  # leakage of the mean (or a drift), not a mode
            delta, height = _refine(a, int(k), spectrum.window, pad)
            candidates.append(((k + delta) * df, height))
        accepted: list[tuple[float, float]] = []
        for f, height in sorted(candidates, key=lambda c: -c[1]):
            bound = sum(_leakage(spectrum.window, h, (f - g) / natural_bin) for g, h in accepted)
            if not accepted or height > 2 * bound:
                accepted.append((f, height))
        for f, height in sorted(accepted):
            omega = 2 * math.pi * f
            if elastic.size:
                j = int(elastic[np.argmin(np.abs(omega_n[elastic] - omega))])
                wn = float(omega_n[j])
                peaks.append(Peak(dof, f, omega, height, j + 1, wn, (omega - wn) / wn))
            else:
                peaks.append(Peak(dof, f, omega, height, 0, math.nan, math.nan))
    return peaks
