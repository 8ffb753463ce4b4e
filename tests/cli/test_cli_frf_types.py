"""vib frf --type (receptance, mobility, accelerance) and --plot-type (bode, nyquist, real-imag):
the CSV columns and units each type names, its features on stdout, and the refusals.

Expected values: the single oscillator m = 2 kg, k = 800 N/m, c = 4 N·s/m, whose mobility
|iωH| = 1/|c + i(mω − k/ω)| peaks at ωₙ = 20 rad/s exactly, 1/c = 0.25 m/(N·s) high.
"""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

SDOF = """\
name: single DOF
masses: {m: 2.0}
springs: {k: {between: [ground, m], k: 800.0}}
dampers: {c: {between: [ground, m], c: 4.0}}
"""


def _table(text):
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], np.array(rows[1:], dtype=float)


@pytest.mark.parametrize(("kind", "columns", "unit", "power"), [
    (None, ["m_mag", "m_phase_deg"], "m/N", 0),
    ("receptance", ["m_mag", "m_phase_deg"], "m/N", 0),
    ("mobility", ["m_mobility_mag", "m_mobility_phase_deg"], "m/(N·s)", 1),
    ("accelerance", ["m_accelerance_mag", "m_accelerance_phase_deg"], "m/(N·s²)", 2),
])
def test_each_type_names_its_columns_and_unit(run, kind, columns, unit, power):
    chosen = [] if kind is None else ["--type", kind]
    grid = ["--f-min", "0.5", "--f-max", "6", "--points", "41"]
    header, values = _table(run("frf", "-", *grid, *chosen, "--format", "csv", input=SDOF).stdout)
    assert header == ["f_hz", "omega_rad_s", *columns]
    w = values[:, 1]
    H = 1 / (800.0 - 2.0 * w**2 + 4j * w) * (1j * w) ** power  # the closed form of each type
    np.testing.assert_allclose(values[:, 2], np.abs(H), rtol=1e-12)
    np.testing.assert_allclose(values[:, 3], np.degrees(np.angle(H)), rtol=1e-10, atol=1e-10)
    data = json.loads(run("frf", "-", *grid, *chosen, "--format", "json", input=SDOF).stdout)
    assert data["unit"] == unit and data["kind"] == (kind or "receptance")
    text = run("frf", "-", *grid, *chosen, input=SDOF).stdout
    assert f"|H| ({unit})" in text and f"{kind or 'receptance'} " in text


def test_the_mobility_features_on_stdout_are_those_of_the_mobility(run):
    r = run("frf", "-", "--f-min", "1", "--f-max", "6", "--points", "20001", "--type", "mobility",
            "--format", "json", input=SDOF)
    (peak,) = [e for e in json.loads(r.stdout)["extrema"] if e["type"] == "peak"]
    assert peak["omega_rad_s"] == pytest.approx(20.0, rel=1e-6)  # ωₙ exactly, not ωₙ√(1 − 2ζ²)
    assert peak["magnitude"] == pytest.approx(1 / 4.0, rel=1e-6)
    r = run("frf", "-", "--f-min", "1", "--f-max", "6", "--points", "20001", "--format", "json", input=SDOF)
    (peak,) = [e for e in json.loads(r.stdout)["extrema"] if e["type"] == "peak"]
    zeta = 4.0 / (2 * math.sqrt(1600.0))
    assert peak["omega_rad_s"] == pytest.approx(20.0 * math.sqrt(1 - 2 * zeta**2), rel=1e-6)


def test_a_mobility_in_us_units_names_its_unit(run, examples):
    header, _ = _table(run("frf", str(examples / "us_press.yaml"), "--units", "US", "--type", "mobility",
                           "--points", "5", "--format", "csv").stdout)
    assert header[2:] == ["press_mobility_mag_in_per_lbf_s", "press_mobility_phase_deg"]


@pytest.mark.parametrize("plot_type", [None, "bode", "nyquist", "real-imag"])
def test_each_plot_type_draws_a_figure(run, tmp_path, plot_type):
    pytest.importorskip("matplotlib")
    out = tmp_path / "frf.png"
    chosen = [] if plot_type is None else ["--plot-type", plot_type]
    r = run("frf", "-", "--points", "200", "--type", "mobility", "--plot", str(out), *chosen, input=SDOF)
    assert r.exit_code == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(("args", "fragment"), [
    (["--base", "--type", "mobility"], "--type mobility is for a force input: under --base"),
    (["--base", "--type", "receptance"], "--type receptance is for a force input"),
    (["--type", "velocity"], "Invalid value for '--type': 'velocity'"),
    (["--plot-type", "nyquist"], "--plot-type is the kind of figure --plot FILE draws"),
    (["--plot", "x.png", "--plot-type", "polar"], "Invalid value for '--plot-type': 'polar'"),
])
def test_bad_type_options_are_one_line_usage_errors(run, assert_one_line_error, args, fragment, tmp_path,
                                                    monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert_one_line_error(run("frf", *args), 2, fragment)
    assert list(tmp_path.iterdir()) == []


def test_a_nyquist_figure_is_drawn_from_a_grid_fine_enough_for_its_circles(vib, examples, tmp_path,
                                                                            monkeypatch):
    """Near a light resonance the circle is swept in a few steps of a 2000-point table: the figure
    gets its own grid of CURVE_POINTS frequencies over the same range (the table keeps its own)."""
    pytest.importorskip("matplotlib")
    import vibcli.output.plot_frequency as vfrequency
    from vibcli.cli.frf import CURVE_POINTS

    grids = []
    real = vfrequency.frf_nyquist_figure
    monkeypatch.setattr(vfrequency, "frf_nyquist_figure",
                        lambda f, *a, **k: grids.append(f) or real(f, *a, **k))
    out = tmp_path / "frf.csv"
    result = vib("frf", str(examples / "tuned_absorber.yaml"), "--input", "main", "--f-min", "0.5",
                 "--f-max", "6", "--plot", str(tmp_path / "n.png"), "--plot-type", "nyquist", "-o", str(out))
    assert result.exit_code == 0, result.stderr
    (f,) = grids
    assert len(f) == CURVE_POINTS and f[0] == 0.5 and f[-1] == 6.0
    assert len(out.read_text().splitlines()) == 2001  # the table's 2000 rows and the header
