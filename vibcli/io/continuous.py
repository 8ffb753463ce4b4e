"""The file of ``vib continuous``: one uniform member (string, bar, shaft or beam) and its two ends.

::

    name: Cantilever with a tip mass
    member: {kind: beam, length: 0.5 m, E: 210 GPa, density: 7850 kg/m^3, A: 1e-4 m^2, I: 8.33e-10 m^4}
    ends: {left: clamped, right: {kind: free, mass: 2.5 kg, rotary_inertia: 0.001 kg*m^2}}

Every value is a plain number in SI units or a number with a unit (``210 GPa``, ``7.85 g/cm^3``),
converted exactly (:func:`vibcli.io.units.convert`) for the dimension its key has
(:data:`MEMBER_DIMENSIONS`, :data:`END_DIMENSIONS`).  What each member kind takes is
:data:`MEMBER_KEYS`; an end is its kind (``clamped``) or a mapping of its kind and what it carries
(:data:`vibcli.model.continuous.ATTACHMENTS`).  Errors are one line naming the file, the line and
the key: ``beam.yaml:3: member.E: expected a modulus (Pa), got '210 kg' (a mass)``.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from typing import Any

from ..errors import InputError, ModelError
from ..model.continuous import (
    ATTACHMENTS,
    AxialBar,
    End,
    EulerBernoulliBeam,
    Member,
    TautString,
    TimoshenkoBeam,
    TorsionShaft,
    allowed_attachments,
    end_kinds,
)
from ..text import article, one_line, shown
from .literals import Path, Reading, SchemaError, dotted
from .safe_yaml import Document, parse_yaml, read_text
from .units import Dimension, convert
from .values import check_keys, not_a_mapping, quantity, type_name

__all__ = ["TOP_KEYS", "MEMBER_KINDS", "THEORIES", "MEMBER_KEYS", "MEMBER_DIMENSIONS", "END_DIMENSIONS",
           "ContinuousFile", "loads_continuous", "load_continuous"]

TOP_KEYS = ("name", "member", "ends")
MEMBER_KINDS = ("string", "bar", "shaft", "beam")
THEORIES = ("euler-bernoulli", "timoshenko")
#: The keys each member kind takes: (required, optional).  A Timoshenko beam takes G or poisson.
MEMBER_KEYS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "string": (("length", "tension", "mass_per_length"), ()),
    "bar": (("length", "E", "density", "A"), ()),
    "shaft": (("length", "G", "density", "J"), ("Kt",)),
    "euler-bernoulli": (("length", "E", "density", "A", "I"), ()),
    "timoshenko": (("length", "E", "density", "A", "I", "shear_coefficient"), ("G", "poisson")),
}
_TIMOSHENKO_ONLY = ("G", "poisson", "shear_coefficient")
_LABELS = {"euler-bernoulli": "Euler–Bernoulli beam", "timoshenko": "Timoshenko beam"}


def _dimension(name: str, si: str, text: str) -> Dimension:
    return Dimension(name, si, text)


#: A member's key → the dimension of its values (absent: a plain number).
MEMBER_DIMENSIONS: dict[str, Dimension] = {
    "length": _dimension("length", "m", "m"),
    "tension": _dimension("force", "N", "N"),
    "mass_per_length": _dimension("mass per length", "kg/m", "kg/m"),
    "E": _dimension("modulus", "Pa", "Pa"),
    "G": _dimension("modulus", "Pa", "Pa"),
    "density": _dimension("density", "kg/m^3", "kg/m³"),
    "A": _dimension("area", "m^2", "m²"),
    "I": _dimension("second moment of area", "m^4", "m⁴"),
    "J": _dimension("polar moment of area", "m^4", "m⁴"),
    "Kt": _dimension("torsion constant", "m^4", "m⁴"),
}
#: An end's attachment → the dimension of its value.
END_DIMENSIONS: dict[str, Dimension] = {
    "mass": _dimension("mass", "kg", "kg"),
    "rotary_inertia": _dimension("inertia", "kg*m^2", "kg·m²"),
    "spring": _dimension("stiffness", "N/m", "N/m"),
    "torsional_spring": _dimension("rotational stiffness", "N*m/rad", "N·m/rad"),
}

_NUMBER = r"(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?"
#: A plain number, or a product or quotient of plain numbers (``1/3``): no unit.
_PLAIN = re.compile(rf"\s*[+-]?{_NUMBER}(\s*[*/]\s*{_NUMBER})*\s*")


@dataclass(frozen=True)
class ContinuousFile:
    """What a continuous-member file describes.

    Attributes
    ----------
    name : str
        The file's ``name`` (default: the file's name without its folder and extension).
    source : str
        How errors name the file.
    kind : str
        ``string``, ``bar``, ``shaft`` or ``beam``.
    theory : str or None
        A beam's ``euler-bernoulli`` or ``timoshenko``; None otherwise.
    member : Member
        The member, SI values (:mod:`vibcli.model.continuous`).
    left, right : End
        Its ends at x = 0 and x = L.
    properties : dict
        The member's keys as the file gives them → their SI values (G too when it came from
        ``poisson``).
    document : Document
        The parsed YAML (its line map names the line of a key in later errors).
    """

    name: str
    source: str
    kind: str
    theory: str | None
    member: Member
    left: End
    right: End
    properties: dict[str, float]
    document: Document

    def error(self, error: ModelError) -> InputError:
        """``error`` (from the analysis: its key ``left.mass``) as one line naming the file, the line
        of that end's key and the key (``ends.left.mass``)."""
        path: Path = ("ends", *error.key.split(".")) if error.key and error.key.split(".")[0] in (
            "left", "right") else ("member",)
        return _located(self.document, path, error.message)


def _located(document: Document, path: Path, message: str) -> InputError:
    line = document.line(path)
    where = f"{document.source}:{line}" if line else document.source
    key = f" {dotted(path)}:" if path else ""
    return InputError(f"{where}:{key} {one_line(message)}")


def _si(value: Any, path: Path, dimension: Dimension | None, reading: Reading, zero: bool = False) -> float:
    """A positive (``zero``: or zero) finite value in SI: a plain number, or (when the key has a
    dimension) a number with a unit."""
    if dimension is not None and isinstance(value, str) and not _PLAIN.fullmatch(value):
        exact = convert(value, path, dimension, reading)
    else:
        exact = quantity(value, path, None, reading)[0]
    result = float(exact)
    if not (exact >= 0 if zero else exact > 0):
        raise SchemaError(path, f"must be {'zero or ' if zero else ''}positive, got {shown(value)}")
    return result


def _attachment(value: Any, path: Path, reading: Reading) -> float:
    return _si(value, path, END_DIMENSIONS[path[-1]], reading, zero=True)


def _kind(spec: Any, path: Path) -> tuple[str, str | None]:
    """The member's kind and (a beam's) theory."""
    if not isinstance(spec, dict):
        raise SchemaError(path, "must be a mapping of the member's kind and properties, got "
                          f"{not_a_mapping(spec)}")
    if "kind" not in spec:
        raise SchemaError(path, f"has no 'kind' ({', '.join(MEMBER_KINDS)})")
    kind = spec["kind"]
    if kind not in MEMBER_KINDS:
        raise SchemaError((*path, "kind"), f"unknown member kind {type_name(kind)} (valid: "
                          f"{', '.join(MEMBER_KINDS)})")
    if kind != "beam":
        if "theory" in spec:
            raise SchemaError((*path, "theory"), f"a {kind} has no theory (a beam's: {', '.join(THEORIES)})")
        return kind, None
    theory = spec.get("theory", "euler-bernoulli")
    if theory not in THEORIES:
        raise SchemaError((*path, "theory"), f"unknown theory {type_name(theory)} (valid: "
                          f"{', '.join(THEORIES)})")
    return kind, theory


def _member(spec: Any, reading: Reading) -> tuple[str, str | None, Member, dict[str, float]]:
    path: Path = ("member",)
    kind, theory = _kind(spec, path)
    required, optional = MEMBER_KEYS[theory or kind]
    if theory == "euler-bernoulli":
        for key in _TIMOSHENKO_ONLY:
            if key in spec:
                raise SchemaError((*path, key), f"an Euler–Bernoulli beam takes no {key}: it is a Timoshenko "
                                  "beam's (theory: timoshenko)")
    check_keys(spec, path, ("kind", "theory", *required, *optional) if kind == "beam" else
               ("kind", *required, *optional), f"a {kind}")
    for key in required:
        if key not in spec:
            raise SchemaError(path, f"{article(_LABELS.get(theory or kind, kind))} needs '{key}' "
                              f"(it takes {', '.join(required)}{''.join(', ' + k for k in optional)})")
    values = {key: _si(spec[key], (*path, key), MEMBER_DIMENSIONS.get(key), reading)
              for key in (*required, *optional) if key in spec and key != "poisson"}
    return kind, theory, _built(kind, theory, spec, values, reading), values


def _built(kind: str, theory: str | None, spec: dict, values: dict[str, float], reading: Reading) -> Member:
    v = values
    if kind == "string":
        return TautString(v["tension"], v["mass_per_length"], v["length"])
    if kind == "bar":
        return AxialBar(v["E"], v["density"], v["A"], v["length"])
    if kind == "shaft":
        return TorsionShaft(v["G"], v["density"], v["J"], v["length"], v.get("Kt"))
    if theory == "euler-bernoulli":
        return EulerBernoulliBeam(v["E"], v["I"], v["density"], v["A"], v["length"])
    return _timoshenko(spec, values, ("member",), reading)


def _timoshenko(spec: dict, values: dict[str, float], path: Path, reading: Reading) -> TimoshenkoBeam:
    if ("G" in spec) == ("poisson" in spec):
        raise SchemaError(path, "a Timoshenko beam needs its shear modulus: 'G', or 'poisson' "
                          "(G = E/2(1 + ν)), " + ("not both" if "G" in spec else "neither is given"))
    if "poisson" in spec:
        nu = float(quantity(spec["poisson"], (*path, "poisson"), None, reading)[0])
        if not -1 < nu <= 0.5:
            raise SchemaError((*path, "poisson"), f"a Poisson's ratio lies in (−1, 0.5], got "
                              f"{shown(spec['poisson'])}")
        values["G"] = values["E"] / (2 * (1 + nu))
    kappa = values["shear_coefficient"]
    if kappa > 1:
        raise SchemaError((*path, "shear_coefficient"), f"a shear coefficient is at most 1, got "
                          f"{shown(spec['shear_coefficient'])}")
    return TimoshenkoBeam(values["E"], values["G"], values["I"], values["A"], values["density"], kappa,
                          values["length"])


def _end(spec: Any, member: Member, side: str, reading: Reading) -> End:
    path: Path = ("ends", side)
    kind_name = member.what
    kinds = end_kinds(member)
    if isinstance(spec, dict):
        check_keys(spec, path, ("kind", *ATTACHMENTS), "an end")
        if "kind" not in spec:
            raise SchemaError(path, f"has no 'kind' ({', '.join(kinds)})")
        kind = spec["kind"]
        kind_path: Path = (*path, "kind")
    else:
        kind, kind_path, spec = spec, path, {}
    if kind not in kinds:
        raise SchemaError(kind_path, f"unknown end {type_name(kind)} for {article(kind_name)} (valid: "
                          f"{', '.join(kinds)})")
    allowed = allowed_attachments(member, kind)
    values = {}
    for name in ATTACHMENTS:
        if name in spec:
            if name not in allowed:
                can = f"it may carry {', '.join(allowed)}" if allowed else "it carries nothing"
                raise SchemaError((*path, name), f"a {kind} end of {article(kind_name)} cannot carry a "
                                  f"{name.replace('_', ' ')} ({can})")
            values[name] = _attachment(spec[name], (*path, name), reading)
    return End(kind, **values)


def loads_continuous(text: str, source: str = "<string>") -> ContinuousFile:
    """The member and ends a YAML text describes (the format of docs/yaml.md, "vib continuous").

    Raises
    ------
    InputError
        ``"<source>:<line>: <key>: <what is wrong>"``, one line.

    Examples
    --------
    >>> f = loads_continuous("member: {kind: bar, length: 2 m, E: 210 GPa, density: 7850, A: 1 cm^2}\\n"
    ...                      "ends: {left: fixed, right: free}\\n")
    >>> f.member.E, f.member.A, f.left.kind
    (210000000000.0, 0.0001, 'fixed')
    """
    document = parse_yaml(text, source)
    data = document.data
    reading = Reading.recording("translational")
    try:
        check_keys(data, (), TOP_KEYS, "a continuous-member file")
        for key in ("member", "ends"):
            if key not in data:
                raise SchemaError((), f"has no '{key}' (a continuous-member file is a name, a member and "
                                  "its ends)")
        name = data.get("name", os.path.splitext(os.path.basename(source))[0] or "member")
        if not isinstance(name, str) or not name.strip():
            raise SchemaError(("name",), f"must be a text, got {type_name(name)}")
        kind, theory, member, values = _member(data["member"], reading)
        ends = check_keys(data["ends"], ("ends",), ("left", "right"), "'ends'")
        for side in ("left", "right"):
            if side not in ends:
                raise SchemaError(("ends",), f"has no '{side}' (give both ends: left at x = 0, right at "
                                  "x = L)")
        left = _end(ends["left"], member, "left", reading)
        right = _end(ends["right"], member, "right", reading)
    except SchemaError as e:
        raise _located(document, e.path, e.message) from None
    except ModelError as e:  # pragma: no cover - every value is checked above
        raise _located(document, ("member",), str(e)) from None
    return ContinuousFile(name, document.source, kind, theory, member, left, right, values, document)


def load_continuous(path: str | os.PathLike[str]) -> ContinuousFile:
    """The member and ends in a YAML file (``"-"``: standard input); see :func:`loads_continuous`.

    Raises
    ------
    InputError
        The file is missing, unreadable, not YAML, or describes no valid member; the message names the
        file, the line and the key.
    """
    text, source = read_text(os.fspath(path))
    return loads_continuous(text, source)
