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
