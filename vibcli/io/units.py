"""Values with units (``18 kN/m``, ``100 lbf/in``, ``1500 rpm``): the dimension each key expects,
and the exact conversion to SI.

:data:`KEY_DIMENSIONS` is the table: a key path of the system file (``"*"`` any name, ``"#"`` any
list index) → the dimension its values have; :data:`SIGNAL_DIMENSIONS` does the same for the keys
of a load (``step``, ``pulse.duration`` …), relative to the signal's own dimension ``S`` (a force,
a displacement or an acceleration of the support).  A torsional system reads each translational
dimension as its rotational counterpart (:data:`TORSIONAL`).  Keys whose name carries their unit
(``frequency_hz``, ``phase_deg``) and dimensionless keys are absent: they take plain numbers.

This module imports pint only in :func:`convert`, which :mod:`vibcli.io.values` calls for a value
that is not a plain number or symbol multiple; a file without units never imports pint.
Conversion is exact: the registry reads its definitions as Fractions (``1 lbf/in`` is exactly
``0.45359237·9.80665/0.0254`` N/m), so ``18 kN/m`` is 18000 exactly.
"""

from __future__ import annotations

import functools
import math
import os
import re
import sys
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..text import article, one_line, shown
from .literals import SYMBOLS, Reading, SchemaError, decimal, finite, scan_number

__all__ = ["DIMENSIONS", "KEY_DIMENSIONS", "SIGNAL_DIMENSIONS", "TORSIONAL", "DISTRIBUTED", "Dimension",
           "dimension_of", "convert"]

Path = tuple[Any, ...]

#: The dimensions: name → (the SI unit pint converts to, how messages write it).
DIMENSIONS: dict[str, tuple[str, str]] = {
    "mass": ("kg", "kg"),
    "inertia": ("kg*m^2", "kg·m²"),
    "stiffness": ("N/m", "N/m"),
    "cubic stiffness": ("N/m^3", "N/m³"),
    "quadratic damping": ("N*s^2/m^2", "N·s²/m²"),
    "rotational stiffness": ("N*m/rad", "N·m/rad"),
    "damping": ("N*s/m", "N·s/m"),
    "rotational damping": ("N*m*s/rad", "N·m·s/rad"),
    "length": ("m", "m"),
    "angle": ("rad", "rad"),
    "force": ("N", "N"),
    "force per length": ("N/m", "N/m"),
    "torque": ("N*m", "N·m"),
    "time": ("s", "s"),
    "frequency": ("rad/s", "rad/s"),
    "velocity": ("m/s", "m/s"),
    "angular velocity": ("rad/s", "rad/s"),
    "acceleration": ("m/s^2", "m/s²"),
    "angular acceleration": ("rad/s^2", "rad/s²"),
    "pressure": ("Pa", "Pa"),
    "density": ("kg/m^3", "kg/m³"),
    "area": ("m^2", "m²"),
    "second moment of area": ("m^4", "m⁴"),
    "unbalance": ("kg*m", "kg·m"),
}

#: A translational dimension → its counterpart in a torsional system (inertias and shafts, or a
#: torsional chain).
TORSIONAL = {"mass": "inertia", "stiffness": "rotational stiffness", "damping": "rotational damping",
             "length": "angle", "force": "torque", "velocity": "angular velocity",
             "acceleration": "angular acceleration"}

#: A load along a member (``forces`` on a beam or bar of a structure) is read per length.
DISTRIBUTED = {"force": "force per length"}

_POINT = {"at": "length", "from": "length", "to": "length"}

#: Key path → dimension.  ``"*"``: any name (a mass, a spring …), ``"#"``: any list index.
KEY_DIMENSIONS: dict[tuple[str, ...], str] = {
    ("masses", "*"): "mass",
    ("inertias", "*"): "inertia",
    ("springs", "*", "k"): "stiffness",
    ("springs", "*", "k", "#"): "stiffness",
    ("springs", "*", "kr"): "rotational stiffness",
    ("springs", "*", "kr", "#"): "rotational stiffness",
    ("shafts", "*", "k"): "rotational stiffness",
    ("dampers", "*", "c"): "damping",
    ("dampers", "*", "c", "#"): "damping",
    ("dampers", "*", "cr"): "rotational damping",
    ("dampers", "*", "cr", "#"): "rotational damping",
    **{(section, "*", key, "#"): dim for section in ("springs", "dampers") for key, dim in _POINT.items()},
    ("forces", "*", "at", "#"): "length",
    # a rotating unbalance (forces.NAME.unbalance, forces.NAME.speed)
    ("forces", "*", "unbalance", "me"): "unbalance",
    ("forces", "*", "unbalance", "m"): "mass",
    ("forces", "*", "unbalance", "e"): "length",
    ("forces", "*", "speed"): "frequency",
    ("bodies", "*", "mass"): "mass",
    ("bodies", "*", "inertia"): "inertia",
    ("bodies", "*", "inertia", "#"): "inertia",
    ("bodies", "*", "inertia", "#", "#"): "inertia",
    ("bodies", "*", "position", "#"): "length",
    ("chain", "m"): "mass",
    ("chain", "J"): "inertia",
    ("chain", "k"): "stiffness",
    ("reference", "m"): "mass",
    ("reference", "J"): "inertia",
    ("reference", "k"): "stiffness",
    ("initial", "displacement", "*"): "length",
    ("initial", "velocity", "*"): "velocity",
    # the structural form (io/frames.py)
    ("materials", "*", "E"): "pressure",
    ("materials", "*", "G"): "pressure",
    ("materials", "*", "density"): "density",
    **{("sections", "*", key): "length" for key in ("b", "h", "d", "t")},
    ("sections", "*", "A"): "area",
    **{("sections", "*", key): "second moment of area" for key in ("Iy", "Iz", "J")},
    ("nodes", "*", "#"): "length",
    ("springs", "*", "cubic"): "cubic stiffness",
    ("springs", "*", "gap", "clearance"): "length",
    ("dampers", "*", "friction"): "force",
    ("dampers", "*", "normal"): "force",
    ("dampers", "*", "quadratic"): "quadratic damping",
    ("gravity",): "acceleration",
    ("gravity", "#"): "acceleration",
    # a rotor (io/frames.py)
    ("rotor", "speed"): "frequency",
    ("discs", "*", "mass"): "mass",
    ("discs", "*", "polar_inertia"): "inertia",
    ("discs", "*", "diametral_inertia"): "inertia",
    **{("discs", "*", key): "length" for key in ("outer_d", "inner_d", "width")},
    **{("bearings", "*", f"k{i}{j}"): "stiffness" for i in "xyz" for j in "xyz"},
    **{("bearings", "*", f"c{i}{j}"): "damping" for i in "xyz" for j in "xyz"},
    ("bearings", "*", "k"): "stiffness",
    ("bearings", "*", "c"): "damping",
    ("unbalance", "*", "me"): "unbalance",
}

#: The keys of a load relative to the load (``forces.NAME``, ``base``, ``base.displacement``,
#: ``base.acceleration``): ``S`` is the signal's dimension, ``S*time`` and ``S/time`` its
#: integral (an impulse) and rate (a ramp's slope).
SIGNAL_DIMENSIONS: dict[tuple[str, ...], str] = {
    ("amplitude",): "S", ("step",): "S", ("scale",): "S", ("impulse",): "S*time",
    ("pulse", "amplitude"): "S", ("pulse", "duration"): "time", ("pulse", "rise"): "time",
    ("ramp", "slope"): "S/time", ("ramp", "until"): "time", ("start",): "time",
    ("periodic", "amplitude"): "S", ("periodic", "series", "#"): "S", ("periodic", "frequency"): "frequency",
    ("frequency",): "frequency",
}
#: Where a load starts in a key path, and the dimension of its signal.
_SIGNALS = ((("base", "displacement"), "length"), (("base", "acceleration"), "acceleration"),
            (("base",), "length"), (("forces", "*"), "force"))
_ROTATIONS = ("rx", "ry", "rz")
#: Dimensions never named as what was given (they coincide with others in pint: rad is 1).
_UNNAMED = ("frequency", "angular velocity", "angle", "rotational stiffness", "rotational damping",
            "angular acceleration")


@dataclass(frozen=True)
class Dimension:
    """What a key expects: ``name`` (``"stiffness"``), ``si`` (the unit pint converts to),
    ``text`` (how messages write that unit)."""

    name: str
    si: str
    text: str


def _pattern(path: Path) -> tuple[str, ...]:
    """The table's form of a key path: names after a section become "*", list indices "#"."""
    out = []
    for i, p in enumerate(path):
        if isinstance(p, int):
            out.append("#")
        elif i == 1 and path[0] in ("masses", "inertias", "springs", "shafts", "dampers", "bodies", "forces",
                                    "materials", "sections", "nodes", "discs", "bearings",
                                    "unbalance"):
            out.append("*")
        elif i == 2 and path[0] == "initial":
            out.append("*")
        else:
            out.append(str(p))
    return tuple(out)


def _signal_dimension(pattern: tuple[str, ...]) -> str | None:
    for prefix, signal in _SIGNALS:
        if pattern[:len(prefix)] == prefix and pattern[len(prefix):] in SIGNAL_DIMENSIONS:
            return SIGNAL_DIMENSIONS[pattern[len(prefix):]].replace("S", signal)
    return None


def _named(name: str, kind: str) -> Dimension:
    if kind == "torsional":
        name = TORSIONAL.get(name, name)
    elif kind == "distributed":  # a load along a member of a structure: its values per length
        name = DISTRIBUTED.get(name, name)
    si, text = DIMENSIONS[name]
    return Dimension(name, si, text)


def dimension_of(path: Path, kind: str = "translational") -> Dimension | None:
    """The dimension the value at a key path has, or None when the key takes plain numbers.

    Parameters
    ----------
    path : tuple
        The key path, as error messages write it dotted (``("springs", "k2", "k")``).
    kind : str
        The system's kind: ``"translational"``, ``"torsional"`` (each dimension becomes its
        rotational counterpart), ``"distributed"`` (a load along a member: a force per length),
        ``"bodies"`` (initial values of a rotation ``*.rz`` are angles)
        or ``"matrix"`` (the coordinates' units are unknown: only times and frequencies).

    Returns
    -------
    Dimension or None
        ``name`` (such as ``"stiffness"``), ``si`` (pint's SI unit) and ``text`` (``"N/m"``).
    """
    pattern = _pattern(path)
    name = KEY_DIMENSIONS.get(pattern) or _signal_dimension(pattern)
    if name is None:
        return None
    if kind == "bodies" and pattern[0] == "initial" and str(path[-1]).rpartition(".")[2] in _ROTATIONS:
        kind = "torsional"
    base, op, _ = name.partition("*") if "*" in name else name.partition("/")
    if kind == "matrix" and base not in ("time", "frequency"):
        return None
    dim = _named(base, kind)
    if not op:
        return dim
    return Dimension(f"{dim.name} {'×' if op == '*' else 'per'} time", f"({dim.si}){op}s",
                     f"{dim.text}{'·' if op == '*' else '/'}s")


# -- conversion -------------------------------------------------------------------------------------

@functools.lru_cache(maxsize=1)
def _registry() -> Any:
    """pint's registry, its definitions read as Fractions, from pint's own disk cache when there is
    one (:func:`cache_folder`: some 0.2 s of a file with units, built afresh, against 0.02 s)."""
    import pint

    folder = cache_folder(pint.__version__)
    if folder is None:
        return pint.UnitRegistry(non_int_type=Fraction)
    if os.path.isdir(folder):
        try:
            return pint.UnitRegistry(non_int_type=Fraction, cache_folder=folder)
        except Exception:  # noqa: BLE001 - a damaged cache: the definitions are read afresh
            return pint.UnitRegistry(non_int_type=Fraction)
    return _cached_afresh(pint, folder)


def cache_folder(pint_version: str) -> str | None:
    """The folder of pint's cache for this pint and Python in the user's cache directory (with
    ``XDG_CACHE_HOME`` on Linux), or None without platformdirs (pint's own dependency).

    pint names each file of its cache by its version, Python's, the number type and a hash of the
    definitions; the folder's name carries the versions too, so that a folder once in place is only
    read (:func:`_cached_afresh` writes it).
    """
    try:
        import platformdirs
    except ImportError:  # pragma: no cover - pint >= 0.24 depends on it
        return None
    python = "{}-{}.{}.{}".format(sys.implementation.name, *sys.version_info[:3])
    root = platformdirs.user_cache_dir("vibcli", appauthor=False)
    return os.path.join(root, f"pint-{pint_version}-{python}")


def _cached_afresh(pint: Any, folder: str) -> Any:
    """The registry built afresh, its cache written to a private folder renamed to ``folder`` once
    complete: a run never reads a cache that another is writing (pint writes its files in place).
    Where nothing can be written, the registry is built without a cache."""
    import shutil
    import tempfile

    try:
        os.makedirs(os.path.dirname(folder), exist_ok=True)
        private = tempfile.mkdtemp(prefix=os.path.basename(folder) + ".", dir=os.path.dirname(folder))
    except OSError:
        return pint.UnitRegistry(non_int_type=Fraction)
    try:
        registry = pint.UnitRegistry(non_int_type=Fraction, cache_folder=private)
    except Exception:  # noqa: BLE001 - the cache could not be written (a full disk): none then
        shutil.rmtree(private, ignore_errors=True)
        return pint.UnitRegistry(non_int_type=Fraction)
    try:
        os.rename(private, folder)  # atomic; refused when another run's folder is in place already
    except OSError:
        shutil.rmtree(private, ignore_errors=True)
    return registry


_GRAVITY = re.compile(r"(?<![\w.])g(?![\w])")
#: ``g`` after ``/`` (``100 kip/g``, ``2 kN / g``): in a mass, a weight over standard gravity.
_OVER_G = re.compile(r"(/\s*)g(?![\w])")

#: Largest exponent of a unit, alone or through parentheses (``(m/s)**2`` is 2, ``((m**2)**3)`` 6):
#: pint evaluates exponents as exact integers, and ``m**9**9**9`` is 9^(9^9), a number of some 370
#: million digits that it would compute for minutes.
MAX_EXPONENT = 12
_UNIT_TOKEN = re.compile(r"\*\*|\^|[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?|[^\W\d]\w*|\s+|.", re.S)
_EXPONENT = re.compile(r"[-+]?(?:[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)")


def _exponent_problem(unit: str) -> str | None:
    """Why pint must not evaluate ``unit`` (as pint's preprocessor leaves it: ``m²`` is ``m**(2)``):
    a power of a power, an exponent that is not a number, or one over :data:`MAX_EXPONENT`; None
    when it is fine.  One left-to-right pass over the tokens (linear in the length)."""
    tokens = [t for t in _UNIT_TOKEN.findall(unit) if not t.isspace()]
    groups = [1.0]  # the largest exponent of an atom, per open parenthesis (the whole unit first)
    atom = 1.0       # that of the factor just read (an atom, or a closed group)
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token == "(":
            groups.append(1.0)
            atom = 1.0
        elif token == ")":
            if len(groups) == 1:
                return None  # unbalanced: pint says so
            atom = groups.pop()
        elif token in ("**", "^"):
            if i + 1 == len(tokens):
                return None  # no exponent at all: pint says so
            text, i = _exponent_text(tokens, i + 1)
            if text is None:
                return "the exponent of a unit must be a number (such as m**2 or s**-1)"
            value = abs(float(Fraction(text))) if "/" in text else abs(float(text))
            if i + 1 < len(tokens) and tokens[i + 1] in ("**", "^"):
                return "a power of a power; write one exponent (such as m**-2)"
            atom *= value
            if atom > MAX_EXPONENT:
                return (f"the exponent {text} is too large (at most {MAX_EXPONENT}, through parentheses "
                        "too)" if value > MAX_EXPONENT else
                        f"exponents multiply through parentheses to {atom:g} (at most {MAX_EXPONENT})")
        else:
            atom = 1.0
        groups[-1] = max(groups[-1], atom)
        i += 1
    return None


def _exponent_text(tokens: list[str], i: int) -> tuple[str | None, int]:
    """The exponent starting at ``tokens[i]`` (``2``, ``-2``, ``(1/2)``, ``(-3)``) as text, and the
    index of its last token; None when it is anything else."""
    text = ""
    parenthesis = i < len(tokens) and tokens[i] == "("
    j = i + 1 if parenthesis else i
    while j < len(tokens) and tokens[j] in "+-":
        text += tokens[j]
        j += 1
    if j >= len(tokens) or not _EXPONENT.fullmatch(tokens[j]) or len(tokens[j]) > 20:
        return None, j
    text += tokens[j]
    if parenthesis:
        denominator = tokens[j + 2] if j + 2 < len(tokens) and tokens[j + 1] == "/" else ""
        if denominator.isdigit() and len(denominator) < 20:
            if "." in text or "e" in text.lower() or int(tokens[j + 2]) == 0:
                return None, j
            text += "/" + tokens[j + 2]
            j += 2
        if j + 1 >= len(tokens) or tokens[j + 1] != ")":
            return None, j
        j += 1
    return (text if text.count("-") + text.count("+") <= 1 else None), j


def _split(text: str) -> tuple[str, str] | None:
    """(the number, the unit) of ``"18 kN/m"``, ``"-1/3 m"``, ``"2*kg"``; None without a number."""
    s = text.strip()
    i = 1 if s[:1] in "+-" else 0
    j = scan_number(s, i)
    if j == i:
        return None
    while True:  # "1/3 m": further factors of the number
        k = j
        while k < len(s) and s[k] == " ":
            k += 1
        if k < len(s) and s[k] in "*/":
            e = k + 1
            while e < len(s) and s[e] == " ":
                e += 1
            end = scan_number(s, e)
            if end > e:
                j = end
                continue
        break
    unit = s[j:].strip()
    if unit.startswith("*"):
        unit = unit[1:].strip()
    return s[:j], unit


def _magnitude(number: str, path: Path, text: str) -> Fraction:
    sign = -1 if number.startswith("-") else 1
    parts = re.split(r"\s*([*/])\s*", number.lstrip("+-").strip())
    value = Fraction(sign) * decimal(parts[0], path, text)
    for op, part in zip(parts[1::2], parts[2::2]):
        factor = decimal(part, path, text)
        if op == "/" and factor == 0:
            raise SchemaError(path, f"'{shown(text)}' divides by zero")
        value = value * factor if op == "*" else value / factor
    return value


def _dimension_name(quantity: Any) -> str:
    """How a message names the dimension of what was given: ``a mass``, or pint's ``[mass] / [time]``."""
    reg = _registry()
    given = quantity.dimensionality
    for name, (si, _) in DIMENSIONS.items():
        if name not in _UNNAMED and reg.Quantity(1, si).dimensionality == given:
            return article(name)
    if not given:
        return "a pure number"
    text = " ".join(f"{k}^{v}" if v != 1 else k for k, v in given.items())
    return f"dimension {text}"


@functools.lru_cache(maxsize=4096)
def _factor(unit: str, si: str) -> tuple[Fraction | None, str, bool]:
    """(the factor from ``unit`` to ``si`` or None, what went wrong, whether the unit has radians)."""
    reg = _registry()
    try:
        q = reg.Quantity(Fraction(1), unit)
    except Exception as e:  # pint raises many kinds for a bad expression
        message = one_line(str(e) if str(e) else type(e).__name__)
        return None, f"'{shown(unit)}' is not a unit pint knows ({shown(message, 80)})", False
    try:
        factor = Fraction(q.to(si).magnitude)
    except Exception:  # DimensionalityError (whose str() fails on Fraction exponents) and kin
        return None, _dimension_name(q), False
    root = q.to_root_units()
    angular = "radian" in getattr(root, "_units", {})
    return factor, "", angular


def convert(text: str, path: Path, dimension: Dimension, reading: Reading) -> Fraction:
    """The exact SI value of ``text`` (a number and a unit) as a value of ``dimension``.

    A frequency comes out in rad/s: ``1500 rpm`` and ``157.08 rad/s`` are angular, ``25 Hz`` and
    ``25 1/s`` are cycles per second (× 2π).  Where an acceleration is expected ``g`` is standard
    gravity (9.80665 m/s², exact), elsewhere it is the gram, except after ``/`` in a mass that the
    gram would not make a mass (``100 kip/g``: a weight over g), which is noted in ``reading``
    (:meth:`~vibcli.io.literals.Reading.note`).  Raises
    :class:`~vibcli.io.values.SchemaError` at ``path`` for a missing number, an unknown unit or a
    unit of another dimension.
    """
    parts = _split(text)
    if parts is None or not parts[1]:
        raise SchemaError(path, f"expected {article(dimension.name)}: a number, optionally with a unit "
                          f"(such as 2 {dimension.text}), got '{shown(text)}'")
    number, unit = parts
    if len(unit) > 200:
        raise SchemaError(path, f"the unit of '{shown(text)}' is {len(unit):,} characters long")
    if "acceleration" in dimension.name:
        unit = _GRAVITY.sub("g_0", unit)
    from pint.util import string_preprocessor

    problem = _exponent_problem(string_preprocessor(unit))
    if problem:
        raise SchemaError(path, f"'{shown(text)}': {problem}")
    factor, problem, angular = _factor(unit, dimension.si)
    if factor is None and dimension.name == "mass" and _OVER_G.search(unit):
        weight = _factor(_OVER_G.sub(r"\1g_0", unit), dimension.si)  # a weight over g: W/g is a mass
        if weight[0] is not None:
            factor, problem, angular = weight
            reading.note(path, f"g in '{shown(text)}' is standard gravity (9.80665 m/s²): a weight over g "
                         "is a mass (elsewhere in a mass, g is the gram)")
    if factor is None:
        hint = f" ('{unit}' is the {SYMBOLS[unit]} symbol)" if unit in SYMBOLS else ""
        if problem.startswith("'"):
            raise SchemaError(path, f"{problem}{hint}")
        raise SchemaError(path, f"expected {article(dimension.name)} ({dimension.text}), got '{shown(text)}' "
                          f"({problem}){hint}")
    value = _magnitude(number, path, text) * factor
    if abs(value) > Fraction(sys.float_info.max):  # 1e306 kHz: a finite number, beyond double range in SI
        raise SchemaError(path, f"{shown(text)} is beyond double range in SI units ({dimension.si})")
    finite(value, path, text)
    if dimension.name == "frequency" and not angular:
        rad = 2 * math.pi * float(value)  # cycles per second → rad/s
        if not math.isfinite(rad):
            raise SchemaError(path, f"{shown(text)} is beyond double range in rad/s (2π × {float(value):.3g} "
                              "Hz)")
        value = Fraction(rad)
    return value
