"""vib fit's curve fits on the command line: --method lscf and circle on a synthesised three-mode FRF file
(1 % noise, the closed-form sum of modes), LSCF's choices of poles, its figures, and bad options one line
each."""

from __future__ import annotations

import json

import numpy as np
import pytest
from modal_synthesis import FN, SHAPES, ZETA, noisy, synthesised


def frf_file(path, lines=4001, noise=0.01, kind="receptance"):
    """A CSV (f_hz, re_NAME, im_NAME for channels a … d) of the three-mode FRF of the given type
    (tests/modal_synthesis.py), each value times (1 + noise·n), n complex Gaussian (seeded)."""
    f = np.linspace(0.5, 40.0, lines)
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
    (["--method", "lscf", "--order", "1"], 2, "'--order': 1 is not in the range x>=2"),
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
