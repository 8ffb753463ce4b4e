"""The time-domain signals of the system file's loads: one parser per kind, errors with key paths.

``SIGNALS`` maps the key that selects a kind in a ``forces`` entry or a ``base`` motion (``step``,
``impulse``, ``pulse``, ``ramp``, ``table``, ``periodic``) to its parser, which returns a signal of
:mod:`vibcli.model.signals`; :func:`signal` picks the one an entry names (None: a harmonic entry).
A new kind of signal is a parser here plus its class in :mod:`vibcli.model.signals`.  Tables are
read by :mod:`vibcli.io.tables`, relative to the system file's folder.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from typing import Any

from ..model import signals as load_kinds
from ..text import shown
from .values import Reading, SchemaError, angular_frequency, check_keys, number, type_name

__all__ = ["SIGNALS", "signal", "HARMONIC_KEYS", "omega"]

Doc = dict[str, Any]
HARMONIC_KEYS = ("amplitude", "frequency_hz", "omega_rad_s", "phase_deg", "frequency")


def omega(spec: Doc, path: tuple[Any, ...], reading: Reading) -> float:
    """Ω (rad/s) of ``frequency_hz``, ``omega_rad_s`` or ``frequency`` (Hz, or with a unit: 1500 rpm)."""
    given = [k for k in ("frequency_hz", "omega_rad_s", "frequency") if k in spec]
    if len(given) != 1:
        raise SchemaError(path, "needs one of 'frequency_hz' or 'omega_rad_s' (or 'frequency' with a unit)"
                          if not given else f"give one of {' or '.join(repr(g) for g in given)}, not both")
    key = given[0]
    if key == "frequency":
        value = angular_frequency(spec[key], (*path, key), reading)
    else:
        freq = number(spec[key], (*path, key), reading)
        value = 2 * math.pi * freq if key == "frequency_hz" else freq
    if not value > 0:
        raise SchemaError((*path, key), f"must be positive, got {shown(spec[key])}")
    if not math.isfinite(value):  # 1e308 Hz: 2π·1e308 rad/s is beyond double range
        raise SchemaError((*path, key), f"{shown(spec[key])} Hz is 2π·{shown(spec[key])} rad/s, beyond "
                          f"double range (at most {sys.float_info.max / (2 * math.pi):.3g} Hz)")
    return value


def _start(spec: Doc, path: tuple[Any, ...], reading: Reading) -> float:
    return number(spec["start"], (*path, "start"), reading) if "start" in spec else 0.0


def _block(spec: Doc, path: tuple[Any, ...], kind: str, keys: tuple[str, ...],
           required: tuple[str, ...]) -> Doc:
    block = check_keys(spec[kind], (*path, kind), keys, kind)
    for key in required:
        if key not in block:
            raise SchemaError((*path, kind), f"{kind} needs '{key}'")
    return block


def _step(spec: Doc, path: tuple[Any, ...], directory: str | None, reading: Reading) -> Any:
    return load_kinds.Step(number(spec["step"], (*path, "step"), reading), _start(spec, path, reading))


def _impulse(spec: Doc, path: tuple[Any, ...], directory: str | None, reading: Reading) -> Any:
    return load_kinds.Impulse(number(spec["impulse"], (*path, "impulse"), reading),
                              _start(spec, path, reading))


def _pulse(spec: Doc, path: tuple[Any, ...], directory: str | None, reading: Reading) -> Any:
    block = _block(spec, path, "pulse", ("amplitude", "duration", "shape", "rise"), ("amplitude", "duration"))
    where = (*path, "pulse")
    duration = number(block["duration"], (*where, "duration"), reading)
    if not duration > 0:
        raise SchemaError((*where, "duration"),
                          f"a pulse lasts a positive time, got {shown(block['duration'])}")
    shape = block.get("shape", "rectangular")
    if shape not in load_kinds.PULSE_SHAPES:
        hint = " (a sawtooth peaks at its end or at its start: terminal-peak-sawtooth or " \
               "initial-peak-sawtooth)" if shape == "sawtooth" else ""
        raise SchemaError((*where, "shape"), f"must be one of {', '.join(load_kinds.PULSE_SHAPES)}, "
                          f"got {shown(shape)}{hint}")
    amplitude = number(block["amplitude"], (*where, "amplitude"), reading)
    rise = number(block["rise"], (*where, "rise"), reading) if "rise" in block else None
    return load_kinds.Pulse(amplitude, duration, shape, _start(spec, path, reading), rise)


def _ramp(spec: Doc, path: tuple[Any, ...], directory: str | None, reading: Reading) -> Any:
    block = _block(spec, path, "ramp", ("slope", "until"), ("slope",))
    until = number(block["until"], (*path, "ramp", "until"), reading) if "until" in block else None
    slope = number(block["slope"], (*path, "ramp", "slope"), reading)
    return load_kinds.Ramp(slope, _start(spec, path, reading), until)


def _table(spec: Doc, path: tuple[Any, ...], directory: str | None, reading: Reading) -> Any:
    from .tables import read_table, resolve

    where = (*path, "table")
    if not isinstance(spec["table"], str) or not spec["table"]:
        raise SchemaError(where, "must be the name of a CSV file (columns t, F), got "
                          f"{type_name(spec['table'])}")
    if "start" in spec:
        raise SchemaError((*path, "start"), "a table's times are in the file; 'start' does not apply")
    column = spec.get("column")
    if column is not None and not isinstance(column, str):
        raise SchemaError((*path, "column"), f"must be a column name, got {type_name(column)}")
    name_ = spec["table"]
    t, v = read_table(resolve(name_, directory), shown(name_), where, column)
    reading.read_from(resolve(name_, directory))
    if "scale" in spec:
        v = v * number(spec["scale"], (*path, "scale"), reading)
    return load_kinds.Table(t, v, shown(name_), resolve(name_, directory))


def _periodic(spec: Doc, path: tuple[Any, ...], directory: str | None, reading: Reading) -> Any:
    where = (*path, "periodic")
    keys = ("shape", "amplitude", "frequency_hz", "omega_rad_s", "series", "frequency")
    block = check_keys(spec["periodic"], where, keys, "periodic")
    if "start" in spec:
        raise SchemaError((*path, "start"), "a periodic load starts at t = 0; 'start' does not apply")
    omega_rad_s = omega(block, where, reading)
    if "series" in block:
        if "shape" in block or "amplitude" in block:
            raise SchemaError(where, "give 'series' or 'shape' with 'amplitude', not both")
        raw = block["series"]
        if not isinstance(raw, list) or not raw or not all(isinstance(r, list) for r in raw):
            raise SchemaError((*where, "series"), f"must be [[a0], [a1, b1], ...], got {type_name(raw)}")
        series = tuple(tuple(number(c, (*where, "series", i), reading) for c in row)
                       for i, row in enumerate(raw))
        return load_kinds.Periodic(omega_rad_s, "series", 0.0, series)
    for key in ("shape", "amplitude"):
        if key not in block:
            raise SchemaError(where, f"periodic needs '{key}' ({', '.join(load_kinds.WAVE_SHAPES)}), "
                              "or 'series'")
    if block["shape"] not in load_kinds.WAVE_SHAPES:
        raise SchemaError((*where, "shape"), f"must be one of {', '.join(load_kinds.WAVE_SHAPES)} (or give "
                          f"'series'), got {shown(block['shape'])}")
    return load_kinds.Periodic(omega_rad_s, block["shape"],
                               number(block["amplitude"], (*where, "amplitude"), reading))


#: The time-domain signals: the key that selects one in an entry, and its parser (the entry, its key
#: path, the folder its table is relative to, the reading).
SIGNALS: dict[str, Callable[[Doc, tuple[Any, ...], str | None, Reading], Any]] = {
    "step": _step, "impulse": _impulse, "pulse": _pulse, "ramp": _ramp, "table": _table,
    "periodic": _periodic,
}


def signal(spec: Doc, path: tuple[Any, ...], directory: str | None, reading: Reading) -> Any:
    """The entry's signal, or None for a harmonic entry (amplitude and frequency); ``reading``: how
    its values are read (:class:`~vibcli.io.literals.Reading`), which records a table it reads."""
    kinds = [k for k in SIGNALS if k in spec] + (["amplitude"] if "amplitude" in spec else [])
    if len(kinds) > 1:
        both = " and ".join(repr(k) for k in kinds)
        raise SchemaError(path, f"give one kind of load per entry, not {both}; loads add up: give each "
                          "its own entry")
    if not kinds:
        raise SchemaError(path, f"needs a kind of load: {', '.join(SIGNALS)}, or 'amplitude' with "
                          "'frequency_hz' (harmonic)")
    for key in ("column", "scale"):
        if key in spec and kinds[0] != "table":
            raise SchemaError((*path, key), f"'{key}' goes with 'table'")
    if kinds[0] == "amplitude":
        if "start" in spec:
            raise SchemaError((*path, "start"), "a harmonic load starts at t = 0; 'start' does not apply")
        return None
    for key in HARMONIC_KEYS[1:]:
        if key in spec:
            raise SchemaError((*path, key),
                              f"'{key}' goes with a harmonic 'amplitude', not with '{kinds[0]}'")
    return SIGNALS[kinds[0]](spec, path, directory, reading)
