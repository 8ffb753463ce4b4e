"""Values with units in system files: exact conversion, the dimension of each key, symbols against
units, errors, and pint only for files that use a unit.

Independent sources: the exact definitions of the units (NIST SP 811: 1 lb = 0.45359237 kg,
1 in = 0.0254 m, standard gravity 9.80665 m/s², all exact), closed forms of one-DOF systems, and
the examples themselves (the same file with every value in other units gives the same numbers).
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from fractions import Fraction

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

import vibcli
from vibcli.errors import InputError
from vibcli.io.safe_yaml import parse_yaml
from vibcli.io.schema import system_kind
from vibcli.io.units import dimension_of
from vibcli.io.values import quantity

LB = Fraction("0.45359237")        # kg, exact by definition
INCH = Fraction("0.0254")          # m, exact
G0 = Fraction("9.80665")           # m/s², exact
LBF = LB * G0                      # N


def one_dof(mass: str, k: str, extra: str = "") -> str:
    return f"masses: {{m1: {mass}}}\nsprings: {{s: {{between: [ground, m1], k: {k}}}}}\n{extra}"


def error(text: str) -> str:
    with pytest.raises(InputError) as e:
        vibcli.loads(text, "sys.yaml")
    message = str(e.value)
    assert "\n" not in message
    return message


# -- exact conversion -----------------------------------------------------------------------------------

@pytest.mark.parametrize("text, path, exact", [
    ("18 kN/m", ("springs", "s", "k"), Fraction(18000)),
    ("100 lbf/in", ("springs", "s", "k"), 100 * LBF / INCH),
    ("1 lbf/in", ("springs", "s", "k"), LBF / INCH),
    ("20 lb", ("masses", "m1"), 20 * LB),
    ("810 kg*m^2", ("inertias", "d"), Fraction(810)),
    ("810 kg m^2", ("inertias", "d"), Fraction(810)),
    ("2 N*s/m", ("dampers", "c1", "c"), Fraction(2)),
    ("1 lbf*s/in", ("dampers", "c1", "c"), LBF / INCH),
    ("-1.5 m", ("bodies", "b", "position", 0), Fraction(-3, 2)),
    ("12 in", ("bodies", "b", "position", 1), 12 * INCH),
    ("250 mm", ("springs", "s", "at", 0), Fraction(1, 4)),
    ("1/3 m", ("springs", "s", "at", 0), Fraction(1, 3)),
    ("1 t", ("masses", "m1"), Fraction(1000)),
    ("500 g", ("masses", "m1"), Fraction(1, 2)),                      # g is the gram in a mass
    ("0.5 g", ("base", "acceleration", "step"), Fraction(1, 2) * G0),   # and gravity in an acceleration
    ("1 g", ("base", "acceleration", "scale"), G0),
    ("20 ms", ("forces", "f", "pulse", "duration"), Fraction(1, 50)),
    ("2 kN*s", ("forces", "f", "impulse"), Fraction(2000)),
])
def test_values_with_units_are_exact_si(text, path, exact):
    assert quantity(text, path, None) == (exact, False)


def test_one_lbf_per_inch_is_the_definitions_value():
    value, _ = quantity("1 lbf/in", ("springs", "s", "k"), None)
    assert value == Fraction(45359237, 10**8) * Fraction(980665, 10**5) / Fraction(254, 10**4)
    assert f"{float(value):.9f}" == "175.126835246"


def test_the_model_keeps_exact_fractions():
    s = vibcli.loads(one_dof("2 kg", "18 kN/m"))
    assert s.exact_stiffness_ratio is not None
    assert s.stiffness_matrix[0, 0] == 18000.0 and s.mass_matrix[0, 0] == 2.0


def test_rpm_and_hz_give_angular_frequencies():
    base = one_dof("1", "1", "forces: {f: {on: m1, amplitude: 5 lbf, frequency: %s}}\n")
    force = vibcli.loads(base % "1500 rpm").loads[0]
    assert force.omega == pytest.approx(1500 * 2 * math.pi / 60, rel=1e-15)
    assert force.amplitude == float(5 * LBF)
    assert vibcli.loads(base % "25 Hz").loads[0].omega == 2 * math.pi * 25
    assert vibcli.loads(base % "25").loads[0].omega == 2 * math.pi * 25         # a plain number: Hz
    assert vibcli.loads(base % "157 rad/s").loads[0].omega == 157.0


def test_torsional_keys_read_rotational_dimensions():
    text = ("inertias: {d: 810 kg m^2}\nshafts: {s: {between: [ground, d], k: 2 kN*m/rad}}\n"
            "forces: {t: {on: d, amplitude: 3 kN*m, frequency: 1 Hz}}\n")
    s = vibcli.loads(text)
    assert (s.mass_matrix[0, 0], s.stiffness_matrix[0, 0], s.loads[0].amplitude) == (810, 2000, 3000)
    assert "expected a torque (N·m), got '3 N' (a force)" in error(text.replace("3 kN*m", "3 N"))


@settings(max_examples=200, deadline=None)
@given(st.integers(-10**12, 10**12).filter(bool), st.integers(0, 6),
       st.sampled_from([("k", 3), ("M", 6), ("G", 9), ("c", -2), ("m", -3), ("u", -6), ("µ", -6), ("n", -9),
                        ("", 0)]))
def test_a_prefixed_unit_converts_to_the_exact_scaled_value(mantissa, places, prefix):
    symbol, power = prefix
    digits = str(abs(mantissa)).rjust(places + 1, "0")
    literal = digits[:-places] + "." + digits[-places:] if places else digits
    literal = ("-" if mantissa < 0 else "") + literal
    value, _ = quantity(f"{literal} {symbol}m", ("bodies", "b", "position", 0), None)
    assert value == Fraction(mantissa, 10**places) * Fraction(10) ** power


@pytest.mark.parametrize("mass, weight", [("100 kip/g", 100_000 * LBF), ("800 lbf/g", 800 * LBF),
                                          ("2 kN / g", Fraction(2000))])
def test_a_weight_over_g_in_a_mass_key_is_a_mass_with_a_note(mass, weight, tmp_path, run):
    """In a mass, g after '/' is standard gravity (W/g, exact): 1 lbf/g is 1 lb = 0.45359237 kg."""
    s = vibcli.loads(one_dof(mass, "1"), "sys.yaml")
    assert Fraction(s.mass_matrix[0, 0]) == Fraction(float(weight / G0))
    [note] = s.warnings
    assert note.startswith("sys.yaml:1: masses.m1: ") and "standard gravity (9.80665 m/s²)" in note
    path = tmp_path / "w.yaml"
    path.write_text(one_dof(mass, "1"))
    r = run("modes", str(path), "--format", "csv")
    assert r.exit_code == 0 and r.stderr.count("\n") == 1 and "standard gravity" in r.stderr, r.stderr


def test_a_gram_in_a_mass_stays_a_gram_without_a_note():
    s = vibcli.loads(one_dof("500 g", "1"))
    assert s.mass_matrix[0, 0] == 0.5 and not s.warnings
    assert vibcli.loads(one_dof("100 kip/g", "1")).mass_matrix[0, 0] == float(100_000 * LB)


@pytest.mark.parametrize("given", ["us", "Us", "si", "US", "SI"])
def test_the_output_unit_system_is_read_case_insensitively(given):
    s = vibcli.loads(one_dof("1", "1", f"units: {{system: {given}}}\n"))
    assert s.output_units == given.upper()


def test_the_article_of_a_dimension_is_english():
    assert "got '1 m/s^2' (an acceleration)" in error(one_dof("1 m/s^2", "1"))
    message = error("inertias: {d: 2 N}\nshafts: {s: {between: [ground, d], k: 1}}\n")
    assert "expected an inertia (kg·m²), got '2 N' (a force)" in message


# -- symbols and units ------------------------------------------------------------------------------------

def test_a_lone_symbol_is_the_symbol_in_its_own_dimension_and_a_unit_elsewhere():
    text = ("reference: {m: 1000 kg, k: 18 kN/m}\nbodies:\n  b: {mass: 0.5 m, position: [-1.5 m, 0]}\n"
            "springs:\n  s: {between: [ground, b], k: 2k, at: [-1.5 m, 0], direction: y}\n"
            "  t: {between: [ground, b], k: 0.1k, at: [-1.5 m, 0], direction: x}\n")
    s = vibcli.loads(text)
    assert s.mass_matrix[0, 0] == 500
    assert s.stiffness_matrix[1, 1] == 36000 and s.stiffness_matrix[0, 0] == 1800
    assert s.geometry.bodies[0].position[0] == -1.5
    assert "expected a number or a multiple of k (e.g. 2k), got '2 m' ('m' is the mass symbol)" in \
        error(one_dof("1", "2 m"))


def test_symbols_without_reference_warn_that_one_newton_per_metre_was_assumed(tmp_path, run):
    path = tmp_path / "s.yaml"
    path.write_text(one_dof("1 kg", "18k"))
    r = run("modes", str(path), "--format", "csv")
    assert r.exit_code == 0
    assert "k = 1 N/m were assumed" in r.stderr
    assert float(r.stdout.splitlines()[1].split(",")[1]) == pytest.approx(math.sqrt(18), rel=1e-15)


# -- errors ------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("text, message", [
    (one_dof("1", "2 kg"), "sys.yaml:2: springs.s.k: expected a stiffness (N/m), got '2 kg' (a mass)"),
    (one_dof("1 N", "1"), "sys.yaml:1: masses.m1: expected a mass (kg), got '1 N' (a force)"),
    (one_dof("1", "2 foo/m"),
     "sys.yaml:2: springs.s.k: 'foo/m' is not a unit pint knows ('foo' is not defined in the unit registry)"),
    (one_dof("1", "2 furlong/fortnight"),
     "sys.yaml:2: springs.s.k: expected a stiffness (N/m), got '2 furlong/fortnight' (a velocity)"),
    (one_dof("1", "2 kg**"), "sys.yaml:2: springs.s.k: 'kg**' is not a unit pint knows ("),
    (one_dof("1", "1", "forces: {f: {on: m1, amplitude: 1, frequency_hz: 25 Hz}}\n"),
     "sys.yaml:3: forces.f.frequency_hz: 'frequency_hz' takes a plain number (its unit, Hz, is in its name), "
     "got '25 Hz'; give 'frequency' for a value with a unit (frequency: 1500 rpm)"),
    (one_dof("1", "1", "forces: {f: {on: m1, amplitude: 1, frequency: 3 m}}\n"),
     "sys.yaml:3: forces.f.frequency: expected a frequency (rad/s), got '3 m' (a length)"),
    (one_dof("1", "1", "damping: {ratio: 5 percent}\n"),
     "sys.yaml:3: damping.ratio: expected a plain number (this key takes no unit), got '5 percent'"),
    ("dofs: [x]\nmass_matrix: [[2 kg]]\nstiffness_matrix: [[1]]\n",
     "sys.yaml:2: mass_matrix.0.0: expected a plain number (this key takes no unit), got '2 kg'"),
])
def test_unit_errors_are_one_line_naming_the_key(text, message):
    assert error(text).startswith(message)


def test_files_without_units_never_import_pint(examples):
    code = ("import sys; from vibcli.cli import main; "
            f"main(['modes', {str(examples / 'two_dof.yaml')!r}, '--format', 'csv'], standalone_mode=False); "
            "print('LOADED', sorted(m for m in sys.modules if m.split('.')[0] == 'pint'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().endswith("LOADED []")


# -- every example in other units gives the same numbers -----------------------------------------------

#: A unit for each dimension and how a value in SI is written in it, exactly.
_WRITE = {
    "mass": "{}*1000 g", "inertia": "{} kg m^2", "stiffness": "{}/1000 kN/m",
    "rotational stiffness": "{} N*m/rad", "damping": "{}/1000 kN*s/m", "rotational damping": "{} N*m*s/rad",
    "length": "{}*1000 mm", "angle": "{} rad", "force": "{}/1000 kN", "torque": "{} N*m",
    "time": "{}*1000 ms", "velocity": "{}*100 cm/s",
    "angular velocity": "{} rad/s", "acceleration": "{} m/s^2",
}
_FREQUENCY = {"frequency_hz": "{} Hz", "omega_rad_s": "{} rad/s"}


def _with_units(node, path, kind, count):
    """The document with every number the table gives a dimension written with a unit."""
    if isinstance(node, dict):
        out = {}
        for key, value in node.items():
            if key in _FREQUENCY and isinstance(value, (int, float)) and not isinstance(value, bool):
                out["frequency"] = _FREQUENCY[key].format(value)
                count.append(key)
            else:
                out[key] = _with_units(value, (*path, key), kind, count)
        return out
    if isinstance(node, list):
        return [_with_units(v, (*path, i), kind, count) for i, v in enumerate(node)]
    if isinstance(node, (int, float)) and not isinstance(node, bool):
        dim = dimension_of(path, kind)
        if dim is not None:
            base = dim.name.split(" × ")[0].split(" per ")[0]
            if base == dim.name and base in _WRITE:
                count.append(path)
                return _WRITE[base].format(node)
    return node


def _json(run, *args):
    r = run(*args, "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    data.pop("source", None)
    return data


@pytest.mark.parametrize("example", sorted(p.name for p in __import__("pathlib").Path(
    __file__).resolve().parents[2].joinpath("examples").glob("*.yaml")))
def test_every_example_with_units_gives_the_same_numbers(examples, run, tmp_path, example):
    doc = parse_yaml((examples / example).read_text(), example).data  # as vib reads it ("on" is a key)
    count: list = []
    rewritten = _with_units(doc, (), system_kind(doc), count)
    for table in examples.glob("*.csv"):
        shutil.copy(table, tmp_path)
    path = tmp_path / example
    path.write_text(yaml.safe_dump(rewritten, allow_unicode=True, sort_keys=False))
    # the matrix form (dofs) takes plain numbers; us_press.yaml has units already
    assert count or "dofs" in doc or example == "us_press.yaml"
    nonlinear = example.startswith("duffing") or example in ("friction_damper.yaml", "large_pendulum.yaml")
    for command in ("check",) if nonlinear else ("check", "modes"):  # no modes: their check and response
        assert _json(run, command, str(path)) == _json(run, command, str(examples / example)), command
    if nonlinear:  # the cubic stiffness, the friction force, the pendulum with units: the same samples
        x0 = "bob.rz=2" if example == "large_pendulum.yaml" else "m=0.1"
        grid = ("--x", x0, "--t-end", "0.1", "--dt", "0.01", "--format", "json")
        given = run("response", str(examples / example), *grid).stdout
        assert run("response", str(path), *grid).stdout == given


# -- US coursework problems against closed forms ------------------------------------------------------------

def test_a_100_lb_weight_on_a_500_lbf_per_inch_spring(run, tmp_path):
    """W = 100 lbf on k = 500 lbf/in: ωn = √(k g / W), with g = 386.09 in/s² (Thomson, ex. 2.1-1 style),
    and the static deflection W/k = 0.2 in."""
    g_in = G0 / INCH                                  # 386.0885826… in/s²
    omega = math.sqrt(500 * float(g_in) / 100)        # rad/s, from lbf and in only
    path = tmp_path / "w.yaml"
    path.write_text(one_dof("100 lb", "500 lbf/in", "forces: {w: {on: m1, step: 100 lbf}}\n"))
    modes = _json(run, "modes", str(path))
    assert modes["modes"][0]["omega_rad_s"] == pytest.approx(omega, rel=1e-14)
    assert omega == pytest.approx(43.94, abs=0.005)   # the published 43.9 rad/s (7.0 Hz)
    static = _json(run, "static", str(path))
    assert static["displacement"][0] == pytest.approx(float(Fraction(1, 5) * INCH), rel=1e-14)
    static = _json(run, "static", str(path), "--units", "US")
    assert static["units"] == {"force": "lbf", "displacement": "in", "system": "US"}
    assert static["displacement"][0] == pytest.approx(0.2, rel=1e-14)
    assert static["force"][0] == pytest.approx(100, rel=1e-14)


def _best_time(text: str) -> float:
    import gc
    import time

    best, enabled = math.inf, gc.isenabled()
    gc.disable()
    try:
        for _ in range(3):
            start = time.perf_counter()
            try:
                quantity(text, ("springs", "s", "k"), "k")
            except vibcli.errors.VibError:
                pass
            except Exception as e:  # a SchemaError (the loader adds the file)
                assert type(e).__name__ == "SchemaError"
            best = min(best, time.perf_counter() - start)
    finally:
        if enabled:
            gc.enable()
    return best


@pytest.mark.parametrize("make", [lambda n: "1*" * n + "1 kN/m", lambda n: "1 " + "k" * n,
                                  lambda n: "1" * n + " kN/m", lambda n: "2 kN/" + "(" * n])
def test_values_with_units_are_read_in_linear_time(make):
    quantity("1 kN/m", ("springs", "s", "k"), "k")  # the registry, once
    small, large = _best_time(make(4000)), _best_time(make(40000))
    assert large < 40 * small + 0.05, (small, large)


@pytest.mark.parametrize("unit, message", [
    ("N/m**9**9**9", "a power of a power; write one exponent"),   # 9^(9^9): minutes inside pint
    ("N/m^9^9^9", "a power of a power; write one exponent"),
    ("N/m**(9**9**9)", "the exponent of a unit must be a number"),
    ("N/m**999999999", "the exponent 999999999 is too large (at most 12"),
    ("N/m⁹⁹⁹⁹⁹⁹⁹⁹⁹", "the exponent 999999999 is too large (at most 12"),
    ("N/" + "(" * 30 + "m**2" + ")**2" * 30, "exponents multiply through parentheses to 16 (at most 12)"),
    ("N/(10**12)**12", "exponents multiply through parentheses to 144 (at most 12)"),
])
def test_a_unit_with_a_huge_exponent_fails_fast_in_one_line(unit, message, tmp_path):
    """pint computes exponents as exact integers: a power tower must be refused before it sees it."""
    import time

    path = tmp_path / "tower.yaml"
    path.write_text(one_dof("1", f"'1 {unit}'"), encoding="utf-8")
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "vibcli", "modes", str(path)], capture_output=True,
                          text=True, timeout=60)
    elapsed = time.perf_counter() - start
    assert elapsed < 10, elapsed  # the import of pint is ~1 s; the tower took > 150 s
    assert done.returncode == 1 and done.stdout == "", done
    assert done.stderr.count("\n") == 1, done.stderr
    assert done.stderr.startswith(f"Error: {path}:2: springs.s.k: "), done.stderr
    assert message in done.stderr, done.stderr


@pytest.mark.parametrize("unit, exact", [
    ("N*m**(1/2)/m**(3/2)", Fraction(1)), ("N*m²/m³", Fraction(1)), ("N/((m**(1/2))**2)", Fraction(1)),
    ("kN/mm", Fraction(10**6)), ("N*m**11/m**12", Fraction(1)),
])
def test_units_with_small_exponents_still_convert(unit, exact):
    assert quantity(f"1 {unit}", ("springs", "s", "k"), "k")[0] == exact


def test_two_equal_weights_on_two_springs_in_lbf_and_in(run, tmp_path):
    """Ground–k–m–k–m with W = 100 lbf each and k = 500 lbf/in: ω² = (3 ∓ √5)/2 · k g/W."""
    path = tmp_path / "two.yaml"
    path.write_text("masses: {m1: 100 lb, m2: 100 lb}\nsprings:\n"
                    "  k1: {between: [ground, m1], k: 500 lbf/in}\n"
                    "  k2: {between: [m1, m2], k: 500 lbf/in}\n")
    g_in = float(G0 / INCH)
    expected = [math.sqrt((3 - math.sqrt(5)) / 2 * 500 * g_in / 100),
                math.sqrt((3 + math.sqrt(5)) / 2 * 500 * g_in / 100)]
    omega = [mode["omega_rad_s"] for mode in _json(run, "modes", str(path))["modes"]]
    assert omega == pytest.approx(expected, rel=1e-14)


def test_a_disc_on_a_shaft_in_lb_in2_and_lbf_in_per_rad(run, tmp_path):
    """A disc of weight 50 lbf and 12 in diameter, J = (W/g)·r²/2 = 900 lb·in² of mass, on a shaft of
    1000 lbf·in/rad: ωn = √(k g / (W r²/2))."""
    path = tmp_path / "disc.yaml"
    path.write_text("inertias: {d: 900 lb*in^2}\nshafts: {s: {between: [ground, d], k: 1000 lbf*in/rad}}\n")
    expected = math.sqrt(1000 * float(G0 / INCH) / (50 * 6**2 / 2))
    assert _json(run, "modes", str(path))["modes"][0]["omega_rad_s"] == pytest.approx(expected, rel=1e-14)
    assert expected == pytest.approx(20.71, abs=0.005)


def test_a_force_on_a_rotation_of_a_body_is_a_torque():
    text = ("bodies: {car: {mass: 1000 kg, inertia: 810 kg m^2, dofs: [y, rz]}}\n"
            "springs: {s: {between: [ground, car], k: 18 kN/m, at: [1 m, 0], direction: y}}\n"
            "forces:\n  t: {on: car.rz, amplitude: 2 kN*m, frequency: 1 Hz}\n"
            "  f: {on: car.y, step: 3 kN}\n")
    torque, force = vibcli.loads(text).loads
    assert (torque.amplitude, force.signal.amplitude) == (2000, 3000)
    assert "forces.t.amplitude: expected a torque (N·m), got '2 kN' (a force)" in \
        error(text.replace("2 kN*m", "2 kN"))
