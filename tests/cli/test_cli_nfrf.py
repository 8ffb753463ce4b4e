"""``vib nfrf``: the curve's CSV and JSON against the library's harmonic balance (which its own tests check
against independent truth), the jumps against the one-harmonic frequency–response equation, the figure,
and the refusals in one line."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest
from scipy import optimize

import vibcli
from vibcli.analysis.harmonic_balance import nonlinear_frf

ARGS = ("--input", "m", "--amplitude", "2", "--f-min", "1", "--f-max", "4")


@pytest.fixture(scope="module")
def example(examples):
    return str(examples / "duffing_jump.yaml")


def test_the_csv_is_the_librarys_curve(run, example):
    r = run("nfrf", example, *ARGS, "--points", "200", "--format", "csv")
    assert r.exit_code == 0, r.stderr
    rows = list(csv.reader(io.StringIO(r.stdout)))
    assert rows[0] == ["f_hz", "omega_rad_s", "m_amplitude", "m_max", "stable"]
    table = np.array(rows[1:], dtype=float)
    s = vibcli.load(example)
    expected = nonlinear_frf(s, 0, 2.0, 2 * math.pi, 8 * math.pi, points=200)
    np.testing.assert_array_equal(table[:, 1], expected.omega)
    np.testing.assert_allclose(table[:, 0], expected.omega / (2 * math.pi), rtol=1e-15)
    np.testing.assert_array_equal(table[:, 2], expected.amplitude[:, 0])
    np.testing.assert_array_equal(table[:, 3], expected.peak[:, 0])
    assert set(table[:, 4]) == {0.0, 1.0}
    assert table[0, 0] == 1.0 and table[-1, 0] == 4.0


def test_the_jumps_are_the_one_harmonic_equations_with_one_harmonic(run, example):
    """--harmonics 1: the folds of [(k − mω² + ¾k₃A²)² + (cω)²]A² = F² (solved here) to 1e-8."""
    r = run("nfrf", example, *ARGS, "--harmonics", "1", "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    assert set(data) >= {"curve", "jumps", "backbone", "harmonics"}
    assert data["curve"]["columns"][:3] == ["f_hz", "omega_rad_s", "m_amplitude"]
    k, k3, c, m, F = 100.0, 1e4, 1.0, 1.0, 2.0

    def equations(p):
        A, w = p
        g = k - m * w**2 + 0.75 * k3 * A**2
        magnitude = g**2 + (c * w) ** 2
        return [magnitude * A**2 - F**2, 2 * g * 1.5 * k3 * A**3 + 2 * magnitude * A]

    assert [(j["sweep"], j["jump"]) for j in data["jumps"]] == [("up", "down"), ("down", "up")]
    for j in data["jumps"]:
        A, w = optimize.fsolve(equations, [j["amplitude"]["m"] * 1.01, j["omega_rad_s"] * 1.001], xtol=1e-12)
        assert j["omega_rad_s"] == pytest.approx(w, rel=1e-8)
        assert j["f_hz"] == pytest.approx(w / (2 * math.pi), rel=1e-8)
    # the backbone with one harmonic: ω² = k/m + ¾(k₃/m)A² exactly
    bb = data["backbone"]
    A = np.array(bb["amplitude"]["m"])
    np.testing.assert_allclose(np.array(bb["omega_rad_s"]) ** 2, k / m + 0.75 * k3 / m * A**2, rtol=1e-10)


def test_the_table_names_the_jumps_and_o_gets_the_curve(run, example, tmp_path):
    out = tmp_path / "curve.json"
    r = run("nfrf", example, *ARGS, "-o", str(out))
    assert r.exit_code == 0, r.stderr
    assert "jump" in r.stdout and "Backbone of mode 1" in r.stdout
    data = json.loads(out.read_text())
    assert data["columns"] == ["f_hz", "omega_rad_s", "m_amplitude", "m_max", "stable"]
    assert len(data["rows"]) > 100


def test_the_plot_is_written(run, example, tmp_path):
    pytest.importorskip("matplotlib")
    path = tmp_path / "jump.png"
    r = run("nfrf", example, *ARGS, "--points", "100", "--plot", str(path))
    assert r.exit_code == 0, r.stderr
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_linear_model_is_refused_naming_vib_frf(run, examples, assert_one_line_error):
    assert_one_line_error(run("nfrf", str(examples / "two_dof.yaml"), "--amplitude", "1", "--f-min", "0.1",
                              "--f-max", "1"), 1, "no nonlinear element", "vib frf")


@pytest.mark.parametrize(("args", "code", "fragment"), [
    (("--input", "nowhere", "--amplitude", "2", "--f-min", "1", "--f-max", "4"), 2, "unknown DOF 'nowhere'"),
    (("--input", "m", "--amplitude", "2", "--f-min", "4", "--f-max", "4"), 2, "must be below --f-max"),
    (("--input", "m", "--amplitude", "2", "--f-min", "5", "--f-max", "4"), 2, "'--f-min'"),
    (("--input", "m", "--amplitude", "0", "--f-min", "1", "--f-max", "4"), 2, "'--amplitude'"),
    (("--input", "m", "--amplitude", "2", "--f-min", "1"), 2, "--f-max"),
    (("--input", "m", "--amplitude", "2", "--f-min", "1", "--f-max", "4", "--harmonics", "0"), 2,
     "'--harmonics'"),
])
def test_bad_options_are_one_line(run, example, assert_one_line_error, args, code, fragment):
    assert_one_line_error(run("nfrf", example, *args), code, fragment)
