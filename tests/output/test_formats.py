"""The format registry: one small class per format, each rendering any report whole."""

from __future__ import annotations

import csv
import io
import json

import pytest

import vibcli
from vibcli.output import formats
from vibcli.output.reports import modes_report


@pytest.fixture(scope="module")
def seed_report():
    system = vibcli.load()
    return modes_report(vibcli.modes(system))


def test_the_registry_is_the_formats_the_cli_offers():
    assert formats.FORMATS == tuple(formats.REGISTRY) == ("table", "csv", "json")
    assert all(f.name == name for name, f in formats.REGISTRY.items())


def test_each_format_renders_the_seed_modes(seed_report):
    # Rao ch. 5's chain: ω = 0.618 and 1.618 √(k/m), (√5 ∓ 1)/2.
    golden = [(5 ** 0.5 - 1) / 2, (5 ** 0.5 + 1) / 2]
    data = json.loads(formats.render(seed_report, "json"))
    assert [m["omega_rad_s"] for m in data["modes"]] == pytest.approx(golden, rel=1e-14)
    rows = list(csv.reader(io.StringIO(formats.render(seed_report, "csv"))))
    assert [float(r[rows[0].index("omega_rad_s")]) for r in rows[1:]] == pytest.approx(golden, rel=1e-14)
    table = formats.render(seed_report, "table")
    assert "0.618" in table and "1.618" in table


def test_a_report_specific_format_comes_from_the_report(seed_report):
    import dataclasses

    special = dataclasses.replace(seed_report, extra={"latex": lambda: "\\\\omega\n"})
    assert formats.render(special, "latex") == "\\\\omega\n"


def test_a_non_finite_result_is_refused_by_json_not_written_as_null(seed_report):
    import dataclasses

    bad = dataclasses.replace(seed_report, data={"omega_rad_s": [float("nan")]})
    with pytest.raises(vibcli.VibError, match="not finite"):
        formats.render(bad, "json")


def test_json_writes_numpy_rows_as_lists_either_way(seed_report):
    # modes' shapes are rows of numpy arrays in report.data: orjson writes them as lists; so does the
    # json module (taken for an exact integer beyond 64 bits); a NaN inside an array is refused.
    import dataclasses

    import numpy as np

    rows = np.array([[1.5, -0.25], [1e-300, 3.0]])
    for data in ({"shape": rows[1]}, {"shape": rows[1], "big": 2**70}):
        text = formats.render(dataclasses.replace(seed_report, data=data), "json")
        assert json.loads(text) == {**data, "shape": [1e-300, 3.0]}
    data = json.loads(formats.render(seed_report, "json"))
    assert data["modes"][1]["shape"] == seed_report.data["modes"][1]["shape"].tolist()
    with pytest.raises(vibcli.VibError, match="not finite"):
        formats.render(dataclasses.replace(seed_report, data={"shape": np.array([1.0, np.nan])}), "json")


def _numeric_csv_by_lines(rows) -> str:
    """The CSV writer's earlier form: the block's text split into lines, the empty cells put back per
    line, each line joined to its labels."""
    import numpy as np

    from vibcli.output.csv_text import format_rows

    values = np.asarray(rows.values, dtype=float)
    empty = np.isnan(values)
    lines = format_rows(np.where(empty, 0.0, values)).decode("ascii").split("\n")[:-1]
    for i in np.flatnonzero(empty.any(axis=1)):
        cells = lines[i].split(",")
        for j in np.flatnonzero(empty[i]):
            cells[j] = ""
        lines[i] = ",".join(cells)
    if rows.labels:
        lines = [",".join([*(str(c) for c in label), line]) for label, line in zip(rows.labels, lines)]
    return "\n".join(lines) + ("\n" if lines else "")


@pytest.mark.parametrize("labelled", [False, True])
@pytest.mark.parametrize("shape", [(0, 3), (1, 1), (7, 3), (40, 45)])
def test_numeric_csv_rows_are_the_lines_of_the_block_with_their_labels(labelled, shape):
    import numpy as np

    from vibcli.output.reports import NumericRows

    rng = np.random.default_rng(shape[0] * 100 + shape[1])
    values = rng.standard_normal(shape) * 10.0 ** rng.integers(-20, 20, shape)
    values[rng.random(shape) < 0.1] = np.nan  # empty cells
    labels = [[i + 1, f"m{i}", "φ"] for i in range(shape[0])] if labelled else []
    rows = NumericRows(labels, values)
    assert formats._numeric_csv(rows) == _numeric_csv_by_lines(rows)
    clean = NumericRows(labels, np.nan_to_num(values))  # no empty cell: the labels and the text alone
    assert formats._numeric_csv(clean) == _numeric_csv_by_lines(clean)


def test_the_modes_json_of_a_damped_chain_is_orjsons_of_the_lists(monkeypatch):
    # The shapes (real and complex) go out as arrays by orjson itself, not through the json module's
    # fallback (slow: 25 s for a 1000-mass chain), in exactly the text of the lists they hold.
    import numpy as np
    import orjson

    text = ("masses: {a: 1, b: 2, c: 1}\nsprings: {k1: {between: [ground, a], k: 10}, k2: {between: [a, b], "
            "k: 20}, k3: {between: [b, c], k: 5}}\ndampers: {d: {between: [ground, a], c: 0.7}}\n")
    system = vibcli.loads(text)
    report = modes_report(vibcli.modes(system), damped=vibcli.damped_modes(system))
    assert isinstance(report.data["modes"][0]["shape_complex"], np.ndarray)

    def lists(item):
        if isinstance(item, dict):
            return {k: lists(v) for k, v in item.items()}
        if isinstance(item, list):
            return [lists(v) for v in item]
        return item.tolist() if isinstance(item, np.ndarray) else item

    expected = orjson.dumps(lists(report.data), option=orjson.OPT_INDENT_2).decode() + "\n"

    def no_fallback(*args, **kwargs):
        raise AssertionError("the json module's fallback was taken")

    monkeypatch.setattr(json, "dumps", no_fallback)
    assert formats.render(report, "json") == expected
