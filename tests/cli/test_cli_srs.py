"""``vib srs``: formats, options and bad input (the numbers: tests/analysis/test_srs.py)."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest


def _record(path, t, a, header="t,a"):
    path.write_text(header + "\n" + "".join(f"{float(x)!r},{float(y)!r}\n" for x, y in zip(t, a)))
    return str(path)


@pytest.fixture
def pulse(tmp_path):
    t = np.linspace(0.0, 0.011, 221)
    return _record(tmp_path / "pulse.csv", t, 100.0 * np.sin(np.pi * t / 0.011))


def test_csv_columns_and_values(run, pulse):
    r = run("srs", pulse, "--q", "10", "--f-min", "10", "--f-max", "1000", "--points", "5", "--format", "csv")
    assert r.exit_code == 0, r.stderr
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert list(rows[0]) == ["f_hz", "absolute_acceleration_m_per_s2", "relative_displacement_m",
                             "pseudo_velocity_m_per_s", "pseudo_acceleration_m_per_s2"]
    f = [float(row["f_hz"]) for row in rows]
    np.testing.assert_allclose(f, np.geomspace(10, 1000, 5), rtol=1e-15)
    for row in rows:  # pseudo-velocity = ω·z, pseudo-acceleration = ω²·z
        omega = 2 * math.pi * float(row["f_hz"])
        z = float(row["relative_displacement_m"])
        assert float(row["pseudo_velocity_m_per_s"]) == pytest.approx(omega * z, rel=1e-12)
        assert float(row["pseudo_acceleration_m_per_s2"]) == pytest.approx(omega**2 * z, rel=1e-12)
    # far above the pulse's content the oscillator follows the base: the SRS tends to the peak, 100
    assert float(rows[-1]["absolute_acceleration_m_per_s2"]) == pytest.approx(100.0, rel=0.02)


def test_output_file_with_all_columns_and_linear_grid(run, pulse, tmp_path):
    out = tmp_path / "srs.csv"
    r = run("srs", pulse, "--damping", "0.02", "--linear", "--f-min", "50", "--f-max", "100", "--points", "3",
            "--all", "-o", str(out))
    assert r.exit_code == 0, r.stderr
    assert r.stdout == ""
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [float(x["f_hz"]) for x in rows] == [50.0, 75.0, 100.0]
    assert list(rows[0])[5:] == ["primary_positive_m_per_s2", "primary_negative_m_per_s2",
                                 "residual_positive_m_per_s2", "residual_negative_m_per_s2"]
    for row in rows:
        parts = [float(row[k]) for k in list(row)[5:]]
        assert float(row["absolute_acceleration_m_per_s2"]) == pytest.approx(max(parts), rel=1e-15)


def test_json_and_g(run, pulse):
    r = run("srs", pulse, "--g", "--f-min", "20", "--f-max", "40", "--points", "2", "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["damping"] == 0.05 and data["q"] == pytest.approx(10.0)
    assert data["method"] == "smallwood" and len(data["absolute_acceleration"]) == 2
    plain = json.loads(run("srs", pulse, "--f-min", "20", "--f-max", "40", "--points", "2", "--format",
                           "json").stdout)
    np.testing.assert_allclose(data["absolute_acceleration"],
                               9.80665 * np.array(plain["absolute_acceleration"]), rtol=1e-12)


def test_table_and_plot(run, pulse, tmp_path):
    png = tmp_path / "srs.png"
    r = run("srs", pulse, "--points", "4", "--plot", str(png))
    assert r.exit_code == 0, r.stderr
    assert "Shock response spectrum" in r.stdout and "maximax" in r.stdout
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_floor_spectrum_of_a_model(run, examples):
    r = run("srs", str(examples / "el_centro_1940_ns.csv"), "--g", "--system",
            str(examples / "shear_frame.yaml"), "--dof", "floor3", "--points", "3", "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["where"].startswith("floor3 of") and any("followed for" in n for n in data["notes"])


@pytest.mark.parametrize("text, fragment", [
    ("t,a\n0,1\n", "at least 2 rows"),
    ("t,a\n0,1\n1,2\n0.5,3\n", ":4: t must increase"),
    ("t,a\n0,1\n1,nan\n", ":3: not a finite number"),
    ("x,a\n0,1\n1,2\n", "no time column"),
])
def test_bad_records(run, tmp_path, monkeypatch, assert_one_line_error, text, fragment):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "bad.csv").write_text(text)
    assert_one_line_error(run("srs", "bad.csv"), 1, "bad.csv", fragment)


@pytest.mark.parametrize("args, fragment", [
    (["--damping", "1.2"], "--damping"),
    (["--q", "0.4"], "--q"),
    (["--q", "3", "--damping", "0.1"], "not both"),
    (["--f-min", "10", "--f-max", "5"], "--f-max"),
    (["--system", "x.yaml"], "go together"),
])
def test_bad_options(run, pulse, assert_one_line_error, args, fragment):
    assert_one_line_error(run("srs", pulse, *args), 2, fragment)


def test_the_record_is_never_overwritten(run, pulse, assert_one_line_error):
    before = open(pulse).read()
    assert_one_line_error(run("srs", pulse, "-o", pulse), 2, "input file")
    assert open(pulse).read() == before


def test_an_impossible_frequency_range_is_refused_before_any_work(run, pulse, assert_one_line_error):
    assert_one_line_error(run("srs", pulse, "--f-max", "1e12", "--points", "3"), 2, "--f-max",
                          "oscillator-samples")


def test_us_units_and_the_units_in_every_header(run, pulse):
    """--units US: every value divided by the inch, the CSV columns, the table and the JSON naming
    their units (the JSON keys as in SI)."""
    args = ("srs", pulse, "--f-min", "20", "--f-max", "400", "--points", "4", "--all")
    si = json.loads(run(*args, "--format", "json").stdout)
    us = json.loads(run(*args, "--format", "json", "--units", "US").stdout)
    assert si["units"] == {"frequency": "Hz", "displacement": "m", "velocity": "m/s", "acceleration": "m/s²"}
    assert us["units"] == {"frequency": "Hz", "displacement": "in", "velocity": "in/s",
                           "acceleration": "in/s²", "system": "US"}
    assert set(us) == set(si)
    for key in ("absolute_acceleration", "relative_displacement", "pseudo_velocity", "pseudo_acceleration",
                "primary_positive", "residual_negative"):
        np.testing.assert_allclose(us[key], np.array(si[key]) / 0.0254, rtol=1e-15)
    assert us["f_hz"] == si["f_hz"]
    header = run(*args, "--format", "csv", "--units", "US").stdout.splitlines()[0]
    assert header == ("f_hz,absolute_acceleration_in_per_s2,relative_displacement_in,"
                      "pseudo_velocity_in_per_s,pseudo_acceleration_in_per_s2,primary_positive_in_per_s2,"
                      "primary_negative_in_per_s2,residual_positive_in_per_s2,residual_negative_in_per_s2")
    table = run(*args, "--units", "US").stdout
    assert "accel (in/s²)" in table and "rel. disp (in)" in table and "pseudo-acc (in/s²)" in table
    assert "accel (m/s²)" in run(*args).stdout


def test_a_us_floor_model_gives_us_output(run, examples, tmp_path):
    """The floor spectrum of a file with units: {system: US} is in inches, without --units."""
    pulse = np.sin(np.linspace(0, np.pi, 41))
    pulse[-1] = 0.0  # ends at rest (a record ending above zero gets its own warning)
    record = _record(tmp_path / "r.csv", np.linspace(0, 0.2, 41), pulse)
    r = run("srs", record, "--system", str(examples / "us_press.yaml"), "--dof", "press", "--points", "3",
            "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["units"]["displacement"] == "in" and data["units"]["system"] == "US"
    si = json.loads(run("srs", record, "--system", str(examples / "us_press.yaml"), "--dof", "press",
                        "--points", "3", "--format", "json", "--units", "SI").stdout)
    np.testing.assert_allclose(data["relative_displacement"], np.array(si["relative_displacement"]) / 0.0254,
                               rtol=1e-15)
    assert "Warning" not in r.stderr


def test_the_csv_is_a_design_spectrum_for_rsa(run, tmp_path, dense_peaks):
    """Chopra ch. 13: the SRS of a record as the design spectrum.  rsa on a 1-DOF system whose
    frequency is a row of the SRS gives its peak displacement D = Sa/ω², spring force k·D and base
    shear m·Sa — the oscillator's own exact peak (a dense exact solution, independent of vibcli)."""
    t = np.linspace(0.0, 2.0, 401)
    rng = np.random.default_rng(13)
    a = np.convolve(rng.normal(size=t.size), np.ones(5) / 5, mode="same") * 3.0
    record = _record(tmp_path / "record.csv", t, a)
    m, f_n, zeta = 2.0, 3.7, 0.05
    k = m * (2 * math.pi * f_n) ** 2
    srs_csv = tmp_path / "srs.csv"
    r = run("srs", record, "--damping", str(zeta), "--f-min", str(f_n), "--f-max", "40", "--points", "30",
            "-o", str(srs_csv))
    assert r.exit_code == 0, r.stderr
    model = tmp_path / "sdof.yaml"
    model.write_text(f"masses: {{m: {m!r}}}\nsprings: {{k: {{between: [ground, m], k: {k!r}}}}}\n"
                     f"damping: {{ratio: {zeta!r}}}\n")
    r = run("rsa", str(model), "--spectrum", str(srs_csv), "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    exact = dense_peaks(t, a, [f_n], zeta)["relative_displacement"][0]
    sa = (2 * math.pi * f_n) ** 2 * exact
    assert data["modes"][0]["sa"] == pytest.approx(sa, rel=1e-8)
    assert data["combined"]["displacement"][0] == pytest.approx(exact, rel=1e-8)
    assert data["combined"]["spring_forces"]["k"] == pytest.approx(k * exact, rel=1e-8)
    assert data["combined"]["base_shear"] == pytest.approx(m * sa, rel=1e-8)


# -- the record's end: one rule for every command (zero after the last row) -----------------------

def _oscillator_peak_ivp(t, a, omega, zeta, tail):
    """max |u| of ü + 2ζω u̇ + ω² u = −a(t) from rest, a linear between the rows and 0 after the
    last one: solve_ivp (DOP853, rtol 1e-12) over the record and over the free decay after it, its
    dense output sampled 4000 times per period, an interior peak refined by a parabola."""
    from scipy.integrate import solve_ivp

    def rhs(tt, y, after):
        force = 0.0 if after else -float(np.interp(tt, t, a))
        return [y[1], force - 2 * zeta * omega * y[1] - omega * omega * y[0]]

    peaks, y0 = [], [0.0, 0.0]
    for span, after in (((t[0], t[-1]), False), ((t[-1], t[-1] + tail), True)):
        sol = solve_ivp(rhs, span, y0, method="DOP853", rtol=1e-12, atol=1e-15, args=(after,),
                        max_step=float(np.diff(t).min()), dense_output=True)
        assert sol.success
        grid = np.linspace(*span, int((span[1] - span[0]) * omega / (2 * math.pi) * 4000) + 2)
        u = np.abs(sol.sol(grid)[0])
        k = int(np.argmax(u))
        if 0 < k < len(u) - 1:  # an interior peak: the parabola's vertex
            left, top, right = u[k - 1], u[k], u[k + 1]
            peaks.append(top - (right - left) ** 2 / (8 * (left - 2 * top + right)))
        else:  # still rising at the end of the span
            peaks.append(u[k])
        y0 = sol.y[:, -1]
    return max(peaks)


def test_a_record_ending_above_zero_is_zero_after_it_in_response_and_srs(run, tmp_path):
    """A record cut off at a = 3.5 m/s²: after its last row the ground stops accelerating, in vib
    response as in vib srs (response held the last value: a static offset a/ω² on top).  The same
    oscillator (2 Hz, ζ = 0.05) gives the same peak relative displacement both ways, that of an
    independent solve_ivp, and each command warns once on stderr, naming the file."""
    t = np.round(np.arange(0.0, 0.3 + 1e-9, 0.01), 12)
    a = 5.0 * np.sin(np.pi * t / 0.4)  # ends at 3.536 m/s²
    record = _record(tmp_path / "cut.csv", t, a)
    omega, zeta = 2 * math.pi * 2.0, 0.05
    model = tmp_path / "oscillator.yaml"
    model.write_text(f"masses: {{m: 1.0}}\nsprings: {{k: {{between: [ground, m], k: {omega * omega!r}}}}}\n"
                     f"damping: {{ratio: {zeta}}}\nbase: {{acceleration: {{table: cut.csv}}}}\n")
    expected = _oscillator_peak_ivp(t, a, omega, zeta, tail=10.0)

    srs = run("srs", record, "--damping", "0.05", "--f-min", "2", "--f-max", "3", "--points", "2",
              "--format", "json")
    assert srs.exit_code == 0, srs.stderr
    assert json.loads(srs.stdout)["relative_displacement"][0] == pytest.approx(expected, rel=2e-6)

    response = run("response", str(model), "--relative", "--t-end", "10.3", "--dt", "0.0001")
    assert response.exit_code == 0, response.stderr
    u = np.loadtxt(io.StringIO(response.stdout), delimiter=",", skiprows=1)[:, 1]
    assert np.abs(u).max() == pytest.approx(expected, rel=2e-6)

    for r in (srs, response):
        lines = r.stderr.splitlines()
        assert len(lines) == 1 and "cut.csv" in lines[0] and "3.53553 m/s²" in lines[0], r.stderr
        assert "after its last row" in lines[0] and "0" in lines[0]
