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

from ..errors import ParameterError, VibError
from .simulate import solve

__all__ = ["WINDOWS", "Spectrum", "Peak", "amplitude_spectrum", "find_peaks", "SpectrumResult", "spectrum",
           "MAX_SAMPLES", "MAX_VALUES"]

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
    """A refined spectral peak of one DOF, matched to the nearest natural frequency or forcing.

    ``source`` is ``"mode"`` (``mode`` is its 1-based number, ``omega_n`` its ωₙ) or
    ``"forcing"`` (the peak is at a load's frequency, ``omega_n`` is that Ω, ``mode`` is 0);
    ``relative_difference`` is (ω_peak − ω)/ω for that ω.
    """

    dof: str
    f_hz: float
    omega_rad_s: float
    amplitude: float
    mode: int
    omega_n: float
    relative_difference: float
    source: str = "mode"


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
        raise VibError(f"pad must be at least 1, got {pad}")
    w = _window(window, n)
    length = n * pad
    big = float(np.abs(x).max(initial=0.0))  # beyond 1e150 the sums of the FFT could overflow:
    scale = math.ldexp(1.0, math.frexp(big)[1] - 1) if 1e150 < big < math.inf else 1.0  # exact
    X = np.fft.rfft(x * (w / scale)[:, None], n=length, axis=0)
    amp = np.abs(X) / w.sum()
    amp[1:] *= 2
    if length % 2 == 0:
        amp[-1] /= 2  # the Nyquist bin has no mirror image
    amp *= scale
    if not np.isfinite(amp).all():
        raise VibError("the amplitude spectrum overflows double precision (the response's amplitudes add "
                       "up beyond it); rescale the units")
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
               min_height: float = 0.05, forcing: tuple[float, ...] = ()) -> list[Peak]:
    """Peaks of each DOF's spectrum, refined and matched to the natural frequencies.

    A peak is a local maximum above ``min_height`` × the DOF's largest amplitude
    that stands at least twice above the window leakage of the larger peaks
    already found (so side lobes are not reported as modes).  Each is refined
    between bins and matched to the nearest non-zero natural frequency in
    ``omega_n`` (rad/s) — or to a forcing frequency in ``forcing`` (rad/s) when that is nearer,
    the peak then being the steady state, not a mode.  The DC bin and its neighbour are never
    peaks.  Peaks are listed per DOF in ascending frequency.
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
            near_mode = float(np.min(np.abs(omega_n[elastic] - omega))) if elastic.size else math.inf
            near_force = min((abs(w - omega) for w in forcing), default=math.inf)
            if near_force < near_mode:
                w = min(forcing, key=lambda w: abs(w - omega))
                peaks.append(Peak(dof, f, omega, height, 0, float(w), (omega - w) / w, "forcing"))
            elif elastic.size:
                j = int(elastic[np.argmin(np.abs(omega_n[elastic] - omega))])
                wn = float(omega_n[j])
                peaks.append(Peak(dof, f, omega, height, j + 1, wn, (omega - wn) / wn))
            else:
                peaks.append(Peak(dof, f, omega, height, 0, math.nan, math.nan))
    return peaks


#: The spectrum holds every sample in memory: at most this many, ...
MAX_SAMPLES = 50_000_000
#: ... and at most this many values of the padded FFT (samples × pad × DOFs: some 2.4 GB at the most).
MAX_VALUES = 100_000_000


@dataclass(frozen=True, eq=False)
class SpectrumResult:
    """What :func:`spectrum` computed.

    Attributes
    ----------
    spectrum : Spectrum
        ``f_hz`` (nf,), ``omega_rad_s``, ``amplitude`` (nf × n_dof, m or rad), ``window``, ...
    peaks : list of Peak
        Per DOF, ascending in frequency, each matched to a mode or a forcing frequency.
    solution : Solution
        The exact solution that was sampled (initial state, modes, forcing).
    grid : TimeGrid
        The sample times.
    warnings : tuple of str
        Aliasing (a natural or forcing frequency above Nyquist) and phase accuracy.
    """

    spectrum: Spectrum
    peaks: list
    solution: object
    grid: object
    warnings: tuple[str, ...] = ()


def spectrum(system, t_end: float | None = None, dt: float | None = None, samples: int | None = None,
             x0=None, v0=None, window: str = "hann", pad: int = 1, min_height: float = 0.05,
             progress=None) -> SpectrumResult:
    """The one-sided amplitude spectrum of the exact response, and its peaks.

    Parameters
    ----------
    system : System
    t_end, dt, samples : optional
        The time grid (s); defaults as for the response (20 periods of the slowest mode at 20
        samples per period of the fastest).
    x0, v0 : optional
        The initial state (see :func:`vibcli.response`).
    window : {"hann", "rect"}
        ``hann`` keeps leakage low so close or weak modes stay visible.
    pad : int
        Zero padding: the FFT length is ``pad`` × the number of samples.
    min_height : float
        Peaks below this fraction of a DOF's largest amplitude are not reported.
    progress : callable, optional
        Called with the number of samples of each block computed.

    Returns
    -------
    SpectrumResult
        A sinusoid of amplitude A shows a peak of height A; peaks are refined between bins.
    """
    system.require_linear("the spectrum")
    if window not in WINDOWS:
        raise ParameterError("window", f"unknown window '{window}' (valid: {', '.join(WINDOWS)})")
    if isinstance(pad, bool) or not isinstance(pad, int) or not 1 <= pad <= 64:
        raise ParameterError("pad", f"must be a whole number from 1 to 64, got {pad!r}")
    if not 0 <= min_height <= 1:
        raise ParameterError("min_height", f"must be between 0 and 1, got {min_height}")
    solution = solve(system, x0, v0)
    grid = solution.grid(t_end, dt, samples)
    if grid.samples < 4:
        raise ParameterError("samples", "a spectrum needs at least 4 samples")
    given = "samples" if samples is not None else "dt" if dt is not None else "t_end"
    if grid.samples > MAX_SAMPLES:
        raise ParameterError(given, f"{grid.samples:.3g} samples: a spectrum holds them all in memory; "
                             f"at most {MAX_SAMPLES:.0e}")
    values = grid.samples * pad * system.n
    if values > MAX_VALUES:  # before any sample is computed
        raise ParameterError("pad" if pad > 1 and grid.samples * system.n <= MAX_VALUES else given,
                             f"{grid.samples:,} samples × {{pad}} {pad} × {system.n:,} DOFs = {values:.3g} "
                             f"values of the padded FFT, held in memory; at most {MAX_VALUES:.0e}")
    warnings = []
    phase = solution.phase_check(grid.t_end)
    if phase:
        warnings.append(phase)
    nyquist = math.pi / grid.dt
    above = [w for w in (*solution.modal.omega_n, *solution.forcing) if w > nyquist]
    if above:
        warnings.append(f"{len(above)} natural or forcing frequenc{'ies' if len(above) > 1 else 'y'} "
                        f"(up to {max(above):.4g} rad/s) lie above the Nyquist frequency π/dt = "
                        f"{nyquist:.4g} rad/s: they alias onto lower frequencies and the peaks are wrong "
                        "there; sample faster (a smaller dt)")
    with np.errstate(all="ignore"):
        parts = []
        for t in grid.blocks():
            parts.append(solution.evaluate(t, derivatives=0).displacement)
            if progress is not None:
                progress(len(t))
    displacement = np.vstack(parts)
    if not np.isfinite(displacement).all():
        first = int(np.argmax(~np.isfinite(displacement).all(axis=1)))
        raise VibError(solution.overflow_message(np.array([first * grid.dt])))
    spec = amplitude_spectrum(displacement, grid.dt, window, pad)
    peaks = find_peaks(spec, system.dofs, solution.modal.omega_n, min_height, solution.forcing)
    return SpectrumResult(spec, peaks, solution, grid, tuple(warnings))
