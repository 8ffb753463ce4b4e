"""Signals: the time functions a user writes — steps, impulses, ramps, pulses, tables, periodic waves.

Each signal is a frozen dataclass giving ``pieces()`` (its time function as primitives of
:mod:`vibcli.model.primitives`: shifted steps, ramps and impulses, windowed sines, periodic pieces),
``harmonics()`` ((phasor, Ω rad/s) pairs for the parts that are sines for all t ≥ 0), ``value(t)``,
``held()`` (the value as t → ∞, None when it does not settle), ``events()`` ((the last event s, the
finest time scale s or None) for the default time grid), ``check(key)`` (raising
:class:`~vibcli.errors.ModelError` at the key path) and ``describe()`` (a JSON-ready record with a
one-line ``text``).  A load (:mod:`vibcli.model.loads`) puts a signal on a body or on the support.

A new kind of signal is a class here, its parser in :mod:`vibcli.io.schema` (``SIGNALS``) and — only
if it needs a new primitive — that primitive's exact response in :mod:`vibcli.analysis.loading`.

Units: the load's (N, N·m, N·s for impulses; m or m/s² for support motion), times in s,
frequencies in rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ModelError
from ..text import g6
from . import checks
from .primitives import PeriodicWave, PiecewiseLinear, WindowedSine

__all__ = ["Step", "Impulse", "Ramp", "Pulse", "Table", "Periodic", "PULSE_SHAPES", "WAVE_SHAPES"]

PULSE_SHAPES = ("rectangular", "half-sine", "triangular", "haversine", "terminal-peak-sawtooth",
                "initial-peak-sawtooth", "trapezoidal")
WAVE_SHAPES = ("square", "triangle", "sawtooth")


def _start(value: float, key: str) -> None:
    checks.finite_number(value, key, "start")
    if value < 0:
        raise ModelError(f"loads act from t = 0 (the initial state is at t = 0); start must be ≥ 0, got "
                         f"{value:g}", key)


class _Signal:
    """Defaults of the signal protocol (see the module docstring)."""

    kind = "signal"
    #: Whether the signal grows without bound (a ramp without 'until'): no static value as t → ∞.
    unbounded = False
    #: Whether support acceleration may take this signal (its double integral is implemented).
    integrable = True

    def pieces(self) -> tuple:
        return ()

    def harmonics(self) -> tuple[tuple[complex, float], ...]:
        return ()

    def value(self, t: object) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, dtype=float))
        out = sum((p.value(t) for p in self.pieces()), np.zeros_like(t))
        for c, w in self.harmonics():
            out = out + np.where(t >= 0, (c * np.exp(1j * w * t)).imag, 0.0)
        return out

    def held(self) -> float | None:
        return None

    def events(self) -> tuple[float, float | None]:
        return (0.0, None)

    @property
    def frequencies(self) -> tuple[float, ...]:
        return ()

    def check(self, key: str) -> None:
        return None

    def describe(self) -> dict:
        return {"kind": self.kind}


@dataclass(frozen=True, eq=False)
class Step(_Signal):
    """``amplitude`` for t ≥ ``start`` (s), 0 before."""

    amplitude: float
    start: float = 0.0
    kind = "step"

    def pieces(self) -> tuple:
        return (PiecewiseLinear.of([self.start], [self.amplitude]),)

    def held(self) -> float:
        return self.amplitude

    def events(self) -> tuple[float, float | None]:
        return (self.start, None)

    def check(self, key: str) -> None:
        checks.finite_number(self.amplitude, f"{key}.step", "step")
        _start(self.start, f"{key}.start")

    def describe(self) -> dict:
        return {"kind": self.kind, "amplitude": self.amplitude, "start_s": self.start,
                "text": f"{g6(self.amplitude)}·H(t - {g6(self.start)})"}


@dataclass(frozen=True, eq=False)
class Impulse(_Signal):
    """A Dirac impulse of ``impulse`` (N·s, or m/s for support acceleration) at ``start`` (s)."""

    impulse: float
    start: float = 0.0
    kind = "impulse"

    def pieces(self) -> tuple:
        return (PiecewiseLinear.of([self.start], impulses=[self.impulse]),)

    def held(self) -> float:
        return 0.0

    def events(self) -> tuple[float, float | None]:
        return (self.start, None)

    def check(self, key: str) -> None:
        checks.finite_number(self.impulse, f"{key}.impulse", "impulse")
        _start(self.start, f"{key}.start")

    def describe(self) -> dict:
        return {"kind": self.kind, "impulse": self.impulse, "start_s": self.start,
                "text": f"{g6(self.impulse)}·δ(t - {g6(self.start)})"}


@dataclass(frozen=True, eq=False)
class Ramp(_Signal):
    """``slope``·(t − start) from ``start`` until ``until`` (s), then held; for ever if ``until``
    is None."""

    slope: float
    start: float = 0.0
    until: float | None = None
    kind = "ramp"

    def pieces(self) -> tuple:
        if self.until is None:
            return (PiecewiseLinear.of([self.start], [0.0], [self.slope]),)
        top = self.slope * (self.until - self.start)
        return (PiecewiseLinear.of([self.start, self.until], [0.0, top], [self.slope, 0.0]),)

    def held(self) -> float | None:
        return None if self.until is None else self.slope * (self.until - self.start)

    @property
    def unbounded(self) -> bool:  # type: ignore[override]
        return self.until is None

    def events(self) -> tuple[float, float | None]:
        return (self.start if self.until is None else self.until, None)

    def check(self, key: str) -> None:
        checks.finite_number(self.slope, f"{key}.ramp.slope", "slope")
        _start(self.start, f"{key}.start")
        if self.until is not None:
            checks.finite_number(self.until, f"{key}.ramp.until", "until")
            if not self.until > self.start:
                raise ModelError(f"until ({self.until:g} s) must come after start ({self.start:g} s)",
                                 f"{key}.ramp.until")
            if not math.isfinite(self.slope * (self.until - self.start)):
                raise ModelError(f"the value it is held at, slope × (until − start) = {self.slope:g} × "
                                 f"{self.until - self.start:g} s, is beyond double range",
                                 f"{key}.ramp.slope")

    def describe(self) -> dict:
        end = "" if self.until is None else f" until {g6(self.until)} s, then held"
        return {"kind": self.kind, "slope": self.slope, "start_s": self.start, "until_s": self.until,
                "text": f"{g6(self.slope)}·(t - {g6(self.start)}) from {g6(self.start)} s{end}"}


@dataclass(frozen=True, eq=False)
class Pulse(_Signal):
    """A pulse of peak ``amplitude`` A lasting ``duration`` d (s) from ``start`` s, τ = t − s on
    0 ≤ τ < d, of ``shape``:

    * rectangular: A;
    * half-sine: A·sin(πτ/d);
    * triangular: rising to A at d/2, back to 0 at d;
    * haversine: A·(1 − cos(2πτ/d))/2 (a versed sine: no jump, no kink at either end);
    * terminal-peak-sawtooth: A·τ/d, then a drop to 0 (the shock-test sawtooth);
    * initial-peak-sawtooth: a jump to A, then A·(1 − τ/d);
    * trapezoidal: rising to A over ``rise`` (s), held, falling to 0 over ``rise`` at d (default
      rise d/10).

    Each is exact: made of pieces of constant slope and windowed sines, whose responses are closed
    forms (:mod:`vibcli.analysis.loading`).
    """

    amplitude: float
    duration: float
    shape: str = "rectangular"
    start: float = 0.0
    rise: float | None = None
    kind = "pulse"

    def pieces(self) -> tuple:
        a, d, s = self.amplitude, self.duration, self.start
        if self.shape == "half-sine":
            return (WindowedSine(s, s + d, a, math.pi / d),)
        if self.shape == "triangular":
            return (PiecewiseLinear.of([s, s + d / 2, s + d], [0.0, a, 0.0], [2 * a / d, -2 * a / d, 0.0]),)
        if self.shape == "haversine":  # A/2 − (A/2)·cos(2πτ/d) = A/2 + (A/2)·sin(2πτ/d − π/2)
            return (PiecewiseLinear.of([s, s + d], [a / 2, 0.0]),
                    WindowedSine(s, s + d, a / 2, 2 * math.pi / d, -math.pi / 2))
        if self.shape == "terminal-peak-sawtooth":
            return (PiecewiseLinear.of([s, s + d], [0.0, 0.0], [a / d, 0.0], rises=[a, 0.0]),)
        if self.shape == "initial-peak-sawtooth":
            return (PiecewiseLinear.of([s, s + d], [a, 0.0], [-a / d, 0.0], rises=[-a, 0.0]),)
        if self.shape == "trapezoidal":
            r = self.rise_time
            return (PiecewiseLinear.of([s, s + r, s + d - r, s + d], [0.0, a, a, 0.0],
                                       [a / r, 0.0, -a / r, 0.0], rises=[a, 0.0, -a, 0.0]),)
        return (PiecewiseLinear.of([s, s + d], [a, 0.0]),)

    @property
    def rise_time(self) -> float:
        """A trapezoid's rise (and fall) time (s): ``rise``, or a tenth of the duration."""
        return self.duration / 10 if self.rise is None else float(self.rise)

    def held(self) -> float:
        return 0.0

    def events(self) -> tuple[float, float | None]:
        return (self.start + self.duration, self.duration / 20)

    def scale_text(self) -> str:
        return f"a 20th of the pulse's {self.duration:.3g} s"

    def check(self, key: str) -> None:
        checks.finite_number(self.amplitude, f"{key}.pulse.amplitude", "amplitude")
        checks.positive_number(self.duration, f"{key}.pulse.duration", "pulse duration")
        _start(self.start, f"{key}.start")
        if self.shape not in PULSE_SHAPES:
            raise ModelError(f"unknown pulse shape '{self.shape}' (valid: {', '.join(PULSE_SHAPES)})",
                             f"{key}.pulse.shape")
        if self.rise is not None and self.shape != "trapezoidal":
            raise ModelError("a rise time is a trapezoidal pulse's", f"{key}.pulse.rise")
        if self.shape == "trapezoidal":
            checks.positive_number(self.rise_time, f"{key}.pulse.rise", "rise time")
            if not 2 * self.rise_time <= self.duration:
                raise ModelError(f"the rise and the fall ({g6(self.rise_time)} s each) take longer than the "
                                 f"pulse ({g6(self.duration)} s)", f"{key}.pulse.rise")

    def describe(self) -> dict:
        rise = {"rise_s": self.rise_time} if self.shape == "trapezoidal" else {}
        return {"kind": self.kind, "shape": self.shape, "amplitude": self.amplitude,
                "duration_s": self.duration, "start_s": self.start, **rise,
                "text": f"{self.shape} pulse of {g6(self.amplitude)} for {g6(self.duration)} s "
                        f"from {g6(self.start)} s"}


@dataclass(frozen=True, eq=False)
class Table(_Signal):
    """Piecewise linear between rows (``times`` s, ``values``), 0 before the first row and 0 after
    the last (a record that ends: the force is off, the ground stops accelerating), or with
    ``hold`` the last value held after it (a support displacement: the ground stays where the
    record leaves it); ``source`` names the file as written (for messages), ``path`` as found."""

    times: np.ndarray
    values: np.ndarray
    source: str = "<table>"
    path: str = ""
    hold: bool = False
    kind = "table"

    def pieces(self) -> tuple:
        return (PiecewiseLinear.table(self.times, self.values, self.hold),)

    def held(self) -> float:
        return float(self.values[-1]) if self.hold else 0.0

    def value(self, t: object) -> np.ndarray:
        """The value at times ``t``: each row's own value at its time (the last row's too, the drop
        to 0 coming just after it), linear between rows, 0 before the first."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        inside = (t >= self.times[0]) & ((t <= self.times[-1]) | self.hold)
        # each piece by its rise (PiecewiseLinear.ramp): a near-step's slope may be beyond double range
        held = PiecewiseLinear.table(self.times, self.values, hold=True)
        return np.where(inside, held.value(t), 0.0)

    @property
    def drops(self) -> bool:
        """Whether the value jumps to 0 after the last row (it is not held, and not 0 there)."""
        return not self.hold and float(self.values[-1]) != 0.0

    def end_warning(self, unit: str) -> str | None:
        """What to tell the user when the table :attr:`drops` (else None); ``unit`` its value's."""
        if not self.drops:
            return None
        return (f"{self.source} ends at {g6(float(self.values[-1]))} {unit}, not 0, at t = "
                f"{g6(float(self.times[-1]))} s: after its last row it is taken as 0 (a step down there)")

    def check(self, key: str) -> None:
        if self.times[0] < 0:
            raise ModelError(f"{self.source}: loads act from t = 0 (the initial state is at t = 0); the "
                             f"first row is at t = {self.times[0]:g}", f"{key}.table")

    def events(self) -> tuple[float, float | None]:
        # the finest row spacing to 12 digits: rows at 0.02 s differ by 0.019999999999999574 in
        # floating point, and a default grid stepping by that would print such times
        return (float(self.times[-1]), float(f"{float(np.diff(self.times).min()):.12g}"))

    def scale_text(self) -> str:
        i = int(np.argmin(np.diff(self.times)))
        return f"table {self.source}: its rows at t = {self.times[i]:.6g} and {self.times[i + 1]:.6g} s"

    def describe(self) -> dict:
        after = "held" if self.hold else "0"
        return {"kind": self.kind, "file": self.source, "rows": int(len(self.times)),
                "t_first_s": float(self.times[0]), "t_last_s": float(self.times[-1]), "after": after,
                "text": f"table {self.source}: {len(self.times):,} rows from {g6(self.times[0])} to "
                        f"{g6(self.times[-1])} s, then {after}"}


@dataclass(frozen=True, eq=False)
class Periodic(_Signal):
    """A periodic signal for t ≥ 0 of fundamental ``omega`` (rad/s): ``shape`` square
    (A·sign(sin ωt)), triangle (0 at t = 0 rising to A at T/4) or sawtooth (from −A at t = 0 to A
    at t = T), of ``amplitude`` A; or ``series``: Fourier coefficients ((a0,), (a1, b1), ...),
    the signal a0 + Σₙ aₙ·cos(nωt) + bₙ·sin(nωt)."""

    omega: float
    shape: str = "square"
    amplitude: float = 1.0
    series: tuple[tuple[float, ...], ...] | None = None
    kind = "periodic"
    integrable = False

    @property
    def period(self) -> float:
        return 2 * math.pi / self.omega

    def wave(self) -> PeriodicWave:
        a, T = self.amplitude, self.period
        if self.shape == "square":
            pieces = PiecewiseLinear.of([0.0, T / 2], [a, -a])
        elif self.shape == "triangle":
            r = 4 * a / T
            pieces = PiecewiseLinear.of([0.0, T / 4, 3 * T / 4], [0.0, a, -a], [r, -r, r])
        else:
            pieces = PiecewiseLinear.of([0.0], [-a], [2 * a / T])
        return PeriodicWave(T, pieces)

    def pieces(self) -> tuple:
        if self.series is None:
            return (self.wave(),)
        a0 = self.series[0][0] if self.series and self.series[0] else 0.0
        return (PiecewiseLinear.of([0.0], [a0]),) if a0 else ()

    def harmonics(self) -> tuple[tuple[complex, float], ...]:
        if self.series is None:
            return ()
        return tuple((complex(ab[1], ab[0]), n * self.omega) for n, ab in enumerate(self.series[1:], 1)
                     if ab[0] or ab[1])

    @property
    def frequencies(self) -> tuple[float, ...]:
        if self.series is None:
            return (self.omega,)
        return tuple(w for _, w in self.harmonics()) or (self.omega,)

    def events(self) -> tuple[float, float | None]:
        return (0.0, self.period / 40 if self.series is None else None)

    def scale_text(self) -> str:
        return f"a 40th of the {self.period:.3g} s period"

    def check(self, key: str) -> None:
        checks.positive_number(self.omega, f"{key}.periodic.frequency_hz", "frequency")
        if self.series is None:
            checks.finite_number(self.amplitude, f"{key}.periodic.amplitude", "amplitude")
            if self.shape not in WAVE_SHAPES:
                raise ModelError(f"unknown periodic shape '{self.shape}' (valid: {', '.join(WAVE_SHAPES)}, "
                                 "or series)", f"{key}.periodic.shape")
            return
        for i, ab in enumerate(self.series):
            if len(ab) != (1 if i == 0 else 2):
                raise ModelError("series is [[a0], [a1, b1], [a2, b2], ...]: one mean, then (cos, sin) "
                                 f"pairs; entry {i} has {len(ab)} numbers", f"{key}.periodic.series.{i}")
            for c in ab:
                checks.finite_number(c, f"{key}.periodic.series.{i}", "coefficient")

    def describe(self) -> dict:
        f = self.omega / (2 * math.pi)
        what = f"{self.shape} wave of {g6(self.amplitude)}" if self.series is None else \
            f"Fourier series of {len(self.series)} terms"
        return {"kind": self.kind, "shape": self.shape if self.series is None else "series",
                "amplitude": self.amplitude if self.series is None else None,
                "series": None if self.series is None else [list(ab) for ab in self.series],
                "omega_rad_s": self.omega, "text": f"periodic {what} at {g6(f)} Hz"}
