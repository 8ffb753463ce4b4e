"""The literals of system files, below the value grammar and the units: decimal literals scanned and
read exactly, the error at a key path, and what one read carries (:class:`Reading`: the system's
kind, its notes and the files it reads).

:mod:`vibcli.io.values` (the grammar) and :mod:`vibcli.io.units` (values with a unit) both stand on
this module; neither imports the other's internals.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

from ..text import shown

__all__ = ["Path", "SchemaError", "dotted", "SYMBOLS", "Reading", "finite", "decimal", "scan_number"]

Path = tuple[Any, ...]

#: Symbols of the format and what each stands for, for hints on a symbol used in the wrong place.
SYMBOLS = {"m": "mass", "J": "inertia", "k": "stiffness"}


class Reading:
    """What one read of a system file carries down its readers, passed to each as an argument.

    :func:`vibcli.io.schema.build` makes one per document (:meth:`recording`); a reader called on
    its own takes ``Reading()``, a translational system whose notes and files go nowhere.

    Parameters
    ----------
    kind : str
        The kind of system being read, which says how the dimension of a key is read
        (:func:`vibcli.io.units.dimension_of`: a torsional system's force is a torque):
        ``"translational"``, ``"torsional"``, ``"bodies"`` or ``"matrix"``.
    notes : list of (tuple, str), or None
        The notes on how values were read, ``(key path, message)`` in reading order, each once
        (the System carries them as warnings); None: a note is dropped.
    sources : list of str, or None
        The files read (the tables), as opened, in reading order, each once (the System's
        ``sources``); None: not recorded.
    """

    __slots__ = ("kind", "notes", "sources")

    def __init__(self, kind: str = "translational", notes: list[tuple[Path, str]] | None = None,
                 sources: list[str] | None = None) -> None:
        self.kind = kind
        self.notes = notes
        self.sources = sources

    @classmethod
    def recording(cls, kind: str) -> Reading:
        """A reading of a system of ``kind`` that keeps its notes and sources (empty lists)."""
        return cls(kind, [], [])

    def of_kind(self, kind: str) -> Reading:
        """This reading with another kind (a torque on a body's rotation is read as torsional),
        its notes and sources the same lists: what either records, both have."""
        return Reading(kind, self.notes, self.sources)

    def note(self, path: Path, message: str) -> None:
        """Note how the value at ``path`` was read (a warning line of the System)."""
        if self.notes is not None and (path, message) not in self.notes:
            self.notes.append((path, message))

    def read_from(self, path: str) -> None:
        """Record that the system being read reads the file ``path``."""
        if self.sources is not None and path not in self.sources:
            self.sources.append(path)

    def __repr__(self) -> str:
        return f"Reading({self.kind!r}, notes={self.notes!r}, sources={self.sources!r})"


class SchemaError(Exception):
    """A schema error at a key path (the loader adds the file and line)."""

    def __init__(self, path: Path, message: str) -> None:
        super().__init__(message)
        self.path = path
        self.message = message


def dotted(path: Path) -> str:
    return ".".join(shown(p) for p in path)


def finite(value: Fraction, path: Path, text: str) -> float:
    """``value`` as a float, refused (naming ``text``, the value as written) beyond double range or
    where it would round to 0."""
    try:
        f = float(value)
    except OverflowError:
        f = math.inf
    if not math.isfinite(f):
        raise SchemaError(path, f"{shown(text)} is not a finite number")
    if f == 0 and value != 0:
        raise SchemaError(path, f"{shown(text)} is too small for double precision (it would be 0)")
    return f


def decimal(text: str, path: Path, what: str) -> Fraction:
    """The exact value of a decimal literal such as ``"1.5e3"`` (``what``: the value as written).

    A literal far outside the range of floats is refused before its exact value is built:
    ``Fraction("1e999999999")`` would compute a billion-digit power of ten, and ``int`` refuses
    literals of more than 4,300 digits.
    """
    approx = float(text)  # fast at any length: inf or 0 when out of range
    if math.isinf(approx):
        raise SchemaError(path, f"{shown(what)} is not a finite number")
    if approx == 0:
        if text.lower().partition("e")[0].strip("+-0."):
            raise SchemaError(path, f"{shown(what)} is too small for double precision (it would be 0)")
        return Fraction(0)
    if len(text) > 100:  # a hundred digits are more than a float holds
        return Fraction(approx)
    return Fraction(text)


def scan_number(s: str, i: int) -> int:
    """End of the decimal literal starting at ``s[i]`` (digits, '.', exponent), or i if none."""
    j, n = i, len(s)
    while j < n and s[j].isdigit() and s[j].isascii():
        j += 1
    if j < n and s[j] == ".":
        j += 1
        while j < n and s[j].isdigit() and s[j].isascii():
            j += 1
    if j == i or s[i:j] == ".":
        return i
    if j < n and s[j] in "eE":
        k = j + 1
        if k < n and s[k] in "+-":
            k += 1
        e = k
        while e < n and s[e].isdigit() and s[e].isascii():
            e += 1
        if e > k:
            j = e
    return j
