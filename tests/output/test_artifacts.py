"""The artifact registry: kinds by extension, tables as CSV or JSON, figures by name, the one rule of
a command's results (data to -o, summary to stdout)."""

from __future__ import annotations

import csv
import importlib
import io
import json

import numpy as np
import pytest

from vibcli.errors import VibError
from vibcli.output.artifacts import FIGURES, KINDS, Table, deliver, write, write_table
from vibcli.output.files import Outputs
from vibcli.output.reports import Report


def _report(rows, header=("a", "b"), data=None, warnings=(), csv_warnings=()) -> Report:
    return Report(data if data is not None else {"rows": rows}, list(header), rows, lambda console: None,
                  warnings, csv_warnings=csv_warnings)


@pytest.mark.parametrize(("kind", "name", "fmt"), [
    ("table", "x.json", "json"), ("table", "x.JSON", "json"), ("table", "x.csv", "csv"),
    ("table", "x.txt", "csv"), ("table", "/dev/stdout", "csv"), ("figure", "m.SVG", "svg"),
    ("figure", "m.pdf", "pdf"), ("animation", "a.htm", "htm"), ("animation", "a.gif", "gif"),
    ("report", "r.pdf", "pdf"), ("report", "r.html", "html"),
])
def test_the_extension_picks_the_format(kind, name, fmt):
    assert KINDS[kind].extension(name) == fmt


@pytest.mark.parametrize(("kind", "name", "message"), [
    ("figure", "m.jpg", "cannot tell the figure format of 'm.jpg' from '.jpg' (valid: .png, .svg, .pdf)"),
    ("figure", "m", "cannot tell the figure format of 'm' from no extension (valid: .png, .svg, .pdf)"),
    ("animation", "a.avi", "cannot tell the animation format of 'a.avi' from '.avi' "
                           "(valid: .gif, .svg, .html, .htm, .mp4)"),
])
def test_a_name_without_a_known_extension_is_one_line_naming_the_valid_ones(kind, name, message):
    with pytest.raises(VibError) as caught:
        KINDS[kind].extension(name)
    assert str(caught.value) == message


def test_every_figure_and_writer_is_found_by_its_name():
    for name in [*FIGURES.values(), *(kind.writer for kind in KINDS.values())]:
        module, _, function = name.partition(":")
        assert callable(getattr(importlib.import_module(module), function)), name


def _blocks(rng, columns: int, sizes=(3, 0, 5, 1)):
    return [rng.standard_normal((n, columns)) * 10.0 ** rng.integers(-300, 300, (n, columns)) for n in sizes]


def test_a_table_as_json_holds_the_same_floats_as_its_csv_row_for_row():
    rng = np.random.default_rng(7)
    blocks = _blocks(rng, 3)
    expected = np.vstack(blocks)
    as_csv, as_json = io.BytesIO(), io.BytesIO()
    write_table(Table(["t", "x", "v"], iter(blocks)), as_csv, "csv")
    write_table(Table(["t", "x", "v"], iter(blocks)), as_json, "json")
    rows = list(csv.reader(io.StringIO(as_csv.getvalue().decode())))
    assert rows[0] == ["t", "x", "v"]
    assert np.array_equal(np.array(rows[1:], dtype=float), expected)  # both read back exactly
    document = json.loads(as_json.getvalue())
    assert document["columns"] == ["t", "x", "v"]
    assert np.array_equal(np.array(document["rows"], dtype=float), expected)


def test_an_empty_table_is_valid_json_and_progress_counts_every_row():
    counted: list[int] = []
    out = io.BytesIO()
    write_table(Table(["t"], [np.empty((0, 1)), np.ones((4, 1))], counted.append), out, "json")
    assert json.loads(out.getvalue()) == {"columns": ["t"], "rows": [[1.0]] * 4}
    assert counted == [0, 4]
    out = io.BytesIO()
    write_table(Table(["t"], []), out, "json")
    assert json.loads(out.getvalue()) == {"columns": ["t"], "rows": []}


def test_a_table_that_is_not_finite_is_refused_in_json():
    with pytest.raises(VibError, match="not finite"):
        write_table(Table(["x"], [np.array([[1.0], [np.inf]])]), io.BytesIO(), "json")


def _run(tmp_path, capfd, fmt, output, **results) -> tuple[str, str, dict[str, str]]:
    """stdout, stderr and the files written by ``deliver``."""
    for old in tmp_path.iterdir():
        old.unlink()
    with Outputs() as outputs:
        deliver(outputs, fmt, None if output is None else str(tmp_path / output), **results)
    files = {p.name: p.read_text() for p in tmp_path.iterdir()}
    captured = capfd.readouterr()
    return captured.out, captured.err, files


def test_the_data_goes_to_the_file_and_the_summary_to_stdout(tmp_path, capfd):
    summary = _report([[1, 2]], data={"peaks": [1]})
    data = Table(["f_hz", "H"], [np.array([[1.0, 0.5], [2.0, 0.25]])])
    out, err, files = _run(tmp_path, capfd, "json", "frf.json", summary=summary, data=data)
    assert json.loads(out) == {"peaks": [1]}
    assert json.loads(files["frf.json"]) == {"columns": ["f_hz", "H"], "rows": [[1.0, 0.5], [2.0, 0.25]]}


def test_format_csv_is_the_data_on_stdout_or_in_the_file(tmp_path, capfd):
    summary = _report([[1, 2]])
    data = Table(["f_hz", "H"], [np.array([[1.0, 0.5]])])
    out, err, files = _run(tmp_path, capfd, "csv", None, summary=summary, data=data)
    assert out == "f_hz,H\n1.0,0.5\n" and files == {}
    data = Table(["f_hz", "H"], [np.array([[1.0, 0.5]])])
    out, err, files = _run(tmp_path, capfd, "csv", "frf.csv", summary=summary, data=data)
    assert out == "" and files == {"frf.csv": "f_hz,H\n1.0,0.5\n"}


def test_a_command_whose_data_is_all_it_has_prints_it_only_without_a_file(tmp_path, capfd):
    report = _report([[1, 2]], warnings=("a warning",))
    out, err, files = _run(tmp_path, capfd, "csv", None, data=report)
    assert out == "a,b\n1,2\n" and files == {} and "a warning" in err
    out, err, files = _run(tmp_path, capfd, "table", "sweep.json", data=report)
    assert out == "" and json.loads(files["sweep.json"]) == {"rows": [[1, 2]]}
    assert "a warning" in err


def test_a_report_written_to_a_file_keeps_its_warnings(tmp_path, capfd):
    report = _report([[1, 2]], warnings=("the last row is not 0",), csv_warnings=("a rigid-body mode",))
    with Outputs() as outputs:
        write(outputs, "table", str(tmp_path / "r.csv"), report)
    err = capfd.readouterr().err
    assert "a rigid-body mode" in err and "the last row is not 0" in err
    with Outputs() as outputs:
        write(outputs, "table", str(tmp_path / "r.json"), report)
    err = capfd.readouterr().err
    assert "a rigid-body mode" not in err and "the last row is not 0" in err  # JSON holds the note
