"""`vib modes` through click's CliRunner: every format, every error's exact text."""

from __future__ import annotations

import csv
import io
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from vibcli import __version__

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"  # for the parametrize list
GOLDEN = (1 + math.sqrt(5)) / 2  # 1.618..., so ω₁ = 1/φ and ω₂ = φ for m = k = 1


def test_default_table_shows_the_lecture_notes_numbers(run):
    r = run("modes")
    assert r.exit_code == 0 and r.stderr == ""
    out = r.stdout
    assert "(ω/ω₀)⁴ - 3(ω/ω₀)² + 1 = 0" in out
    assert "ω₀ = √(k/m) = 1 rad/s, from the reference m = 1 kg, k = 1 N/m" in out
    rows = [line.split() for line in out.splitlines()
            if len(line.split()) == 7 and line.split()[0] in ("1", "2")]
    assert rows[0][:2] == ["1", "0.618"] and rows[1][:2] == ["2", "1.618"]
    # mode, ω, f, T, ω/ω₀, A_m1, A_m2 — compared with the closed form at 4 figures
    for row, omega in zip(rows, [1 / GOLDEN, GOLDEN]):
        values = [float(v) for v in row[1:]]
        expected = [omega, omega / (2 * math.pi), 2 * math.pi / omega, omega]
        np.testing.assert_allclose(values[:4], expected, rtol=5e-4)
    assert rows[0][5:] == ["0.618", "1"] and rows[1][5:] == ["-1.618", "1"]
    assert "\x1b[" not in out  # not a terminal: no colour codes


def test_csv_header_is_stable_and_numbers_are_full_precision(run):
    r = run("modes", "--format", "csv")
    assert r.exit_code == 0
    lines = r.stdout.splitlines()
    assert lines[0] == "mode,omega_rad_s,f_hz,period_s,ratio,shape_m1,shape_m2"
    rows = list(csv.reader(io.StringIO(r.stdout)))[1:]
    assert len(rows) == 2
    values = np.array(rows, dtype=float)
    np.testing.assert_allclose(values[:, 1], [1 / GOLDEN, GOLDEN], rtol=1e-14)
    np.testing.assert_allclose(values[:, 2], values[:, 1] / (2 * math.pi), rtol=1e-14)
    np.testing.assert_allclose(values[:, 5], [1 / GOLDEN, -GOLDEN], rtol=1e-14)


def test_json_document(run):
    r = run("modes", "--format", "json")
    data = json.loads(r.stdout)
    assert data["dofs"] == ["m1", "m2"] and data["omega0_rad_s"] == 1.0
    assert data["characteristic_polynomial"] == [1, -3, 1]
    assert data["characteristic_polynomial_exact"] == ["1", "-3", "1"]
    assert data["source"] == "built-in default" and data["normalization"] == "last"
    m1, m2 = data["modes"]
    assert (m1["mode"], m2["mode"]) == (1, 2)
    assert m1["omega_rad_s"] == pytest.approx(1 / GOLDEN, rel=1e-14)
    assert m1["period_s"] == pytest.approx(2 * math.pi * GOLDEN, rel=1e-14)
    assert m2["shape"] == pytest.approx([-GOLDEN, 1.0], rel=1e-14)
    assert m1["ratio"] == pytest.approx(m1["omega_rad_s"], rel=0)


def test_json_mass_normalization_and_matrices(examples, run, tmp_path):
    path = examples / "unequal_masses.yaml"
    data = json.loads(run("modes", str(path), "--normalize", "mass", "--matrices",
                          "--format", "json").stdout)
    M, K = np.array(data["mass_matrix"]), np.array(data["stiffness_matrix"])
    np.testing.assert_array_equal(M, np.diag([10.0, 5.0]))
    np.testing.assert_array_equal(K, [[4000, -2000], [-2000, 2000]])
    phi = np.array([m["shape"] for m in data["modes"]]).T
    np.testing.assert_allclose(phi.T @ M @ phi, np.eye(2), atol=1e-12)
    for mode in data["modes"]:
        w2 = mode["omega_rad_s"] ** 2
        shape = np.array(mode["shape"])
        np.testing.assert_allclose(K @ shape, w2 * (M @ shape), rtol=1e-11)


def test_free_free_rigid_mode_in_every_format(examples, run):
    path = str(examples / "free_free_pair.yaml")
    data = json.loads(run("modes", path, "--format", "json").stdout)
    assert data["modes"][0]["omega_rad_s"] == 0.0 and data["modes"][0]["period_s"] is None
    assert data["modes"][0]["shape"] == [1.0, 1.0]
    assert data["modes"][1]["omega_rad_s"] == pytest.approx(math.sqrt(6e5 * 2500 / 1.5e6), rel=1e-13)
    rows = run("modes", path, "--format", "csv").stdout.splitlines()
    assert rows[1].startswith("1,0.0,0.0,,0.0,")  # no period for a rigid-body mode
    table = run("modes", path).stdout
    assert "1 rigid-body mode (ω = 0)" in table and "∞" in table


def test_stdin(examples, run):
    text = (examples / "two_dof.yaml").read_text()
    r = run("modes", "-", "--format", "csv", input=text)
    assert r.exit_code == 0 and r.stdout.splitlines()[1].startswith("1,0.618033988749")


def test_help_and_version(run):
    assert "Example" in run("--help").stdout
    assert "Example" in run("modes", "--help").stdout
    assert run("--version").stdout == f"vib, version {__version__}\n"


@pytest.mark.parametrize("args, code, message", [
    (["modes", "nope.yaml"], 1, "Error: nope.yaml: no such file\n"),
    (["modes", "--format", "xml"], 2,
     "Error: Invalid value for '--format': 'xml' is not one of 'table', 'csv', 'json'. "
     "(see 'vib modes --help')\n"),
    (["modes", "--normalize", "first"], 2,
     "Error: Invalid value for '--normalize': 'first' is not one of 'last', 'max', 'mass'. "
     "(see 'vib modes --help')\n"),
    (["modes", "--digits", "0"], 2,
     "Error: Invalid value for '--digits': 0 is not in the range 1<=x<=17. "
     "(see 'vib modes --help')\n"),
    (["mode"], 2, "Error: No such command 'mode'. Did you mean 'modes'? (see 'vib --help')\n"),
    (["modes", "a.yaml", "b.yaml"], 2, "Error: Got unexpected extra argument (b.yaml) "
                                      "(see 'vib modes --help')\n"),
])
def test_errors_are_one_line(run, args, code, message):
    r = run(*args)
    assert (r.exit_code, r.stdout, r.stderr) == (code, "", message)


def test_invalid_file_is_exit_1_with_file_line_key(run, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("masses:\n  m1: 1\nsprings:\n  k1: {between: [ground, m9], k: 1}\n")
    r = run("modes", str(bad))
    assert r.exit_code == 1 and r.stdout == ""
    assert r.stderr == (f"Error: {bad}:4: springs.k1.between: unknown body 'm9' "
                        "(valid: ground, m1)\n")


#: The examples of nonlinear models (a Duffing spring, a friction damper, a pendulum's large angle): vib
#: modes refuses them.
NONLINEAR = ("duffing.yaml", "duffing_driven.yaml", "duffing_jump.yaml", "friction_damper.yaml",
             "large_pendulum.yaml")


@pytest.mark.parametrize("example", sorted(p.name for p in EXAMPLES.glob("*.yaml")))
@pytest.mark.parametrize("fmt", ["table", "csv", "json"])
def test_every_example_runs_in_every_format(examples, run, example, fmt):
    r = run("modes", str(examples / example), "--format", fmt, "--matrices")
    if example in NONLINEAR:  # no modes: refused in one line, naming the nonlinear element
        assert r.exit_code == 1 and "the modal analysis needs a linear system" in r.stderr
        return
    assert r.exit_code == 0, r.stderr
    # a rigid-body mode is said in the table and JSON; CSV has no room for it, so stderr says it
    rigid = "Warning: 1 rigid-body mode (ω = 0): the system is not fully restrained\n"
    assert r.stderr == (rigid if fmt == "csv" and example == "free_free_pair.yaml" else "")


def test_csv_path_imports_neither_scipy_nor_rich():
    code = ("import sys; from vibcli.cli import main; main(['modes', '--format', 'csv'], "
            "standalone_mode=False); "
            "print('LOADED', sorted(m for m in ('scipy', 'rich', 'matplotlib', 'sympy', 'pint') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.splitlines()[-1] == "LOADED []"


def test_json_modal_mass_and_residual_against_independent_products(examples, run):
    data = json.loads(run("modes", str(examples / "unequal_masses.yaml"), "--matrices",
                          "--format", "json").stdout)
    M, K = np.array(data["mass_matrix"]), np.array(data["stiffness_matrix"])
    for mode in data["modes"]:
        phi, w2 = np.array(mode["shape"]), mode["omega_rad_s"] ** 2
        assert mode["modal_mass"] == pytest.approx(phi @ M @ phi, rel=1e-14)
        # the documented ∞-norm residual ‖Kφ − ω²Mφ‖ / ((‖K‖ + ω²‖M‖)‖φ‖), recomputed here
        scale = (np.abs(K).sum(axis=1).max() + w2 * np.abs(M).sum(axis=1).max()) * np.abs(phi).max()
        assert mode["residual"] < 1e-14
        assert np.abs(K @ phi - w2 * (M @ phi)).max() / scale < 1e-14
