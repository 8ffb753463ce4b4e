"""Shock response spectra: the peak responses of single-DOF oscillators on a base acceleration
record (maximax over the record and the free decay after it), and the spectrum of one DOF of a
model driven by the record (the floor spectrum).

The oscillators' exact responses and their refined peaks are :mod:`vibcli.analysis.oscillators`
(Smallwood's filters for uniform rows, the exact march otherwise; peaks at most
:data:`~vibcli.analysis.oscillators.PEAK_TOLERANCE` = 1.2e-6 low; the free decay in closed form).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, VibError
from .oscillators import (
    PEAK_TOLERANCE,
    SAMPLES_PER_PERIOD,
    check_damping,
    check_record,
    march,
    march_refined,
    oscillator_response,
    oscillators,
    refined_peaks,
    residual_peaks,
    smallwood,
    subdivide,
    uniform_step,
)

__all__ = ["SrsResult", "srs", "srs_frequencies", "SAMPLES_PER_PERIOD", "oscillator_response", "floor_srs",
           "floor_acceleration", "RecordRangeError", "MIN_F_HZ"]

#: Most samples (rows after the exact subdivision, times oscillators) one spectrum may take, and
#: most rows one oscillator may (the subdivided record is held in memory: ~1 GB).
MAX_WORK = 2 * 10**9
MAX_ROWS = 2 * 10**7
#: Most oscillator frequencies of one spectrum (nine result arrays of this length).
MAX_POINTS = 1_000_000
#: Lowest oscillator frequency (Hz): ω² and 1/ω of the filters stay in double range.
MIN_F_HZ = 1e-150


@dataclass(frozen=True, eq=False)
class SrsResult:
    """A shock response spectrum (maximax) with its primary and residual parts.

    Attributes
    ----------
    f_hz : ndarray, shape (F,)
        Oscillator natural frequencies, Hz.
    damping : float
        Damping ratio ζ of every oscillator (Q = 1/(2ζ)).
    absolute_acceleration : ndarray, shape (F,)
        Maximax |ÿ| over the record and the free decay after it, m/s² (the record's units).
    relative_displacement : ndarray, shape (F,)
        Maximax |z|, m.
    pseudo_velocity : ndarray, shape (F,)
        ω·relative_displacement, m/s.
    primary_positive, primary_negative, residual_positive, residual_negative : ndarray, shape (F,)
        The largest and the most negative absolute acceleration during the record (primary) and
        after it (residual), m/s²; the negative ones as magnitudes (≥ 0).
    duration : float
        The record's length (s).
    method : str
        ``"smallwood"`` (uniform rows) or ``"exact-march"`` (unequal rows).
    notes : tuple of str
    """

    f_hz: np.ndarray
    damping: float
    absolute_acceleration: np.ndarray
    relative_displacement: np.ndarray
    pseudo_velocity: np.ndarray
    primary_positive: np.ndarray
    primary_negative: np.ndarray
    residual_positive: np.ndarray
    residual_negative: np.ndarray
    duration: float
    method: str
    notes: tuple[str, ...] = ()


def srs_frequencies(t: np.ndarray, f_min: float | None = None, f_max: float | None = None,
                    points: int | None = None, log: bool = True) -> np.ndarray:
    """The default oscillator frequencies of a record (Hz), shape (points,).

    Parameters
    ----------
    t : ndarray, shape (N,)
        The record's times (s).
    f_min, f_max : float, optional
        Default: one cycle per record length (at least 1e-3 Hz), and a tenth of the mean sampling
        rate.
    points : int, optional
        Default 100 (log spacing) or 200 (linear).
    log : bool
        Logarithmic (default) or linear spacing.
    """
    duration = float(t[-1] - t[0])
    h = duration / (len(t) - 1)  # the mean step: one short interval does not set the range
    default = f_max is None
    f_max = 0.1 / h if f_max is None else f_max
    if f_min is None:  # a record of fewer than ten rows: two decades below f_max
        f_min = max(1.0 / duration, 1e-3)
        f_min = f_min if f_min < f_max else f_max / 100
    points = (100 if log else 200) if points is None else points
    for name, value in (("f_max", f_max), ("f_min", f_min)):  # f_max first: f_min may follow from it
        if not (math.isfinite(value) and value > 0):
            raise ParameterError(name, f"must be a positive frequency (Hz), got {value:g}")
        if value < MIN_F_HZ and name == "f_max" and default:  # rows 1e300 s apart
            raise ParameterError(name, f"the default {{f_max}}, a tenth of the record's mean sampling rate, "
                                 f"is {value:g} Hz, below {MIN_F_HZ:g} Hz: give {{f_min}} and {{f_max}}",
                                 depends_on_input=True)
        if value < MIN_F_HZ:  # ω² of 1e-310 Hz underflows in the oscillators' filters
            raise ParameterError(name, f"must be at least {MIN_F_HZ:g} Hz (an oscillator's ω² stays in "
                                 f"double range), got {value:g}")
    if not f_max > f_min:
        raise ParameterError("f_max", f"{{f_max}} ({f_max:g} Hz) must exceed {{f_min}} ({f_min:g} Hz)")
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)) or not 1 <= points <= MAX_POINTS:
        raise ParameterError("points", f"must be a whole number from 1 to {MAX_POINTS:.0e}, got {points}")
    if points * len(t) > MAX_WORK:  # each oscillator steps through every row at least
        raise ParameterError("points", f"{points:,} oscillators over {len(t):,} rows are "
                             f"{points * len(t):.3g} oscillator-samples; at most {MAX_WORK:.0e}: ask for "
                             "fewer points")
    if points == 1:
        return np.array([f_min])
    return np.geomspace(f_min, f_max, points) if log else np.linspace(f_min, f_max, points)


def _work(t: np.ndarray, f: np.ndarray) -> tuple[float, float]:
    """(samples times oscillators :func:`srs` will step through, the most rows held at once)."""
    duration = float(t[-1] - t[0])
    rows = np.maximum(len(t), SAMPLES_PER_PERIOD * f * duration)
    if uniform_step(t) is not None:
        return float(rows.sum()), float(rows.max())
    return float(len(f) * rows.max()), float(rows.max())


def srs(t: np.ndarray, a: np.ndarray, f_hz: np.ndarray | None = None, damping: float = 0.05) -> SrsResult:
    """The shock response spectrum of a base acceleration record (see the module docstring).

    Parameters
    ----------
    t : ndarray, shape (N,)
        Times of the rows (s), strictly increasing, N ≥ 2; any spacing.
    a : ndarray, shape (N,)
        Base acceleration at the rows (m/s², or g: the spectrum is in the record's units), linear
        between rows, zero after the last one.
    f_hz : ndarray, shape (F,), optional
        Oscillator frequencies (Hz, positive); default :func:`srs_frequencies`.
    damping : float
        Damping ratio of the oscillators, 0 ≤ ζ < 1 (Q = 1/(2ζ)); default 0.05 (Q = 10).

    Returns
    -------
    SrsResult
    """
    t, a = np.asarray(t, dtype=float), np.asarray(a, dtype=float)
    check_record(t, a)
    check_damping(damping)
    scale = _record_scale(a)
    if scale != 1.0:  # the spectrum is linear in the record: computed on it scaled by a power of two
        return _rescaled(srs(t, a / scale, f_hz, damping), scale, a)
    f = srs_frequencies(t) if f_hz is None else np.atleast_1d(np.asarray(f_hz, dtype=float))
    if f.size == 0 or not (np.isfinite(f).all() and (f >= MIN_F_HZ).all()):
        raise ParameterError("f_hz", f"oscillator frequencies must be finite and at least {MIN_F_HZ:g} Hz")
    if f.size > MAX_POINTS:
        raise ParameterError("points", f"{f.size:,} oscillator frequencies; at most {MAX_POINTS:.0e}")
    work, rows = _work(t, f)
    if work > MAX_WORK or rows > MAX_ROWS:
        work = max(work, rows)
        raise ParameterError("f_max", f"{work:.3g} oscillator-samples are needed ({SAMPLES_PER_PERIOD} per "
                             f"period of {f.max():g} Hz over {t[-1] - t[0]:g} s): lower {{f_max}} or ask for "
                             "fewer points")
    sigma, omega_d, lam = oscillators(f, damping)
    n = len(f)
    hi, lo, big_z = np.zeros(n), np.zeros(n), np.zeros(n)  # at rest before the record
    step = uniform_step(t)
    uniform = step is not None
    if uniform:
        t0 = float(t[0])
        eta = np.zeros(n, dtype=complex)
        for j in range(n):
            parts = max(1, math.ceil(SAMPLES_PER_PERIOD * f[j] * step * (1 - 1e-12)))
            tt, aa = subdivide(t0 + step * np.arange(len(t)), a, step / parts)
            acc, z, etas = smallwood(aa, step / parts, float(sigma[j]), float(omega_d[j]))
            hi[j], lo[j], big_z[j] = refined_peaks(tt, aa, acc, z, etas, float(sigma[j]), float(omega_d[j]),
                                              complex(lam[j]))
            eta[j] = etas[-1]
        method = "smallwood"
    else:
        tt, aa = subdivide(t, a, 1.0 / (SAMPLES_PER_PERIOD * float(f.max())))
        eta = march(tt, aa, lam, sigma, omega_d, (hi, lo, big_z))
        march_refined(tt, aa, lam, sigma, omega_d, (hi, lo, big_z))
        method = "exact-march"
    acc_weight = -2 * sigma - 1j * (2 * sigma**2 - (sigma**2 + omega_d**2)) / omega_d
    res_hi, res_lo = residual_peaks(eta, sigma, omega_d, acc_weight)
    z_hi, z_lo = residual_peaks(eta, sigma, omega_d, -1j / omega_d)
    res_hi, res_lo = np.maximum(res_hi, 0.0), np.maximum(res_lo, 0.0)
    absolute = np.maximum.reduce([hi, -lo, res_hi, res_lo])
    relative = np.maximum.reduce([big_z, z_hi, z_lo])
    how = "Smallwood ramp-invariant filters" if uniform else "exact steps of unequal rows"
    notes = (f"{how}; peaks found at ≥ {SAMPLES_PER_PERIOD} samples per period and refined by exact "
             f"sub-steps (at most {PEAK_TOLERANCE:.1e} low); the free decay after the record maximised in "
             "closed form over all later time",)
    return SrsResult(f_hz=f, damping=float(damping), absolute_acceleration=absolute,
                     relative_displacement=relative, pseudo_velocity=2 * np.pi * f * relative,
                     primary_positive=hi, primary_negative=-lo, residual_positive=res_hi,
                     residual_negative=res_lo, duration=float(t[-1] - t[0]), method=method, notes=notes)


class RecordRangeError(VibError):
    """The spectrum of a record is beyond double range (the record's values are near its top)."""


def _record_scale(a: np.ndarray) -> float:
    """A power of two near the record's largest |value| when that is beyond 1e150 or below 1e-150
    (the oscillators' sums would overflow, or lose digits to subnormals), else 1."""
    big = float(np.abs(a).max(initial=0.0))
    if big == 0 or 1e-150 <= big <= 1e150:
        return 1.0
    return math.ldexp(1.0, math.frexp(big)[1] - 1)


def _rescaled(result: SrsResult, scale: float, a: np.ndarray) -> SrsResult:
    """``result`` of the record divided by ``scale``, in the record's units; refused beyond range."""
    from dataclasses import replace

    fields = ("absolute_acceleration", "relative_displacement", "pseudo_velocity", "primary_positive",
              "primary_negative", "residual_positive", "residual_negative")
    with np.errstate(over="ignore"):
        values = {name: getattr(result, name) * scale for name in fields}
    if not all(np.isfinite(v).all() for v in values.values()):
        raise RecordRangeError(f"the spectrum is beyond double range (the record reaches "
                               f"{float(np.abs(a).max()):.3g}, and an oscillator amplifies it): rescale the "
                               "record")
    return replace(result, **values)


#: Periods of the model's lowest mode for which its response is followed after the record.
TAIL_PERIODS = 10
#: Samples per period of the model's highest mode in the floor acceleration handed to the SRS.
FLOOR_SAMPLES = 64


def floor_acceleration(system, dof, t: np.ndarray, a: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """The absolute acceleration of one DOF of ``system`` driven from rest by the record as base
    acceleration (exact, :func:`vibcli.solve`), sampled for an SRS.

    Parameters
    ----------
    system : System
        A network tied to ground (the model's own loads and initial state are ignored).
    dof : str or int
        The DOF (name or 0-based index).
    t, a : ndarray, shape (N,)
        The record (s, m/s²), linear between rows; shifted to start at t = 0, and ramped to zero
        over one more step when its last value is not zero (the record then stays zero).

    Returns
    -------
    t, acceleration : ndarray, shape (M,)
        The record's rows and a grid of at least 64 samples per period of the model's highest
        mode, through the record and ``tail`` after it.
    tail : float
        How long after the record the response is followed: 10 periods of the lowest mode (s).
    """
    from ..model.build import with_loads_and_damping
    from ..model.loads import BaseAcceleration
    from ..model.signals import Table
    from .modal import modes
    from .simulate import solve

    t, a = np.asarray(t, dtype=float), np.asarray(a, dtype=float)
    check_record(t, a)
    index = system.dof_index(dof)
    times, values = t - t[0], a
    if values[-1] != 0:
        times, values = np.append(times, 2 * times[-1] - times[-2]), np.append(values, 0.0)
    model = with_loads_and_damping(system, loads=[BaseAcceleration(Table(times, values, source="record"))])
    modal = modes(model)
    omega = modal.omega_n[modal.omega_n > 0]
    tail = TAIL_PERIODS * 2 * math.pi / float(omega.min())
    mean = float(times[-1] - times[0]) / (len(times) - 1)  # one short interval does not set it: every
    step = min(mean, 2 * math.pi / (FLOOR_SAMPLES * float(omega.max())))  # row is a sample all the same
    end = float(times[-1]) + tail
    count = end / step + len(times)
    if not count <= MAX_ROWS:  # before the grid is formed
        why = (f"the record's mean step, {step:.3g} s" if step == mean else f"{FLOOR_SAMPLES} samples per "
               f"period of the model's highest mode ({float(omega.max()):.4g} rad/s)")
        raise VibError(f"the floor response would need {count:.3g} samples over {end:.4g} s (the record and "
                       f"{TAIL_PERIODS} periods of the model's lowest mode) at {why}; at most {MAX_ROWS:.0e}")
    grid = np.union1d(times, np.linspace(0.0, end, int(math.ceil(end / step)) + 1))
    solution = solve(model, x0=np.zeros(model.n), v0=np.zeros(model.n), modal=modal)
    acc = solution.evaluate(grid, derivatives=2).acceleration[:, index]
    return grid + t[0], acc, tail


def floor_srs(system, dof, t: np.ndarray, a: np.ndarray, f_hz: np.ndarray | None = None,
              damping: float = 0.05) -> SrsResult:
    """The SRS of the absolute acceleration of one DOF of a model driven by a base acceleration
    record (the equipment-on-a-floor spectrum): :func:`floor_acceleration`, then :func:`srs`.

    Parameters
    ----------
    system : System
    dof : str or int
        The DOF (name or 0-based index).
    t, a : ndarray, shape (N,)
        The record (s, m/s²).
    f_hz : ndarray, shape (F,), optional
        Oscillator frequencies (Hz); default :func:`srs_frequencies` of the record.
    damping : float
        The oscillators' damping ratio (0 ≤ ζ < 1).

    Returns
    -------
    SrsResult
        Its duration is the record's plus the tail; a note says how long the tail is.
    """
    t, a = np.asarray(t, dtype=float), np.asarray(a, dtype=float)
    check_record(t, a)
    check_damping(damping)
    scale = _record_scale(a)
    if scale != 1.0:  # linear in the record, as the plain spectrum
        return _rescaled(floor_srs(system, dof, t, a / scale, f_hz, damping), scale, a)
    f = srs_frequencies(t) if f_hz is None else f_hz
    grid, acc, tail = floor_acceleration(system, dof, t, a)
    result = srs(grid, acc, f, damping)
    note = (f"the model's response is followed for {tail:.4g} s after the record ({TAIL_PERIODS} periods of "
            "its lowest mode), sampled at ≥ 64 points per period of its highest; each oscillator's decay "
            "after that is in closed form")
    from dataclasses import replace

    return replace(result, notes=(*result.notes, note))
