"""The value grammar of system files: numbers, the symbols m, J and k, names; schema errors.

A value is a number in SI units or a product or quotient of numbers and at most one symbol, in
any order: ``2``, ``1.5e3``, ``1/3``, ``m``, ``2m``, ``0.5 m``, ``3*m``, ``m*3``, ``m/2``,
``k*0.1``, ``-k``; or a number with a unit, ``18 kN/m``, ``100 lbf/in``, ``-1.5 m``, ``1500 rpm``
(:mod:`vibcli.io.units`, which imports pint: only for such a value).  In a key whose dimension is
that of a symbol (a mass, an inertia, a stiffness) a lone symbol letter is the symbol (``0.5 m`` is
half the reference mass); anywhere else letters are a unit (``-1.5 m`` in a position is metres).
Every value is read exactly (a :class:`fractions.Fraction`) and checked to fit
double precision.  The tokenizer is a single left-to-right scan: any value fails in time linear in
its length.  Names start with a letter or ``_`` (any script: ``θ1``, ``mass_A``) and go on with
letters, digits (``m₁`` too), ``_`` and ``-``.
"""

from __future__ import annotations

import datetime
import math
import re
import unicodedata
from fractions import Fraction
from typing import Any

from ..text import shown
from .literals import SYMBOLS, Path, Reading, SchemaError, decimal, dotted, finite, scan_number
from .units import convert, dimension_of

__all__ = ["SchemaError", "type_name", "not_a_mapping", "check_keys", "dotted", "quantity", "number", "name",
           "Values", "SYMBOLS", "Reading", "angular_frequency"]

_SYMBOL_DIMENSIONS = ("mass", "inertia", "stiffness", "rotational stiffness")
#: Other names of keys: a key written so suggests the key (with what it is), whatever difflib finds.
SYNONYMS = {"zeta": ("ratio", "the damping ratio ζ"), "ζ": ("ratio", "the damping ratio ζ"),
            "xi": ("ratio", "the damping ratio ζ"), "damping_ratio": ("ratio", "the damping ratio ζ"),
            "zetas": ("ratios", "one damping ratio per mode"),
            "damping_ratios": ("ratios", "one damping ratio per mode")}

def type_name(v: Any) -> str:
    """How a value of the wrong type is described in a message."""
    if v is None:
        return "nothing (null)"
    if isinstance(v, bool):
        return f"a boolean ({str(v).lower()})"
    if isinstance(v, dict):
        return "a mapping"
    if isinstance(v, list):
        return "a list" if v else "an empty list"
    if isinstance(v, bytes):
        return "binary data (!!binary)"
    if isinstance(v, (datetime.date, datetime.datetime)):
        return f"a date ({v.isoformat()})"
    return f"'{shown(v)}'"


_KEY_WITHOUT_SPACE = re.compile(r"([^\W\d][\w.\-]*):(\S.*)")


def not_a_mapping(v: Any) -> str:
    """How a value is described where a mapping was expected: :func:`type_name`, and for text such
    as ``m1:10`` (YAML's one scalar, not the pair ``m1: 10``) the space that is missing."""
    m = _KEY_WITHOUT_SPACE.fullmatch(v) if isinstance(v, str) else None
    if m is None:
        return type_name(v)
    return (f"{type_name(v)} (a space is missing after ':': write "
            f"'{shown(m.group(1), 30)}: {shown(m.group(2), 30)}')")


def check_keys(value: Any, path: Path, allowed: tuple[str, ...], what: str) -> dict:
    """``value`` as a mapping whose keys are all in ``allowed`` (else the closest one is named)."""
    if not isinstance(value, dict):
        raise SchemaError(path, f"{what} must be a mapping, got {not_a_mapping(value)}")
    for key in value:
        if key not in allowed:
            import difflib

            synonym, meaning = SYNONYMS.get(str(key).lower(), ("", ""))
            close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.6)
            if synonym in allowed:
                hint = f"; did you mean '{synonym}' ({meaning})?"
            else:
                hint = f"; did you mean '{close[0]}'?" if close else f" (valid: {', '.join(allowed)})"
            raise SchemaError((*path, key), f"unknown key '{shown(key)}'{hint}")
    return value


def _tokens(s: str) -> list[tuple[str, str]] | None:
    """("num", text) | ("sym", letters) | ("op", "*" or "/") tokens of a value; None if it is not one."""
    out: list[tuple[str, str]] = []
    i, n = 0, len(s)
    while i < n:
        c = s[i]
        if c.isspace():
            i += 1
            continue
        if c in "*/":
            out.append(("op", c))
            i += 1
            continue
        j = scan_number(s, i)
        if j > i:
            out.append(("num", s[i:j]))
            i = j
            continue
        if c.isascii() and c.isalpha():
            j = i
            while j < n and s[j].isascii() and s[j].isalpha():
                j += 1
            out.append(("sym", s[i:j]))
            i = j
            continue
        return None
    return out


def _symbol_factor(text: str, path: Path, tok: str, symbol: str | None, op: str) -> str:
    if symbol is not None:
        raise SchemaError(path, f"'{shown(text)}' uses two symbols ({symbol} and {tok}); use at most one")
    if op == "/":
        raise SchemaError(path, f"'{shown(text)}' divides by the symbol {tok}; a value is a multiple of "
                          f"{tok}, such as 2{tok} or {tok}/2")
    return tok


def _number_factor(text: str, path: Path, tok: str, coef: Fraction, op: str) -> Fraction:
    value = decimal(tok, path, text)
    if op != "/":
        return coef * value
    if value == 0:
        raise SchemaError(path, f"'{shown(text)}' divides by zero")
    return coef / value


def _parse_expression(text: str, path: Path) -> tuple[Fraction, str | None] | None:
    """(coefficient, symbol or None) of ``[sign] factor ([*|/|juxtaposed] factor)*``, or None
    when ``text`` is not of that form.  Raises for a second symbol, a symbol divided by, or a
    division by zero."""
    s = text.strip()
    if not s:
        return None
    sign = 1
    if s[0] in "+-":
        sign = -1 if s[0] == "-" else 1
        s = s[1:]
    tokens = _tokens(s)
    if not tokens or tokens[0][0] == "op" or tokens[-1][0] == "op":
        return None
    coef, symbol, op = Fraction(sign), None, "*"
    previous = "op"
    for kind, tok in tokens:
        if kind == "op":
            if previous == "op":
                return None
            op, previous = tok, "op"
            continue
        if previous != "op" and not (previous == "num" and kind == "sym"):
            return None  # "2 3" or "m k": no operator between two numbers or two symbols
        previous = kind
        if kind == "sym":
            symbol = _symbol_factor(text, path, tok, symbol, op)
        else:
            coef = _number_factor(text, path, tok, coef, op)
        op = "*"
    return coef, symbol


def _carries_unit(value: str, path: Path, symbol: str | None, kind: str) -> bool:
    """Whether a string value is a number with a unit rather than a number or a symbol multiple
    (decided without pint: letters other than one symbol, or characters the grammar has not)."""
    s = value.strip()
    s = s[1:] if s[:1] in "+-" else s
    if scan_number(s, 0) == 0:  # "fast", "inf": no number to carry a unit
        return False
    tokens = _tokens(s)
    if tokens is None:
        return any(c.isalpha() for c in s)
    letters = [tok for kind, tok in tokens if kind == "sym"]
    if not letters:
        return False
    if len(letters) == 1 and letters[0] in SYMBOLS:  # a lone symbol: the symbol in a key of its kind
        if symbol is not None:
            return False
        dim = dimension_of(path, kind)
        return dim is None or dim.name not in _SYMBOL_DIMENSIONS
    return True


def _plain_only(value: Any, path: Path) -> SchemaError:
    key = next((str(p) for p in reversed(path) if isinstance(p, str)), "")
    for suffix, unit in (("_hz", "Hz"), ("_rad_s", "rad/s"), ("_deg", "degrees"), ("_s", "s")):
        if key.endswith(suffix):
            hint = "; give 'frequency' for a value with a unit (frequency: 1500 rpm)" \
                if suffix in ("_hz", "_rad_s") else ""
            return SchemaError(path, f"'{key}' takes a plain number (its unit, {unit}, is in its name), "
                               f"got '{shown(value)}'{hint}")
    return SchemaError(path, f"expected a plain number (this key takes no unit), got '{shown(value)}'")


def _unit_value(value: Any, path: Path, symbol: str | None, reading: Reading) -> Fraction | None:
    """The exact SI value of a string with a unit (frequencies in rad/s), or None for any other value."""
    if not isinstance(value, str) or not _carries_unit(value, path, symbol, reading.kind):
        return None
    dim = dimension_of(path, reading.kind)
    if dim is None:
        raise _plain_only(value, path)
    return convert(value, path, dim, reading)


def angular_frequency(value: Any, path: Path, reading: Reading) -> float:
    """Ω (rad/s) of a ``frequency`` value: a plain number is in Hz, or a unit says (``1500 rpm``)."""
    with_unit = _unit_value(value, path, None, reading)
    if with_unit is not None:
        return float(with_unit)
    return 2 * math.pi * number(value, path, reading)


def quantity(value: Any, path: Path, symbol: str | None, reading: Reading | None = None
             ) -> tuple[Fraction, bool]:
    """A number or a multiple of ``symbol``: ``(coefficient, uses_symbol)``, exact.

    A string with a unit (``"18 kN/m"``) is converted exactly to SI for the dimension the key
    path has (:data:`vibcli.io.units.KEY_DIMENSIONS`) in a system of ``reading.kind``, a frequency
    to rad/s; how a value was read is noted in ``reading`` (None: ``Reading()``, a translational
    system, the notes dropped).
    """
    with_unit = _unit_value(value, path, symbol, Reading() if reading is None else reading)
    if with_unit is not None:
        return with_unit, False
    what = f"a number or a multiple of {symbol} (e.g. 2{symbol})" if symbol else "a number"
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise SchemaError(path, f"expected {what}, got {type_name(value)}")
    if isinstance(value, int):
        coef = Fraction(value)
        finite(coef, path, str(value) if value.bit_length() < 200 else f"a {value.bit_length()}-bit integer")
        return coef, False
    if isinstance(value, float):
        if not math.isfinite(value):
            raise SchemaError(path, f"{value} is not a finite number")
        return Fraction(repr(value)), False
    parsed = _parse_expression(value, path)
    if parsed is not None:
        coef, used = parsed
        if used is None or (symbol is not None and used == symbol):
            finite(coef, path, value)
            return coef, used is not None
        hint = ""
        if used in SYMBOLS:
            hint = (f" ('{used}' is the {SYMBOLS[used]} symbol)" if symbol
                    else " (give a plain number in SI units)")
        raise SchemaError(path, f"expected {what}, got '{shown(value)}'{hint}")
    raise SchemaError(path, f"expected {what}, got '{shown(value)}'")


def number(value: Any, path: Path, reading: Reading) -> float:
    """A plain number (no symbol) as a float (``reading``: as in :func:`quantity`)."""
    return float(quantity(value, path, None, reading)[0])


def _name_char(c: str, first: bool) -> bool:
    category = unicodedata.category(c)
    if c == "_" or category.startswith("L"):
        return True
    return not first and (c == "-" or category in ("Nd", "No", "Nl"))


_ASCII_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_\-]*")


def name(key: Any, path: Path, what: str) -> str:
    """A name: a letter (any script) or ``_``, then letters, digits, ``_`` or ``-``."""
    if isinstance(key, str) and _ASCII_NAME.fullmatch(key):
        return key  # the common case, at regex speed
    if not isinstance(key, str) or not key or not _name_char(key[0], True) \
            or not all(_name_char(c, False) for c in key[1:]):
        raise SchemaError(path, f"{what} name '{shown(key)}' must start with a letter and use letters, "
                          "digits, _ or -")
    return key


class Values:
    """Reads the quantities of one system: exact (Fraction) for small systems, float otherwise.

    ``symbolic`` records whether any value used a symbol (then ω₀ comes from the symbols);
    ``reading`` is how the values are read (:func:`quantity`).
    """

    def __init__(self, exact: bool, ref: dict[str, Fraction], reading: Reading) -> None:
        self.exact = exact
        self.ref = ref
        self.reading = reading
        self.symbolic = False

    def get(self, value: Any, path: Path, symbol: str | None) -> float | Fraction:
        if not self.exact:  # fast path for plain numbers of large systems
            kind = type(value)
            if kind is float and 0 < abs(value) < math.inf:
                return value
            if kind is int and 0 < abs(value) < 2**53:
                return float(value)
            if kind is str and value and value.strip("0123456789.eE+-") == "":
                try:
                    f = float(value)
                except ValueError:
                    pass
                else:
                    if 0 < abs(f) < math.inf:
                        return f
        coef, sym = quantity(value, path, symbol, self.reading)
        if sym:
            assert symbol is not None  # a symbol is used only when one is given
            self.symbolic = True
            coef = coef * self.ref[symbol]
            finite(coef, path, f"{shown(value)} with {symbol} = {float(self.ref[symbol]):g}")
        return coef if self.exact else float(coef)
