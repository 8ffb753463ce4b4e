"""``vib rsa``: the JSON the issue asks for, CSV, f_hz spectra, --g, and bad input (the numbers:
tests/analysis/test_rsa.py)."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest


def test_json_layout(run, examples):
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(examples / "design_spectrum.csv"),
            "--combine", "cqc", "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["dofs"] == ["floor1", "floor2", "floor3"] and data["combination"] == "cqc"
    assert [m["mode"] for m in data["modes"]] == [1, 2, 3]
    for m in data["modes"]:
        assert set(m) >= {"mode", "omega_rad_s", "sa", "displacement", "spring_forces", "base_shear"}
        assert len(m["displacement"]) == 3
    assert data["modes"][1]["displacement"] == pytest.approx([0.0005, 0.0005, -0.001], rel=1e-12)
    combined = data["combined"]
    assert len(combined["displacement"]) == 3
    assert list(combined["spring_forces"]) == ["storey1", "storey2", "storey3"]
    assert combined["base_shear"] == pytest.approx(combined["spring_forces"]["storey1"], rel=1e-12)


def test_csv_and_frequency_column_and_g(run, examples, tmp_path):
    # the same spectrum by f_hz = 1/T (T = 0 left out), in g
    g = 9.80665
    path = tmp_path / "f.csv"
    rows = [(4.0, 0.75), (2.0, 1.5), (1.0, 3.0), (0.5, 6.0), (0.1, 6.0), (0.05, 4.25)]
    path.write_text("f_hz,acceleration\n" + "".join(f"{1 / t!r},{a / g!r}\n" for t, a in rows))
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(path), "--g", "--format", "csv")
    assert r.exit_code == 0, r.stderr
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert [row["mode"] for row in rows] == ["1", "2", "3", "combined"]
    assert list(rows[0]) == ["mode", "period_s", "sa_m_per_s2", "displacement_floor1_m",
                             "displacement_floor2_m", "displacement_floor3_m", "force_storey1_N",
                             "force_storey2_N", "force_storey3_N", "base_shear_N"]
    assert float(rows[0]["sa_m_per_s2"]) == pytest.approx(6.0, rel=1e-14)
    assert float(rows[2]["sa_m_per_s2"]) == pytest.approx(2.5 + 35 * float(rows[2]["period_s"]), rel=1e-12)
    assert float(rows[1]["base_shear_N"]) == pytest.approx(30000.0, rel=1e-12)


def test_table(run, examples):
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(examples / "design_spectrum.csv"))
    assert r.exit_code == 0, r.stderr
    assert "Base shear (SRSS): 2.547e+05" in r.stdout and "storey3" in r.stdout


@pytest.mark.parametrize("text, fragment", [
    ("period_s,acceleration\n-0.1,1\n1,1\n", "a period is never negative"),
    ("period_s,acceleration\n0.1,1\n1,1\n", "outside the spectrum"),
    ("period_s,acceleration\n0,1\n1,-1\n", "never negative"),
    ("period_s,acceleration\n0,1\n", "at least 2 rows"),
    ("f_hz,acceleration\n0,1\n10,1\n", "f_hz must be positive"),
])
def test_bad_spectra(run, examples, tmp_path, monkeypatch, assert_one_line_error, text, fragment):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sp.csv").write_text(text)
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", "sp.csv")
    assert_one_line_error(r, 1, "sp.csv", fragment)


def test_direction_on_a_network_is_a_usage_error(run, examples, assert_one_line_error):
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(examples / "design_spectrum.csv"),
            "--direction", "x")
    assert_one_line_error(r, 2, "--direction", "rigid bodies only")


def test_plot_and_the_spectrum_is_never_overwritten(run, examples, tmp_path, assert_one_line_error):
    png = tmp_path / "rsa.png"
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(examples / "design_spectrum.csv"),
            "--plot", str(png), "--format", "csv")
    assert r.exit_code == 0, r.stderr
    assert png.read_bytes()[:4] == b"\x89PNG"
    spectrum = tmp_path / "s.png"
    spectrum.write_text("period_s,acceleration\n0,1\n10,1\n")
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(spectrum), "--plot", str(spectrum))
    assert_one_line_error(r, 2, "input file")
    assert spectrum.read_text() == "period_s,acceleration\n0,1\n10,1\n"


def test_us_output_and_units(run, examples):
    """A file with units: {system: US} gets its tables, CSV and JSON in in, lbf, in/s² (Γ and q for
    shapes mass-normalized in lbf·s²/in); the JSON keys as in SI, with a units object."""
    args = ("rsa", str(examples / "us_press.yaml"), "--spectrum", str(examples / "design_spectrum.csv"))
    us = json.loads(run(*args, "--format", "json").stdout)
    si = json.loads(run(*args, "--format", "json", "--units", "SI").stdout)
    inch, lbf = 0.0254, 0.45359237 * 9.80665
    slinch = lbf / inch
    assert us["units"]["system"] == "US" and us["units"]["sa"] == "in/s²"
    assert us["units"]["displacement"] == ["in"] and us["units"]["base_shear"] == "lbf"
    assert si["units"]["sa"] == "m/s²" and si["units"]["participation_factor"] == "√kg"
    mode_us, mode_si = us["modes"][0], si["modes"][0]
    assert set(mode_us) == set(mode_si)
    assert mode_us["sa"] == pytest.approx(mode_si["sa"] / inch, rel=1e-15)
    assert mode_us["displacement"][0] == pytest.approx(mode_si["displacement"][0] / inch, rel=1e-15)
    assert mode_us["base_shear"] == pytest.approx(mode_si["base_shear"] / lbf, rel=1e-15)
    gamma = mode_si["participation_factor"] / math.sqrt(slinch)
    assert mode_us["participation_factor"] == pytest.approx(gamma, rel=1e-15)
    # u = Γ·Sa/ω²·φ holds in US units too: the 1-DOF's φ = 1/√m
    mass = 800 / 386.08858267716535  # 800 lb in lbf·s²/in
    u = mode_us["modal_coordinate"] / math.sqrt(mass)
    assert u == pytest.approx(mode_us["displacement"][0], rel=1e-12)
    force = si["combined"]["spring_forces"]["mounts"] / lbf
    assert us["combined"]["spring_forces"]["mounts"] == pytest.approx(force, rel=1e-15)
    header = run(*args, "--format", "csv").stdout.splitlines()[0]
    assert header == "mode,period_s,sa_in_per_s2,displacement_press_in,force_mounts_lbf,base_shear_lbf"
    table = run(*args)
    assert "Sa (in/s²)" in table.stdout and "base shear (lbf)" in table.stdout
    assert "Warning" not in table.stderr


def test_units_of_a_model_of_bodies(run, examples):
    r = run("rsa", str(examples / "engine_mounts.yaml"), "--spectrum", str(examples / "design_spectrum.csv"),
            "--direction", "z", "--format", "csv")
    assert r.exit_code == 0, r.stderr
    header = r.stdout.splitlines()[0].split(",")
    assert header[2] == "sa_m_per_s2" and header[-1] == "base_shear_N"
    assert "displacement_engine.z_m" in header and "displacement_engine.rx_rad" in header
    assert "force_front_left.z_N" in header


@pytest.mark.parametrize("sa", [1e150, 1e300])
def test_huge_spectra_are_computed_in_scale(run, examples, tmp_path, sa):
    """Sa = 1e150 wrote inf in the combined spring forces (their squares overflow) and 1e300 an SRSS
    of ∞: every response is linear in Sa, so each is the Sa = 1 one times Sa, to rounding."""
    path = tmp_path / "big.csv"
    for value, name in ((1.0, "one.csv"), (sa, "big.csv")):
        (tmp_path / name).write_text(f"period_s,acceleration\n0,{value!r}\n10,{value!r}\n")
    one = json.loads(run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(tmp_path / "one.csv"),
                         "--format", "json").stdout)
    for combination in ("srss", "cqc", "abs"):
        r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(path), "--format", "json",
                "--combine", combination)
        assert r.exit_code == 0, r.stderr
        big = json.loads(r.stdout)["combined"]
        ref = json.loads(run("rsa", str(examples / "shear_frame.yaml"), "--spectrum",
                             str(tmp_path / "one.csv"), "--format", "json", "--combine",
                             combination).stdout)["combined"]
        np.testing.assert_allclose(big["displacement"], np.array(ref["displacement"]) * sa, rtol=1e-13)
        np.testing.assert_allclose(list(big["spring_forces"].values()),
                                   np.array(list(ref["spring_forces"].values())) * sa, rtol=1e-13)
        assert big["base_shear"] == pytest.approx(ref["base_shear"] * sa, rel=1e-13)
    table = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(path)).stdout
    assert "∞" not in table and "inf" not in table and "nan" not in table
    assert one["combined"]["base_shear"] > 0


def test_a_spectrum_beyond_double_precision_is_refused(run, examples, tmp_path, assert_one_line_error):
    (tmp_path / "sp.csv").write_text("period_s,acceleration\n0,1e308\n10,1e308\n")
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(tmp_path / "sp.csv"))
    assert_one_line_error(r, 1, "sp.csv", "beyond double range")
    assert r.stdout == ""


@pytest.mark.parametrize("column, scale", [("acceleration_in_per_s2", 0.0254),
                                           ("pseudo_acceleration_g", 9.80665),
                                           ("pseudo_acceleration_m_per_s2", 1.0)])
def test_a_spectrum_column_may_name_its_unit(run, examples, tmp_path, column, scale):
    (tmp_path / "sp.csv").write_text(f"period_s,{column}\n0,{2.5 / scale!r}\n0.1,{6 / scale!r}\n"
                                     f"0.5,{6 / scale!r}\n")
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(tmp_path / "sp.csv"), "--format",
            "json")
    assert r.exit_code == 0, r.stderr
    assert json.loads(r.stdout)["modes"][1]["base_shear"] == pytest.approx(30000.0, rel=1e-12)


def test_g_with_a_column_naming_its_unit_is_a_usage_error(run, examples, tmp_path, assert_one_line_error):
    (tmp_path / "sp.csv").write_text("period_s,acceleration_m_per_s2\n0,1\n10,1\n")
    r = run("rsa", str(examples / "shear_frame.yaml"), "--spectrum", str(tmp_path / "sp.csv"), "--g")
    assert_one_line_error(r, 2, "--g", "names its unit")
