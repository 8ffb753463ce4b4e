"""vib fit's curve fits on the command line: --method lscf and circle on a synthesised three-mode FRF file
(1 % noise, the closed-form sum of modes), LSCF's choices of poles, its figures, and bad options one line
each."""

from __future__ import annotations

import json

import numpy as np
import pytest
from modal_synthesis import FN, SHAPES, ZETA, noisy, synthesised


def frf_file(path, lines=4001, noise=0.01, kind="receptance", f_low=0.5):
    """A CSV (f_hz, re_NAME, im_NAME for channels a … d) of the three-mode FRF of the given type
    (tests/modal_synthesis.py) from f_low to 40 Hz, each value times (1 + noise·n), n complex Gaussian
    (seeded)."""
    f = np.linspace(f_low, 40.0, lines)
    H, _ = synthesised(f, kind=kind)
    H = noisy(H, noise)
    columns = [f] + [part for j in range(4) for part in (H[:, j].real, H[:, j].imag)]
    header = "f_hz," + ",".join(f"re_{c},im_{c}" for c in "abcd")
    np.savetxt(path, np.column_stack(columns), delimiter=",", header=header, comments="", fmt="%.17g")
    return str(path)


@pytest.mark.parametrize("method", ["lscf", "circle"])
@pytest.mark.parametrize("kind", ["receptance", "accelerance"])
def test_the_curve_fits_find_the_three_modes(run, tmp_path, kind, method):
    """The issue's check through the command: frequencies within 1e-3, ζ within 5 %, shapes within 0.05,
    modal constants within 5 % of the synthesised ones."""
    path = frf_file(tmp_path / "frf.csv", kind=kind)
    r = run("fit", path, "--method", method, "--type", kind, "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["method"] == method and data["frf_type"] == kind
    assert data.get("order") == (30 if method == "lscf" else None)
    assert [m["f_hz"] for m in data["modes"]] == pytest.approx(FN, rel=1e-3)
    assert [m["damping_ratio"] for m in data["modes"]] == pytest.approx(ZETA, rel=0.05)
    for m, r_ in zip(data["modes"], range(3)):
        expected = SHAPES[:, r_] / SHAPES[np.argmax(np.abs(SHAPES[:, r_])), r_]
        np.testing.assert_allclose(m["shape"], expected, atol=0.05)
        constant = np.array(m["modal_constant_re"]) + 1j * np.array(m["modal_constant_im"])
        C = SHAPES[:, r_] * (2 * np.pi * FN[r_]) ** 2
        assert np.max(np.abs(constant - C)) / np.max(np.abs(C)) < 0.05


@pytest.mark.parametrize("method", ["lscf", "circle"])
@pytest.mark.parametrize("kind", ["receptance", "mobility", "accelerance"])
def test_a_first_line_at_0_hz(run, tmp_path, kind, method):
    """vib frf --measured writes its first line at 0 Hz, where LSFD's lower residual −L/ω² is infinite (its
    least squares failed: exit 70), as is the mobility H/(iω) of an accelerance the circle fit draws: the
    curve fits leave 0 Hz out and find the three modes."""
    path = frf_file(tmp_path / "frf.csv", kind=kind, f_low=0.0)
    r = run("fit", path, "--method", method, "--type", kind, "--format", "json")
    assert r.exit_code == 0, r.stderr
    assert [m["f_hz"] for m in json.loads(r.stdout)["modes"]] == pytest.approx(FN, rel=1e-3)


def test_lscf_table_and_choices(run, tmp_path):
    path = frf_file(tmp_path / "frf.csv")
    r = run("fit", path, "--method", "lscf", "--order", "20")
    assert r.exit_code == 0, r.stderr
    assert "3 modes by LSCF poles and LSFD constants, order 20 (receptance)" in r.stdout
    assert "Modal constants C (re, im):" in r.stdout
    near = json.loads(run("fit", path, "--method", "lscf", "--near", "27.5,4.9", "--format", "json").stdout)
    assert [m["f_hz"] for m in near["modes"]] == pytest.approx([5.0, 27.0], rel=1e-3)
    two = json.loads(run("fit", path, "--method", "lscf", "--modes", "2", "--format", "json").stdout)
    assert len(two["modes"]) == 2


@pytest.mark.parametrize(("args", "code", "message"), [
    (["--method", "lscf", "--order", "1"], 2, "'--order': 1 is not in the range 2<=x<=200"),
    (["--method", "lscf", "--order", "100000"], 2, "'--order': 100000 is not in the range 2<=x<=200"),
    (["--method", "lscf", "--near", "50"], 2, "50 Hz is outside the band fitted, 0.5 to 40 Hz"),
    (["--method", "lscf", "--near", "5,x"], 2, "is not a list of frequencies"),
    (["--method", "lscf", "--near", "5,5.02"], 1, "two --near frequencies pick the same pole"),
    (["--method", "lscf", "--f-max", "1"], 1, "51 frequencies in the band: LSCF of order 30"),
    (["--method", "lscf", "--modes", "2", "--near", "5"], 2, "either --modes K or --near"),
    (["--order", "20"], 2, "--order is LSCF's: give --method lscf"),
])
def test_bad_options_are_one_line(run, tmp_path, assert_one_line_error, args, code, message):
    path = frf_file(tmp_path / "frf.csv")
    assert_one_line_error(run("fit", path, *args), code, message)


def test_stability_chart_and_fitted_frf_are_written(run, tmp_path):
    pytest.importorskip("matplotlib")
    path = frf_file(tmp_path / "frf.csv")
    chart, fitted = tmp_path / "chart.png", tmp_path / "fitted.svg"
    r = run("fit", path, "--method", "lscf", "--order", "12", "--stability", str(chart),
            "--plot", str(fitted))
    assert r.exit_code == 0, r.stderr
    assert chart.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in fitted.read_bytes()[:400]


@pytest.mark.parametrize(("args", "message"), [
    (["--stability", "c.png"], "--stability is LSCF's: give --method lscf"),
    (["--plot", "c.png"], "--plot draws the FRF a curve fit rebuilds"),
    (["--method", "circle", "--order", "5"], "--order is LSCF's"),
    (["--method", "lscf", "--stability", "c.txt"], "cannot tell the figure format"),
])
def test_figure_options_refused_in_one_line(run, tmp_path, assert_one_line_error, args, message):
    pytest.importorskip("matplotlib")
    path = frf_file(tmp_path / "frf.csv", lines=401)
    args = [str(tmp_path / a) if a.startswith("c.") else a for a in args]
    assert_one_line_error(run("fit", path, *args), 2, message)
    assert not (tmp_path / "c.png").exists()


TWO_DOF = """masses: {m1: 1, m2: 1}
springs: {k1: {between: [ground, m1], k: 1000}, k2: {between: [m1, m2], k: 1000}}
"""


def two_dof_frf(path):
    """The 2-DOF network's receptance for a force on m1, from its modes by hand (ω² = (3 ∓ √5)·1000/2,
    shapes (1, φ) and (1, 1 − φ), each mode's constant φ_j φ_1/(φᵀφ)), ζ 2 %, 1 % noise; channels a (m1)
    and b (m2)."""
    phi = (1 + 5**0.5) / 2
    w2 = np.array([(3 - 5**0.5) / 2, (3 + 5**0.5) / 2]) * 1000
    modes = np.array([[1.0, 1.0], [phi, 1 - phi]])
    f = np.linspace(0.5, 12.0, 2301)
    H, _ = synthesised(f, np.sqrt(w2) / (2 * np.pi), np.array([0.02, 0.02]),
                       modes * modes[0] / np.sum(modes**2, axis=0) / w2)
    H = noisy(H)
    columns = [f, H[:, 0].real, H[:, 0].imag, H[:, 1].real, H[:, 1].imag]
    np.savetxt(path, np.column_stack(columns), delimiter=",", header="f_hz,re_a,im_a,re_b,im_b",
               comments="", fmt="%.17g")
    return str(path), np.sqrt(w2) / (2 * np.pi), modes


@pytest.mark.parametrize("method", ["lscf", "circle"])
def test_the_mac_against_the_model(run, tmp_path, method):
    """The fitted modes of the network's FRF against vib's modes of the same network at a=m1, b=m2: paired
    in order, MAC ≥ 0.999 on the diagonal and ≤ 1e-3 off it (the shapes are orthogonal), the frequencies
    within 1e-3; the MAC matrix against the hand shapes' MAC with the fitted shapes (independent of vib
    modes) to 1e-3."""
    path, fn, modes = two_dof_frf(tmp_path / "frf.csv")
    model = tmp_path / "two.yaml"
    model.write_text(TWO_DOF)
    r = run("fit", path, "--method", method, "--model", str(model), "--points", "a=m1,b=m2",
            "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    M = np.array(data["mac"])
    assert np.all(np.diag(M) >= 0.999) and M[0, 1] <= 1e-3 and M[1, 0] <= 1e-3
    shapes = np.array([m["shape"] for m in data["modes"]]).T
    by_hand = (shapes.T @ modes) ** 2 / np.outer(np.sum(shapes**2, axis=0), np.sum(modes**2, axis=0))
    np.testing.assert_allclose(M, by_hand, atol=1e-3)
    assert [(p["mode"], p["model_mode"]) for p in data["pairs"]] == [(1, 1), (2, 2)]
    assert [p["model_f_hz"] for p in data["pairs"]] == pytest.approx(fn, rel=1e-12)
    assert [abs(p["frequency_difference"]) for p in data["pairs"]] == pytest.approx([0, 0], abs=1e-3)
    table = run("fit", path, "--method", method, "--model", str(model), "--points", "a=m1,b=m2")
    assert "MAC against the model at a, b" in table.stdout and "model mode" in table.stdout


@pytest.mark.parametrize(("points", "message"), [
    ("a=m1,b=m9", "unknown DOF 'm9'"),
    ("a=m1,c=m2", "the FRF file has no channel 'c'"),
    ("a=m1", "at 2 points at least"),
    ("a=m1,a=m2", "channel 'a' is given twice"),
    ("a,b=m2", "'a' is not NAME=DOF"),
])
def test_bad_points_are_one_line(run, tmp_path, assert_one_line_error, points, message):
    path, _, _ = two_dof_frf(tmp_path / "frf.csv")
    model = tmp_path / "two.yaml"
    model.write_text(TWO_DOF)
    assert_one_line_error(run("fit", path, "--method", "lscf", "--model", str(model), "--points", points), 2,
                          message)


def test_model_and_points_go_together(run, tmp_path, assert_one_line_error):
    path, _, _ = two_dof_frf(tmp_path / "frf.csv")
    assert_one_line_error(run("fit", path, "--points", "a=m1,b=m2"), 2, "go together")


def test_from_a_hammer_test_to_the_rigs_modes(run, tmp_path, examples):
    """docs/signals.md's hammer test: examples/hammer_frf.csv is what vib frf --measured writes from the
    hammer records (byte for byte), and LSCF to order 20 against the rig's model (examples/test_pair.yaml:
    2.251 and 4.502 Hz, ζ 5 %, shapes (0.5, 1) and (−1, 1)) finds both modes within 0.2 % in frequency, ζ
    less the exponential window's 1/(2πfτ) (τ = T/ln 100 = 2.224 s, as vib frf reports it) within 1 % of
    0.05, the shapes within 0.01, MAC ≥ 0.9999 with the paired mode and the hand value 0.5²/(1.25·2) = 0.1
    off it (to 0.005)."""
    written = tmp_path / "hammer_frf.csv"
    r = run("frf", "--measured", "--input", str(examples / "hammer_force.csv"), "--output",
            str(examples / "hammer_accel.csv"), "--segments", "1", "--window", "exponential", "--f-max", "10",
            "--type", "accelerance", "-o", str(written))
    assert r.exit_code == 0, r.stderr
    shipped = (examples / "hammer_frf.csv").read_bytes()
    assert written.read_bytes() == shipped
    fitted = run("fit", str(examples / "hammer_frf.csv"), "--type", "accelerance", "--method", "lscf",
                 "--order", "20", "--model", str(examples / "test_pair.yaml"),
                 "--points", "table=table,top=top", "--format", "json")
    assert fitted.exit_code == 0, fitted.stderr
    data = json.loads(fitted.stdout)
    f = np.array([m["f_hz"] for m in data["modes"]])
    assert f == pytest.approx([2.2507907903927653, 4.501581580785531], rel=2e-3)
    tau = 2048 / 200 / np.log(100)  # the window ends at 1 % of its start
    zeta = np.array([m["damping_ratio"] for m in data["modes"]]) - 1 / (2 * np.pi * f * tau)
    assert zeta == pytest.approx([0.05, 0.05], rel=1e-2)
    np.testing.assert_allclose(data["modes"][0]["shape"], [0.5, 1.0], atol=0.01)
    np.testing.assert_allclose(data["modes"][1]["shape"], [1.0, -1.0], atol=0.01)
    M = np.array(data["mac"])
    assert M[0, 0] >= 0.9999 and M[1, 1] >= 0.9999
    assert M[0, 1] == pytest.approx(0.1, abs=5e-3) and M[1, 0] == pytest.approx(0.1, abs=5e-3)


def test_the_exponential_windows_damping_is_taken_off_exactly(run, tmp_path, assert_one_line_error):
    """A noise-free FRF of two modes measured through e^(−t/τ): each pole s moved to s − 1/τ with its
    residue kept (the window multiplies each mode's impulse response e^(st)); --window-tau gives
    back the structure's ωₙ and ζ, not ζ + 1/(ωτ) (0.012 added to ζ = 0.01 at 13 Hz here)."""
    tau = 1.0
    structure = [(4.0, 0.02, 1.0 + 0.3j), (13.0, 0.01, 0.5 - 0.2j)]  # (f Hz, ζ, residue)
    f = np.linspace(0.5, 25.0, 4001)
    s = 2j * np.pi * f
    h = np.zeros_like(s)
    for fn, zeta, residue in structure:
        wn = 2 * np.pi * fn
        pole = complex(-zeta * wn, wn * np.sqrt(1 - zeta**2)) - 1.0 / tau
        h += residue / (s - pole) + np.conj(residue) / (s - np.conj(pole))
    path = tmp_path / "windowed.csv"
    np.savetxt(path, np.column_stack([f, h.real, h.imag]), delimiter=",", header="f_hz,re_a,im_a",
               comments="", fmt="%.17g")
    plain = json.loads(run("fit", str(path), "--method", "lscf", "--order", "8", "--format", "json").stdout)
    r = run("fit", str(path), "--method", "lscf", "--order", "8", "--window-tau", str(tau),
            "--format", "json")
    assert r.exit_code == 0 and "1/τ = 1 1/s" in r.stderr, r.stderr
    modes = json.loads(r.stdout)["modes"]
    np.testing.assert_allclose([m["f_hz"] for m in modes], [4.0, 13.0], rtol=1e-7)
    np.testing.assert_allclose([m["damping_ratio"] for m in modes], [0.02, 0.01], rtol=1e-5)
    assert plain["modes"][1]["damping_ratio"] > 0.02  # without it: ζ + 1/(ωτ) ≈ 0.0222
    assert_one_line_error(run("fit", str(path), "--method", "lscf", "--order", "8", "--window-tau", "0.001"),
                          1, "mode 1", "not faster than the window's 1/τ")
