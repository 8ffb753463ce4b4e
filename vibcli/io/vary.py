"""A system file with values varied at key paths: parsed once, each variant built by the schema.

A :class:`Family` holds the parsed document of one system file.  :meth:`Family.path` checks a
dotted key path (``springs.k2.k``, ``mass_matrix.0.0``: the paths the error messages use) and
names the closest valid one when it is wrong; :meth:`Family.value` reads a value given for that
key (a number, or the file's reference symbols where the key takes them: ``0.1k`` in a
stiffness, ``2m`` in a mass) with the file's own value grammar; :meth:`Family.system` builds the
System with values substituted at the paths, through the same :func:`~vibcli.io.schema.build` as
:func:`~vibcli.io.reader.load`, so a varied value is checked exactly as one written in the file.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np

from ..errors import InputError, ModelError, ParameterError
from ..model.system import System
from ..text import key_text, one_line
from .safe_yaml import parse_yaml, read_text
from .schema import build, system_kind
from .values import Reading, SchemaError, quantity

__all__ = ["Family", "family", "key_path"]

Path = tuple[Any, ...]


def key_path(path: str | Sequence[Any]) -> Path:
    """A dotted path (``"springs.k2.k"``) as a key tuple; list indices become ints."""
    parts = path.split(".") if isinstance(path, str) else list(path)
    return tuple(int(p) if isinstance(p, str) and p.isdigit() else p for p in parts)


def _numeric(value: Any, path: Path, reading: Reading) -> bool:
    """Whether a value of the file at ``path`` is a number (a multiple of a reference symbol,
    ``2m``, or a value with a unit of the key's dimension, ``800 lb``, read as ``reading``'s kind
    of system reads it)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        return False
    if not isinstance(value, str):
        return True
    for symbol in (None, "m", "J", "k"):
        try:
            quantity(value, path, symbol, reading)
            return True
        except SchemaError:
            continue
    return False


def _leaves(data: Any, reading: Reading, prefix: Path = ()) -> list[Path]:
    """Every path of a number in the document, in document order."""
    if isinstance(data, dict):
        return [leaf for k, v in data.items() for leaf in _leaves(v, reading, (*prefix, k))]
    if isinstance(data, list):
        return [leaf for i, v in enumerate(data) for leaf in _leaves(v, reading, (*prefix, i))]
    return [prefix] if prefix and _numeric(data, prefix, reading) else []


#: The reference symbol a key takes: (first key, last key) → symbol; see :meth:`Family.symbol`.
_MASS_SECTIONS = {"masses": "m", "inertias": "J", "mass_matrix": "m"}
_STIFFNESS_SECTIONS = ("springs", "shafts", "stiffness_matrix")


@dataclass(frozen=True, eq=False)
class Family:
    """One parsed system file whose values can be replaced at key paths.

    Attributes
    ----------
    source : str
        How errors name the file.
    data : dict
        The parsed YAML document (never modified).
    directory : str or None
        The folder load tables are read from.
    document : object
        The parsed document with its line map (for the line numbers of errors).
    file : str or None
        The system file as opened (None from standard input or a mapping): the first of each
        variant's ``sources``.
    """

    source: str
    data: Any
    directory: str | None
    document: Any = None
    file: str | None = None

    @property
    def reading(self) -> Reading:
        """How the file's values are read (its kind of system: a torsional file's k is N·m/rad)."""
        return Reading(system_kind(self.data) if isinstance(self.data, dict) else "translational")

    def path(self, path: str | Sequence[Any], parameter: str = "vary") -> Path:
        """The key tuple of a dotted path naming a number of the file (ParameterError if none)."""
        key = key_path(path)
        node: Any = self.data
        for part in key:
            if isinstance(node, dict) and part in node:
                node = node[part]
            elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
                node = node[part]
            else:
                node = None
                break
        if key and node is not None and _numeric(node, key, self.reading):
            return key
        if key and isinstance(node, (str, bool)):
            raise ParameterError(parameter, f"'{one_line(key_text(key))}' is not a number of the file (it is "
                                 f"'{one_line(str(node))[:40]}')", depends_on_input=True)
        raise ParameterError(parameter, self._no_value(key), depends_on_input=True)

    def _no_value(self, key: Path) -> str:
        import difflib

        leaves = [key_text(p) for p in _leaves(self.data, self.reading)]
        text = one_line(key_text(key))
        close = difflib.get_close_matches(text, leaves, n=1, cutoff=0.5)
        if close:
            return f"'{text}' names no value of the file; did you mean '{close[0]}'?"
        return f"'{text}' names no value of the file (such as {', '.join(leaves[:3])})"

    def symbol(self, path: Path) -> str | None:
        """The reference symbol (``m``, ``J``, ``k``) a value at ``path`` may use, or None."""
        if path[0] in _MASS_SECTIONS:
            return _MASS_SECTIONS[path[0]]
        if path[0] == "chain" and path[-1] in ("m", "J", "k"):
            return path[-1]
        if path[0] in _STIFFNESS_SECTIONS and path[-1] == "k" or path[0] == "stiffness_matrix":
            return "k"
        if path[0] == "bodies" and path[-1] == "mass":
            return "m"
        return None

    def value(self, path: Path, given: Any, parameter: str = "vary") -> float:
        """A value given for the key at ``path`` (a number, or text such as ``"0.1k"``), in SI."""
        if isinstance(given, (int, float)) and not isinstance(given, bool):
            if not math.isfinite(given):
                raise ParameterError(parameter, f"{key_text(path)}: {given} is not a finite number")
            return float(given)
        symbol = self.symbol(path)
        try:
            coef, used = quantity(given, path, symbol, self.reading)
        except SchemaError as e:
            raise ParameterError(parameter, f"{key_text(path)}: {e.message}") from None
        if not used:
            return float(coef)
        reference = self.data.get("reference") if isinstance(self.data, dict) else None
        ref = reference.get(symbol, 1) if isinstance(reference, dict) else 1
        try:
            scale = quantity(ref, ("reference", symbol), None)[0]
        except SchemaError:
            scale = Fraction(1)  # the build names the bad reference
        return float(coef * scale)

    def system(self, values: Mapping[Path, float]) -> System:
        """The System with ``values`` substituted at their key paths (InputError naming the value)."""
        data = self.data
        for path, v in values.items():
            data = _replaced(data, path, float(v))
        try:
            with np.errstate(all="ignore"):
                system = build(data, self.source, self.directory)
        except SchemaError as e:
            raise self._error(e.path, e.message, values) from None
        except ModelError as e:
            raise self._error(key_path(e.key) if e.key else (), e.message, values) from None
        if self.file is None:
            return system
        import dataclasses

        return dataclasses.replace(system, sources=(self.file, *system.sources))

    def _error(self, path: Path, message: str, values: Mapping[Path, float]) -> InputError:
        """The error of a variant: naming the varied value when it is at fault, else the file's line."""
        key = f" {key_text(path)}:" if path else ""
        varied = [p for p in values if path[:len(p)] == p or p[:len(path)] == path and path]
        if varied:
            given = ", ".join(f"{key_text(p)} = {values[p]:.10g}" for p in varied)
            key = "" if len(varied) == 1 and varied[0] == path else key
            return InputError(f"{self.source}: {given} (a varied value):{key} {one_line(message)}")
        line = self.document.line(path) if self.document is not None else None
        where = f"{self.source}:{line}" if line else self.source
        return InputError(f"{where}:{key} {one_line(message)}")


def _replaced(data: Any, path: Path, value: float) -> Any:
    """``data`` with the value at ``path`` replaced: copies along the path only."""
    if not path:
        return value
    head, rest = path[0], path[1:]
    copy = dict(data) if isinstance(data, dict) else list(data)
    copy[head] = _replaced(data[head], rest, value)
    return copy


def family(system: str | os.PathLike | Mapping | Family) -> Family:
    """The :class:`Family` of a system file (or of a parsed document).

    Parameters
    ----------
    system : str, path-like, mapping or Family
        A YAML file (``"-"``: standard input), or an already parsed document (a dict of the
        YAML format's sections).

    Returns
    -------
    Family
        The parsed document; build variants with :meth:`Family.system`.

    Raises
    ------
    InputError
        The file cannot be read or is not valid YAML (the system itself is checked when a
        variant is built).
    """
    if isinstance(system, Family):
        return system
    if isinstance(system, Mapping):
        return Family("<document>", dict(system), None)
    path = os.fspath(system)
    text, source = read_text(path)
    document = parse_yaml(text, source)
    return Family(document.source, document.data, None if path == "-" else os.path.dirname(path) or None,
                  document, None if path == "-" else path)
