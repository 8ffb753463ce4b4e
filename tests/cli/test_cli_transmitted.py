"""vib frf --transmitted and --isolate: the force to ground per attachment, the isolation table,
and the refusals, one line each.

Expected values: the single oscillator m = 2 kg, k = 800 N/m (ωₙ = 20 rad/s) with a damper c or
modal damping ζ: TR = √(1 + (2ζr)²)/√((1 − r²)² + (2ζr)²), its crossover at r = √2, and the
static deflection g/ωₙ² = mg/k.
"""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

G = 9.80665
SDOF = """\
name: single DOF
masses: {m: 2.0}
springs: {k: {between: [ground, m], k: 800.0}}
dampers: {c: {between: [ground, m], c: 4.0}}
"""
ZETA = 4.0 / (2 * math.sqrt(1600.0))
MODAL = """\
name: modal
masses: {m: 2.0}
springs: {k: {between: [ground, m], k: 800.0}}
damping: {ratio: 0.15}
"""


def _tr(r, zeta):
    return math.sqrt(1 + (2 * zeta * r) ** 2) / math.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


def _table(text):
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], np.array(rows[1:], dtype=float)


def test_the_transmitted_table_has_each_attachment_and_the_total(run):
    header, values = _table(run("frf", "-", "--transmitted", "--f-min", "0.5", "--f-max", "8",
                                "--points", "31", "--format", "csv", input=SDOF).stdout)
    assert header == ["f_hz", "omega_rad_s", "k_tr_mag", "k_tr_phase_deg", "c_tr_mag", "c_tr_phase_deg",
                      "total_tr_mag", "total_tr_phase_deg"]
    w = values[:, 1]
    H = 1 / (800.0 - 2.0 * w**2 + 4j * w)
    np.testing.assert_allclose(values[:, 2], 800.0 * np.abs(H), rtol=1e-12)
    np.testing.assert_allclose(values[:, 4], 4.0 * w * np.abs(H), rtol=1e-12)
    np.testing.assert_allclose(values[:, 6], [_tr(x / 20.0, ZETA) for x in w], rtol=1e-12)
    np.testing.assert_allclose(values[:, 7], np.degrees(np.angle((800.0 + 4j * w) * H)), rtol=1e-10,
                               atol=1e-10)


def test_the_transmitted_summary_names_the_crossover(run):
    data = json.loads(run("frf", "-", "--transmitted", "--format", "json", input=SDOF).stdout)
    assert data["kind"] == "transmitted force" and data["input"] == "m" and data["unit"] == "1"
    assert [a["name"] for a in data["attachments"]] == ["k", "c"]
    (cross,) = [e for e in data["extrema"] if e["type"] == "crossover"]
    assert cross["attachment"] == "total" and cross["omega_rad_s"] == pytest.approx(20 * math.sqrt(2),
                                                                                     rel=1e-12)
    text = run("frf", "-", "--transmitted", input=SDOF).stdout
    assert "force transmitted to ground F_T/F for a force on m" in text and "crossover" in text


@pytest.mark.parametrize(("text", "zeta", "rows"), [(SDOF, ZETA, ["k", "c", "total"]),
                                                    (MODAL, 0.15, ["k", "damping.m", "total"])])
def test_the_isolation_table_is_the_textbook_one(run, text, zeta, rows):
    f_hz = 2.5 * 20 / (2 * math.pi)  # r = 2.5
    data = json.loads(run("frf", "-", "--isolate", repr(f_hz), "--format", "json", input=text).stdout)
    assert data["kind"] == "force" and [r["name"] for r in data["rows"]] == rows
    assert data["frequency_ratio"] == pytest.approx(2.5, rel=1e-12)
    total = data["rows"][-1]
    assert total["transmissibility"] == pytest.approx(_tr(2.5, zeta), rel=1e-12)
    assert total["isolation_percent"] == pytest.approx((1 - _tr(2.5, zeta)) * 100, rel=1e-12)
    assert data["static_deflection"] == pytest.approx(2.0 * G / 800.0, rel=1e-12)
    assert data["static_deflection_unit"] == "m"
    base = json.loads(run("frf", "-", "--base", "--isolate", repr(f_hz), "--format", "json",
                          input=text).stdout)
    assert base["kind"] == "base" and base["input"] is None
    assert base["rows"][0]["transmissibility"] == pytest.approx(_tr(2.5, zeta), rel=1e-12)
    table = run("frf", "-", "--isolate", repr(f_hz), input=text).stdout
    assert "frequency ratio r = ω/ω₁ = 2.5" in table and "δ = g/ω₁²" in table


def test_the_static_deflection_is_in_the_output_units(run, examples):
    data = json.loads(run("frf", str(examples / "us_press.yaml"), "--isolate", "30", "--format",
                          "json").stdout)
    w1 = data["omega_1_rad_s"]
    assert data["static_deflection_unit"] == "in"
    assert data["static_deflection"] == pytest.approx(G / w1**2 / 0.0254, rel=1e-12)


def test_transmitted_under_base_is_the_absolute_transmissibility(run):
    grid = ["--f-min", "0.5", "--f-max", "8", "--points", "31", "--format", "csv"]
    assert run("frf", "-", "--base", "--transmitted", *grid, input=SDOF).stdout == \
        run("frf", "-", "--base", *grid, input=SDOF).stdout


def test_a_transmitted_figure_is_drawn(run, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "tr.png"
    r = run("frf", "-", "--transmitted", "--points", "100", "--plot", str(out), input=SDOF)
    assert r.exit_code == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(("args", "fragments"), [
    (["--isolate", "0"], ["'--isolate'", "x>0"]),
    (["--isolate", "-3"], ["'--isolate'"]),
    (["--isolate", "nan"], ["'--isolate'", "nan"]),
    (["--isolate", "fast"], ["'--isolate'"]),
    (["--transmitted", "--type", "mobility"], ["--type is for the FRF of a DOF"]),
    (["--isolate", "3", "--response", "m2"], ["--response is for the FRF of a DOF"]),
    (["examples/bounce_pitch_matrix.yaml", "--transmitted"],
     ["'--transmitted'", "bounce_pitch_matrix.yaml", "a network"]),
    (["examples/engine_mounts.yaml", "--isolate", "10"], ["'--transmitted'", "engine_mounts.yaml"]),
    (["examples/free_free_pair.yaml", "--transmitted"], ["free_free_pair.yaml", "nothing is attached"]),
])
def test_bad_transmitted_options_are_one_line_usage_errors(run, assert_one_line_error, examples, args,
                                                          fragments, monkeypatch):
    monkeypatch.chdir(examples.parent)
    assert_one_line_error(run("frf", *args), 2, *fragments)
