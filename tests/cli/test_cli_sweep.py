"""vib sweep and vib tune on the command line: CSV and JSON layouts, -o, --plot, exit codes of bad
input (2 for a malformed option, 1 for a value the model refuses), the input never modified."""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

PAIR = ("name: pair\nmasses: {m1: 1, m2: 1}\nsprings:\n  k1: {between: [ground, m1], k: 1}\n"
        "  k2: {between: [ground, m2], k: k}\n  kc: {between: [m1, m2], k: 0.05}\nreference: {m: 1, k: 2}\n")


@pytest.fixture
def pair(tmp_path: Path) -> Path:
    path = tmp_path / "pair.yaml"
    path.write_text(PAIR)
    return path


def table(text: str) -> tuple[list[str], np.ndarray]:
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def test_csv_columns_values_and_the_closed_form(run, pair):
    r = run("sweep", str(pair), "--vary", "springs.k2.k=0.25k..0.75k", "--points", "5", "--format", "csv")
    assert r.exit_code == 0, r.stderr
    header, x = table(r.stdout)
    assert header == ["springs.k2.k_N_per_m", "omega_1_rad_s", "omega_2_rad_s"]
    np.testing.assert_allclose(x[:, 0], np.linspace(0.5, 1.5, 5), rtol=1e-15)  # k = 2 N/m
    v = x[:, 0]
    mean, half = (1 + v) / 2 + 0.05, np.sqrt(((1 - v) / 2) ** 2 + 0.05 ** 2)
    np.testing.assert_allclose(x[:, 1:], np.column_stack([np.sqrt(mean - half), np.sqrt(mean + half)]),
                               rtol=1e-13)


def test_the_table_reports_the_veering_and_json_has_the_fields(run, pair):
    r = run("sweep", str(pair), "--vary", "springs.k2.k=0.5..1.5", "--points", "21")
    assert r.exit_code == 0, r.stderr
    assert "veer" in r.stdout and "springs.k2.k ≈ 1 " in r.stdout
    j = json.loads(run("sweep", str(pair), "--vary", "springs.k2.k=0.5..1.5", "--points", "21",
                       "--format", "json").stdout)
    assert j["parameters"] == ["springs.k2.k"] and j["shape"] == [21] and j["method"] == "affine"
    assert len(j["omega_rad_s"]) == 21 and j["zeta"] is None and any("veer" in n for n in j["notes"])


def test_values_list_two_parameter_grid_and_output_file(run, pair, tmp_path):
    r = run("sweep", str(pair), "--vary", "masses.m1", "--values", "1,2,4", "--format", "csv")
    header, x = table(r.stdout)
    assert header[0] == "masses.m1_kg" and x[:, 0].tolist() == [1, 2, 4]
    out = tmp_path / "grid.csv"
    r = run("sweep", str(pair), "--vary", "masses.m1=1..2", "--vary", "springs.kc.k=0.1..0.3",
            "--points", "3", "-o", str(out), "--format", "csv")
    assert r.exit_code == 0 and r.stdout == "", r.stderr
    header, x = table(out.read_text())
    assert header[:2] == ["masses.m1_kg", "springs.kc.k_N_per_m"] and x.shape == (9, 4)
    assert x[:3, 1].tolist() == [0.1] * 3 and x[:3, 0].tolist() == [1.0, 1.5, 2.0]
    assert pair.read_text() == PAIR


def test_damping_and_frf_peak_columns(run, tmp_path):
    path = tmp_path / "sdof.yaml"
    path.write_text("masses: {m: 2}\nsprings: {k: {between: [ground, m], k: 50}}\n"
                    "dampers: {c: {between: [ground, m], c: 1}}\n")
    header, x = table(run("sweep", str(path), "--vary", "dampers.c.c=1..4", "--points", "4", "--what",
                          "damping", "--format", "csv").stdout)
    assert header == ["dampers.c.c_N_s_per_m", "omega_1_rad_s", "zeta_1"]
    np.testing.assert_allclose(x[:, 2], x[:, 0] / 20, rtol=1e-12)  # ζ = c/(2√(km))
    r = run("sweep", str(path), "--vary", "dampers.c.c=1..4", "--points", "4", "--what", "frf-peak",
            "--input", "m", "--format", "csv")
    header, x = table(r.stdout)
    assert header == ["dampers.c.c_N_s_per_m", "omega_1_rad_s", "peak_magnitude_m_per_N", "peak_f_hz"]
    z = x[:, 0] / 20
    np.testing.assert_allclose(x[:, 2], 1 / (2 * z * np.sqrt(1 - z * z) * 50), rtol=1e-9)


def test_plot_is_written(run, pair, tmp_path):
    png = tmp_path / "veer.png"
    r = run("sweep", str(pair), "--vary", "springs.k2.k=0.5..1.5", "--plot", str(png), "--format", "csv")
    assert r.exit_code == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(("args", "code", "fragment"), [
    (["--vary", "springs.k2.kk=1..2"], 2, "did you mean 'springs.k2.k'"),
    (["--vary", "springs.k2.k"], 2, "PATH=START..STOP"),
    (["--vary", "name=1..2"], 2, "'name' is not a number of the file (it is 'pair')"),
    (["--vary", "springs.k2=1..2"], 2, "did you mean 'springs.k2.k'"),
    (["--vary", "springs.k2.k=1-2"], 2, "PATH=START..STOP"),
    (["--vary", "springs.k2.k=1...2"], 2, "PATH=START..STOP"),
    (["--vary", "springs.k2.k=1..x"], 2, "expected a number or a multiple of k"),
    (["--vary", "springs.k2.k=-1..2", "--log"], 2, "must be positive"),
    (["--vary", "springs.k2.k=1..2", "--points", "1"], 2, "--points"),
    (["--vary", "springs.k2.k=1..2", "--input", "m1"], 2, "--what frf-peak"),
    (["--vary", "springs.k2.k=1..2", "--what", "frf-peak", "--input", "m9"], 2, "unknown DOF 'm9'"),
    (["--vary", "springs.k2.k=-1..2"], 1, "springs.k2.k = -1 (a varied value): stiffness must be positive"),
    (["--vary", "masses.m1=0..2"], 1, "masses.m1 = 0 (a varied value)"),
    (["--vary", "springs.k2.k=1..2", "--what", "frf-peak"], 1, "undamped"),
    ([], 2, "--vary"),
    (["--vary", "masses.m1", "--values", "1,2", "--log"], 2, "--log spaces the values of a range"),
    (["--vary", "masses.m1", "--values", "1,,2"], 2, "comma-separated"),
])
def test_bad_input_is_one_line_with_the_right_exit_code(run, pair, assert_one_line_error, args, code,
                                                        fragment):
    assert_one_line_error(run("sweep", str(pair), *args), code, fragment)
    assert pair.read_text() == PAIR


def test_tune_den_hartog_json(run, examples):
    r = run("tune", str(examples / "den_hartog.yaml"), "--vary", "springs.k2.k=100..300", "--minimize",
            "peak:main", "--format", "json")
    assert r.exit_code == 0, r.stderr
    j = json.loads(r.stdout)
    assert j["parameter"] == "springs.k2.k"
    mu = 0.05
    assert math.sqrt(j["value"] / 0.5) / 20 == pytest.approx(1 / (1 + mu), rel=1e-3)
    assert j["objective"] * 4000 == pytest.approx(math.sqrt(1 + 2 / mu), rel=2e-3)


def test_tune_target_and_its_errors(run, pair, assert_one_line_error):
    r = run("tune", str(pair), "--vary", "springs.kc.k=0.01..1", "--target", "omega_2=1.6", "--format", "csv")
    assert r.exit_code == 0, r.stderr
    [[name, value, objective]] = list(csv.reader(io.StringIO(r.stdout)))[1:]
    kc = float(value)
    # k2 = k = 2: ω₂² = (1 + 2)/2 + kc + √(1/4 + kc²) = 1.6²
    assert 1.5 + kc + math.sqrt(0.25 + kc * kc) == pytest.approx(2.56, rel=1e-12)
    assert name == "springs.kc.k" and float(objective) == pytest.approx(1.6, rel=1e-12)
    assert_one_line_error(run("tune", str(pair), "--vary", "springs.kc.k=0.01..1", "--target", "omega_2"),
                          2, "omega_J=W")
    assert_one_line_error(run("tune", str(pair), "--vary", "springs.kc.k=0.01..1", "--target",
                              "omega_2=9"), 2, "never 9")
    assert_one_line_error(run("tune", str(pair), "--vary", "springs.kc.k=0.01..1", "--minimize", "top:m1"), 2,
                          "peak:DOF")
    assert_one_line_error(run("tune", str(pair), "--vary", "springs.kc.k=0.01..1"), 2, "one goal")


def test_help_has_examples(run):
    for command in ("sweep", "tune"):
        r = run(command, "--help")
        assert r.exit_code == 0 and "Example:" in r.stdout and f"vib {command} examples/" in r.stdout


def test_vary_takes_values_with_units_and_reads_a_file_written_with_units(vib, examples):
    # examples/us_press.yaml: W = 800 lbf on k (lbf/in): ωn = √(k·g/W), g = 386.0886 in/s²
    # (9.80665 m/s² / 0.0254 m/in); the range is read in the key's dimension and swept in SI.
    out = vib("sweep", str(examples / "us_press.yaml"), "--vary",
              "springs.mounts.k=4000 lbf/in..12000 lbf/in", "--points", "3", "--format", "csv")
    assert out.exit_code == 0, out.stderr
    rows = list(csv.reader(io.StringIO(out.stdout)))
    assert rows[0] == ["springs.mounts.k_N_per_m", "omega_1_rad_s"]
    assert out.stderr == ("Warning: the file asks for US output units; vib sweep writes SI "
                          "(springs.mounts.k in N/m, ω in rad/s)\n")
    lbf_per_in = 0.45359237 * 9.80665 / 0.0254
    g_in = 9.80665 / 0.0254
    for row, k in zip(rows[1:], (4000, 8000, 12000)):
        assert float(row[0]) == pytest.approx(k * lbf_per_in, rel=1e-13)
        assert float(row[1]) == pytest.approx(math.sqrt(k * g_in / 800), rel=1e-12)


def test_tune_names_the_units_of_its_value_and_objective(run, pair, examples):
    r = run("tune", str(pair), "--vary", "springs.kc.k=0.01..1", "--target", "omega_2=1.6", "--format", "csv")
    assert r.stdout.splitlines()[0] == "parameter,value_N_per_m,objective_rad_per_s"
    data = json.loads(run("tune", str(pair), "--vary", "springs.kc.k=0.01..1", "--target", "omega_2=1.6",
                          "--format", "json").stdout)
    assert data["units"] == {"value": "N/m", "objective": "rad/s"}
    r = run("tune", str(examples / "den_hartog.yaml"), "--vary", "springs.k2.k=100..300", "--minimize",
            "peak:main")
    assert " N/m  (objective " in r.stdout and " m/N at " in r.stdout
    r = run("tune", str(examples / "us_press.yaml"), "--vary", "springs.mounts.k=4000 lbf/in..12000 lbf/in",
            "--target", "omega_1=60", "--format", "csv")
    assert r.exit_code == 0, r.stderr
    assert "writes SI (springs.mounts.k in N/m, ω in rad/s)" in r.stderr


def test_sweep_json_and_table_name_the_units(run, pair):
    data = json.loads(run("sweep", str(pair), "--vary", "springs.k2.k=0.5..1.5", "--points", "3", "--format",
                          "json").stdout)
    assert data["units"] == {"values": ["N/m"], "omega": "rad/s", "peak_magnitude": None, "peak_f": "Hz"}
    assert "springs.k2.k (N/m)" in run("sweep", str(pair), "--vary", "springs.k2.k=0.5..1.5", "--points",
                                       "3").stdout


def test_a_file_invalid_only_where_the_sweep_varies_it_still_sweeps_and_keeps_its_table(
        run, tmp_path, assert_one_line_error):
    """k2: 0 in the file, swept from 1 to 2: the sweep runs as before, and -o onto the load table the
    file reads is still refused (checked at a swept point, since the file as written builds no system)."""
    (tmp_path / "load.csv").write_text("t,F\n0,0\n1,1\n")
    path = tmp_path / "zero.yaml"
    path.write_text("masses: {m1: 1, m2: 1}\nsprings: {k1: {between: [ground, m1], k: 1}, "
                    "k2: {between: [m1, m2], k: 0}}\nforces: {f: {on: m2, table: load.csv}}\n")
    ok = run("sweep", str(path), "--vary", "springs.k2.k=1..2", "--points", "3", "--format", "csv")
    assert ok.exit_code == 0, ok.stderr
    golden = (math.sqrt(5) - 1) / 2  # k2 = 1: the notes' chain, ω₁ = 0.618
    assert float(ok.stdout.splitlines()[1].split(",")[1]) == pytest.approx(golden, rel=1e-12)
    before = (tmp_path / "load.csv").read_bytes()
    refused = run("sweep", str(path), "--vary", "springs.k2.k=1..2", "--points", "3",
                  "-o", str(tmp_path / "load.csv"))
    assert_one_line_error(refused, 2, "'-o'", "a load table of the system; refusing to overwrite it")
    assert (tmp_path / "load.csv").read_bytes() == before
