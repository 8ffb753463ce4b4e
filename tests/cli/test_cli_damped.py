"""Damped and forced systems, and the undamped FRF, through the CLI: modes, response, frf —
against closed forms."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

SDOF = """\
name: single DOF
masses: {m: 2.0}
springs: {k: {between: [ground, m], k: 800.0}}
dampers: {c: {between: [ground, m], c: 4.0}}
"""
W_N, ZETA, K = 20.0, 4.0 / (2 * math.sqrt(800.0 * 2.0)), 800.0  # ωₙ = √(k/m), ζ = c/(2√(km))
#: The same oscillator driven by F sin Ωt, with no initial block: it starts at rest.
FORCED_SDOF = SDOF + "forces: {f: {on: m, amplitude: 3.0, omega_rad_s: 10.0}}\n"
F, OMEGA, M, C = 3.0, 10.0, 2.0, 4.0
W1, W2 = (math.sqrt(5) - 1) / 2, (math.sqrt(5) + 1) / 2  # the notes' chain (the default system)


def table(text: str) -> tuple[list[str], np.ndarray]:
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], np.array(rows[1:], dtype=float)


def test_single_dof_damped_mode(run):
    data = json.loads(run("modes", "-", "--format", "json", input=SDOF).stdout)
    (mode,) = data["modes"]
    assert mode["omega_rad_s"] == pytest.approx(W_N, rel=1e-14)
    assert mode["damping_ratio"] == pytest.approx(ZETA, rel=1e-12)
    assert mode["omega_d_rad_s"] == pytest.approx(W_N * math.sqrt(1 - ZETA**2), rel=1e-12)
    assert mode["eigenvalue"] == pytest.approx([-ZETA * W_N, W_N * math.sqrt(1 - ZETA**2)], rel=1e-12)
    header, _ = table(run("modes", "-", "--format", "csv", input=SDOF).stdout)
    assert header[-2:] == ["damping_ratio", "omega_d_rad_s"]


def test_single_dof_receptance_peak(run):
    r = run("frf", "-", "--f-min", "2", "--f-max", "4.5", "--points", "20001", "--format", "json",
            input=SDOF)
    (peak,) = [e for e in json.loads(r.stdout)["extrema"] if e["type"] == "peak"]
    # exact peak of 1/|k − mω² + icω|: at ωₙ√(1 − 2ζ²), height 1/(2ζk√(1 − ζ²))
    assert peak["omega_rad_s"] == pytest.approx(W_N * math.sqrt(1 - 2 * ZETA**2), rel=1e-6)
    assert peak["magnitude"] == pytest.approx(1 / (2 * ZETA * K * math.sqrt(1 - ZETA**2)), rel=1e-6)
    assert peak["magnitude"] == pytest.approx(1 / (2 * ZETA * K), rel=ZETA**2)  # the textbook value


def test_frf_csv_grid_and_values(examples, run):
    out = run("frf", str(examples / "tuned_absorber.yaml"), "--input", "main", "--f-min", "0.5",
              "--f-max", "6", "--points", "101", "--format", "csv").stdout
    header, data = table(out)
    assert header == ["f_hz", "omega_rad_s", "main_mag", "main_phase_deg", "absorber_mag",
                      "absorber_phase_deg"]
    assert data[0, 0] == 0.5 and data[-1, 0] == 6.0 and len(data) == 101
    M, K, C = np.diag([10.0, 0.5]), np.array([[4200.0, -200.0], [-200.0, 200.0]]), np.diag([2.0, 0.0])
    for row in data[::10]:
        w = row[1]
        H = np.linalg.solve(K - w**2 * M + 1j * w * C, [1.0, 0.0])  # independent direct solve
        np.testing.assert_allclose(row[[2, 4]], np.abs(H), rtol=1e-10)
        np.testing.assert_allclose(row[[3, 5]], np.degrees(np.angle(H)), rtol=1e-9, atol=1e-9)


def test_absorber_antiresonance_at_sqrt_k2_over_m2(examples, run):
    data = json.loads(run("frf", str(examples / "tuned_absorber.yaml"), "--input", "main",
                          "--f-min", "0.5", "--f-max", "6", "--points", "4000", "--format", "json").stdout)
    anti = [e for e in data["extrema"] if e["dof"] == "main" and e["type"] == "antiresonance"]
    assert len(anti) == 1 and anti[0]["omega_rad_s"] == pytest.approx(math.sqrt(200 / 0.5), rel=1e-4)


def test_absorber_steady_state_is_the_closed_form(examples, run):
    # Driven at √(k2/m2): the main mass stands still, the absorber moves −F/k2 sin Ωt.
    out = run("response", str(examples / "tuned_absorber.yaml"), "--t-end", "600", "--dt", "0.01").stdout
    _, data = table(out)
    late = data[data[:, 0] >= 590]
    t = late[:, 0]
    np.testing.assert_allclose(late[:, 2], -10.0 / 200.0 * np.sin(20.0 * t), atol=1e-9)
    np.testing.assert_allclose(late[:, 1], 0.0, atol=1e-9)
    solution = run("response", str(examples / "tuned_absorber.yaml"), "--solution").stdout
    assert "- 0.05·sin(20t)" in solution
    # the file's initial block: both masses at rest at 0
    assert solution.splitlines()[:2] == ["Tuned vibration absorber: forced vibration",
                                         "x(0) = (0, 0) m, ẋ(0) = (0, 0) m/s"]
    data = json.loads(run("response", str(examples / "tuned_absorber.yaml"), "--solution", "--format",
                          "json").stdout)
    assert data["kind"] == "forced"
    assert (data["initial_displacement"], data["initial_velocity"]) == ([0.0, 0.0], [0.0, 0.0])
    (steady,) = data["steady_state"]
    assert steady["omega_rad_s"] == 20.0
    assert steady["amplitudes"] == pytest.approx([0.0, 10.0 / 200.0], rel=1e-12, abs=1e-15)


def test_shear_frame_modal_damping(examples, run):
    data = json.loads(run("modes", str(examples / "shear_frame.yaml"), "--format", "json").stdout)
    for mode in data["modes"]:
        assert mode["damping_ratio"] == pytest.approx(0.02, rel=1e-9)
        assert mode["omega_d_rad_s"] == pytest.approx(mode["omega_rad_s"] * math.sqrt(1 - 0.02**2), rel=1e-9)
        assert "shape_complex" not in mode  # proportional damping keeps real shapes
    # the undamped frame: det(K − ω²M) with m = 1e4 kg, k = 2e7 N/m; -4λ³ + 20λ² - 25λ + 6 = 0
    lam = np.sort(np.roots([-4, 20, -25, 6]).real)
    np.testing.assert_allclose([m["ratio"] for m in data["modes"]], np.sqrt(lam), rtol=1e-12)


def test_damped_free_response_decays_and_starts_where_told(run):
    out = run("response", "-", "--x", "m=0.1", "--velocity", "--t-end", "5", "--dt", "0.001", input=SDOF)
    _, data = table(out.stdout)
    assert data[0].tolist() == [0.0, 0.1, 0.0]
    t = data[:, 0]
    wd = W_N * math.sqrt(1 - ZETA**2)
    exact = 0.1 * np.exp(-ZETA * W_N * t) * (np.cos(wd * t) + ZETA * W_N / wd * np.sin(wd * t))
    np.testing.assert_allclose(data[:, 1], exact, atol=1e-12)


def test_quarter_car_transmissibility_tends_to_one(examples, run):
    data = json.loads(run("frf", str(examples / "quarter_car.yaml"), "--base", "--log", "--f-min", "0.1",
                          "--f-max", "30", "--format", "json").stdout)
    assert data["kind"] == "transmissibility" and data["unit"] == "1"
    out = run("frf", str(examples / "quarter_car.yaml"), "--base", "--f-min", "0.001", "--f-max", "0.002",
              "--points", "2", "--format", "csv").stdout
    _, rows = table(out)
    np.testing.assert_allclose(rows[:, [2, 4]], 1.0, atol=1e-5)  # the car follows a slow road


@pytest.mark.parametrize("args, code, message", [
    (["frf", "--f-min", "5", "--f-max", "1"], 2,
     "Error: Invalid value for '--f-min': --f-min (5 Hz) must be below --f-max (1 Hz) "
     "(see 'vib frf --help')"),
    (["frf", "--input", "m9"], 2,
     "Error: Invalid value for '--input': unknown DOF 'm9' (valid: 1..2 or m1, m2) (see 'vib frf --help')"),
    (["frf", "--base", "--input", "m1"], 2,
     "Error: --base excites the support; --input goes with a force (see 'vib frf --help')"),
])
def test_frf_usage_errors(run, args, code, message):
    r = run(*args)
    assert (r.exit_code, r.stdout, r.stderr) == (code, "", message + "\n")


def test_undamped_frf_at_a_resonance_is_a_clear_error(run):
    w1 = (math.sqrt(5) - 1) / 2
    r = run("frf", "--f-min", str(w1 / (2 * math.pi)), "--f-max", "1", "--points", "3")
    assert r.exit_code == 1 and r.stderr.startswith("Error: ") and len(r.stderr.splitlines()) == 1


def test_damped_solution_json_is_the_sdof_closed_form(run):
    # x = x0·e^(−σt)(cos ω_d t + σ/ω_d sin ω_d t) = (x0·ωₙ/ω_d)·e^(−σt)·sin(ω_d t + atan(ω_d/σ))
    data = json.loads(run("response", "-", "--x", "m=0.1", "--solution", "--format", "json",
                          input=SDOF).stdout)
    (term,) = data["terms"]
    sigma, wd = ZETA * W_N, W_N * math.sqrt(1 - ZETA**2)
    assert term["decay_rate_per_s"] == pytest.approx(sigma, rel=1e-12)
    assert term["omega_d_rad_s"] == pytest.approx(wd, rel=1e-12)
    assert term["amplitudes"] == pytest.approx([0.1 * W_N / wd], rel=1e-12)
    assert term["phases_rad"] == pytest.approx([math.atan2(wd, sigma)], rel=1e-12)
    assert data["steady_state"] == []
    assert data["kind"] == "damped"
    assert (data["initial_displacement"], data["initial_velocity"]) == ([0.1], [0.0])
    table_text = run("response", "-", "--x", "m=0.1", "--solution", input=SDOF).stdout
    assert table_text.splitlines()[:2] == ["single DOF: damped free vibration",
                                           "x(0) = (0.1) m, ẋ(0) = (0) m/s"]


def forced_sdof_from_rest(t):
    """x(t) of m ẍ + c ẋ + k x = F sin Ωt from x(0) = ẋ(0) = 0, written out by hand: the steady
    state Im(X e^{iΩt}), X = F/(k − mΩ² + icΩ), plus e^{−σt}(A cos ω_d t + B sin ω_d t) fitted to
    the initial state."""
    X = F / (K - M * OMEGA**2 + 1j * C * OMEGA)
    sigma, wd = ZETA * W_N, W_N * math.sqrt(1 - ZETA**2)
    A = -X.imag  # x(0) = Im X + A = 0
    B = (sigma * A - OMEGA * X.real) / wd  # ẋ(0) = Ω Re X − σA + ω_d B = 0
    return (X * np.exp(1j * OMEGA * t)).imag + np.exp(-sigma * t) * (A * np.cos(wd * t) + B * np.sin(wd * t))


def test_forced_system_without_an_initial_block_starts_at_rest(run):
    out = run("response", "-", "--t-end", "10", "--dt", "0.01", input=FORCED_SDOF).stdout
    _, data = table(out)
    assert data[0].tolist() == [0.0, 0.0]
    np.testing.assert_allclose(data[:, 1], forced_sdof_from_rest(data[:, 0]), rtol=0, atol=1e-13)
    # free vibration of the same oscillator still starts displaced by 1
    _, free = table(run("response", "-", "--samples", "3", input=SDOF).stdout)
    assert free[0].tolist() == [0.0, 1.0]
    data = json.loads(run("response", "-", "--solution", "--format", "json", input=FORCED_SDOF).stdout)
    assert data["kind"] == "forced"
    assert (data["initial_displacement"], data["initial_velocity"]) == ([0.0], [0.0])
    (steady,) = data["steady_state"]
    X = F / (K - M * OMEGA**2 + 1j * C * OMEGA)
    assert steady["omega_rad_s"] == OMEGA
    assert steady["amplitudes"] == pytest.approx([abs(X)], rel=1e-13)
    assert steady["phases_rad"] == pytest.approx([math.atan2(X.imag, X.real)], rel=1e-13)


def test_undamped_frf_names_exact_resonances_and_antiresonances(run):
    # H = (K − ω²M)⁻¹e₁ of the notes' chain: H₁₁ = (1 − ω²)/D, H₂₁ = 1/D, D = ω⁴ − 3ω² + 1.
    # Resonances at the roots of D, ω = (√5 ∓ 1)/2; H₁₁ vanishes at ω = 1; |H₂₁| has no zero,
    # only a minimum where D is extremal, ω² = 3/2, |H₂₁| = 1/|9/4 − 9/2 + 1| = 0.8.
    data = json.loads(run("frf", "--format", "json").stdout)
    assert data["input"] == "m1" and data["kind"] == "receptance"
    assert len(data["notes"]) == 1 and "unbounded" in data["notes"][0]
    got = [(e["dof"], e["type"], e["exact"]) for e in data["extrema"]]
    assert got == [("m1", "resonance", True), ("m1", "antiresonance", True), ("m1", "resonance", True),
                   ("m2", "resonance", True), ("m2", "minimum", False), ("m2", "resonance", True)]
    omega = [e["omega_rad_s"] for e in data["extrema"]]
    np.testing.assert_allclose(omega, [W1, 1.0, W2, W1, math.sqrt(1.5), W2], rtol=1e-6)
    np.testing.assert_allclose([omega[i] for i in (0, 1, 2, 3, 5)], [W1, 1.0, W2, W1, W2], rtol=1e-14)
    magnitudes = [e["magnitude"] for e in data["extrema"]]
    assert magnitudes[:4] == [None, 0.0, None, None] and magnitudes[5] is None  # |H| = ∞ is null
    assert magnitudes[4] == pytest.approx(0.8, rel=1e-6)
    for e in data["extrema"]:
        assert e["f_hz"] == pytest.approx(e["omega_rad_s"] / (2 * math.pi), rel=1e-15)
    table_text = run("frf").stdout
    assert "resonance" in table_text and "∞" in table_text and "Note: undamped" in table_text


def test_frf_response_option_reports_one_dof(run, tmp_path):
    # --response DOF (formerly --output DOF): only that DOF's features and CSV columns
    data = json.loads(run("frf", "--response", "m2", "--format", "json").stdout)
    assert {e["dof"] for e in data["extrema"]} == {"m2"}
    out = tmp_path / "frf.csv"
    r = run("frf", "--response", "2", "--points", "3", "-o", str(out))
    assert r.exit_code == 0 and "m2" in r.stdout
    header, rows = table(out.read_text())
    assert header == ["f_hz", "omega_rad_s", "m2_mag", "m2_phase_deg"]
    w = rows[:, 1]
    np.testing.assert_allclose(rows[:, 2], 1 / np.abs(w**4 - 3 * w**2 + 1), rtol=1e-12)
    r = run("frf", "--response", "m9")
    assert (r.exit_code, r.stdout) == (2, "")
    assert r.stderr == ("Error: Invalid value for '--response': unknown DOF 'm9' (valid: 1..2 or m1, m2) "
                        "(see 'vib frf --help')\n")


def test_check_prints_the_rayleigh_coefficients_two_modes_fix(run, examples):
    """α = 2ζω₁ω₃/(ω₁ + ω₃), β = 2ζ/(ω₁ + ω₃) for one ζ at modes 1 and 3 (the 2 × 2 system's closed form)."""
    import json
    import math

    data = json.loads(run("check", str(examples / "rayleigh_frame.yaml"), "--format", "json").stdout)
    # the fixed-free chain of three equal masses and springs: ω_j = 2√(k/m)·sin((2j − 1)π/14)
    w1, w3 = (math.sqrt(2e7 / 1e4) * 2 * math.sin((2 * j - 1) * math.pi / 14) for j in (1, 3))
    assert data["damping"]["kind"] == "rayleigh"
    assert data["damping"]["alpha_per_s"] == pytest.approx(2 * 0.05 * w1 * w3 / (w1 + w3), rel=1e-12)
    assert data["damping"]["beta_s"] == pytest.approx(2 * 0.05 / (w1 + w3), rel=1e-12)
    assert data["damping"]["from_modes"] == [1, 3] and data["damping"]["ratios"] == [0.05, 0.05]
    table = run("check", str(examples / "rayleigh_frame.yaml")).stdout
    assert "Rayleigh damping C = αM + βK: α = 1.596 1/s, β = 0.0009951 s (ζ = 0.05 at mode 1" in table
