"""Hysteretic damping through the CLI: vib modes, frf, random, check take it; the time domain refuses
it in one line unless vib response --equivalent-at gives the equivalent viscous damping."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

M, K, ETA = 2.0, 800.0, 0.02
SDOF = f"""\
name: hysteretic oscillator
masses: {{m: {M}}}
springs: {{k: {{between: [ground, m], k: {K}}}}}
damping: {{loss_factor: {ETA}}}
"""
W_N = math.sqrt(K / M)
TWO_DOF = """\
name: loss factor per spring
masses: {m1: 1.5, m2: 2.0}
springs:
  k1: {between: [ground, m1], k: 1000, eta: 0.05}
  k2: {between: [m1, m2], k: 500, eta: 0.1}
"""


def test_modes_print_each_modes_loss_factor(run):
    r = run("modes", "-", "--format", "json", input=SDOF)
    (mode,) = json.loads(r.stdout)["modes"]
    assert mode["loss_factor"] == pytest.approx(ETA, rel=1e-12)
    assert mode["omega_r_rad_s"] == pytest.approx(W_N, rel=1e-12)
    assert mode["eigenvalue"] == pytest.approx([W_N**2, W_N**2 * ETA], rel=1e-12)
    assert mode["damping"] == "hysteretic" and "shape_complex" not in mode
    rows = list(csv.reader(io.StringIO(run("modes", "-", "--format", "csv", input=SDOF).stdout)))
    assert rows[0][-2:] == ["loss_factor", "omega_r_rad_s"]
    assert float(rows[1][-2]) == pytest.approx(ETA, rel=1e-12)
    text = run("modes", "-", input=SDOF).stdout
    assert "η" in text and "ω_r (rad/s)" in text and "(K + iD − λM)φ = 0" in text


def test_modes_of_per_spring_loss_factors_are_complex(run):
    r = run("modes", "-", "--format", "json", input=TWO_DOF)
    data = json.loads(r.stdout)
    Mm = np.diag([1.5, 2.0])
    Kc = np.array([[1000 * (1 + 0.05j) + 500 * (1 + 0.1j), -500 * (1 + 0.1j)],
                   [-500 * (1 + 0.1j), 500 * (1 + 0.1j)]])
    expected = np.sort_complex(np.linalg.eigvals(np.linalg.solve(Mm, Kc)))
    got = np.array([complex(*m["eigenvalue"]) for m in data["modes"]])
    np.testing.assert_allclose(got, expected, rtol=1e-12)
    for mode, lam in zip(data["modes"], expected):
        assert mode["loss_factor"] == pytest.approx(lam.imag / lam.real, rel=1e-12)
        assert "shape_complex" in mode
    assert not data["damping"]["proportional"]
    assert "complex mode shapes" in run("modes", "-", input=TWO_DOF).stdout


def test_frf_peak_is_one_over_eta_k(run):
    r = run("frf", "-", "--f-min", "2", "--f-max", "4.5", "--points", "20001", "--format", "json", input=SDOF)
    (peak,) = [e for e in json.loads(r.stdout)["extrema"] if e["type"] == "peak"]
    assert peak["omega_rad_s"] == pytest.approx(W_N, rel=1e-7)
    assert peak["magnitude"] == pytest.approx(1 / (ETA * K), rel=1e-7)


def test_frf_csv_is_the_complex_stiffness_solved_directly(run):
    out = run("frf", "-", "--f-min", "0.5", "--f-max", "10", "--points", "51", "--format", "csv",
              input=TWO_DOF).stdout
    rows = np.array(list(csv.reader(io.StringIO(out)))[1:], dtype=float)
    Mm = np.diag([1.5, 2.0])
    Kc = np.array([[1000 * (1 + 0.05j) + 500 * (1 + 0.1j), -500 * (1 + 0.1j)],
                   [-500 * (1 + 0.1j), 500 * (1 + 0.1j)]])
    for row in rows:
        H = np.linalg.solve(Kc - row[1] ** 2 * Mm, [1.0, 0.0])
        np.testing.assert_allclose(row[[2, 4]], np.abs(H), rtol=1e-12)
        np.testing.assert_allclose(row[[3, 5]], np.degrees(np.angle(H)), rtol=1e-12)


def test_random_takes_a_loss_factor(run, tmp_path):
    psd = tmp_path / "psd.csv"
    psd.write_text("f_hz,psd\n1,2\n10,2\n")
    r = run("random", "-", "--psd", str(psd), "--input", "m", "--format", "json", input=SDOF)
    assert r.exit_code == 0, r.stderr
    from scipy.integrate import quad

    def u2(f):
        w = 2 * math.pi * f
        return 2.0 / abs(K * (1 + 1j * ETA) - M * w * w) ** 2

    m0, _ = quad(u2, 1, 10, points=[W_N / (2 * math.pi)], epsabs=0, epsrel=1e-11, limit=500)
    assert json.loads(r.stdout)["rms_displacement"][0] == pytest.approx(math.sqrt(m0), rel=1e-8)


def test_check_names_the_loss_factors(run):
    assert "loss factor η = 0.02, K(1 + iη)" in run("check", "-", input=SDOF).stdout
    assert "k1 η = 0.05, k2 η = 0.1" in run("check", "-", input=TWO_DOF).stdout
    data = json.loads(run("check", "-", "--format", "json", input=TWO_DOF).stdout)
    assert data["damping"] == {"kind": "hysteretic", "loss_factor": None,
                               "spring_loss_factors": {"k1": 0.05, "k2": 0.1}}
    assert data["damping_matrix"] is None


@pytest.mark.parametrize("command", [("response",), ("response", "--solution"), ("spectrum",),
                                     ("frf", "--transmitted")])
def test_the_time_domain_refuses_hysteretic_damping_in_one_line(run, assert_one_line_error, command):
    r = run(command[0], "-", *command[1:], input=SDOF)
    assert_one_line_error(r, 1, "damping.loss_factor: hysteretic damping", "non-causal", "--equivalent-at")


def test_response_with_the_equivalent_viscous_damping(run):
    # c = ηk/ω at f: a viscous oscillator with ζ = c/(2√(km)); x(0) = 1 at rest decays as
    # e^(−ζωₙt)(cos ω_d t + ζωₙ/ω_d sin ω_d t)
    f = 3.0
    c = ETA * K / (2 * math.pi * f)
    zeta = c / (2 * math.sqrt(K * M))
    wd = W_N * math.sqrt(1 - zeta**2)
    r = run("response", "-", "--equivalent-at", str(f), "--x1", "1", "--t-end", "2", "--dt", "0.01",
            input=SDOF)
    assert r.exit_code == 0, r.stderr
    rows = np.array(list(csv.reader(io.StringIO(r.stdout)))[1:], dtype=float)
    t = rows[:, 0]
    x = np.exp(-zeta * W_N * t) * (np.cos(wd * t) + zeta * W_N / wd * np.sin(wd * t))
    np.testing.assert_allclose(rows[:, 1], x, rtol=1e-10, atol=1e-12)


def test_equivalent_at_needs_hysteretic_damping_and_a_positive_frequency(run, assert_one_line_error,
                                                                         examples):
    assert_one_line_error(run("response", str(examples / "shear_frame.yaml"), "--equivalent-at", "2"), 2,
                          "'--equivalent-at'", "hysteretic", "modal damping")
    assert_one_line_error(run("response", "-", "--equivalent-at", "0", input=SDOF), 2, "'--equivalent-at'",
                          "positive")
    assert_one_line_error(run("response", "-", "--equivalent-at", "nan", input=SDOF), 2, "'--equivalent-at'")


def test_a_loss_stiffness_beyond_double_range_is_one_line_naming_its_spring(run, tmp_path,
                                                                          assert_one_line_error):
    # found by the fuzz: η·k of 1e200 · 1.34e154 made vib modes --format json exit 70 (LinAlgError)
    path = tmp_path / "huge.yaml"
    path.write_text("masses: {base: 20000, roof: 10000}\n"
                    "springs:\n"
                    "  storey: {between: [base, roof], k: 4e7, eta: 0.02}\n"
                    "  bearings: {between: [ground, base], k: 1.34e154, eta: 1e200}\n")
    for command in (["modes", str(path), "--format", "json"], ["frf", str(path), "--input", "base"]):
        assert_one_line_error(run(*command), 1, "springs.bearings.eta", "beyond double range")
