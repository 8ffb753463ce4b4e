"""Output units: ``units: {system: US}`` and ``--units SI|US`` (lbf, in, lbf/in, lbf·s²/in), and
``--freq-unit`` for the table of ``vib modes``.

Independent sources: closed forms of the one-DOF press of examples/us_press.yaml (W = 800 lbf on
k = 8000 lbf/in: ωn = √(k g/W), δ = W/k), the exact definitions 1 in = 0.0254 m and
1 lbf = 0.45359237 kg × 9.80665 m/s², and the invariant φᵀMφ = 1 of mass-normalized shapes.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

INCH = 0.0254
LBF = 0.45359237 * 9.80665
G_IN = 9.80665 / INCH            # standard gravity in in/s²
W, K, C = 800.0, 8000.0, 10.0    # lbf, lbf/in, lbf·s/in: the press


def _json(run, *args):
    r = run(*args, "--format", "json")
    assert r.exit_code == 0, r.stderr
    return json.loads(r.stdout)


def test_the_press_in_us_units_against_its_closed_form(examples, run):
    data = _json(run, "modes", str(examples / "us_press.yaml"), "--matrices")
    omega = math.sqrt(K * G_IN / W)
    assert data["modes"][0]["omega_rad_s"] == pytest.approx(omega, rel=1e-14)
    assert omega == pytest.approx(62.14, abs=0.005)           # √(8000·386.09/800)
    assert data["units"] == {"mass": "lbf·s²/in", "stiffness": "lbf/in", "coordinate": "in", "system": "US"}
    assert data["mass_matrix"][0][0] == pytest.approx(W / G_IN, rel=1e-14)
    assert data["stiffness_matrix"][0][0] == pytest.approx(K, rel=1e-14)
    assert data["reference"] == pytest.approx({"m": W / G_IN, "k": K}, rel=1e-14)
    assert data["modes"][0]["damping_ratio"] == pytest.approx(C / (2 * math.sqrt(K * W / G_IN)), rel=1e-12)
    static = _json(run, "static", str(examples / "us_press.yaml"))
    assert static["displacement"][0] == pytest.approx(W / K, rel=1e-14)          # 0.1 in


def test_units_si_overrides_the_file(examples, run):
    data = _json(run, "static", str(examples / "us_press.yaml"), "--units", "SI")
    assert data["units"] == {"force": "N", "displacement": "m"}
    assert data["displacement"][0] == pytest.approx(W / K * INCH, rel=1e-14)
    assert data["force"][0] == pytest.approx(W * LBF, rel=1e-14)
    r = run("static", str(examples / "us_press.yaml"), "--units", "SI", "--format", "csv")
    assert r.stdout.splitlines()[0] == "dof,force,displacement"


def test_us_csv_headers_name_their_units(examples, run):
    r = run("static", str(examples / "us_press.yaml"), "--format", "csv")
    header, row = r.stdout.splitlines()
    assert header == "dof,force_lbf,displacement_in"
    assert float(row.split(",")[2]) == pytest.approx(W / K, rel=1e-14)


def test_freq_unit_gives_one_frequency_column(examples, run):
    omega = math.sqrt(K * G_IN / W)
    for unit, head, value in (("rpm", "n (rpm)", omega * 60 / (2 * math.pi)),
                              ("Hz", "f (Hz)", omega / (2 * math.pi)), ("rad/s", "ω (rad/s)", omega)):
        r = run("modes", str(examples / "us_press.yaml"), "--freq-unit", unit, "--digits", "6")
        assert r.exit_code == 0, r.stderr
        lines = r.stdout.splitlines()
        at = next(i for i, line in enumerate(lines) if line.startswith("Mode "))
        assert head in lines[at] and lines[at].count("(Hz)") + lines[at].count("(rpm)") <= 1
        row = lines[at + 2]
        assert float(row.split()[1]) == pytest.approx(value, rel=5e-6)


def test_mass_normalized_shapes_in_us_units(examples, run):
    data = _json(run, "modes", str(examples / "torsional_shaft.yaml"), "--units", "US", "--matrices",
                 "--normalize", "mass")
    M = np.array(data["mass_matrix"])
    si = _json(run, "modes", str(examples / "torsional_shaft.yaml"), "--matrices")
    np.testing.assert_allclose(M, np.array(si["mass_matrix"]) / (LBF * INCH), rtol=1e-14)
    K_si = np.array(si["stiffness_matrix"])
    np.testing.assert_allclose(np.array(data["stiffness_matrix"]), K_si / (LBF * INCH), rtol=1e-14)
    for mode in data["modes"]:
        phi = np.array(mode["shape"])
        assert phi @ M @ phi == pytest.approx(1.0, rel=1e-12)
        assert mode["modal_mass"] == pytest.approx(1.0, rel=1e-12)
    assert data["units"]["mass"] == "lbf·in·s²"


def test_us_units_of_a_model_of_bodies_are_refused(examples, run, tmp_path, assert_one_line_error):
    r = run("modes", str(examples / "bounce_pitch.yaml"), "--units", "US")
    assert_one_line_error(r, 2, "'--units'", "US output is for translational and torsional systems")
    path = tmp_path / "b.yaml"
    path.write_text((examples / "bounce_pitch.yaml").read_text() + "units: {system: US}\n")
    assert_one_line_error(run("modes", str(path)), 1, "units.system: US output is for translational")
    path.write_text((examples / "two_dof.yaml").read_text() + "units: {system: imperial}\n")
    assert_one_line_error(run("modes", str(path)), 1, "units.system: must be SI or US, got imperial")


def test_the_press_receptance_in_in_per_lbf_against_its_closed_form(examples, run):
    """One damped DOF: the peak of |X/F| is 1/(2ζk√(1-ζ²)) at ω = ωn√(1-2ζ²) (k in lbf/in: in/lbf)."""
    data = _json(run, "frf", str(examples / "us_press.yaml"))
    zeta = C / (2 * math.sqrt(K * W / G_IN))
    peak = data["extrema"][0]
    assert data["unit"] == "in/lbf" and peak["type"] == "peak"
    assert peak["magnitude"] == pytest.approx(1 / (2 * zeta * K * math.sqrt(1 - zeta**2)), rel=1e-6)
    assert peak["omega_rad_s"] == pytest.approx(math.sqrt(K * G_IN / W * (1 - 2 * zeta**2)), rel=1e-6)
    us = run("frf", str(examples / "us_press.yaml"), "--format", "csv", "--points", "5").stdout.splitlines()
    si = run("frf", str(examples / "us_press.yaml"), "--format", "csv", "--points", "5", "--units", "SI")
    si = si.stdout.splitlines()
    assert us[0] == "f_hz,omega_rad_s,press_mag_in_per_lbf,press_phase_deg"
    assert si[0] == "f_hz,omega_rad_s,press_mag,press_phase_deg"
    for a, b in zip(us[1:], si[1:]):
        assert float(a.split(",")[2]) == pytest.approx(float(b.split(",")[2]) * LBF / INCH, rel=1e-14)
        assert a.split(",")[3] == b.split(",")[3]


def test_commands_without_units_say_they_write_si(examples, run):
    r = run("estimate", str(examples / "us_press.yaml"), "--format", "json")
    assert r.exit_code == 0
    assert r.stderr == ("Warning: the file asks for US output units; vib estimate writes SI "
                        "(--units is on vib modes, static, frf, check, response, srs, rsa and random)\n")
    assert run("modes", str(examples / "us_press.yaml")).stderr == ""


def test_check_in_us_units(examples, run):
    data = _json(run, "check", str(examples / "us_press.yaml"))
    assert (data["mass_matrix"][0][0], data["stiffness_matrix"][0][0], data["damping_matrix"][0][0]) == \
        pytest.approx((W / G_IN, K, C), rel=1e-14)
    weight, unbalance = data["forces"]
    assert weight["amplitude"] == pytest.approx(W, rel=1e-14) and weight["text"] == "800·H(t - 0)"
    assert unbalance["amplitude"] == pytest.approx(50, rel=1e-14)
    assert unbalance["omega_rad_s"] == pytest.approx(300 * 2 * math.pi / 60, rel=1e-15)
    r = run("check", str(examples / "us_press.yaml"), "--format", "csv")
    assert r.stdout.splitlines()[0] == "dof,mass_lbf_s2_per_in,stiffness_diagonal_lbf_per_in"
    si = _json(run, "check", str(examples / "quarter_car.yaml"))
    us = _json(run, "check", str(examples / "quarter_car.yaml"), "--units", "US")
    assert us["base"]["amplitude"] == pytest.approx(si["base"]["amplitude"] / INCH, rel=1e-14)
    np.testing.assert_allclose(us["damping_matrix"], np.array(si["damping_matrix"]) * INCH / LBF, rtol=1e-14)
    assert us["omega0_rad_s"] == si["omega0_rad_s"]


def test_response_samples_in_inches(examples, run):
    args = ("response", str(examples / "us_press.yaml"), "--t-end", "0.5", "--dt", "0.05", "--velocity",
            "--acceleration")
    us, si = run(*args).stdout.splitlines(), run(*args, "--units", "SI").stdout.splitlines()
    assert us[0] == "t,press_in,v_press_in_per_s,a_press_in_per_s2" and si[0] == "t,press,v_press,a_press"
    rows_us = np.array([[float(c) for c in line.split(",")] for line in us[1:]])
    rows_si = np.array([[float(c) for c in line.split(",")] for line in si[1:]])
    np.testing.assert_array_equal(rows_us[:, 0], rows_si[:, 0])
    np.testing.assert_allclose(rows_us[:, 1:], rows_si[:, 1:] / INCH, rtol=1e-15)
    # at rest at t = 0 under its weight (the unbalance starts at sin 0 = 0): ẍ(0) = W/m = g
    assert rows_us[0, 3] == pytest.approx(G_IN, rel=1e-14)
    r = run("response", str(examples / "us_press.yaml"), "--solution", "--t-end", "1")
    assert r.exit_code == 0 and "the closed form is printed in SI (m)" in r.stderr


def test_units_option_takes_either_case(examples, run):
    upper = run("static", str(examples / "us_press.yaml"), "--units", "US", "--format", "csv")
    lower = run("static", str(examples / "us_press.yaml"), "--units", "us", "--format", "csv")
    assert upper.exit_code == lower.exit_code == 0, lower.stderr
    assert lower.stdout == upper.stdout and lower.stdout.startswith("dof,force_lbf,displacement_in")
