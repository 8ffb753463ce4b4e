"""Certified peaks of an oscillator's exact response between its samples.

Over one step [0, h] the input a_in is split into its chord ℓ (linear between the two sampled
values) and a remainder r = a_in − ℓ, zero at both ends (r ≡ 0 for a record: it is linear there).
The response to ℓ from the sampled state is linear plus one damped sinusoid: with the particular
solution z_p = A + Bs of ℓ (B = u'/ω², A = (u₀ − 2σB)/ω², u = −ℓ) the homogeneous part is
η_h = η₀ − (B + (σ + iω_d)A), and any output f = Re(wη) has |f''| ≤ |w|ω²|η_h|, so by the chord
error of a function of bounded curvature f ≤ max(f(0), f(h)) + |w|ω²|η_h|·h²/8 on the step.  The
response to r starts at 0 and stays within |w|·h·max|r| (absolute acceleration) and
min(h/ω_d, h²/2)·max|r| (relative displacement); max|r| ≤ h²/8·max|a_in''|, and for the drive's
modal coordinates max|a_in''| ≤ Σ_p |c_p|·min(|ν_p|²|w_p − w_p,particular|, |ν_p|²(|w_p| + h|g_p|
max|a|) + |ν_p||g_p|max|a| + |g_p||a'|).  Every bound holds for the true response (rounding of the
subtracted particular parts included), so a step can hold a higher peak than its samples only if
its bound exceeds the largest sample.

Such steps are split in :data:`SPLIT` exact sub-steps, their samples taken, and the sub-steps'
bounds tested again, until no bound exceeds the largest value found by more than
:data:`PEAK_TOLERANCE` of the peak: the reported maximum, minimum and largest |z| are then at most
that far below the true ones (branch and bound; they are never above them but for rounding).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .oscillators import Drive, Oscillator, outputs, steps

__all__ = ["Peaks", "certify", "step_slacks", "PEAK_TOLERANCE", "SPLIT", "MAX_LEVELS"]

#: Relative shortfall bound of a certified peak (of the largest |value| of the response).
PEAK_TOLERANCE = 1e-9
#: Sub-steps each uncertain step is split into.
SPLIT = 16
#: Most rounds of splitting (each shrinks the bounds about SPLIT² times).
MAX_LEVELS = 12
_CHUNK = 2048
_EPS = float(np.finfo(float).eps)


@dataclass(frozen=True, eq=False)
class Peaks:
    """The certified extremes of one response over a stretch of samples.

    Attributes
    ----------
    high, low : float
        Largest and smallest absolute acceleration (m/s²).
    displacement : float
        Largest |relative displacement| (m).
    slack : float
        The bound on how far below the true extremes they can be, relative to the largest
        |value| (≤ :data:`PEAK_TOLERANCE` unless :data:`MAX_LEVELS` ran out).
    """

    high: float
    low: float
    displacement: float
    slack: float


def step_slacks(osc: Oscillator, drive: Drive, h: np.ndarray, eta0: np.ndarray, w0: np.ndarray,
                a0: np.ndarray, a1: np.ndarray, ain0: np.ndarray, ain1: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
    """How far the absolute acceleration can rise above the larger of its two end values (or
    fall below the smaller) within each step, and |z| above the larger of its end values.

    Parameters
    ----------
    h : ndarray, shape (K,)
        The steps (s).
    eta0 : ndarray of complex, shape (K,)
        The oscillator's state at each step's start.
    w0 : ndarray of complex, shape (K, P)
        The drive's coordinates there.
    a0, a1 : ndarray, shape (K,)
        The record at both ends (linear between).
    ain0, ain1 : ndarray, shape (K,)
        The oscillator's input a_in at both ends.
    """
    slope = (ain0 - ain1) / h  # of u = −ℓ
    B = slope / osc.omega2
    A = (-ain0 - 2 * osc.sigma * B) / osc.omega2
    re, im = eta0.real - B - osc.sigma * A, eta0.imag - osc.omega_d * A  # η₀ − η_particular
    # |x| ≤ |Re x| + |Im x|: upper bounds without square roots; rounding of the subtraction added
    homogeneous = np.abs(re) + np.abs(im) + 8 * _EPS * (np.abs(eta0.real) + np.abs(eta0.imag) + np.abs(B)
                                                       + (osc.sigma + osc.omega_d) * np.abs(A))
    chord = osc.omega2 * homogeneous * h * h / 8
    acc, z = abs(osc.acc_weight) * chord, abs(osc.z_weight) * chord
    top_in = np.maximum(np.abs(ain0), np.abs(ain1))  # max |a_in| over the step (+ the remainder's, below)
    if drive.size:
        nu, gain = drive.nu[None, :], drive.gain[None, :]
        rate, size = np.abs(nu), np.abs(gain)
        slope_a = ((a1 - a0) / h)[:, None]
        top = np.maximum(np.abs(a0), np.abs(a1))[:, None]
        hh = h[:, None]
        B_w = -gain * slope_a / nu
        A_w = (B_w - gain * a0[:, None]) / nu
        free = rate**2 * (np.abs(w0 - A_w) + 8 * _EPS * (np.abs(w0) + np.abs(A_w)))
        crude = rate**2 * (np.abs(w0) + hh * size * top) + rate * size * top + size * np.abs(slope_a)
        curvature = (np.abs(drive.coupling)[None, :] * np.minimum(free, crude)).sum(axis=1)
        remainder = h * h / 8 * curvature
        acc = acc + 2 * abs(osc.acc_weight) * h * remainder
        z = z + 2 * np.minimum(h / osc.omega_d, h * h / 2) * remainder
        top_in = top_in + remainder
    return acc, np.minimum(z, _direct_z(osc, h, np.abs(eta0.real) + np.abs(eta0.imag), top_in))


def _direct_z(osc: Oscillator, h, state, top_in):
    """A second bound of |z| above the larger of its end values on a step: z'' = Im(λ²η)/ω_d − a_in
    and |η| ≤ |η₀| + h·max|a_in| on it, so |z''| ≤ ω²(|η₀| + h·max|a_in|)/ω_d + max|a_in| (``state``
    bounds |η₀|, ``top_in`` max|a_in|).  Free of the particular solution, whose 1/ω² parts make the
    chord bound above useless for an oscillator far below the record's frequencies (1e-100 Hz: its
    bound of 1e93 m never fell below the peak, and the splitting ran out of memory)."""
    curvature = osc.omega2 * (state + h * top_in) / osc.omega_d + top_in
    return curvature * h * h / 8 * (1 + 8 * _EPS)


class _Best:
    """The running extremes and the tolerance they are certified to."""

    def __init__(self, high: float, low: float, big: float, scale: tuple[float, float], tolerance: float):
        self.high, self.low, self.big = high, low, big
        self.scale, self.tolerance = scale, tolerance
        self.slack = 0.0

    def update(self, acc: np.ndarray, z: np.ndarray) -> None:
        if acc.size:
            self.high = max(self.high, float(acc.max()))
            self.low = min(self.low, float(acc.min()))
            self.big = max(self.big, float(np.abs(z).max()))

    def margins(self) -> tuple[float, float]:
        s_acc = max(self.high, -self.low, self.scale[0])
        s_z = max(self.big, self.scale[1])
        return self.tolerance * s_acc, self.tolerance * s_z

    def uncertain(self, acc0, acc1, z0, z1, s_acc, s_z) -> np.ndarray:
        m_acc, m_z = self.margins()
        return ((np.maximum(acc0, acc1) + s_acc > self.high + m_acc)
                | (np.minimum(acc0, acc1) - s_acc < self.low - m_acc)
                | (np.maximum(np.abs(z0), np.abs(z1)) + s_z > self.big + m_z))

    def excess(self, acc0, acc1, z0, z1, s_acc, s_z) -> float:
        s_a = max(self.high, -self.low, self.scale[0], 1e-300)
        s_d = max(self.big, self.scale[1], 1e-300)
        over = np.concatenate([(np.maximum(acc0, acc1) + s_acc - self.high) / s_a,
                               (self.low - np.minimum(acc0, acc1) + s_acc) / s_a,
                               (np.maximum(np.abs(z0), np.abs(z1)) + s_z - self.big) / s_d])
        return float(over.max(initial=0.0))


def _starts(x: np.ndarray) -> np.ndarray:
    """The values at the start of each piece of x (K, SPLIT + 1, ...), as (K·SPLIT, ...)."""
    return x[:, :-1].reshape(x.shape[0] * SPLIT, *x.shape[2:])


def _ends(x: np.ndarray) -> np.ndarray:
    return x[:, 1:].reshape(x.shape[0] * SPLIT, *x.shape[2:])


def _split(osc: Oscillator, drive: Drive, best: _Best, h, eta0, w0, a0, a1) -> None:
    """Split the uncertain steps (arrays of K) until every piece is certified (updates ``best``):
    each piece's end state by one exact step from the step's start."""
    frac = np.arange(SPLIT + 1) / SPLIT
    for _ in range(MAX_LEVELS):
        K, P = w0.shape
        if not K:
            return
        lengths = np.outer(h, frac[1:]).ravel()
        unique, index = np.unique(lengths, return_inverse=True)
        st = steps(osc, drive, unique).take(index)
        aa = a0[:, None] + (a1 - a0)[:, None] * frac[None, :]
        eta, w = st.advance(np.repeat(eta0, SPLIT), np.repeat(w0, SPLIT, axis=0), np.repeat(a0, SPLIT),
                            aa[:, 1:].ravel())
        etas = np.concatenate([eta0[:, None], eta.reshape(K, SPLIT)], axis=1)
        ws = np.concatenate([w0[:, None, :], w.reshape(K, SPLIT, P)], axis=1)
        acc, z = outputs(osc, etas)
        best.update(acc[:, 1:], z[:, 1:])
        ain = drive.acceleration(aa.ravel(), ws.reshape(K * (SPLIT + 1), P)).reshape(K, SPLIT + 1)
        h = np.repeat(h / SPLIT, SPLIT)
        eta0, w0, a0, a1 = _starts(etas), _starts(ws), _starts(aa), _ends(aa)
        ends = (_starts(acc), _ends(acc), _starts(z), _ends(z))
        s_acc, s_z = step_slacks(osc, drive, h, eta0, w0, a0, a1, _starts(ain), _ends(ain))
        keep = best.uncertain(*ends, s_acc, s_z)
        h, eta0, w0, a0, a1 = h[keep], eta0[keep], w0[keep], a0[keep], a1[keep]
        ends, last = tuple(e[keep] for e in ends), (s_acc[keep], s_z[keep])
    if len(h):
        best.slack = max(best.slack, best.excess(*ends, *last))


def certify(osc: Oscillator, drive: Drive, t: np.ndarray, a: np.ndarray, eta: np.ndarray, w: np.ndarray,
            acc: np.ndarray | None = None, z: np.ndarray | None = None, *, known: tuple | None = None,
            scale: tuple[float, float] = (0.0, 0.0), tolerance: float = PEAK_TOLERANCE) -> Peaks:
    """The extremes of one oscillator's response over samples ``t`` (N,), certified between them.

    Parameters
    ----------
    osc, drive : Oscillator, Drive
    t, a : ndarray, shape (N,)
        The samples' times (s) and the record there (linear between).
    eta : ndarray of complex, shape (N,)
        The oscillator's exact state at the samples.
    w : ndarray of complex, shape (N, P)
        The drive's coordinates there.
    acc, z : ndarray, shape (N,), optional
        The outputs at the samples, if already computed.
    known : (high, low, displacement), optional
        Values the response reaches over this stretch already (start from them).
    scale : (float, float)
        The acceleration and displacement the tolerance is relative to, at least (the maximax of
        the whole response when this is a part of it).
    tolerance : float
        Relative bound on the shortfall (default :data:`PEAK_TOLERANCE`).

    Returns
    -------
    Peaks
    """
    if acc is None or z is None:
        acc, z = outputs(osc, eta)
    high, low, big = known if known is not None else (-np.inf, np.inf, 0.0)
    best = _Best(high, low, big, scale, tolerance)
    best.update(acc, z)
    h = np.diff(t)
    ain = drive.acceleration(a, w)
    # first the steps whose samples come within a bound common to all steps of the largest (few),
    # then each of those against its own bound
    g_acc, g_z = _common_slacks(osc, drive, float(h.max()), eta, w, a, ain, t)
    m_acc, m_z = best.margins()
    near = (acc > best.high + m_acc - g_acc) | (acc < best.low - m_acc + g_acc)
    near_z = np.abs(z) > best.big + m_z - g_z
    index = np.flatnonzero(near[:-1] | near[1:] | near_z[:-1] | near_z[1:])
    s_acc, s_z = step_slacks(osc, drive, h[index], eta[index], w[index], a[index], a[index + 1], ain[index],
                             ain[index + 1])
    ends = (acc[index], acc[index + 1], z[index], z[index + 1])
    keep = best.uncertain(*ends, s_acc, s_z)
    index, s_acc, ends = index[keep], s_acc[keep], tuple(e[keep] for e in ends)
    # the most promising first: the largest found early prunes the rest
    reach = np.maximum(np.maximum(ends[0], ends[1]) + s_acc, s_acc - np.minimum(ends[0], ends[1]))
    index = index[np.argsort(-reach, kind="stable")]
    for c0 in range(0, len(index), _CHUNK):
        part = index[c0:c0 + _CHUNK]
        s_acc, s_z = step_slacks(osc, drive, h[part], eta[part], w[part], a[part], a[part + 1], ain[part],
                                 ain[part + 1])
        part = part[best.uncertain(acc[part], acc[part + 1], z[part], z[part + 1], s_acc, s_z)]
        if part.size:
            _split(osc, drive, best, h[part], eta[part], w[part], a[part], a[part + 1])
    return Peaks(best.high, best.low, best.big, best.slack)


def _common_slacks(osc: Oscillator, drive: Drive, h: float, eta: np.ndarray, w: np.ndarray, a: np.ndarray,
                   ain: np.ndarray, t: np.ndarray) -> tuple[float, float]:
    """Bounds of :func:`step_slacks` over every step at once (from the largest state, input, slope
    and step)."""
    slope = float(np.max(np.abs(np.diff(ain) / np.diff(t)), initial=0.0))
    B = slope / osc.omega2
    A = (float(np.abs(ain).max()) + 2 * osc.sigma * B) / osc.omega2
    state = float(np.abs(eta.real).max() + np.abs(eta.imag).max())
    homogeneous = (state + B + (osc.sigma + osc.omega_d) * A) * (1 + 8 * _EPS)
    chord = osc.omega2 * homogeneous * h * h / 8
    acc, z = abs(osc.acc_weight) * chord, abs(osc.z_weight) * chord
    if drive.size:
        rate, size = np.abs(drive.nu), np.abs(drive.gain)
        top = float(np.abs(a).max())
        slope_a = float(np.max(np.abs(np.diff(a) / np.diff(t)), initial=0.0))
        biggest = np.abs(w.real).max(axis=0) + np.abs(w.imag).max(axis=0)
        crude = rate**2 * (biggest + h * size * top) + rate * size * top + size * slope_a
        remainder = h * h / 8 * float(np.sum(np.abs(drive.coupling) * crude))
        acc += 2 * abs(osc.acc_weight) * h * remainder
        z += 2 * min(h / osc.omega_d, h * h / 2) * remainder
    else:
        remainder = 0.0
    return acc, min(z, float(_direct_z(osc, h, state, float(np.abs(ain).max()) + remainder)))
