"""Time functions made of primitives: what every time-domain load is built from.

Three primitives, each a frozen dataclass of arrays (times in s, values in the load's unit — N, N·m,
m or m/s² — per second or per second² where it says so):

* :class:`PiecewiseLinear` — 0 before ``times[0]``; ``values[k] + slopes[k]·(t − times[k])`` on
  ``[times[k], times[k+1])``, the last piece continuing for ever; ``impulses[k]·δ(t − times[k])``
  at each breakpoint.  A shifted step, a ramp, a rectangular or triangular pulse and a table are
  all of this kind (a sum of shifted steps, ramps and impulses).  A piece that ends is also given
  by its ``rises[k]`` (its change over the piece), which stays finite where the slope does not (a
  table rising by 1e10 in 1e-300 s): every formula here and in the analysis uses the rise of a
  piece that ends, and the slope only for the last one.
* :class:`WindowedSine` — ``amplitude·sin(ω(t − start) + phase)`` on ``[start, end)``, 0 elsewhere
  (the half-sine pulse).
* :class:`PeriodicWave` — a :class:`PiecewiseLinear` of one period ``[0, T)`` repeated for t ≥ 0
  (square, triangle and sawtooth waves).

The exact responses to each primitive live in :mod:`vibcli.analysis.loading`; here they are only
data with their values, derivatives and integrals (for support motion).  The functions are right-
continuous: the value at a breakpoint is the value just after it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["PiecewiseLinear", "WindowedSine", "PeriodicWave"]


def _float(a: object) -> np.ndarray:
    return np.atleast_1d(np.asarray(a, dtype=float))


@dataclass(frozen=True, eq=False)
class PiecewiseLinear:
    """Pieces of constant slope with jumps and impulses at their breakpoints.

    Attributes
    ----------
    times : ndarray, shape (N,)
        Breakpoints (s), strictly increasing.
    values : ndarray, shape (N,)
        The value just after each breakpoint.
    slopes : ndarray, shape (N,)
        The slope (unit/s) on each piece; ``slopes[-1]`` continues for ever.  May be ±inf on a
        piece that ends (a near-step); ``rises`` holds it then.
    impulses : ndarray, shape (N,)
        The strength (unit·s) of a Dirac impulse at each breakpoint.
    rises : ndarray, shape (N,)
        The change of the value over each piece that ends, ``slopes[k]·(times[k+1] − times[k])``
        (default: computed so); ``rises[-1]`` is 0 (the last piece is its slope).
    """

    times: np.ndarray
    values: np.ndarray
    slopes: np.ndarray
    impulses: np.ndarray
    rises: np.ndarray = None  # type: ignore[assignment]  # None: from the slopes, in __post_init__

    def __post_init__(self) -> None:
        if self.rises is None:
            rises = np.zeros_like(self.times)
            with np.errstate(invalid="ignore"):
                rises[:-1] = self.slopes[:-1] * np.diff(self.times)
            object.__setattr__(self, "rises", rises)

    @classmethod
    def of(cls, times, values=None, slopes=None, impulses=None, rises=None) -> PiecewiseLinear:
        """Build from array-likes; omitted arrays are zeros (``rises``: from the slopes)."""
        t = _float(times)
        zero = np.zeros_like(t)
        given = {} if rises is None else {"rises": _float(rises)}  # omitted: from the slopes
        return cls(t, zero if values is None else _float(values), zero if slopes is None else _float(slopes),
                   zero if impulses is None else _float(impulses), **given)

    @classmethod
    def table(cls, times: np.ndarray, values: np.ndarray, hold: bool = False) -> PiecewiseLinear:
        """Linear between the rows (t_k, F_k), 0 before the first; after the last row 0 (the
        value drops to 0 at the last row's time, just after its value is reached), or with
        ``hold`` the last value held."""
        t, f = _float(times), _float(values)
        rises = np.zeros_like(f)
        rises[:-1] = np.diff(f)
        slopes = np.zeros_like(f)
        with np.errstate(over="ignore"):
            slopes[:-1] = rises[:-1] / np.diff(t)
        after = f.copy()
        if not hold:
            after[-1] = 0.0
        return cls(t, after, slopes, np.zeros_like(t), rises)

    def ramp(self, k: np.ndarray, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(c, w) with c·w = slopes[k]·tau, the rise over ``tau`` (s) into piece ``k``, in a form that
        does not overflow: c = rises[k] and w = tau/h_k (≤ 1) on a piece that ends, c = slopes[k]
        and w = tau on the last.  Arrays of one shape, k ≥ 0."""
        k = np.asarray(k)
        last = k >= len(self.times) - 1
        inner = np.where(last, 0, k)
        h = self.times[np.minimum(inner + 1, len(self.times) - 1)] - self.times[inner]
        c = np.where(last, self.slopes[k], self.rises[k])
        with np.errstate(divide="ignore", invalid="ignore"):
            w = np.where(last, tau, tau / np.where(last, 1.0, h))
        return c, w

    def value(self, t: object) -> np.ndarray:
        """g(t) at times ``t`` (shape (M,)), impulses not counted."""
        t = _float(t)
        k = np.searchsorted(self.times, t, side="right") - 1
        kk = np.maximum(k, 0)
        c, w = self.ramp(kk, t - self.times[kk])
        out = self.values[kk] + c * w
        return np.where(k >= 0, out, 0.0)

    def left_values(self) -> np.ndarray:
        """The value just before each breakpoint, shape (N,) (0 before the first)."""
        left = np.zeros_like(self.values)
        left[1:] = self.values[:-1] + self.rises[:-1]
        return left

    def derivative(self) -> list:
        """[dg/dt]: piecewise constant, with an impulse for each jump (needs no impulses in g); a
        list, as for the other primitives."""
        if self.impulses.any():
            raise ValueError("the derivative of an impulse is not a load")
        return [PiecewiseLinear(self.times, self.slopes.copy(), np.zeros_like(self.times),
                                self.values - self.left_values())]

    def integrals(self) -> tuple[np.ndarray, np.ndarray]:
        """(∫g, ∫∫g) from −∞ to each breakpoint (just after it), shape (N,) each, exactly."""
        h = np.diff(self.times)
        v, r, imp = self.values[:-1], self.rises[:-1], self.impulses
        one = np.concatenate([[0.0], np.cumsum(v * h + r * h / 2)]) + np.cumsum(imp)
        # ∫∫ over a piece: I1(t_k)·h + v h²/2 + s h³/6 (s h = r, the piece's rise)
        two = np.concatenate([[0.0], np.cumsum(one[:-1] * h + v * h * h / 2 + r * h * h / 6)])
        return one, two

    def integral_values(self, t: object) -> tuple[np.ndarray, np.ndarray]:
        """(∫g, ∫∫g) from −∞ to times ``t``, shape (M,) each (exact: quadratic and cubic pieces)."""
        t = _float(t)
        one, two = self.integrals()
        k = np.searchsorted(self.times, t, side="right") - 1
        kk = np.maximum(k, 0)
        tau = t - self.times[kk]
        v = self.values[kk]
        c, w = self.ramp(kk, tau)  # c·w = s·τ
        i1 = one[kk] + v * tau + c * w * tau / 2
        i2 = two[kk] + one[kk] * tau + v * tau * tau / 2 + c * w * tau * tau / 6
        return np.where(k >= 0, i1, 0.0), np.where(k >= 0, i2, 0.0)

    @property
    def end(self) -> float:
        """The last breakpoint (s)."""
        return float(self.times[-1])


@dataclass(frozen=True, eq=False)
class WindowedSine:
    """``amplitude·sin(omega·(t − start) + phase)`` for start ≤ t < end (``end`` may be inf).

    ``omega`` in rad/s, ``phase`` in rad, ``amplitude`` in the load's unit.
    """

    start: float
    end: float
    amplitude: float
    omega: float
    phase: float = 0.0

    def value(self, t: object) -> np.ndarray:
        t = _float(t)
        inside = (t >= self.start) & (t < self.end)
        return np.where(inside, self.amplitude * np.sin(self.omega * (t - self.start) + self.phase), 0.0)

    def derivative(self) -> list:
        """dg/dt: the cosine window and the impulses of its jumps at the window's edges."""
        out: list = [WindowedSine(self.start, self.end, self.amplitude * self.omega, self.omega,
                                  self.phase + math.pi / 2)]
        times, jumps = [self.start], [self.amplitude * math.sin(self.phase)]
        if math.isfinite(self.end):
            times.append(self.end)
            jumps.append(-self.amplitude * math.sin(self.omega * (self.end - self.start) + self.phase))
        if any(abs(j) > 1e-15 * abs(self.amplitude) for j in jumps):
            out.append(PiecewiseLinear.of(times, impulses=jumps))
        return out

    def integral_values(self, t: object) -> tuple[np.ndarray, np.ndarray]:
        """(∫g, ∫∫g) from −∞ to times ``t`` (closed forms), shape (M,) each."""
        t = _float(t)
        a, w, p = self.amplitude, self.omega, self.phase
        tau = np.clip(t - self.start, 0.0, self.end - self.start)
        i1 = a * (math.cos(p) - np.cos(w * tau + p)) / w
        i2 = a * (tau * math.cos(p) / w - (np.sin(w * tau + p) - math.sin(p)) / w**2)
        after = np.maximum(t - self.end, 0.0) if math.isfinite(self.end) else 0.0
        return i1, i2 + i1 * after


@dataclass(frozen=True, eq=False)
class PeriodicWave:
    """One period ``[0, period)`` of a :class:`PiecewiseLinear`, repeated for t ≥ 0 (0 before)."""

    period: float
    pieces: PiecewiseLinear

    def value(self, t: object) -> np.ndarray:
        t = _float(t)
        return np.where(t >= 0, self.pieces.value(np.mod(t, self.period)), 0.0)

    def end_value(self) -> float:
        """The value just before the end of a period."""
        p = self.pieces
        return float(p.values[-1] + p.slopes[-1] * (self.period - p.times[-1]))  # the last piece: a slope

    def derivative(self) -> list:
        """dg/dt: a periodic wave of the slopes with the impulses of the jumps, and the one-time
        impulse of the first jump at t = 0 (from 0, not from the end of a previous period)."""
        d = self.pieces.derivative()[0]
        impulses = d.impulses.copy()
        if d.times[0] == 0:
            impulses[0] -= self.end_value()
        wave = PeriodicWave(self.period, PiecewiseLinear(d.times, d.values, d.slopes, impulses))
        return [wave, PiecewiseLinear.of([0.0], impulses=[self.end_value()])]

