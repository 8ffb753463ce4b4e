"""Extreme numbers in the system file and the options: a correct answer, or one line naming the key
(exit 1, or 2 for an option), never an internal error (exit 70) nor inf or nan printed.

The cases came from substituting ±1e308, 1e300, 1e200, 1e155, 1e-154, 1e-200, 1e-300, 1e-310 and
5e-324 into every numeric key of a few systems and running every command on them.
"""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

NOT_FINITE = re.compile(r"\b(inf|nan|Infinity|NaN)\b")


def ok(result) -> str:
    assert result.exit_code == 0, result.stderr
    assert not NOT_FINITE.search(result.stdout), result.stdout[:500]
    return result.stdout


def check_json(vib, text: str) -> dict:
    data = json.loads(ok(vib("check", "-", "--format", "json", input=text)))
    for key in ("name", "source"):
        data.pop(key)
    return data


# -- directions of any length ------------------------------------------------------------------

BODY = "bodies: {b: {mass: 2, position: [0, 0]}}\n"
SPRINGS = ("springs: {s: {between: [ground, b], k: 3, at: [0.5, 0], direction: DIRECTION},\n"
           "          t: {between: [ground, b], k: 1, at: [0, 0], direction: x}}\n")


@pytest.mark.parametrize("direction", ["[0, 1e200]", "[0, 1e-320]", "[0, 5e-324]", "[0, 1.7e308]",
                                       "[1e-310, 1e-310]", "[1e300, 1e300]"])
def test_spring_direction_is_scaled_before_its_length(vib, direction):
    """|d|² of [0, 1e200] overflowed (exit 70) and of [0, 1e-320] was 0 (a division by zero): a
    direction is scaled by its largest component first, so any non-zero one is valid."""
    unit = "[0, 1]" if direction.startswith("[0") else "[1, 1]"
    assert check_json(vib, BODY + SPRINGS.replace("DIRECTION", direction)) == \
        check_json(vib, BODY + SPRINGS.replace("DIRECTION", unit))


def test_spring_from_to_1e300_apart_is_the_spring_along_them(vib):
    """The line from [0, -1e300] to [0, 1e300] is y: |to − from|² = 4e600 overflowed (exit 70)."""
    far = BODY + ("springs: {s: {between: [ground, b], k: 3, from: [0, -1e300], to: [0, 1e300]},\n"
                  "          t: {between: [ground, b], k: 1, at: [0, 0], direction: x}}\n")
    modes = json.loads(ok(vib("modes", "-", "--format", "json", input=far)))
    assert [m["omega_rad_s"] for m in modes["modes"]] == pytest.approx([math.sqrt(1 / 2), math.sqrt(3 / 2)],
                                                                       rel=1e-15)


FORCE = ("springs: {s: {between: [ground, b], k: 3, at: [0, 0], direction: y},\n"
         "          t: {between: [ground, b], k: 1, at: [0, 0], direction: x}}\n"
         "forces: {f: {on: b, direction: DIRECTION, step: 6}}\n")


@pytest.mark.parametrize("direction", ["[0, 1e200]", "[0, 1e-200]", "[0, 1e-320]"])
def test_force_direction_is_scaled_before_its_length(vib, direction):
    """A force along [0, 1e200] overflowed (exit 70) and along [0, 1e-200] divided by zero."""
    text = BODY + FORCE.replace("DIRECTION", direction)
    static = json.loads(ok(vib("static", "-", "--format", "json", input=text)))
    assert static["displacement"] == [0.0, 2.0]  # 6 N along y on 3 N/m, exactly


# -- tables with a near-step ---------------------------------------------------------------------

ONE = "masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 4}}\n"  # ω = 2 rad/s


def with_table(tmp_path, rows: str, system: str = ONE, on: str = "m") -> str:
    """A system file (path) whose force on ``on`` is the table of ``rows`` (t,F lines)."""
    (tmp_path / "load.csv").write_text("t,F\n" + rows)
    path = tmp_path / "system.yaml"
    path.write_text(system + f"forces: {{f: {{on: {on}, table: load.csv}}}}\n")
    return str(path)


def samples(result) -> np.ndarray:
    return np.loadtxt(ok(result).splitlines()[1:], delimiter=",", ndmin=2)


def test_table_stepping_1e10_newtons_in_1e_300_seconds_is_the_step_response(vib, tmp_path):
    """Its slope, 1e10/1e-300, overflows: the march took s·τ²φ₂ = inf·0 (refused as "not finite").
    The ramp's rise over τ multiplies τφ₂ instead: the response is F/k·(1 − cos ωt) to rounding.
    (The row at 10 s holds the step through t_end: a table is 0 after its last row.)"""
    path = with_table(tmp_path, "0,0\n1e-300,1e10\n10,1e10\n")
    x = samples(vib("response", path, "--t-end", "3", "--samples", "31"))
    t = x[:, 0]
    np.testing.assert_allclose(x[:, 1], 1e10 / 4 * (1 - np.cos(2 * t)), rtol=1e-13, atol=1e-3)


def test_damped_table_near_step_equals_the_step(vib, tmp_path):
    damped = ONE + "damping: {ratio: 0.1}\n"
    near = samples(vib("response", with_table(tmp_path, "0,0\n1e-310,3\n10,3\n", damped), "--t-end", "5",
                       "--samples", "26", "--velocity"))
    step = tmp_path / "step.yaml"
    step.write_text(damped + "forces: {f: {on: m, step: 3}}\n")
    exact = samples(vib("response", str(step), "--t-end", "5", "--samples", "26", "--velocity"))
    np.testing.assert_allclose(near, exact, rtol=1e-14, atol=1e-15)


DEFECTIVE = ("dofs: [a, b]\nmass_matrix: [[1, 0], [0, 1]]\nstiffness_matrix: [[1, 0], [0, 4]]\n"
             "damping_matrix: [[1.9799556562322875, 0.3], [0.3, 0.5]]\n")  # a double real root


def test_table_near_step_on_defective_modes_equals_the_step(vib, tmp_path):
    """The matrix-exponential path (defective damped modes): the ramp per its rise over τ."""
    near = samples(vib("response", with_table(tmp_path, "0,0\n1e-310,2\n10,2\n", DEFECTIVE, "a"),
                       "--t-end", "4", "--samples", "9"))
    step = tmp_path / "step.yaml"
    step.write_text(DEFECTIVE + "forces: {f: {on: a, step: 2}}\n")
    exact = samples(vib("response", str(step), "--t-end", "4", "--samples", "9"))
    np.testing.assert_allclose(near, exact, rtol=1e-12, atol=1e-14)


def test_base_acceleration_near_step_is_the_step(vib, tmp_path):
    """Support acceleration a = A for t > 1e-310 s: u = −A/ω²·(1 − cos ωt) relative to the ground."""
    (tmp_path / "record.csv").write_text("t,a\n0,0\n1e-310,5\n10,5\n")
    path = tmp_path / "base.yaml"
    path.write_text(ONE + "base: {acceleration: {table: record.csv}}\n")
    x = samples(vib("response", str(path), "--relative", "--t-end", "3", "--samples", "13"))
    np.testing.assert_allclose(x[:, 1], -5 / 4 * (1 - np.cos(2 * x[:, 0])), rtol=1e-13, atol=1e-15)
    absolute = samples(vib("response", str(path), "--t-end", "3", "--samples", "13"))
    np.testing.assert_allclose(absolute[:, 1], x[:, 1] + 5 * x[:, 0] ** 2 / 2, rtol=1e-13, atol=1e-15)


TINY = "0,0\n1e-310,1\n10,1\n"  # a step, held through every t_end here (0 after the last row)


@pytest.mark.parametrize("command", ["response", "spectrum"])
def test_default_grid_of_a_table_step_of_1e_310_seconds_names_the_rows(assert_one_line_error, vib, tmp_path,
                                                                       command):
    """The default grid samples the loads' finest time scale: 126 s / 1e-310 s overflowed the count
    (exit 70); it is refused naming the table's rows, and --t-end with --dt or --samples compute it."""
    path = with_table(tmp_path, TINY)
    assert_one_line_error(vib(command, path), 2, "'--t-end'", "forces.f (table load.csv: its rows at t = 0 "
                          "and 1e-310 s)", "more than 1e308 samples")


def test_default_grid_of_rows_5e_324_seconds_apart_is_refused(assert_one_line_error, vib, tmp_path):
    """The default step, a short decimal of the rows' spacing, divided by 10^-326 = 0 (exit 70)."""
    path = with_table(tmp_path, "0,0\n5e-324,1\n10,1\n")
    assert_one_line_error(vib("response", path), 2, "'--t-end'", "its rows at t = 0 and 4.94066e-324 s",
                          "more than 1e308 samples")


def test_table_step_of_1e_310_seconds_with_a_grid_is_the_step_response(vib, tmp_path):
    x = samples(vib("response", with_table(tmp_path, TINY), "--t-end", "3", "--samples", "7"))
    np.testing.assert_allclose(x[:, 1], (1 - np.cos(2 * x[:, 0])) / 4, rtol=1e-14, atol=1e-16)


def test_report_and_animation_of_a_table_step_of_1e_310_seconds(vib, tmp_path):
    """vib report (which has no grid option) draws the default duration at 20,000 samples; vib
    animate --response said "response overflows: reduce the initial conditions"."""
    path = with_table(tmp_path, TINY)
    assert "2 figures" in ok(vib("report", path, "-o", str(tmp_path / "r.html")))
    assert "200 frames" in ok(vib("animate", path, "--response", "-o", str(tmp_path / "a.svg")))


def test_an_overflowing_load_is_named_as_the_cause(assert_one_line_error, vib, tmp_path):
    """"reduce the initial conditions" was said whatever overflowed; the system starts at rest (1e308 N
    on 0.25 N/m: x reaches 8e308 m)."""
    soft = "masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 0.25}}\n"
    path = with_table(tmp_path, "0,0\n1,1e308\n10,1e308\n", soft)
    for command in (("response", "--t-end", "4", "--samples", "5"), ("animate", "--response", "-o",
                                                                     str(tmp_path / "a.svg"))):
        assert_one_line_error(vib(command[0], path, *command[1:]), 1, "the response to the time-domain loads "
                              "overflows double precision from t =")


@pytest.mark.parametrize("cell, why", [("1_0", "(no '_' between digits)"), ("١٢", "(digits 0-9 only)"),
                                       ("３", "(digits 0-9 only)")])
def test_table_cell_python_reads_but_numpy_does_not_names_line_and_column(assert_one_line_error, vib,
                                                                         tmp_path, monkeypatch, cell, why):
    """float() reads '1_0' and other scripts' digits, numpy's reader does not: the rows were refused
    as "cannot read the rows as numbers", naming no row."""
    monkeypatch.chdir(tmp_path)
    with_table(tmp_path, f"0,0\n0.5,{cell}\n1,0\n")
    assert_one_line_error(vib("modes", "system.yaml"), 1, f"system.yaml:3: forces.f.table: load.csv:3: "
                          f"column 2 (F): '{cell}' is not a number {why}")
    (tmp_path / "record.csv").write_text(f"t,a\n0,0\n# a comment\n{cell},1\n")
    assert_one_line_error(vib("srs", "record.csv"), 1,
                          f"record.csv:4: column 1 (t): '{cell}' is not a number {why}")


# -- vib response --solution: why there is no printed closed form ---------------------------------

@pytest.mark.parametrize("loads, reason", [
    ("forces: {p: {on: m, pulse: {amplitude: 1, duration: 0.5, shape: half-sine}}}\n",
     "forces.p drives the undamped system at its natural frequency 6.28319 rad/s (1 Hz): a resonance"),
    ("forces: {p: {on: m, periodic: {shape: square, amplitude: 1, frequency_hz: 3}}}\n",
     "forces.p is a periodic wave"),
    ("forces: {p: {on: m, table: many.csv}}\n", "the loads have 14 breakpoints (a long table); it is printed "
                                                "for at most 11"),
    ("forces: {p: {on: m, table: near.csv}}\n",
     "forces.p rises by 1e+10 in 1e-300 s (from t = 0 s): its slope, which the printed form holds, is beyond "
     "double range"),
])
def test_solution_says_why_it_prints_no_closed_form(vib, tmp_path, loads, reason):
    """--solution said one note for every reason ("too many breakpoints, periodic waves, or a
    resonance"): for a resonant pulse, which was it?  (k = (2π)² N/m on 1 kg: ω = 2π rad/s, the
    half-sine of 0.5 s is sin(2πt).)"""
    (tmp_path / "many.csv").write_text("t,F\n" + "".join(f"{i / 10},{i % 3}\n" for i in range(15)))
    (tmp_path / "near.csv").write_text("t,F\n0,0\n1e-300,1e10\n")
    path = tmp_path / "system.yaml"
    path.write_text(f"masses: {{m: 1}}\nsprings: {{k: {{between: [ground, m], k: {4 * math.pi**2!r}}}}}\n"
                    + loads)
    table = ok(vib("response", str(path), "--solution"))
    assert f"No closed form printed: {reason}" in " ".join(table.split())
    note = json.loads(ok(vib("response", str(path), "--solution", "--format", "json")))["note"]
    assert reason in note


def test_solution_of_defective_modes_says_so(vib, tmp_path):
    path = tmp_path / "system.yaml"
    path.write_text(DEFECTIVE + "forces: {f: {on: a, step: 2}}\n")
    note = json.loads(ok(vib("response", str(path), "--solution", "--format", "json")))["note"]
    assert "the damped modes are defective" in note


# -- initial states near the top of double range ---------------------------------------------------

HUGE = ("masses: {a: 1, b: 1}\nsprings: {s: {between: [ground, a], k: 1}, t: {between: [a, b], k: 1}}\n"
        "initial: {displacement: {a: 1e308, b: -1e308}, velocity: {a: 1e308}}\n")


def test_free_response_near_double_range_is_computed(vib):
    """x(0) + Φ[(cos ωt − 1)q(0) + …] overflowed in its partial sums where x(t) itself (at most
    1.73e308) does not: the state is scaled by a power of two first.  Checked against the closed
    form x = Σ Aⱼ sin(ωⱼt + φⱼ) of the modes of [[2, −1], [−1, 1]]."""
    x = samples(vib("response", "-", "--t-end", "30", "--samples", "61", input=HUGE))
    w2, phi = np.linalg.eigh(np.array([[2.0, -1.0], [-1.0, 1.0]]))
    w = np.sqrt(w2)
    q0 = phi.T @ np.array([1.0, -1.0])  # in units of 1e308
    qd0 = phi.T @ np.array([1.0, 0.0])
    t = x[:, 0]
    exact = (np.cos(np.outer(t, w)) * q0 + np.sin(np.outer(t, w)) * qd0 / w) @ phi.T
    np.testing.assert_allclose(x[:, 1:] / 1e308, exact, rtol=0, atol=1e-14)


def test_spectrum_near_double_range_finds_the_modes(vib):
    """The FFT's sums of 1e308-sized samples overflowed: "No peaks found".  The samples are scaled
    by a power of two; the peaks are the closed form's amplitudes."""
    peaks = json.loads(ok(vib("spectrum", "-", "--format", "json", input=HUGE)))["peaks"]
    solution = json.loads(ok(vib("response", "-", "--solution", "--format", "json", input=HUGE)))
    assert len(peaks) == 4
    for p in peaks:
        mode = solution["modes"][p["mode"] - 1]
        amplitude = mode["amplitudes"][solution["dofs"].index(p["dof"])]
        assert p["amplitude"] == pytest.approx(abs(amplitude), rel=1e-4)  # the peak's refinement


# -- drawings ----------------------------------------------------------------------------------------

def test_animation_of_a_motion_of_1e_310_is_the_animation_of_1(vib, tmp_path):
    """The drawing's scale, 0.2/1e-310, overflowed (NaN pixels: exit 70): the motion is divided by
    its largest value first; the response is linear, so the drawing is that of a motion of 1."""
    base = ("masses: {m1: 1}\nsprings: {k1: {between: [ground, m1], k: 4}}\n"
            "dampers: {c1: {between: [ground, m1], c: 0.2}}\n"
            "base: {amplitude: AMPLITUDE, frequency_hz: 0.7}\n")
    drawn = []
    for amplitude in ("1e-310", "1"):
        out = tmp_path / f"{amplitude}.svg"
        ok(vib("animate", "-", "--response", "-o", str(out), input=base.replace("AMPLITUDE", amplitude)))
        drawn.append(out.read_bytes())
    assert drawn[0] == drawn[1]


# -- PSDs reaching far up, or of huge values -------------------------------------------------------

#: 1 kg on k = (2π·10)² N/m with ζ = 0.05: a 10 Hz oscillator.
OSCILLATOR = ("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 3947.8417604357433}}\n"
              "dampers: {c: {between: [ground, m], c: 6.283185307179586}}\n")


def oscillator_moments(top: float, g: float) -> dict:
    """m0, m2, m4 of the relative displacement and the absolute acceleration's variance of the
    oscillator under base acceleration of flat PSD g from 1 Hz to ``top``, by mpmath's quadrature."""
    import mpmath

    with mpmath.workdps(20):
        return _moments_mp(mpmath, top, g)


def _moments_mp(mpmath, top: float, g: float) -> dict:
    wn, zeta = 2 * mpmath.pi * 10, mpmath.mpf("0.05")

    def h(f):  # relative displacement per unit base acceleration, and the transmissibility
        w = 2 * mpmath.pi * f
        d = wn**2 - w**2 + 2j * zeta * wn * w
        return w, 1 / d, (wn**2 + 2j * zeta * wn * w) / d

    # in u = ln f (df = f du), where every integrand is smooth: cut at the resonance and by decades
    cuts = [mpmath.log(c) for c in (1, 9, 10, 11, 100)] + [k * mpmath.log(10) for k in range(5, 101, 5)
                                                             if k <= mpmath.log10(top)]
    out = {}
    terms = {"m0": lambda f: abs(h(f)[1]) ** 2, "m2": lambda f: (h(f)[0] * abs(h(f)[1])) ** 2,
             "m4": lambda f: (h(f)[0] ** 2 * abs(h(f)[1])) ** 2, "a2": lambda f: abs(h(f)[2]) ** 2}
    for name, term in terms.items():
        out[name] = float(g * mpmath.quad(lambda u, term=term: term(mpmath.exp(u)) * mpmath.exp(u), cuts))
    return out


def test_psd_up_to_1e100_hz_is_integrated(vib, tmp_path):
    """A PSD row at 1e100 Hz: ω⁴|U|² overflowed in the integrand, and the absolute acceleration
    r − ω²u, a difference of two nearly equal terms far above the mode, left rounding noise that the
    adaptive rule bisected without end (the intervals doubled each round: exit 70).  The moments are
    now squares of bounded products, the acceleration Z⁻¹(K + iωC)r, and decades are break points."""
    (tmp_path / "sd.yaml").write_text(OSCILLATOR)
    (tmp_path / "psd.csv").write_text("f_hz,psd\n1,1e-3\n1e100,1e-3\n")
    got = json.loads(ok(vib("random", str(tmp_path / "sd.yaml"), "--psd", str(tmp_path / "psd.csv"), "--base",
                            "--format", "json")))
    exact = oscillator_moments(1e100, 1e-3)
    for key in ("m0", "m2", "m4"):
        assert got[key][0] == pytest.approx(exact[key], rel=1e-7), key
    assert got["rms_acceleration"][0] ** 2 == pytest.approx(exact["a2"], rel=1e-7)


def test_psd_of_1e308_is_1e308_times_the_psd_of_1(vib, tmp_path):
    """The moments are linear in the PSD: 1e308 m²/s⁴/Hz (its integrand overflowed: exit 70)."""
    (tmp_path / "sd.yaml").write_text(OSCILLATOR)
    results = []
    for g in ("1e308", "1"):
        (tmp_path / "psd.csv").write_text(f"f_hz,psd\n1,{g}\n1.5,{g}\n")
        result = vib("random", str(tmp_path / "sd.yaml"), "--psd", str(tmp_path / "psd.csv"), "--base",
                     "--format", "json")
        results.append(json.loads(ok(result)))
    for key in ("m0", "m2", "m4"):
        assert results[0][key][0] == pytest.approx(1e308 * results[1][key][0], rel=1e-12)


@pytest.mark.parametrize("rows, fragment", [
    ("1,1e-3\n1e300,1e-3\n", "psd.csv: the row at f_hz = 1e+300 Hz is above 1e+150 Hz"),
    ("1,1e308\n100,1e308\n", "the relative acceleration's variance m4 is beyond double range"),
])
def test_psd_beyond_range_is_one_line_naming_it(assert_one_line_error, vib, tmp_path, rows, fragment):
    (tmp_path / "sd.yaml").write_text(OSCILLATOR)
    (tmp_path / "psd.csv").write_text("f_hz,psd\n" + rows)
    result = vib("random", str(tmp_path / "sd.yaml"), "--psd", str(tmp_path / "psd.csv"), "--base")
    assert_one_line_error(result, 1, fragment)


# -- values spanning beyond double range -------------------------------------------------------------

def test_characteristic_polynomial_beyond_double_range_is_not_printed(vib):
    """A body of 1e308 kg beside one of 5 kg: det(M/m) and the products of the λᵢ overflow; the
    equation printed nan(ω/ω₀)⁶ (or ±∞ coefficients); it is left out, saying why."""
    text = ("bodies: {car: {mass: 1e308, inertia: 810, position: [0, 0]},\n"
            "        box: {mass: 5, position: [2, 0.5]}}\n"
            "springs: {a: {between: [ground, car], k: 18000, at: [1, 0], direction: y},\n"
            "          b: {between: [ground, car], k: 22000, at: [-1.5, 0], direction: y},\n"
            "          c: {between: [ground, car], k: 5000, at: [0, 0], angle_deg: 10},\n"
            "          d: {between: [car, box], k: 500, from: [1, 0], to: [2, 0.5]},\n"
            "          e: {between: [ground, box], k: [100, 200], at: [2, 0.5]}}\n")
    table = ok(vib("modes", "-", input=text))
    assert "∞(ω/ω₀)" not in table
    assert "Characteristic polynomial not shown: its coefficients are beyond double range" in \
        " ".join(table.split())
    assert "100.0" in table.split("Kinetic energy")[1]  # φᵀMφ overflowed: nan% of each mode's energy
    # mass-normalized (in the last-DOF normalization the rigid mode's modal mass is 3e309: refused)
    data = json.loads(ok(vib("modes", "-", "--format", "json", "--normalize", "mass", input=text)))
    assert data["characteristic_polynomial"] is None
    assert all(abs(sum(m["kinetic_energy_fraction"]) - 1) < 1e-12 for m in data["modes"])


def test_modal_damping_of_a_1e308_mass(vib):
    """M symmetrized as (M + Mᵀ)/2 overflowed to inf for 1e308 kg: C was nan.  C = 2ζ√(km) here."""
    text = ("masses: {m1: 1e308}\nsprings: {k1: {between: [ground, m1], k: 4}}\ndamping: {ratio: 0.05}\n")
    c = json.loads(ok(vib("check", "-", "--format", "json", input=text)))["damping_matrix"]
    assert c[0][0] == pytest.approx(2 * 0.05 * 2 * 1e154, rel=1e-14)  # √(4 × 1e308) = 2e154


def test_closed_form_whose_coefficients_are_beyond_range_says_so(vib):
    """1e300 kg on Rayleigh damping under a Fourier series: the printed form read x1(t) = nan."""
    text = ("masses: {m1: 1e300}\nsprings: {k1: {between: [ground, m1], k: 4}}\n"
            "damping: {alpha: 0.1, beta: 0.01}\n"
            "forces: {f1: {on: m1, periodic: {series: [[1.0], [0.5, 0.2]], frequency_hz: 0.5}}}\n")
    note = json.loads(ok(vib("response", "-", "--solution", "--format", "json", input=text)))["note"]
    assert "its coefficients on t ≥ 0 s are beyond double range" in note


# -- the hand methods ----------------------------------------------------------------------------------

def test_hand_methods_on_a_mass_of_1e154(vib):
    """Rayleigh's xᵀMx of the static deflection (2.5e154 m on 1e154 kg) overflowed: nan, or a
    division by zero; the quotient is formed on x, K and M scaled by powers of two.  ω = √(4/1e154)."""
    data = json.loads(ok(vib("estimate", "-", "--format", "json",
                             input="masses: {m: 1e154}\nsprings: {k: {between: [ground, m], k: 4}}\n")))
    got = {e["method"]: e["estimate_rad_s"][0] for e in data["estimates"]}
    assert set(got) == {"dunkerley", "rayleigh", "holzer", "iteration", "jacobi"}
    for method, omega in got.items():
        assert omega == pytest.approx(2e-77, rel=1e-2 if method == "holzer" else 1e-14), method


def test_hand_methods_that_break_down_say_so_in_one_line(assert_one_line_error, vib):
    """A strut of 1e300 N/m beside springs of 1e4: K is singular to double precision (exit 70 from
    numpy's inverse, the LDLᵀ of inf, a root finder's NaN); each method is named with how it broke."""
    text = ("bodies: {car: {mass: 1000, inertia: 810, position: [0, 0]},\n"
            "        box: {mass: 5, position: [2, 0.5]}}\n"
            "springs: {a: {between: [ground, car], k: 18000, at: [1, 0], direction: y},\n"
            "          b: {between: [ground, car], k: 22000, at: [-1.5, 0], direction: y},\n"
            "          c: {between: [ground, car], k: 5000, at: [0, 0], direction: x},\n"
            "          d: {between: [car, box], k: 1e300, from: [1, 0], to: [2, 0.5]},\n"
            "          e: {between: [ground, box], k: [100, 200], at: [2, 0.5]}}\n")
    assert_one_line_error(vib("estimate", "-", input=text), 1, "no hand method applies: holzer: Holzer's "
                          "method needs a chain", "; the others break down in double precision (dunkerley: a "
                          "matrix singular to double precision, rayleigh: ", "rescale the units")
    assert_one_line_error(vib("estimate", "-", "--method", "iteration", input=text), 1,
                          "iteration breaks down in double precision")


# -- the static deflection -------------------------------------------------------------------------

def test_static_deflection_on_a_spring_of_1e_154(vib):
    """1 + 1e-154 rounds to 1: K of a chain on a 1e-154 N/m spring is singular to double precision
    (numpy's solve: exit 70).  It is not in fact: solved exactly on the values as given, x = F/k."""
    text = ("masses: {m1: 1, m2: 2}\nsprings: {k1: {between: [ground, m1], k: 1e-154}, "
            "k2: {between: [m1, m2], k: 1}}\nforces: {f: {on: m2, step: 4}}\n")
    x = json.loads(ok(vib("static", "-", "--format", "json", input=text)))["displacement"]
    assert x == [4e154, 4e154 + 4]  # the second is 4e154 in doubles: exactly, with the rounding of 4e154


def test_static_deflection_singular_to_double_precision_is_one_line(assert_one_line_error, vib):
    """Beyond 12 DOFs there is no exact form to solve: one line (it was numpy's LinAlgError)."""
    masses = ", ".join(f"m{i}: 1" for i in range(1, 14))
    springs = ", ".join(f"k{i + 1}: {{between: [m{i}, m{i + 1}], k: 1}}" for i in range(1, 13))
    text = (f"masses: {{{masses}}}\nsprings: {{k1: {{between: [ground, m1], k: 1e-154}}, {springs}}}\n"
            "forces: {f: {on: m13, step: 4}}\n")
    assert_one_line_error(vib("static", "-", input=text), 1, "the stiffness matrix is singular to double "
                          "precision (its diagonal runs from 1 to 2)", "rescale the units")


# -- figures and drawings near the top of double range ---------------------------------------------

def test_report_leaves_out_a_response_that_overflows(vib, tmp_path):
    """A step of 1e308 N on 0.25 N/m reaches 8e308 m: the figure's save raised (exit 70); the
    report is written without it, saying why."""
    path = tmp_path / "big.yaml"
    path.write_text("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 0.25}}\n"
                    "forces: {f: {on: m, step: 1e308}}\n")
    out = tmp_path / "r.html"
    assert "left out: 1" in ok(vib("report", str(path), "-o", str(out)))
    assert "The response figure: the response to the time-domain loads overflows double precision" in \
        out.read_text(encoding="utf-8")


def test_figure_of_values_near_1e308_is_one_line(assert_one_line_error, vib, tmp_path):
    """x up to 1.5e308 m is finite, but matplotlib's transforms overflow on it (exit 70)."""
    pytest.importorskip("matplotlib")
    path = tmp_path / "big.yaml"
    path.write_text("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 0.4}}\n"
                    "forces: {f: {on: m, step: 3e307}}\n")
    result = vib("response", str(path), "--plot", str(tmp_path / "x.png"), "-o", str(tmp_path / "x.csv"),
                 "--t-end", "10", "--samples", "50")
    assert_one_line_error(result, 1, "cannot be drawn: its values are beyond what the plotting library")
    assert not (tmp_path / "x.csv").exists()


def test_drawing_of_bodies_1e200_m_apart_is_one_line(assert_one_line_error, vib, tmp_path):
    text = ("bodies: {car: {mass: 1000, inertia: 810, position: [0, 0]},\n"
            "        box: {mass: 5, position: [1e200, 0.5]}}\n"
            "springs: {a: {between: [ground, car], k: 18000, at: [1, 0], direction: y},\n"
            "          b: {between: [ground, car], k: 22000, at: [-1.5, 0], direction: y},\n"
            "          c: {between: [ground, car], k: 5000, at: [0, 0], direction: x},\n"
            "          e: {between: [ground, box], k: [100, 200], at: [1e200, 0.5]}}\n")
    assert_one_line_error(vib("animate", "-", "-o", str(tmp_path / "a.svg"), input=text), 1,
                          "the drawing reaches beyond double range (its positions far apart): it cannot be "
                          "scaled to pixels")


def test_participation_of_a_total_mass_beyond_range_is_one_line(assert_one_line_error, vib):
    """Three masses of 1e308 kg: rᵀMr is inf; the table printed nan for every mode."""
    assert_one_line_error(vib("modes", "-", "--participation", input="chain: {n: 3, m: 1e308, k: 5}\n"), 1,
                          "the total mass rᵀMr moved by the ground is beyond double range")


# -- options at the edges of double range ------------------------------------------------------------

@pytest.mark.parametrize("option, value", [("--f-min", "5e-324"), ("--f-min", "1e-310"),
                                           ("--f-max", "1e-310")])
def test_srs_frequency_below_1e_150_hz_is_refused(assert_one_line_error, vib, examples, option, value):
    """An oscillator at 1e-310 Hz: its ω² underflows (nan in the spectrum, or a division by zero)."""
    result = vib("srs", str(examples / "half_sine.csv"), option, value, "--points", "5")
    assert_one_line_error(result, 2, f"'{option}'", "must be at least 1e-150 Hz")


def test_srs_of_an_oscillator_at_1e_100_hz_is_the_velocity_change(vib, examples):
    """Far below the pulse's frequencies an oscillator is left with the base's velocity change Δv =
    ∫a dt as its relative velocity: z = (Δv/ω_d)·e^(−ζωt)·sin(ω_d t), whose largest value makes the
    pseudo-velocity ω·z_max = Δv·exp(−ζ·atan(√(1−ζ²)/ζ)/√(1−ζ²)) (ζ = 0.05: 0.927 Δv)."""
    data = json.loads(ok(vib("srs", str(examples / "half_sine.csv"), "--f-min", "1e-100", "--f-max", "1e-90",
                             "--points", "2", "--format", "json")))
    text = (examples / "half_sine.csv").read_text().splitlines()
    rows = np.loadtxt([line for line in text if not line.startswith("#")][1:], delimiter=",")
    dv = float(np.trapezoid(rows[:, 1], rows[:, 0]))
    zeta = 0.05
    s = math.sqrt(1 - zeta**2)
    expected = dv * math.exp(-zeta * math.atan(s / zeta) / s)
    np.testing.assert_allclose(data["pseudo_velocity"], [expected, expected], rtol=1e-6)


@pytest.mark.parametrize("vary", [["--vary", "springs.k2.k=1e308..1", "--points", "3"],
                                  ["--vary", "springs.k2.k", "--values", "1,1e308"]])
def test_sweep_to_a_stiffness_of_1e308_is_refused(assert_one_line_error, vib, examples, vary):
    """ω² of 1e308 N/m on 1 kg is 2e308: eigh refused the matrices (exit 70)."""
    assert_one_line_error(vib("sweep", str(examples / "two_dof.yaml"), *vary), 2, "'--vary'",
                          "ω² (a stiffness over a mass) is beyond double range")


def test_sweep_notes_a_mode_below_the_rounding_level(vib, examples):
    """k2 = 1e307 beside k1 = 1: ω₁² ≈ 0.5 is far below the rounding of ω₂² ≈ 2e307 and was printed
    as 0 without a word."""
    out = ok(vib("sweep", str(examples / "two_dof.yaml"), "--vary", "springs.k2.k", "--values", "1,1e307"))
    assert "at 1 point(s) a mode's ω² is below the rounding level of the largest" in " ".join(out.split())


def test_tune_over_a_range_reaching_1e308_is_refused(assert_one_line_error, vib, examples):
    """ω₂ = inf at the range's far end steered the root finder to the near end: it printed k2 = 0.1
    as the stiffness giving ω₂ = 1e10 rad/s (ω₂ is 1.05 there)."""
    args = ("tune", str(examples / "two_dof.yaml"), "--target", "omega_2=1e10", "--vary")
    assert_one_line_error(vib(*args, "springs.k2.k=0.1..1e308"), 2, "'--vary'", "beyond double range")
    out = ok(vib(*args, "springs.k2.k=0.1..1e30"))
    assert "springs.k2.k = 5e+19" in out  # ω₂² = 2·k2/1 kg for k2 ≫ 1: k2 = 1e20/2


# -- records near the top of double range ---------------------------------------------------------------

def test_srs_of_a_record_of_1e300_is_1e300_times_that_of_1(vib, tmp_path):
    """The spectrum is linear in the record: ±1e308 printed nan, ±1e300 lost nothing but must stay so."""
    for name, a in (("big", "1e300"), ("one", "1")):
        (tmp_path / f"{name}.csv").write_text(f"t,a\n0,{a}\n1,-{a}\n2,0\n")
    big, one = (json.loads(ok(vib("srs", str(tmp_path / f"{n}.csv"), "--points", "3", "--format", "json")))
                for n in ("big", "one"))
    for key in ("absolute_acceleration", "relative_displacement", "pseudo_velocity"):
        np.testing.assert_allclose(big[key], np.array(one[key]) * 1e300, rtol=1e-14)


def test_srs_beyond_double_range_names_the_record(assert_one_line_error, vib, tmp_path, examples):
    (tmp_path / "rec.csv").write_text("t,a\n0,1e308\n1,-1e308\n2,0\n")
    assert_one_line_error(vib("srs", str(tmp_path / "rec.csv"), "--points", "3"), 1,
                          "rec.csv: the spectrum is beyond double range (the record reaches 1e+308")
    # the floor's spectrum: "Invalid value for '--a'" (no such option) said the floor overflowed
    assert_one_line_error(vib("srs", str(tmp_path / "rec.csv"), "--points", "3", "--system",
                              str(examples / "shear_frame.yaml"), "--dof", "1"), 1,
                          "rec.csv: the spectrum is beyond double range")


def test_srs_default_f_max_below_the_limit_says_so(assert_one_line_error, vib, tmp_path):
    (tmp_path / "rec.csv").write_text("t,a\n0,0\n1e300,1\n")
    assert_one_line_error(vib("srs", str(tmp_path / "rec.csv")), 2, "the default --f-max, a tenth of the "
                          "record's mean sampling rate, is 1e-301 Hz")


# -- response spectra near the top of double range -----------------------------------------------------

def _rsa(vib, examples, tmp_path, reference: str, spectrum: str) -> dict:
    model = tmp_path / "frame.yaml"
    model.write_text((examples / "shear_frame.yaml").read_text().replace("reference: {m: 10000.0, k: 2.0e7}",
                                                                         reference))
    return json.loads(ok(vib("rsa", str(model), "--spectrum", spectrum, "--format", "json")))


def test_rsa_of_a_frame_of_1e200_kg_is_1e200_times_that_of_1_kg(vib, examples, tmp_path):
    """Its storey forces are 1e200 N: their SRSS squared them (∞ printed); each combination now
    scales its column by a power of two first.  (ω is that of the frame of 1 kg on 2e3 N/m.)"""
    spectrum = str(examples / "design_spectrum.csv")
    big = _rsa(vib, examples, tmp_path, "reference: {m: 1.0e200, k: 2.0e203}", spectrum)
    one = _rsa(vib, examples, tmp_path, "reference: {m: 1.0, k: 2.0e3}", spectrum)
    assert big["combined"]["base_shear"] == pytest.approx(1e200 * one["combined"]["base_shear"], rel=1e-13)


def test_rsa_of_a_spectrum_of_1e300_is_1e300_times_that_of_1(vib, examples, tmp_path):
    results = []
    for sa in ("1e300", "1"):
        (tmp_path / "sp.csv").write_text(f"period_s,acceleration\n0,{sa}\n4,{sa}\n")
        results.append(_rsa(vib, examples, tmp_path, "reference: {m: 10000.0, k: 2.0e7}",
                            str(tmp_path / "sp.csv")))
    big, one = (r["combined"]["base_shear"] for r in results)
    assert big == pytest.approx(1e300 * one, rel=1e-13)


def test_rsa_of_a_spectrum_of_1e308_is_one_line(assert_one_line_error, vib, examples, tmp_path):
    """Its base shear is 4e312 N: a table of nan."""
    (tmp_path / "sp.csv").write_text("period_s,acceleration\n0,1e308\n4,1e308\n")
    result = vib("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(tmp_path / "sp.csv"))
    assert_one_line_error(result, 1, "sp.csv: the responses are beyond double range")


def test_static_deflection_beyond_double_range_is_one_line(assert_one_line_error, vib):
    """1.7e308 N on springs of 3 and 1 N/m in series: x₂ = 2.3e308 m.  The exact solve's float()
    overflowed (exit 70)."""
    text = ("masses: {m1: 1, m2: 2}\nsprings: {k1: {between: [ground, m1], k: 3}, "
            "k2: {between: [m1, m2], k: 1}}\nforces: {f: {on: m2, step: 1.7e308}}\n")
    assert_one_line_error(vib("static", "-", input=text), 1, "the static deflection is beyond double range")
