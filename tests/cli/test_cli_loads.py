"""The command line with time-domain loads: tables found relative to the system file, special files
and symlinks, vib static, --relative, --solution, and start-up that does not pay for any of it."""

from __future__ import annotations

import csv
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

CHAIN = ("masses: {m1: 1, m2: 1}\nsprings:\n  k1: {between: [ground, m1], k: 4}\n"
         "  k2: {between: [m1, m2], k: 4}\n")


def rows(text: str) -> np.ndarray:
    return np.array([[float(v) for v in r] for r in list(csv.reader(io.StringIO(text)))[1:]])


@pytest.fixture
def project(tmp_path: Path) -> Path:
    """A folder with a system file that names a table beside it."""
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "load.csv").write_text("# a comment\nt,F\n0,0\n0.5,2\n\n1.5,-1\n3,0\n")
    (tmp_path / "system.yaml").write_text(CHAIN + "forces:\n  f: {on: m2, table: data/load.csv}\n")
    return tmp_path


def test_a_table_is_relative_to_the_system_file_not_the_current_directory(run, project, monkeypatch):
    monkeypatch.chdir(project / "data")
    result = run("response", str(project / "system.yaml"), "--t-end", "2", "--dt", "0.5")
    assert result.exit_code == 0, result.stderr
    x = rows(result.stdout)
    assert x.shape == (5, 3) and x[0].tolist() == [0.0, 0.0, 0.0] and np.abs(x[1:, 1:]).min() > 0


def test_from_stdin_a_table_is_relative_to_the_current_directory(run, project, monkeypatch):
    text = (project / "system.yaml").read_text()
    monkeypatch.chdir(project)
    ok = run("response", "-", "--t-end", "1", "--dt", "0.5", input=text)
    assert ok.exit_code == 0, ok.stderr
    monkeypatch.chdir(project / "data")
    missing = run("response", "-", input=text)
    assert missing.exit_code == 1 and "data/load.csv: no such file" in missing.stderr


def test_a_symlinked_table_is_followed_and_neither_is_touched(run, project):
    link = project / "link.csv"
    link.symlink_to(project / "data" / "load.csv")
    (project / "s2.yaml").write_text(CHAIN + "forces:\n  f: {on: m2, table: link.csv}\n")
    before = (project / "data" / "load.csv").read_bytes()
    a = run("response", str(project / "s2.yaml"), "--t-end", "2", "--dt", "0.5")
    b = run("response", str(project / "system.yaml"), "--t-end", "2", "--dt", "0.5")
    assert a.exit_code == 0 and a.stdout == b.stdout
    assert link.is_symlink() and (project / "data" / "load.csv").read_bytes() == before


def test_output_onto_a_table_is_refused(assert_one_line_error, run, project):
    table = project / "data" / "load.csv"
    before = table.read_bytes()
    for option in ("-o", "--plot"):
        target = str(table) if option == "-o" else str(table.with_suffix(".png"))
        result = run("response", str(project / "system.yaml"), option, target)
        if option == "-o":
            assert_one_line_error(result, 2, "a load table of the system")
    assert table.read_bytes() == before


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs named pipes")
def test_a_table_from_a_named_pipe_is_read_as_a_stream(project):
    fifo = project / "pipe.csv"
    os.mkfifo(fifo)
    (project / "s3.yaml").write_text(CHAIN + "forces:\n  f: {on: m2, table: pipe.csv}\n")
    writer = subprocess.Popen([sys.executable, "-c", f"open({str(fifo)!r}, 'w').write('t,F\\n0,0\\n1,1\\n')"])
    code = "import sys; from vibcli.cli import main; main(sys.argv[1:])"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    out = subprocess.run([sys.executable, "-c", code, "static", str(project / "s3.yaml"), "--at", "1",
                          "--format", "csv"], capture_output=True, text=True, timeout=60, env=env)
    writer.wait(timeout=10)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[2].startswith("m2,1.0,")  # the last row's value at its time


def test_table_with_more_columns_needs_column_and_takes_scale(run, tmp_path):
    (tmp_path / "rec.csv").write_text("time,north,east\n0,0,0\n1,0.5,2\n2,0,0\n")
    base = CHAIN + "forces:\n  f: {on: m1, table: rec.csv%s}\n"
    (tmp_path / "a.yaml").write_text(base % "")
    (tmp_path / "b.yaml").write_text(base % ", column: east, scale: 9.81")
    bad = run("static", str(tmp_path / "a.yaml"))
    assert bad.exit_code == 1 and "3 columns (time, north, east): name the value column" in bad.stderr
    good = run("static", str(tmp_path / "b.yaml"), "--at", "1", "--format", "json")
    data = json.loads(good.stdout)
    assert data["force"] == [2 * 9.81, 0.0]


def test_static_json_and_table(run, examples):
    result = run("static", str(examples / "sdld102.yaml"), "--format", "json")
    data = json.loads(result.stdout)
    assert data["dofs"] == ["x1", "x2", "x3"] and data["at_s"] is None
    np.testing.assert_allclose(data["displacement"], [0.75, 0.5, 0.25], rtol=1e-15)
    table = run("static", str(examples / "sdld102.yaml"))
    assert "x1       1    0.75" in table.stdout


def test_static_refuses_a_free_system(assert_one_line_error, run, tmp_path):
    path = tmp_path / "free.yaml"
    path.write_text("masses: {a: 1, b: 1}\nsprings: {s: {between: [a, b], k: 1}}\n"
                    "forces: {f: {on: a, step: 1}}\n")
    assert_one_line_error(run("static", str(path)), 1, "K is singular: the system has 1 rigid-body mode")


def test_relative_needs_base_motion_and_differs_by_the_ground(assert_one_line_error, run, tmp_path, examples):
    assert_one_line_error(run("response", str(examples / "sdld102.yaml"), "--relative"), 2, "--relative")
    path = tmp_path / "quake.yaml"
    (tmp_path / "acc.csv").write_text("t,a\n0,0\n0.1,2\n0.2,-2\n0.3,0\n")
    path.write_text(CHAIN + "base:\n  acceleration: {table: acc.csv}\n")
    absolute = rows(run("response", str(path), "--t-end", "1", "--dt", "0.25").stdout)
    relative = rows(run("response", str(path), "--t-end", "1", "--dt", "0.25", "--relative").stdout)
    ground = absolute[:, 1:] - relative[:, 1:]
    np.testing.assert_allclose(ground[:, 0], ground[:, 1], rtol=1e-12)  # every DOF moves with ground
    assert abs(ground[-1, 0]) > 0


def test_legacy_and_new_harmonic_base_forms_agree(run, tmp_path):
    spec = "amplitude: 0.01, frequency_hz: 1.5"
    old, new = tmp_path / "old.yaml", tmp_path / "new.yaml"
    old.write_text(CHAIN + f"base: {{{spec}}}\n")
    new.write_text(CHAIN + f"base:\n  displacement: {{{spec}}}\n")
    a = run("response", str(old), "--t-end", "2", "--dt", "0.1")
    b = run("response", str(new), "--t-end", "2", "--dt", "0.1")
    assert a.exit_code == 0 and a.stdout == b.stdout


def test_solution_prints_each_interval_and_json_the_initial_state(run, tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(CHAIN + "forces:\n  f: {on: m1, step: 4, start: 0.5}\n")
    table = run("response", str(path), "--solution", "--x1", "0.1")
    assert "x(0) = (0.1, 0) m" in table.stdout and "For 0 ≤ t < 0.5 s:" in table.stdout
    assert "For t ≥ 0.5 s:" in table.stdout and "x2(t) = 1 - " in table.stdout
    data = json.loads(run("response", str(path), "--solution", "--format", "json").stdout)
    assert data["initial_displacement"] == [0.0, 0.0] and data["intervals"][1]["start_s"] == 0.5
    assert data["intervals"][1]["end_s"] is None and len(data["intervals"][1]["formulas"]) == 2


def test_a_long_table_has_no_printed_closed_form(run, project):
    result = run("response", str(project / "system.yaml"), "--solution")
    assert result.exit_code == 0 and "Coordinates" in result.stdout  # 4 rows: printed
    many = project / "data" / "long.csv"
    many.write_text("t,F\n" + "".join(f"{i * 0.1},{i % 3}\n" for i in range(40)))
    (project / "long.yaml").write_text(CHAIN + "forces:\n  f: {on: m2, table: data/long.csv}\n")
    result = run("response", str(project / "long.yaml"), "--solution")
    assert result.exit_code == 0 and "No closed form printed" in result.stdout


def test_check_lists_the_loads(run, project):
    result = run("check", str(project / "system.yaml"), "--format", "json")
    force = json.loads(result.stdout)["forces"][0]
    assert force["kind"] == "table" and force["rows"] == 4 and force["file"] == "data/load.csv"


def test_modes_csv_start_up_imports_none_of_the_load_machinery():
    code = ("import sys; from vibcli.cli import main; "
            "main(['modes', '--format', 'csv'], standalone_mode=False); "
            "print('LOADED', sorted(m for m in sys.modules if m.startswith(('vibcli.analysis.loading', "
            "'vibcli.analysis.first_order', 'vibcli.io.tables', 'vibcli.model.signals', "
            "'vibcli.model.primitives', 'scipy', 'pint'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                         env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().endswith("LOADED []")
