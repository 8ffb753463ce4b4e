"""The ``bodies`` form: rigid bodies and point masses in the plane and in space, with springs and
dampers at points and angles and forces at points (docs/yaml.md).

It is one entry of :data:`vibcli.io.schema.FORMS` (imported when a file has ``bodies``); what it
reads becomes :class:`~vibcli.model.elements.RigidBody`, :class:`~vibcli.model.elements.PointSpring`
and :class:`~vibcli.model.elements.PointDamper` elements, assembled by
:func:`vibcli.model.forms.assemble`.  Errors are :class:`~vibcli.io.values.SchemaError` at the key
path (the shapes of values); what the values mean is checked by the model (ModelError at the key).

A file is *planar* when nothing in it leaves the x–y plane (2-component points and directions, a
number as inertia, no z, rx or ry coordinate): a body's default coordinates are then x, y (and rz
with an inertia); in space x, y, z (and rx, ry, rz).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from ..model.elements import COORDINATES, Line, Pivot, PointDamper, PointSpring, RigidBody, unit_vector
from ..model.forms import assemble
from ..model.loads import PointForce, PointSignalForce
from ..model.system import EXACT_MAX_DOF, GROUND, System
from ..text import shown
from . import sections
from .values import Reading, SchemaError, Values, check_keys, name, not_a_mapping, type_name

__all__ = ["BODY_KEYS", "PIVOT_KEYS", "SPRING_KEYS", "DAMPER_KEYS", "POINT_FORCE_KEYS", "bodies_form",
           "point_force"]

Doc = dict[str, Any]
Path = tuple[Any, ...]

BODY_KEYS = ("mass", "inertia", "position", "dofs", "pivot", "large_angle")
PIVOT_KEYS = ("on", "at")
_PLACE = ("at", "from", "to", "direction", "angle_deg", "axis")
SPRING_KEYS = ("between", "k", "kr", *_PLACE)
DAMPER_KEYS = ("between", "c", "cr", *_PLACE)
POINT_FORCE_KEYS = ("at", "direction", "angle_deg")
_OTHER_FORMS = ("masses", "inertias", "shafts", "chain", "dofs", "mass_matrix", "stiffness_matrix",
                "damping_matrix")
_AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}


# -- the model's space ------------------------------------------------------------------------------

def _leaves_plane(spec: Any) -> bool:
    """Whether one entry of bodies/springs/dampers/forces says the model is in space."""
    if not isinstance(spec, dict):
        return False
    dofs = spec.get("dofs")
    if isinstance(dofs, list) and any(d in ("z", "rx", "ry") for d in dofs):
        return True
    if isinstance(spec.get("inertia"), list):
        return True
    for key in ("position", "at", "from", "to", "direction", "axis"):
        v = spec.get(key)
        if isinstance(v, list) and len(v) == 3:
            return True
    return spec.get("direction") == "z" or spec.get("axis") in ("x", "y")


def _planar(doc: Doc) -> bool:
    for section in ("bodies", "springs", "dampers", "forces"):
        block = doc.get(section)
        if isinstance(block, dict) and any(_leaves_plane(spec) for spec in block.values()):
            return False
    return True


# -- values -----------------------------------------------------------------------------------------

def _vector(value: Any, path: Path, values: Values, what: str) -> tuple:
    """A point or direction: a list of 2 (z = 0) or 3 numbers."""
    if not isinstance(value, list) or len(value) not in (2, 3):
        got = f"{len(value)} numbers" if isinstance(value, list) else type_name(value)
        raise SchemaError(path, f"must be a list of 2 or 3 numbers ([x, y] or [x, y, z]), got {got}")
    return tuple(values.get(v, (*path, i), None) for i, v in enumerate(value))


def _direction(spec: Doc, path: Path, values: Values, key: str = "direction") -> tuple | None:
    """``direction`` (an axis letter or a vector, not zero) or ``angle_deg``, or None when neither."""
    if key == "direction" and "angle_deg" in spec:
        if "direction" in spec:
            raise SchemaError(path, "give 'direction' or 'angle_deg', not both")
        angle = values.get(spec["angle_deg"], (*path, "angle_deg"), None)
        if Fraction(angle) % 90 == 0:  # exact on the axes
            quarter = int(Fraction(angle) / 90) % 4
            return ((1, 0), (0, 1), (-1, 0), (0, -1))[quarter] + (0,)
        radians = math.radians(float(angle))
        return (math.cos(radians), math.sin(radians), 0.0)
    if key not in spec:
        return None
    raw = spec[key]
    if isinstance(raw, str):
        if raw not in _AXES:
            raise SchemaError((*path, key), f"must be x, y, z or a vector [nx, ny(, nz)], got '{shown(raw)}'")
        return _AXES[raw]
    vector = _vector(raw, (*path, key), values, key)
    if not any(vector):
        listed = ", ".join(shown(v) for v in raw)
        raise SchemaError((*path, key), f"the {key} [{listed}] has zero length")
    return vector


def _positive(value: Any, path: Path, values: Values, symbol: str | None, what: str) -> Any:
    v = values.get(value, path, symbol)
    if not v > 0:
        raise SchemaError(path, f"{what} must be positive, got {shown(value)}")
    return v


def _per_axis(raw: list, path: Path, values: Values, what: str) -> list[tuple[int, Any]]:
    """(axis index, value) of the positive entries of [vx, vy] or [vx, vy, vz] (each ≥ 0)."""
    if len(raw) not in (2, 3):
        raise SchemaError(path, f"{what} per axis must be [{what}x, {what}y] or [{what}x, {what}y, {what}z], "
                          f"got {len(raw)} numbers")
    out = []
    for i, v in enumerate(raw):
        value = values.get(v, (*path, i), None)
        if value < 0:
            raise SchemaError((*path, i), f"{what} must be non-negative, got {shown(v)}")
        if value:
            out.append((i, value))
    if not out:
        raise SchemaError(path, f"every {what} is 0: the element does nothing")
    return out


# -- bodies -----------------------------------------------------------------------------------------

def _body(key: Any, spec: Any, values: Values, planar: bool) -> RigidBody:
    path = ("bodies", key)
    body = name(key, path, "body")
    spec = check_keys(spec, path, BODY_KEYS, f"body '{body}'")
    if "mass" not in spec:
        raise SchemaError(path, f"body '{body}' needs 'mass'")
    mass = _positive(spec["mass"], (*path, "mass"), values, "m", "mass")
    inertia: Any = None  # a number, 3 numbers or 3 rows, as given
    if "inertia" in spec:
        raw = spec["inertia"]
        if isinstance(raw, list):
            rows = [r if isinstance(r, list) else None for r in raw]
            if all(r is not None for r in rows) and raw:
                inertia = [[values.get(v, (*path, "inertia", i, j), None) for j, v in enumerate(r)]
                           for i, r in enumerate(raw)]
            else:
                inertia = [values.get(v, (*path, "inertia", i), None) for i, v in enumerate(raw)]
        else:
            inertia = values.get(raw, (*path, "inertia"), None)
    position = _vector(spec["position"], (*path, "position"), values, "position") if "position" in spec \
        else (0, 0, 0)
    pivot = _pivot(spec["pivot"], (*path, "pivot"), values, planar) if "pivot" in spec else None
    dofs = _dofs(spec, path, pivot is not None, inertia is not None, planar)
    if not isinstance(inertia, list) and inertia is not None and any(d in ("rx", "ry") for d in dofs):
        raise SchemaError((*path, "inertia"), "a number is the moment of inertia about z; a body rotating "
                          "about x or y needs [Ixx, Iyy, Izz] or a 3×3 list")
    large = spec.get("large_angle", False)
    if not isinstance(large, bool):
        raise SchemaError((*path, "large_angle"), f"must be true or false, got {type_name(large)}")
    return RigidBody(body, mass, inertia, position, tuple(dofs), pivot, large)


def _dofs(spec: Doc, path: Path, pivoted: bool, inertia: bool, planar: bool) -> list[str]:
    """A body's coordinates: ``dofs`` as given, [rz] on a pivot, else by default x, y (z) and with
    an inertia the rotations."""
    if pivoted:
        if "dofs" in spec and spec["dofs"] != ["rz"]:
            raise SchemaError((*path, "dofs"), "a body on a pivot turns about it: its one coordinate is rz "
                              "(drop 'dofs' or give [rz])")
        return ["rz"]
    if "dofs" not in spec:
        dofs = ["x", "y"] if planar else ["x", "y", "z"]
        return dofs + ((["rz"] if planar else ["rx", "ry", "rz"]) if inertia else [])
    dofs = spec["dofs"]
    if not isinstance(dofs, list) or not dofs:
        raise SchemaError((*path, "dofs"), f"must be a list of coordinates ({', '.join(COORDINATES)}), "
                          f"got {type_name(dofs)}")
    for i, d in enumerate(dofs):
        if not isinstance(d, str):
            raise SchemaError((*path, "dofs", i), f"must be one of {', '.join(COORDINATES)}, got "
                              f"{type_name(d)}")
    return dofs


def _pivot(raw: Any, path: Path, values: Values, planar: bool) -> Pivot:
    """``pivot``: a point [x, y] (a pin to ground there) or ``{on: body, at: [x, y]}``."""
    if not planar:
        raise SchemaError(path, "a pivot is a pin about z in the x–y plane; this model is in space (a point "
                          "or direction with z, an inertia list or a coordinate z, rx, ry): pins are planar "
                          "only")
    if isinstance(raw, dict):
        spec = check_keys(raw, path, PIVOT_KEYS, "pivot")
        if "at" not in spec:
            raise SchemaError(path, "a pivot needs 'at' (the pin's point [x, y])")
        on = spec.get("on", GROUND)
        if not isinstance(on, str):
            raise SchemaError((*path, "on"), f"must be a body name or ground, got {type_name(on)}")
        return Pivot(on, _vector(spec["at"], (*path, "at"), values, "at"))
    if isinstance(raw, list):
        return Pivot(GROUND, _vector(raw, path, values, "pivot"))
    raise SchemaError(path, f"must be a point [x, y] (a pin to ground) or {{on: body, at: [x, y]}}, got "
                      f"{type_name(raw)}")


def _bodies(doc: Doc, values: Values, planar: bool) -> list[RigidBody]:
    raw = doc["bodies"]
    if raw is None or raw == {}:
        raise SchemaError(("bodies",), "the system has no bodies")
    if not isinstance(raw, dict):
        raise SchemaError(("bodies",), f"must map names to {{mass: m, position: [x, y], dofs: [...]}}, got "
                          f"{not_a_mapping(raw)}")
    return [_body(key, spec, values, planar) for key, spec in raw.items()]


# -- springs and dampers at points ------------------------------------------------------------------

def _points(spec: Doc, path: Path, values: Values) -> tuple[tuple | None, tuple | None]:
    """(start, end): ``at`` for both, or ``from`` and ``to``; (None, None) when none is given."""
    given = [k for k in ("at", "from", "to") if k in spec]
    if "at" in given and len(given) > 1:
        raise SchemaError(path, "give 'at' (one point: both ends there, a mount) or 'from' and 'to', "
                          "not both")
    if given == ["at"]:
        at = _vector(spec["at"], (*path, "at"), values, "at")
        return at, at
    if given and len(given) == 1:
        missing = "to" if given == ["from"] else "from"
        raise SchemaError(path, f"'{given[0]}' needs '{missing}' (the point on the other body)")
    if given:
        return (_vector(spec["from"], (*path, "from"), values, "from"),
                _vector(spec["to"], (*path, "to"), values, "to"))
    return None, None


def _translation_lines(spec: Doc, path: Path, values: Values, field: str, label: str) -> list[Line]:
    """The terms of ``k`` (``c``) along a line or per axis.  Without a point (no ``at``, ``from``,
    ``to``) a line with a direction is left unplaced: on point masses the point does not matter, and
    the model places it at the masses (or refuses it on a body that rotates)."""
    start, end = _points(spec, path, values)
    if start is None and not isinstance(spec[field], list) and _direction(spec, path, values) is None:
        raise SchemaError(path, f"{label} needs 'at' (the attachment point, both ends there: a mount) or "
                          f"'from' and 'to' (its line of action between them); between point masses, "
                          f"a 'direction' alone")
    raw = spec[field]
    if isinstance(raw, list):
        if "direction" in spec or "angle_deg" in spec:
            raise SchemaError((*path, field), f"{field} per axis acts along x, y and z; drop 'direction' (or "
                              f"give one {field} along it)")
        return [Line(v, _AXES["xyz"[i]], start, end, label="xyz"[i])
                for i, v in _per_axis(raw, (*path, field), values, field)]
    value = _positive(raw, (*path, field), values, "k" if field == "k" else None,
                      "stiffness" if field == "k" else "damping coefficient")
    direction = _direction(spec, path, values)
    if direction is None:
        if "at" in spec:
            raise SchemaError(path, f"{label} at one point needs 'direction' (x, y, z or a vector) or "
                              f"'angle_deg', or {field} per axis [{field}x, {field}y(, {field}z)]")
        assert start is not None and end is not None  # refused above with neither points nor direction
        direction = tuple(b - a for a, b in zip(start, end))
        if not any(direction):
            raise SchemaError((*path, "to"), "'from' and 'to' are the same point: give 'direction' (or 'at')")
    return [Line(value, direction, start, end)]


def _rotation_lines(spec: Doc, path: Path, values: Values, field: str, planar: bool) -> list[Line]:
    raw = spec[field]
    if isinstance(raw, list):
        if "axis" in spec:
            raise SchemaError((*path, field), f"{field} per axis acts about x, y and z; drop 'axis'")
        if len(raw) != 3:
            raise SchemaError((*path, field), f"{field} per axis must be [{field}x, {field}y, {field}z], got "
                              f"{len(raw)} numbers")
        return [Line(v, _AXES["xyz"[i]], rotation=True, label="r" + "xyz"[i])
                for i, v in _per_axis(raw, (*path, field), values, field)]
    value = _positive(raw, (*path, field), values, None, "rotational " +
                      ("stiffness" if field == "kr" else "damping coefficient"))
    axis = _direction(spec, path, values, "axis")
    if axis is None:
        if not planar:
            raise SchemaError(path, f"{field} in space needs 'axis' (x, y, z or a vector), or "
                              f"[{field}x, {field}y, {field}z]")
        axis = _AXES["z"]
    return [Line(value, axis, rotation=True, label="r")]


def _point_elements(doc: Doc, section: str, values: Values, planar: bool) -> list:
    sections.refuse_nonlinear(doc, section, "a model of bodies")
    kind, keys, field = (PointSpring, SPRING_KEYS, "k") if section == "springs" else \
        (PointDamper, DAMPER_KEYS, "c")
    out = []
    for ename, spec, path in sections.entries(doc, section, keys, ("between",),
                                      f"{{between: [body, body], {field}: value, at: [x, y], direction: y}}"):
        label = f"{kind.what} '{ename}'"
        bodies = sections.between(spec, path)
        if field not in spec and f"{field}r" not in spec:
            raise SchemaError(path, f"{label} needs '{field}' (or '{field}r' on a rotation)")
        lines = _translation_lines(spec, path, values, field, label) if field in spec else []
        if f"{field}r" in spec:
            lines += _rotation_lines(spec, path, values, f"{field}r", planar)
        elif "axis" in spec:
            raise SchemaError((*path, "axis"), f"'axis' is the axis of '{field}r' (a rotation); the line of "
                              f"'{field}' is 'direction'")
        out.append(kind(ename, bodies, tuple(lines)))
    return out


# -- the form -----------------------------------------------------------------------------------------

def bodies_form(doc: Doc, title: str, reading: Reading) -> System:
    """``bodies``, ``springs`` (and ``dampers``) at points: a system of rigid bodies and point masses
    (``reading``: how its values are read, :class:`~vibcli.io.literals.Reading`)."""
    for wrong in _OTHER_FORMS:
        if wrong in doc:
            hint = " (a point mass is a body without inertia)" if wrong == "masses" else ""
            raise SchemaError((wrong,), f"'{wrong}' cannot be combined with 'bodies'{hint}")
    pendulums = isinstance(doc["bodies"], dict) and any(isinstance(b, dict) and "pivot" in b
                                                        for b in doc["bodies"].values())
    if doc.get("springs") is None and not pendulums:
        raise SchemaError(("springs",) if "springs" in doc else (), "the system has no springs")
    planar = _planar(doc)
    ref, has_ref = sections.reference(doc, "m", reading)
    values = Values(isinstance(doc["bodies"], dict) and len(doc["bodies"]) <= EXACT_MAX_DOF, ref, reading)
    elements = [*_bodies(doc, values, planar)]
    if doc.get("springs") is not None:
        elements += _point_elements(doc, "springs", values, planar)
    elements += _point_elements(doc, "dampers", values, planar)
    gravity = sections.gravity(doc["gravity"], True, planar, reading) if "gravity" in doc else None
    return assemble(title, elements, reference=sections.references(ref, has_ref, values, "m"),
                    initial=sections.initial(doc, reading), gravity=gravity)


def _xyz(v: Sequence[Any]) -> tuple[float, float, float]:
    """A point or direction of 2 (z = 0) or 3 numbers, as 3 floats."""
    return (float(v[0]), float(v[1]), float(v[2]) if len(v) == 3 else 0.0)


def point_force(fname: str, spec: Doc, path: Path, reading: Reading, signal: Any = None) -> Any:
    """A force at a point of a body along a direction: ``{on: body, at: [x, y], direction: y,
    amplitude: F, frequency_hz: f}`` (``at`` defaults to the body's position), or with a
    time-domain ``signal`` (``step: F`` …) in place of the harmonic keys; its values read as
    ``reading`` says."""
    values = Values(True, {"m": Fraction(1), "k": Fraction(1)}, reading)
    if not isinstance(spec["on"], str):
        raise SchemaError((*path, "on"), f"must be a body name, got {type_name(spec['on'])}")
    direction = _direction(spec, path, values)
    if direction is None:
        raise SchemaError(path, "a force at a point needs 'direction' (x, y, z or a vector) or 'angle_deg'")
    at = _vector(spec["at"], (*path, "at"), values, "at") if "at" in spec else None
    unit = _xyz(unit_vector(direction))  # [0, 1e200] is y
    point = None if at is None else _xyz(at)
    if signal is not None:
        return PointSignalForce(fname, spec["on"], signal, at=point, direction=unit)
    return PointForce(fname, spec["on"], *sections.harmonic(spec, path, reading), at=point, direction=unit)
