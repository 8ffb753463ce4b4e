"""The system file's schema: one table of sections, each with its parser; errors with key paths.

The format (docs/yaml.md): ``name`` and ``description``; one *form* — ``masses`` and
``springs`` (or ``inertias`` and ``shafts``), ``chain``, ``bodies`` with ``springs`` at points
(:mod:`vibcli.io.bodies`), or the matrix form ``dofs``, ``mass_matrix``, ``stiffness_matrix``;
``reference`` (the symbols' values) and ``initial``; and
what C is and what drives the system: ``dampers``, ``damping``, ``damping_matrix``, ``forces``,
``base``.  :data:`FORMS` and :data:`EXTRAS` are the tables; a new element or load is a parser
here plus its class in :mod:`vibcli.model`.
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Callable
from fractions import Fraction
from typing import Any

from ..errors import ModelError
from ..model import damping as damping_kinds
from ..model import loads as load_kinds
from ..model import support
from ..model.build import chain_system, network_system, with_loads_and_damping
from ..model.contacts import PiecewiseSpring, gap_law, table_law
from ..model.dense import matrix_system, stiffness_of_flexibility
from ..model.elements import Damper, Shaft, Spring
from ..model.friction import NonlinearDamper
from ..model.nonlinear_elements import CubicSpring
from ..model.system import EXACT_MAX_DOF, GROUND, TORSIONAL, TRANSLATIONAL, System, Units
from ..text import shown
from . import frame_keys, sections
from .bodies import bodies_form, point_force
from .signal_schema import HARMONIC_KEYS, SIGNALS
from .signal_schema import signal as signal_of
from .values import (
    Reading,
    SchemaError,
    Values,
    angular_frequency,
    check_keys,
    dotted,
    name,
    not_a_mapping,
    number,
    type_name,
)

__all__ = ["TOP_KEYS", "FORMS", "EXTRAS", "build"]

Doc = dict[str, Any]

CHAIN_KEYS = ("n", "m", "J", "k", "ends", "prefix", "kind")
SPRING_KEYS = ("between", "k", "eta", "cubic", "gap", "law")
DAMPER_KEYS = ("between", "c", "friction", "mu", "normal", "quadratic")
GAP_KEYS = ("clearance", "sides")
DAMPING_KEYS = ("ratio", "ratios", "alpha", "beta", "rayleigh", "loss_factor")
FORCE_KEYS = ("on", "amplitude", "frequency_hz", "omega_rad_s", "phase_deg", "at", "direction", "angle_deg",
              "frequency")
BASE_KEYS = ("amplitude", "frequency_hz", "omega_rad_s", "phase_deg", "frequency")


# -- the forms ------------------------------------------------------------------------------------

def _network(doc: Doc, title: str, reading: Reading) -> System:
    """``masses``/``springs`` or ``inertias``/``shafts``: point masses (discs) on springs (shafts)."""
    torsional = "inertias" in doc
    units = TORSIONAL if torsional else TRANSLATIONAL
    msec, ssec = ("inertias", "shafts") if torsional else ("masses", "springs")
    for wrong in ("springs", "shafts", "dofs", "mass_matrix", "stiffness_matrix", "masses"):
        if wrong in doc and wrong not in (msec, ssec):
            raise SchemaError((wrong,), f"'{wrong}' cannot be combined with '{msec}'")
    ref, has_ref = sections.reference(doc, units.mass_symbol, reading)
    values = Values(isinstance(doc[msec], dict) and len(doc[msec]) <= EXACT_MAX_DOF, ref, reading)
    masses = _masses(doc, msec, values, units, "inertia" if torsional else "mass")
    springs, loss_factors = _springs(doc, ssec, values, Shaft if torsional else Spring, reading)
    dampers = [_damper(dname, spec, path, torsional, reading)
               for dname, spec, path in sections.entries(doc, "dampers", DAMPER_KEYS, ("between",),
                                                         "{between: [body, body], c: value}")]
    system = network_system(title, masses, [*springs, *dampers], units=units,
                            reference=sections.references(ref, has_ref, values, units.mass_symbol),
                            initial=sections.initial(doc, reading))
    if not loss_factors:
        return system
    if dampers:
        raise SchemaError((ssec, loss_factors[0][0], "eta"), "a spring's loss factor (hysteretic damping) "
                          "cannot be combined with dampers (viscous) in one system; give the dampers' "
                          "effect as loss factors, or the springs' as dampers")
    for other in ("damping", "damping_matrix"):
        if other in doc:
            raise SchemaError((other,), f"the springs' loss factors ('eta') say what the damping is; "
                              f"'{other}' cannot be added to them")
    return with_loads_and_damping(system, damping=damping_kinds.HystereticDamping(
        spring_loss_factors=tuple(loss_factors), springs_section=ssec))


def _masses(doc: Doc, msec: str, values: Values, units: Units, what: str) -> dict[str, float | Fraction]:
    raw = doc[msec]
    if raw is None or raw == {}:
        raise SchemaError((msec,), f"the system has no {msec}")
    if not isinstance(raw, dict):
        raise SchemaError((msec,), f"must map names to values, got {not_a_mapping(raw)}")
    masses: dict[str, float | Fraction] = {}
    for key, v in raw.items():
        dof = name(key, (msec, key), what)
        if dof == GROUND:
            raise SchemaError((msec, key), f"'{GROUND}' is reserved for the fixed support; rename this body")
        masses[dof] = values.get(v, (msec, key), units.mass_symbol)
        if masses[dof] <= 0:  # checked here too, to quote the value as written ("-2.5", not "-5/2")
            raise SchemaError((msec, key), f"{what} must be positive, got {shown(v)}")
    return masses


def _springs(doc: Doc, ssec: str, values: Values, kind: type,
             reading: Reading) -> tuple[list, list[tuple[str, float]]]:
    """The springs (shafts), and the (name, η) of those given a loss factor ``eta`` (k(1 + iη))."""
    raw = doc.get(ssec)
    if raw is None:
        raise SchemaError((ssec,) if ssec in doc else (), f"the system has no {ssec}")
    if not isinstance(raw, dict):
        raise SchemaError((ssec,),
                          f"must map names to {{between: [body, body], k: value}}, got {not_a_mapping(raw)}")
    springs = []
    loss_factors: list[tuple[str, float]] = []
    for key, spec in raw.items():
        path = (ssec, key)
        sname = name(key, path, "spring")
        if not (type(spec) is dict and len(spec) == 2 and "between" in spec and "k" in spec):
            spec = check_keys(spec, path, SPRING_KEYS, f"spring '{sname}'")
            for required in ("between", "law" if "law" in spec else "k"):
                if required not in spec:
                    raise SchemaError(path, f"spring '{sname}' needs '{required}'")
        springs.append(_spring(spec, path, sname, values, kind, reading))
        if "eta" in spec:
            eta = number(spec["eta"], (*path, "eta"), reading)
            if not (math.isfinite(eta) and eta >= 0):
                raise SchemaError((*path, "eta"), f"a loss factor must be non-negative and finite, got "
                                  f"{shown(spec['eta'])}")
            loss_factors.append((sname, float(eta)))
    if not springs:
        raise SchemaError((ssec,), f"the system has no {ssec}")
    return springs, loss_factors


def _spring(spec: Doc, path: tuple, sname: str, values: Values, kind: type, reading: Reading) -> Any:
    """One spring: linear, or with a ``cubic`` term, a ``gap`` or a ``law``."""
    bodies = sections.between(spec, path)
    if "law" in spec:
        return _law(spec, path, bodies, kind, reading)
    k = values.get(spec["k"], (*path, "k"), "k")
    if k <= 0:
        raise SchemaError((*path, "k"), f"stiffness must be positive, got {shown(spec['k'])}")
    if "cubic" in spec:
        return _cubic(spec, path, sname, bodies, k, kind, reading)
    if "gap" in spec:
        return _gap(spec, path, bodies, k, kind, reading)
    return kind(sname, bodies, k)


def _cubic(spec: Doc, path: tuple, sname: str, bodies: tuple[str, str], k: Any, kind: type,
           reading: Reading) -> Any:
    """A Duffing spring: ``cubic: k3`` (N/m³; > 0 hardening, < 0 softening) beside its ``k``."""
    _translational(spec, path, "cubic", kind)
    k3 = number(spec["cubic"], (*path, "cubic"), reading)
    if not (math.isfinite(k3) and k3 != 0):
        raise SchemaError((*path, "cubic"), f"the cubic stiffness must be finite and not 0, got "
                          f"{shown(spec['cubic'])}")
    return CubicSpring(sname, bodies, k, k3)


def _translational(spec: Doc, path: tuple, key: str, kind: type) -> None:
    """A nonlinear key on a shaft, or beside a loss factor or another nonlinear law, refused."""
    if kind is not Spring:
        what = "a cubic (Duffing) term" if key == "cubic" else f"'{key}'"
        raise SchemaError((*path, key), f"{what} is a translational spring's; this is a shaft")
    if "eta" in spec:
        raise SchemaError((*path, key), "a nonlinear spring cannot also have a loss factor (hysteretic "
                          "damping is for linear frequency-domain analyses)")
    others = [other for other in ("cubic", "gap", "law") if other in spec and other != key]
    if others:
        raise SchemaError((*path, key), f"a spring has one nonlinear law: '{key}' or '{others[0]}', not both")


def _gap(spec: Doc, path: tuple, bodies: tuple[str, str], k: Any, kind: type, reading: Reading) -> Any:
    """``gap: {clearance: c, sides: 1|2}`` beside the contact stiffness ``k``."""
    _translational(spec, path, "gap", kind)
    block = check_keys(spec["gap"], (*path, "gap"), GAP_KEYS, "gap")
    if "clearance" not in block:
        raise SchemaError((*path, "gap"), "a gap needs 'clearance' (m: no force while |stretch| ≤ clearance)")
    clearance = number(block["clearance"], (*path, "gap", "clearance"), reading)
    if not (math.isfinite(clearance) and clearance >= 0):
        raise SchemaError((*path, "gap", "clearance"), f"the clearance must be ≥ 0 and finite, got "
                          f"{shown(block['clearance'])}")
    sides = block.get("sides", 2)
    if type(sides) is not int or sides not in (1, 2):
        raise SchemaError((*path, "gap", "sides"), f"must be 1 (a stop in compression) or 2 (both ways), got "
                          f"{shown(sides)}")
    if sides == 2 and clearance == 0:
        raise SchemaError((*path, "gap", "clearance"), "a two-sided gap of clearance 0 is a linear spring: "
                          "give a clearance > 0, or drop 'gap'")
    return PiecewiseSpring(path[-1], bodies, gap_law(float(k), clearance, sides))


def _law(spec: Doc, path: tuple, bodies: tuple[str, str], kind: type, reading: Reading) -> Any:
    """``law: [[δ, F], ...]`` (m, N): a piecewise-linear force–deflection table, the whole force."""
    _translational(spec, path, "law", kind)
    if "k" in spec:
        raise SchemaError((*path, "k"), "a spring with a law takes its stiffness from the law: drop 'k'")
    raw = spec["law"]
    key = (*path, "law")
    if not isinstance(raw, list):
        raise SchemaError(key, f"must be a list of rows [deflection (m), force (N)], got {type_name(raw)}")
    if len(raw) > 100_000:
        raise SchemaError(key, f"{len(raw):,} rows are more than the 100,000 a law may have")
    rows = []
    for i, row in enumerate(raw):
        if not (isinstance(row, list) and len(row) == 2):
            raise SchemaError((*key, i), "must be a row [deflection (m), force (N)]")
        rows.append((number(row[0], (*key, i, 0), reading), number(row[1], (*key, i, 1), reading)))
    try:
        law = table_law(rows, dotted(key))
    except ModelError as error:
        row = (error.key or "")[len(dotted(key)) + 1:]
        raise SchemaError((*key, int(row)) if row else key, error.message) from None
    return PiecewiseSpring(path[-1], bodies, law)


def _damper(dname: str, spec: Doc, path: tuple, torsional: bool, reading: Reading) -> Any:
    """A damper: viscous ``c``, and/or Coulomb ``friction`` F (or ``mu`` with ``normal``) and/or
    ``quadratic`` c₂ (those two in masses and springs only)."""
    bodies = sections.between(spec, path)
    nonlinear = [key for key in ("friction", "mu", "normal", "quadratic") if key in spec]
    if not nonlinear:
        if "c" not in spec:
            raise SchemaError(path, f"damper '{dname}' needs 'c' (or 'friction', 'mu' with 'normal', "
                              "'quadratic')")
        return Damper(dname, bodies, number(spec["c"], (*path, "c"), reading))
    if torsional:
        raise SchemaError((*path, nonlinear[0]), f"'{nonlinear[0]}' is a translational damper's (masses and "
                          "springs); this system has inertias and shafts")
    c = number(spec["c"], (*path, "c"), reading) if "c" in spec else 0.0
    if "c" in spec and not (math.isfinite(c) and c > 0):
        raise SchemaError((*path, "c"), f"damping coefficient must be positive, got {shown(spec['c'])}")
    friction = 0.0
    if "friction" in spec:
        if "mu" in spec or "normal" in spec:
            raise SchemaError((*path, "friction"), "give the friction force, or 'mu' with 'normal', not both")
        friction = _positive(spec, path, "friction", "the friction force", reading)
    elif "mu" in spec or "normal" in spec:
        for needed, other in (("normal", "mu"), ("mu", "normal")):
            if needed not in spec:
                raise SchemaError((*path, other), f"'{other}' needs '{needed}' (the friction force is "
                                  "mu × normal)")
        friction = _positive(spec, path, "mu", "the friction coefficient", reading) * \
            _positive(spec, path, "normal", "the normal force", reading)
    quadratic = _positive(spec, path, "quadratic", "the quadratic damping coefficient", reading) \
        if "quadratic" in spec else 0.0
    return NonlinearDamper(dname, bodies, c, friction, quadratic)


def _positive(spec: Doc, path: tuple, key: str, what: str, reading: Reading) -> float:
    value = number(spec[key], (*path, key), reading)
    if not (math.isfinite(value) and value > 0):
        raise SchemaError((*path, key), f"{what} must be positive and finite, got {shown(spec[key])}")
    return value


def _chain(doc: Doc, title: str, reading: Reading) -> System:
    """``chain: {n: 100000, m: 1, k: 1, ends: fixed-free}``: n equal masses on equal springs."""
    for other in ("masses", "inertias", "springs", "shafts", "dofs", "mass_matrix", "stiffness_matrix"):
        if other in doc:
            raise SchemaError((other,), f"'{other}' cannot be combined with 'chain'")
    block = check_keys(doc["chain"], ("chain",), CHAIN_KEYS, "chain")
    kind = block.get("kind", "translational")
    if kind not in ("translational", "torsional"):
        raise SchemaError(("chain", "kind"), f"must be translational or torsional, got {shown(kind)}")
    units = TORSIONAL if kind == "torsional" else TRANSLATIONAL
    sym = units.mass_symbol
    for required in ("n", sym, "k"):
        if required not in block:
            raise SchemaError(("chain",), f"the chain needs '{required}'")
    n = block["n"]
    if type(n) is not int or n < 1:
        raise SchemaError(("chain", "n"), f"must be a whole number ≥ 1, got {shown(n)}")
    ref, has_ref = sections.reference(doc, sym, reading)
    values = Values(n <= EXACT_MAX_DOF, ref, reading)
    mass = values.get(block[sym], ("chain", sym), sym)
    stiffness = values.get(block["k"], ("chain", "k"), "k")
    prefix = block.get("prefix", "x" if kind == "torsional" else "m")
    if not isinstance(prefix, str):
        raise SchemaError(("chain", "prefix"), f"must start with a letter, got {shown(prefix)}")
    name(prefix + "1", ("chain", "prefix"), "prefix")
    return chain_system(title, n, mass, stiffness, ends=block.get("ends", "fixed-free"), prefix=prefix,
                        units=units, reference=sections.references(ref, has_ref, values, sym),
                        initial=sections.initial(doc, reading))


def _matrix(doc: Doc, title: str, reading: Reading) -> System:
    """``dofs``, ``mass_matrix``, ``stiffness_matrix`` (or ``flexibility_matrix``, its inverse: the
    influence coefficients): coupled coordinates given by their matrices."""
    given = [key for key in ("stiffness_matrix", "flexibility_matrix") if key in doc]
    if len(given) > 1:
        raise SchemaError(("flexibility_matrix",), "give stiffness_matrix or flexibility_matrix (its "
                          "inverse), not both")
    stiffness_key = given[0] if given else "stiffness_matrix"
    for key in ("dofs", "mass_matrix", stiffness_key):
        if key not in doc:
            raise SchemaError((), "the matrix form needs 'dofs', 'mass_matrix' and 'stiffness_matrix' (or "
                              f"'flexibility_matrix'); '{key}' is missing")
    for wrong in ("masses", "inertias", "springs", "shafts"):
        if wrong in doc:
            raise SchemaError((wrong,), f"'{wrong}' cannot be combined with the matrix form "
                              "('dofs', 'mass_matrix', 'stiffness_matrix')")
    if "dampers" in doc:
        raise SchemaError(("dampers",), "dampers need the network form (masses and springs); give a "
                          "damping_matrix with the matrix form")
    dofs = doc["dofs"]
    if not isinstance(dofs, list) or not dofs:
        raise SchemaError(("dofs",), f"must be a list of DOF names, got {type_name(dofs)}")
    names = [name(d, ("dofs", i), "DOF") for i, d in enumerate(dofs)]
    ref, has_ref = sections.reference(doc, "m", reading)
    values = Values(len(names) <= EXACT_MAX_DOF, ref, reading)
    mats = []
    # a flexibility is in m/N: no multiple of a reference symbol
    k_symbol = "k" if stiffness_key == "stiffness_matrix" else None
    for key, symbol in (("mass_matrix", "m"), (stiffness_key, k_symbol)):
        rows = doc[key]
        if not isinstance(rows, list) or not all(isinstance(r, list) for r in rows):
            raise SchemaError((key,), f"must be a list of rows (a list of lists), got {type_name(rows)}")
        mats.append([[values.get(v, (key, i, j), symbol) for j, v in enumerate(r)] for i,
                     r in enumerate(rows)])
    if stiffness_key == "flexibility_matrix":
        mats[1] = stiffness_of_flexibility(mats[1], len(names))
    return matrix_system(title, names, mats[0], mats[1], stiffness_key=stiffness_key,
                         reference=sections.references(ref, has_ref, values, "m"),
                         initial=sections.initial(doc, reading))


# -- damping and loads ------------------------------------------------------------------------------

def _damping(doc: Doc, reading: Reading) -> Any:
    block = check_keys(doc["damping"], ("damping",), DAMPING_KEYS, "damping")
    if "loss_factor" in block:
        return _loss_factor(block, reading)
    if "rayleigh" in block:
        return _rayleigh_from_modes(block, reading)
    modal = [k for k in ("ratio", "ratios") if k in block]
    rayleigh = [k for k in ("alpha", "beta") if k in block]
    if len(modal) > 1 or (modal and rayleigh) or not (modal or rayleigh):
        raise SchemaError(("damping",), "give {ratio: ζ}, {ratios: [ζ1, ζ2, ...]} or Rayleigh "
                          "{alpha: α, beta: β}, one of them")
    if rayleigh:
        return damping_kinds.RayleighDamping(
            alpha=number(block["alpha"], ("damping", "alpha"), reading) if "alpha" in block else 0.0,
            beta=number(block["beta"], ("damping", "beta"), reading) if "beta" in block else 0.0)
    ratios = block.get("ratios")
    if "ratios" in block and not isinstance(ratios, list):
        raise SchemaError(("damping", "ratios"), f"must be a list of ratios, got {type_name(ratios)}")
    return damping_kinds.ModalDamping(
        ratio=number(block["ratio"], ("damping", "ratio"), reading) if "ratio" in block else None,
        ratios=None if ratios is None else tuple(number(z, ("damping", "ratios", i), reading)
                                                for i, z in enumerate(ratios)))


def _loss_factor(block: Doc, reading: Reading) -> Any:
    """``damping: {loss_factor: η}``: hysteretic damping of the whole system, K(1 + iη)."""
    if len(block) > 1:
        other = next(k for k in block if k != "loss_factor")
        raise SchemaError(("damping", other), "'loss_factor' (hysteretic damping) cannot be combined with "
                          f"'{other}' (viscous)")
    eta = number(block["loss_factor"], ("damping", "loss_factor"), reading)
    if not (math.isfinite(eta) and eta >= 0):
        raise SchemaError(("damping", "loss_factor"), "a loss factor must be non-negative and finite, got "
                          f"{shown(block['loss_factor'])}")
    return damping_kinds.HystereticDamping(loss_factor=float(eta))


def _rayleigh_from_modes(block: Doc, reading: Reading) -> Any:
    """``damping: {rayleigh: {modes: [1, 3], ratio: 0.05}}`` (or ``ratios: [ζ1, ζ3]``): α and β
    that give these two modes these damping ratios."""
    if len(block) > 1:
        other = next(k for k in block if k != "rayleigh")
        raise SchemaError(("damping", other), "'rayleigh' gives α and β from two modes; it cannot be "
                          f"combined with '{other}'")
    where = ("damping", "rayleigh")
    spec = check_keys(block["rayleigh"], where, ("modes", "ratio", "ratios"), "damping.rayleigh")
    modes = spec.get("modes")
    if not (isinstance(modes, list) and len(modes) == 2
            and all(isinstance(m, int) and not isinstance(m, bool) for m in modes)):
        raise SchemaError((*where, "modes"), "must be two mode numbers, such as [1, 3], got "
                          f"{type_name(modes) if not isinstance(modes, list) else modes}")
    given = [k for k in ("ratio", "ratios") if k in spec]
    if len(given) != 1:
        raise SchemaError(where, "give 'ratio' (one ζ for both modes) or 'ratios' (one each), one of them")
    if given[0] == "ratio":
        z = number(spec["ratio"], (*where, "ratio"), reading)
        ratios = (z, z)
    else:
        listed = spec["ratios"]
        if not (isinstance(listed, list) and len(listed) == 2):
            raise SchemaError((*where, "ratios"), "must be two ratios, one per mode, got "
                              f"{type_name(listed)}")
        ratios = (number(listed[0], (*where, "ratios", 0), reading),
                  number(listed[1], (*where, "ratios", 1), reading))
    return damping_kinds.RayleighDamping(modes=(modes[0], modes[1]), ratios=ratios)


def _damping_matrix(doc: Doc, reading: Reading) -> Any:
    rows = doc["damping_matrix"]
    if not isinstance(rows, list) or not all(isinstance(r, list) for r in rows):
        raise SchemaError(("damping_matrix",), f"must be a list of rows, got {type_name(rows)}")
    return damping_kinds.DampingMatrix([[number(v, ("damping_matrix", i, j), reading)
                                         for j, v in enumerate(r)] for i, r in enumerate(rows)])


#: The time-domain entries' keys (one kind per entry, :mod:`vibcli.io.signal_schema`), and where a
#: base motion goes.
SIGNAL_KEYS = tuple(SIGNALS)
MOTION_KEYS = (*HARMONIC_KEYS, *SIGNAL_KEYS, "start", "column", "scale")
LOAD_KEYS = (*FORCE_KEYS, *MOTION_KEYS[len(HARMONIC_KEYS):], "unbalance", "speed")
#: A rotating unbalance's keys: m·e (or m and e) at a speed.
UNBALANCE_KEYS = ("me", "m", "e")
SUPPORT_KEYS = (*BASE_KEYS, "displacement", "acceleration", "direction")


def _forces(doc: Doc, directory: str | None, reading: Reading) -> list:
    out = []
    for fname, spec, path in sections.entries(doc, "forces", LOAD_KEYS, ("on",),
                                      "{on: body, amplitude: F, frequency_hz: f} or {on: body, step: F}"):
        if "nodes" in doc and frame_keys.on_member(doc, spec):  # along a member of a structure
            frames = importlib.import_module("vibcli.io.frames")
            out.append(frames.member_load(doc, fname, spec, path, directory, reading))
            continue
        if any(k in spec for k in ("at", "direction", "angle_deg")):  # at a point of a rigid body
            out.append(point_force(fname, spec, path, reading, signal_of(spec, path, directory, reading)))
            continue
        if not isinstance(spec["on"], str):
            raise SchemaError((*path, "on"), f"must be a body name, got {type_name(spec['on'])}")
        if "unbalance" in spec or "speed" in spec:
            out.append(_unbalance(fname, spec, path, reading))
            continue
        # a force on a body's rotation (on: car.rz) is a torque: its values with units read so
        torque = reading.kind == "bodies" and spec["on"].rpartition(".")[2] in ("rx", "ry", "rz")
        entry = reading.of_kind("torsional") if torque else reading
        signal = signal_of(spec, path, directory, entry)
        harmonic = sections.harmonic(spec, path, entry) if signal is None else None
        if signal is None:
            assert harmonic is not None  # read when there is no signal
            out.append(load_kinds.HarmonicForce(fname, spec["on"], *harmonic))
        else:
            out.append(load_kinds.Force(fname, spec["on"], signal))
    return out


def _unbalance(fname: str, spec: Doc, path: tuple, reading: Reading) -> Any:
    """``{on: m1, unbalance: {me: 0.02 kg*m}, speed: 1500 rpm}`` (or ``unbalance: {m: 0.5 kg, e: 4 cm}``;
    ``phase_deg`` too): the force m·e·Ω² at Ω on the DOF (a plain speed is in Hz, as ``frequency``)."""
    for key in ("unbalance", "speed"):
        if key not in spec:
            raise SchemaError(path, f"a rotating unbalance needs 'unbalance' ({{me: m·e}}) and 'speed'; "
                              f"'{key}' is missing")
    other = next((k for k in spec if k not in ("on", "unbalance", "speed", "phase_deg")), None)
    if other is not None:
        raise SchemaError((*path, other), "a rotating unbalance's force is m·e·Ω² at its speed: "
                          f"'{other}' cannot be given with it")
    where = (*path, "unbalance")
    block = check_keys(spec["unbalance"], where, UNBALANCE_KEYS, "unbalance")
    if ("me" in block) == ("m" in block or "e" in block) or (("m" in block) != ("e" in block)):
        raise SchemaError(where, "give 'me' (the product m·e, such as 0.02 kg*m) or 'm' and 'e' (the mass "
                          "and its eccentricity)")
    if "me" in block:
        me = number(block["me"], (*where, "me"), reading)
    else:
        me = number(block["m"], (*where, "m"), reading) * number(block["e"], (*where, "e"), reading)
        if not math.isfinite(me):
            raise SchemaError(where, "m·e is beyond double range")
    if not (math.isfinite(me) and me > 0):
        key = "me" if "me" in block else ("m" if number(block["m"], (*where, "m"), reading) <= 0 else "e")
        raise SchemaError((*where, key), f"must be positive, got {shown(block[key])}")
    omega = angular_frequency(spec["speed"], (*path, "speed"), reading)
    if not (math.isfinite(omega) and omega > 0):
        raise SchemaError((*path, "speed"), "must be a positive speed (1500 rpm, or Hz), got "
                          f"{shown(spec['speed'])}")
    phase = math.radians(number(spec["phase_deg"], (*path, "phase_deg"), reading)) if "phase_deg" in spec \
        else 0.0
    if not math.isfinite(me * omega * omega):
        raise SchemaError((*path, "speed"), f"m·e·Ω² = {me:g}·{omega:g}² N is beyond double range")
    return load_kinds.RotatingUnbalance.spinning(fname, spec["on"], me, omega, phase)


def _base(doc: Doc, directory: str | None, reading: Reading) -> list:
    if doc.get("base") is None:
        return []
    spec = check_keys(doc["base"], ("base",), SUPPORT_KEYS, "base")
    direction = spec.get("direction")
    if direction is not None and direction not in support.SUPPORT_DIRECTIONS:
        raise SchemaError(("base", "direction"), "the ground moves along "
                          f"{', '.join(support.SUPPORT_DIRECTIONS)} (a translation), got {direction!r}")
    spec = {k: v for k, v in spec.items() if k != "direction"}
    motions = [k for k in ("displacement", "acceleration") if k in spec]
    if not motions:
        return [support.BaseMotion(*sections.harmonic(spec, ("base",), reading), direction=direction)]
    if len(motions) > 1 or any(k in spec for k in HARMONIC_KEYS):
        raise SchemaError(("base",), "give one support motion: {displacement: {...}}, {acceleration: {...}} "
                          "or a harmonic {amplitude, frequency_hz}")
    kind = motions[0]
    path = ("base", kind)
    inner = check_keys(spec[kind], path, MOTION_KEYS, f"base {kind}")
    signal = signal_of(inner, path, directory, reading)
    if signal is None:
        if kind == "acceleration":
            raise SchemaError(path, "a harmonic support motion is given as a displacement "
                              "(base: {amplitude, frequency_hz})")
        return [support.BaseMotion(*sections.harmonic(inner, path, reading), direction=direction)]
    make = support.BaseDisplacement if kind == "displacement" else support.BaseAcceleration
    return [make(signal, direction)]


# -- the tables ---------------------------------------------------------------------------------------

def _bodies(doc: Doc, title: str, reading: Reading) -> System:
    """``bodies`` with ``springs`` and ``dampers`` at points (:mod:`vibcli.io.bodies`)."""
    return bodies_form(doc, title, reading)


def _structure(doc: Doc, title: str, reading: Reading) -> System:
    """``nodes`` and members: a structure of finite elements, read by :mod:`vibcli.io.frames`, loaded
    by name here (it and the elements it builds cost some 30 M instructions on every other file)."""
    return importlib.import_module("vibcli.io.frames").frames_form(doc, title, reading)


#: The forms, in the order they are looked for: (the keys that select it, its parser).  Each parser
#: here (and in DAMPING and LOADS) takes, last, the :class:`~vibcli.io.literals.Reading` that
#: :func:`build` made for the document: how its values are read, where notes and files read go.
FORMS: tuple[tuple[tuple[str, ...], Callable[[Doc, str, Reading], System]], ...] = (
    (("nodes",), _structure),
    (("bodies",), _bodies),
    (("chain",), _chain),
    (("masses", "inertias"), _network),
    (("dofs", "mass_matrix", "stiffness_matrix", "flexibility_matrix"), _matrix),
)
#: What C is (at most one; ``dampers`` are elements of the network form) and the loads.
DAMPING: dict[str, Callable[[Doc, Reading], Any]] = {"damping": _damping, "damping_matrix": _damping_matrix}
#: Each takes the document and the folder table files are relative to (None: the current one).
LOADS: tuple[Callable[[Doc, str | None, Reading], list], ...] = (_forces, _base)
#: Sections read by the forms themselves.
EXTRAS = ("name", "description", "reference", "initial", "dampers")

TOP_KEYS = (*EXTRAS[:2], "masses", "inertias", "springs", "shafts", "dofs", "mass_matrix",
            "stiffness_matrix", "flexibility_matrix", "chain", "bodies", "reference", "initial", "dampers",
            *DAMPING, "forces", "base", "units", "gravity", *frame_keys.TOP_KEYS)


def _text(doc: Doc, key: str) -> str:
    value = doc.get(key, "")
    if not isinstance(value, (str, int, float)) or isinstance(value, bool):
        raise SchemaError((key,), f"must be text, got {type_name(value)}")
    return str(value)


def _output_units(doc: Doc) -> str:
    """``units: {system: SI | US}``: the unit system of the output (values in the file take units of
    their own)."""
    if "units" not in doc:
        return "SI"
    block = check_keys(doc["units"], ("units",), ("system",), "units")
    system = block.get("system", "SI")
    if isinstance(system, str) and system.upper() in ("SI", "US"):
        return system.upper()  # us, Us and US are the one system
    raise SchemaError(("units", "system"), f"must be SI or US, got {shown(system)}")


def system_kind(doc: Doc) -> str:
    """How the keys of the document read units (:func:`vibcli.io.units.dimension_of`)."""
    if "bodies" in doc or "nodes" in doc:
        return "bodies"
    chain = doc.get("chain")
    if "inertias" in doc or (isinstance(chain, dict) and chain.get("kind") == "torsional"):
        return "torsional"
    return "matrix" if "dofs" in doc or "mass_matrix" in doc else "translational"


def build(doc: Any, source: str, directory: str | None = None) -> System:
    """The System a parsed document describes (SchemaError or ModelError naming the key); load
    tables are read relative to ``directory`` (None: the current directory).

    One :class:`~vibcli.io.literals.Reading` of the document's kind goes down every parser: the
    notes on how values were read become the System's warnings, the tables it read its sources.
    """
    reading = Reading.recording(system_kind(doc) if isinstance(doc, dict) else "translational")
    system = _build(doc, source, directory, reading)
    notes, sources = reading.notes or [], reading.sources or []
    if notes or sources:
        import dataclasses

        warnings = tuple(f"{dotted(path)}: {message}" for path, message in notes)
        system = dataclasses.replace(system, warnings=(*warnings, *system.warnings),
                                     sources=(*system.sources, *sources))
    return system


def _build(doc: Any, source: str, directory: str | None, reading: Reading) -> System:
    if doc is None:
        raise SchemaError((), "the file is empty; expected a mapping with 'masses' and 'springs'")
    if not isinstance(doc, dict):
        raise SchemaError((), f"the top level must be a mapping (name, masses, springs, ...), got "
                          f"{type_name(doc) if isinstance(doc, (dict, list)) else 'a single value'}")
    check_keys(doc, (), TOP_KEYS, "the top level")
    title = _text(doc, "name") or source
    description = _text(doc, "description")
    if "masses" in doc and "inertias" in doc:
        raise SchemaError(("inertias",), "give 'masses' or 'inertias', not both")
    frame_keys.refuse_structure_keys(doc)
    for keys, parse in FORMS:
        if any(k in doc for k in keys):
            system = parse(doc, title, reading)
            break
    else:
        raise SchemaError((), "no system: give 'masses' and 'springs', 'inertias' and 'shafts', 'bodies' "
                          "and 'springs', 'nodes' and 'beams', or 'dofs', 'mass_matrix' and "
                          "'stiffness_matrix'")
    output_units = _output_units(doc)
    if output_units != "SI" and system.units.kind not in ("translational", "torsional"):
        raise SchemaError(("units", "system"), f"US output is for translational and torsional systems "
                          f"(masses and springs, inertias and shafts); this one is {system.units.kind}")
    system = _with_extras(system, doc, description, output_units, reading)
    damping = None
    for key, parse_damping in DAMPING.items():
        if key in doc:
            given = parse_damping(doc, reading)
            if damping is not None or system.damping is not None:
                first = "dampers" if system.damping is not None else "damping"
                raise SchemaError((key,), f"give one of 'dampers', 'damping' or 'damping_matrix', not "
                                  f"{first} and {key}: each says what the damping matrix is")
            damping = given
    loads = [load for parse_loads in LOADS for load in parse_loads(doc, directory, reading)]
    if damping is None and not loads:
        return system
    return with_loads_and_damping(system, damping=damping, loads=loads)


def _with_extras(system: System, doc: Doc, description: str, output_units: str, reading: Reading) -> System:
    """The system with its description, output units and gravity."""
    changes: dict[str, Any] = {}
    if description or output_units != "SI":
        changes.update(description=description, output_units=output_units)
    if "gravity" in doc:
        changes["gravity"] = _gravity(doc["gravity"], system, reading)
    if not changes:
        return system
    import dataclasses

    return dataclasses.replace(system, **changes)


def _gravity(value: Any, system: System, reading: Reading) -> tuple[float, ...]:
    """``gravity`` (:func:`vibcli.io.sections.gravity`), refused where nothing carries weight."""
    path = ("gravity",)
    if system.units.kind in ("torsional", "matrix"):
        why = "a torsional system carries no weight" if system.units.kind == "torsional" else \
            "the matrix form does not say which coordinates translate"
        raise SchemaError(path, f"{why}: gravity has nothing to load; give its weights as forces")
    if system.gravity is not None:  # read by the form (bodies on pivots: gravity's stiffness)
        return system.gravity
    geometry = system.geometry
    return sections.gravity(value, geometry is not None, geometry is not None and geometry.planar, reading)
