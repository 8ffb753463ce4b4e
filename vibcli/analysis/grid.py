"""Time grids: the uniform sample times of a response, their defaults and bounds, phase accuracy.

The default grid covers 20 periods of the slowest elastic mode at 20 samples per period of the
fastest (and of the fastest forcing).  Bad values raise :class:`~vibcli.errors.ParameterError`
naming ``t_end``, ``dt`` or ``samples``.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..errors import ParameterError, VibError
from .modal import ModalResult

__all__ = ["TimeGrid", "default_time_grid", "time_grid", "MIN_DT", "MAX_SAMPLES", "PHASE_WARN",
           "PHASE_LOST", "phase_uncertainty", "DEFAULT_PERIODS", "DEFAULT_SAMPLES_PER_PERIOD"]


@dataclass(frozen=True)
class TimeGrid:
    """Uniform sample times t_k = k·dt, k = 0 … samples − 1 (s).

    ``step`` is dt exactly, a fraction: by default the decimal dt is written as (0.02 is 1/50), or
    t_end/(samples − 1) for a grid of so many samples over a decimal t_end.  Each t_k is the double
    nearest the exact k·step, which prints as the grid's own short decimal (0.3, not
    0.30000000000000004 = 3 × 0.1 in floating point); the responses are computed at exactly those
    doubles.  A step whose numerator times the last k does not fit in 53 bits (an irrational dt,
    say) gives t_k = k·dt.
    """

    dt: float
    samples: int
    step: Fraction | None = None

    def _exact(self) -> tuple[int, int] | None:
        step = self.step if self.step is not None else Fraction(repr(float(self.dt)))
        p, q = step.numerator, step.denominator
        return (p, q) if q < _EXACT and p * max(self.samples - 1, 1) < _EXACT else None

    def _at(self, k: np.ndarray) -> np.ndarray:
        exact = self._exact()
        if exact is None:
            return k * self.dt
        p, q = exact
        return (k * p).astype(float) / float(q)  # both exact in double: one correct rounding

    @property
    def t_end(self) -> float:
        exact = self._exact()
        if exact is None:  # (also a grid too long to sample, whose size is only reported)
            return self.dt * (self.samples - 1)
        return float((self.samples - 1) * exact[0]) / float(exact[1])

    def times(self) -> np.ndarray:
        """Sample times, shape (samples,), in s."""
        return self._at(np.arange(self.samples, dtype=np.int64))

    def blocks(self, size: int = 65536) -> Iterator[np.ndarray]:
        """The sample times in consecutive blocks of ``size``: constant memory for long runs."""
        for start in range(0, self.samples, size):
            yield self._at(np.arange(start, min(start + size, self.samples), dtype=np.int64))


#: Integers below this are exact in double precision (2⁵³).
_EXACT = 2**53


#: Default coverage: periods of the slowest elastic mode, samples per period of the fastest.
DEFAULT_PERIODS = 20
DEFAULT_SAMPLES_PER_PERIOD = 20


def short_step(dt: float) -> TimeGrid:
    """The largest decimal of 3 significant digits not above ``dt`` (s), as a grid step: a default
    step is a short decimal, so that every default time stamp prints short (0.194, 0.388, …)."""
    if not (math.isfinite(dt) and dt >= MIN_DT):  # below MIN_DT a grid is refused; 10.0**exponent
        return TimeGrid(dt, 2)  # would underflow to 0 (a table's rows 5e-324 s apart: exit 70)
    exponent = math.floor(math.log10(dt)) - 2
    digits = math.floor(dt / 10.0 ** exponent * (1 + 1e-12))
    step = Fraction(digits) * Fraction(10) ** exponent
    while float(step) > dt * (1 + 1e-12) and digits > 100:  # log10's rounding at a power of ten
        digits -= 1
        step = Fraction(digits) * Fraction(10) ** exponent
    return TimeGrid(float(step), 2, step)


def default_time_grid(modal: ModalResult) -> TimeGrid:
    """At least 20 periods of the slowest elastic mode, ≥ 20 samples per period of the fastest,
    stepping by a short decimal (3 significant digits, rounded down).

    A system with only rigid-body modes gets 10 s at 100 samples per second.

    Raises
    ------
    ParameterError
        Naming ``t_end``: the modes span so many orders of magnitude that the number of samples
        is beyond double range.
    """
    span, dt = _modal_default(modal)
    step = short_step(dt).dt
    return TimeGrid(step, _steps(span, step, MODAL_DEFAULT) + 1)


def _modal_default(modal: ModalResult) -> tuple[float, float]:
    """(t_end, dt) of the default grid before dt is made a short decimal and t_end is rounded up
    to whole steps."""
    elastic = modal.omega_n[modal.omega_n > 0]
    if elastic.size == 0:
        return 10.0, 0.01
    return (DEFAULT_PERIODS * 2 * math.pi / float(elastic.min()),
            2 * math.pi / float(elastic.max()) / DEFAULT_SAMPLES_PER_PERIOD)


#: What sets the default grid, for messages.
MODAL_DEFAULT = "20 periods of the slowest mode, 20 samples per period of the fastest"


def _steps(span: float, dt: float, why: str) -> int:
    """The whole steps of ``dt`` covering ``span`` (s), for a default grid set by ``why``."""
    count = span / dt if dt > 0 else math.inf
    if not math.isfinite(count):
        raise _grid_error("t_end", f"the default time grid ({why}) needs more samples than a double "
                          f"counts ({span:.3g} s at dt = {dt:.3g} s): give {{t_end}} with {{dt}}, or "
                          "{samples}", depends_on_input=True)
    return math.ceil(count - 1e-9)


#: Finest sampling interval accepted (s): below it 1/dt or π/dt (the spectrum's ω) overflow.
MIN_DT = 1e-300
#: Most samples of one time grid (they are streamed; 1e9 rows of 2 DOF are some 50 GB of CSV).
MAX_SAMPLES = 1_000_000_000


def _grid_error(parameter: str, template: str, depends_on_input: bool = False) -> VibError:
    return ParameterError(parameter, template, depends_on_input=depends_on_input)


def _checked(grid: TimeGrid, how: str) -> TimeGrid:
    if grid.dt < MIN_DT:
        raise _grid_error("dt", f"a sampling interval of {grid.dt:.3g} s ({how}) is below {MIN_DT:g} s")
    return grid


def time_grid(modal: ModalResult, t_end: float | None = None, dt: float | None = None,
              samples: int | None = None, forcing: tuple[float, ...] = (),
              events: tuple | None = None) -> TimeGrid:
    """The sample grid from ``t_end`` and ``dt`` or ``samples`` (defaults as above).

    With ``samples``, the grid runs from 0 to ``t_end`` inclusive; with ``dt``,
    it steps by ``dt`` up to the last sample not beyond ``t_end``.  With only
    ``t_end``, the default sampling interval is kept.  ``forcing``: frequencies
    (rad/s) of harmonic loads, also sampled 20 times per period by default.  ``events``: the
    loads' (last event s, finest time scale s or None[, what sets that scale]) — the default
    grid runs past the last event and samples the finest scale.  The default is computed only
    where an option does not give the grid.

    Raises
    ------
    ParameterError
        Naming ``t_end``, ``dt`` or ``samples``: not positive or not finite, both ``dt`` and
        ``samples``, ``dt`` longer than ``t_end`` or below ``MIN_DT``, more than ``MAX_SAMPLES``
        (the default grid's, naming what sets it).
    """
    _check_options(t_end, dt, samples)
    if t_end is not None and samples is not None:
        return _checked(_over(t_end, samples), "{t_end} over {samples}")
    if t_end is not None and dt is not None:
        return _stepped(t_end, dt, None)
    default = _default_with_forcing(modal, forcing, events)
    if samples is not None:
        return _checked(_over(default.t_end, samples), "the default {t_end} over {samples}")
    return _stepped(default.t_end if t_end is None else t_end, default.dt if dt is None else dt,
                    default.why if dt is None else None)


def _stepped(t_end: float, step: float, why: str | None) -> TimeGrid:
    """Steps of ``step`` up to ``t_end``; ``why``: what set a default step (None: ``dt`` given)."""
    if step > t_end:
        raise _grid_error("dt", f"{{dt}} = {step:g} s is longer than {{t_end}} = {t_end:g} s")
    count = t_end / step * (1 + 1e-12) if step > 0 else math.inf
    many = f"{count:.3g}" if math.isfinite(count) else "more than 1e308"
    if not count < MAX_SAMPLES and why is not None:
        raise _grid_error("t_end", f"the default time grid ({why}) needs {many} samples: give {{t_end}} "
                          "with {dt}, or {samples}", depends_on_input=True)
    if not count < MAX_SAMPLES:
        raise _grid_error("dt", f"{{t_end}} = {t_end:g} s at {{dt}} = {step:g} s makes {many} samples; "
                          f"at most {MAX_SAMPLES:.0e}")
    return _checked(TimeGrid(step, math.floor(count) + 1), "dt")


def _over(t_end: float, samples: int) -> TimeGrid:
    """``samples`` from 0 to ``t_end`` inclusive: the step t_end/(samples − 1) of the decimal t_end."""
    return TimeGrid(t_end / (samples - 1), samples, Fraction(repr(float(t_end))) / (samples - 1))


def _check_options(t_end: float | None, dt: float | None, samples: int | None) -> None:
    if dt is not None and samples is not None:
        raise _grid_error("samples", "give {dt} or {samples}, not both")
    for name, value in (("t_end", t_end), ("dt", dt)):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise _grid_error(name, f"must be a positive number, got {value}")
    if samples is not None and not 2 <= samples <= MAX_SAMPLES:
        raise _grid_error("samples", f"must be between 2 and {MAX_SAMPLES:.0e}, got {samples}")


@dataclass(frozen=True)
class _Default:
    """The default grid's t_end and dt (s), and what sets them (for messages); t_end is rounded
    up to whole steps of each finer dt in turn, where that many steps can be counted."""

    t_end: float
    dt: float
    why: str

    def refined(self, dt: float, span: float, why: str) -> _Default:
        """A finer dt over ``span`` (s), t_end rounded up to whole steps of it where it can be (the
        decimal t_end of so many steps of the decimal dt, as :class:`TimeGrid` makes it)."""
        count = span / dt if dt > 0 else math.inf
        t_end = TimeGrid(dt, math.ceil(count - 1e-9) + 1).t_end if math.isfinite(count) else span
        return _Default(t_end, dt, why)


def _default_with_forcing(modal: ModalResult, forcing: tuple[float, ...],
                          events: tuple | None = None) -> _Default:
    """The default grid, refined to 20 samples per period of the fastest forcing too, and past the
    loads' last event (sampling their finest time scale); each finer dt a short decimal."""
    span, dt = _modal_default(modal)
    dt = short_step(dt).dt
    default = _Default(span, dt, MODAL_DEFAULT).refined(dt, span, MODAL_DEFAULT)
    if events is not None:
        last, scale = events[0], events[1]
        why = default.why
        if scale is not None and scale < default.dt:
            where = f": {events[2]}" if len(events) > 2 and events[2] else ""
            why = f"{MODAL_DEFAULT}, and the loads' finest time scale, {scale:.3g} s{where}"
        dt = default.dt if scale is None or scale >= default.dt else short_step(scale).dt
        default = default.refined(dt, max(last, 0.0) + default.t_end, why)
    if forcing:
        finest = 2 * math.pi / max(forcing) / DEFAULT_SAMPLES_PER_PERIOD
        if finest < default.dt:
            why = f"{default.why}, and 20 samples per period of the fastest forcing, {max(forcing):.4g} rad/s"
            default = default.refined(short_step(finest).dt, default.t_end, why)
    return default


#: A phase ω·t uncertain by more than this (rad) gets a warning ...
PHASE_WARN = 1e-6
#: ... and by more than this, the response at that time is refused.
PHASE_LOST = 0.1


def phase_uncertainty(omega: np.ndarray, accuracy: np.ndarray, t: float) -> tuple[float, int]:
    """The largest uncertainty (rad) of the phases ωⱼ·t at time ``t`` (s), and its mode.

    Parameters
    ----------
    omega : ndarray, shape (m,)
        Frequencies in rad/s (natural frequencies, forcing frequencies).
    accuracy : ndarray, shape (m,)
        Estimated relative error of each ω² (0 for a frequency given exactly): ω is uncertain to
        half of it, and the product ω·t in double precision adds about 2 eps.
    """
    omega = np.asarray(omega, dtype=float)
    if omega.size == 0:
        return 0.0, -1
    error = omega * t * (np.asarray(accuracy, dtype=float) / 2 + 2 * np.finfo(float).eps)
    j = int(np.argmax(error))
    return float(error[j]), j
