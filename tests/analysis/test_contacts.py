"""Gaps and piecewise-linear laws (model/contacts.py) integrated piece by piece (analysis/nonlinear.py)
against independent truth: a symmetric gap oscillator's period from its piecewise closed form, the
energy it conserves, a table law equal to the gap it describes; bad input one line each."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vibcli
from vibcli.analysis.nonlinear import nonlinear_response
from vibcli.model.contacts import gap_law, table_law

M_, K_GAP, C_ = 1.0, 1e4, 1e-3


def gap_model(k0: float | None, sides: int = 2) -> vibcli.System:
    springs = f"g: {{between: [ground, m], k: {K_GAP}, gap: {{clearance: 1 mm, sides: {sides}}}}}"
    if k0 is not None:
        springs += f", s: {{between: [ground, m], k: {k0}}}"
    return vibcli.loads(f"masses: {{m: {M_}}}\nsprings: {{{springs}}}\n")


def quarter_period(k0: float, x0: float) -> float:
    """Released at rest from x0 > c: in contact (stiffness k0 + k about x_c = kc/(k0 + k)) down to x = c,
    then free on k0 alone from c to 0.  k0 = 0: the free part is a flight at the contact's exit speed."""
    w1 = math.sqrt((k0 + K_GAP) / M_)
    xc = K_GAP * C_ / (k0 + K_GAP)
    t1 = math.acos((C_ - xc) / (x0 - xc)) / w1
    speed = (x0 - xc) * w1 * math.sin(w1 * t1)
    if k0 == 0:
        return t1 + C_ / speed
    w0 = math.sqrt(k0 / M_)
    return t1 + math.atan(C_ * w0 / speed) / w0


def first_zero(t: np.ndarray, x: np.ndarray) -> float:
    """The first downward zero of x, by the chord (ẍ = −ω₀²x = 0 there: exact to third order)."""
    i = int(np.argmax((x[:-1] > 0) & (x[1:] <= 0)))
    return float(t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i]))


@pytest.mark.parametrize(("k0", "x0"), [(0.0, 3e-3), (100.0, 3e-3), (100.0, 1.2e-3), (2500.0, 5e-3)])
def test_a_symmetric_gap_oscillators_period_is_the_piecewise_closed_form(k0, x0):
    """The zero crossings at T/4 and 3T/4 and the return to x0 at T, each to 1e-8, with the energy
    ½k0x0² + ½k(x0 − c)² conserved through four contacts a period."""
    model = gap_model(k0 or None)
    quarter = quarter_period(k0, x0)
    t = np.linspace(0.0, 4 * quarter, 40001)
    r = nonlinear_response(model, t, x0=[x0], v0=[0.0], rtol=1e-12, atol=1e-16)
    x = r.displacement[:, 0]
    assert first_zero(t, x) == pytest.approx(quarter, rel=1e-8)
    assert first_zero(t[-1] - t[::-1], x[::-1]) == pytest.approx(quarter, rel=1e-8)  # the last, at 3T/4
    assert x[-1] == pytest.approx(x0, rel=1e-8)
    assert r.switches == 4
    assert r.energy[0] == pytest.approx(0.5 * k0 * x0**2 + 0.5 * K_GAP * (x0 - C_) ** 2, rel=1e-13)
    assert r.energy_drift is not None and r.energy_drift < 1e-10
    assert r.balance_drift < 1e-10


def test_a_table_law_of_the_gap_is_the_gap():
    """law: [[−2c, −kc], [−c, 0], [c, 0], [2c, kc]] (its end slopes go on) moves as the gap does."""
    law = f"[[-0.002, {-K_GAP * C_}], [-0.001, 0], [0.001, 0], [0.002, {K_GAP * C_}]]"
    model = vibcli.loads(f"masses: {{m: {M_}}}\nsprings: {{g: {{between: [ground, m], law: {law}}}, "
                         "s: {between: [ground, m], k: 100}}\n")
    t = np.linspace(0.0, 0.5, 501)
    r = nonlinear_response(model, t, x0=[3e-3], v0=[0.0], rtol=1e-12, atol=1e-16)
    gap = nonlinear_response(gap_model(100.0), t, x0=[3e-3], v0=[0.0], rtol=1e-12, atol=1e-16)
    np.testing.assert_allclose(r.displacement, gap.displacement, rtol=0, atol=1e-12)


def test_a_one_sided_stop_only_pushes_in_compression():
    """sides: 1: released at +3 mm (stretched beyond the clearance) nothing pushes back but k0 until the
    mass comes within c of the stop's side: the first quarter is the linear spring's, π/(2ω₀)."""
    k0 = 100.0
    model = gap_model(k0, sides=1)
    w0 = math.sqrt(k0 / M_)
    t = np.linspace(0.0, 0.3, 30001)
    r = nonlinear_response(model, t, x0=[3e-3], v0=[0.0], rtol=1e-12, atol=1e-16)
    assert first_zero(t, r.displacement[:, 0]) == pytest.approx(math.pi / (2 * w0), rel=1e-8)
    # in compression it bounces: the lowest point is where ½k0x² + ½k(x + c)² = ½k0x0²
    lowest = float(r.displacement[:, 0].min())
    expected = (-K_GAP * C_ - math.sqrt((K_GAP * C_) ** 2 - (k0 + K_GAP) * (K_GAP * C_**2 - k0 * 9e-6))) / (
        k0 + K_GAP)
    assert lowest == pytest.approx(expected, rel=1e-5)  # (the samples' lowest, 1e-5 s apart)


def test_the_laws_energy_is_the_integral_of_its_force():
    law = table_law([(-1.0, -3.0), (-0.5, -1.0), (0.25, 0.5), (1.0, 4.0)], "springs.s.law")
    d = np.linspace(-2.0, 2.0, 4001)
    f, _ = law.force(d)
    numeric = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(d))])
    numeric -= numeric[2000]  # ∫ from 0
    np.testing.assert_allclose(law.energy(d), numeric, rtol=0, atol=1e-6)
    assert gap_law(10.0, 0.1, 2).energy(np.asarray(0.3)) == pytest.approx(0.5 * 10.0 * 0.2**2, rel=1e-14)


@pytest.mark.parametrize(("spring", "message"), [
    ("{between: [ground, m], k: 100, gap: {clearance: -1 mm}}", "springs.s.gap.clearance: the clearance must "
                                                               "be ≥ 0"),
    ("{between: [ground, m], k: 100, gap: {clearance: 1 mm, sides: 3}}", "springs.s.gap.sides: must be 1"),
    ("{between: [ground, m], k: 100, gap: {sides: 1}}", "a gap needs 'clearance'"),
    ("{between: [ground, m], k: 100, gap: {clearance: 0}}", "two-sided gap of clearance 0"),
    ("{between: [ground, m], law: [[-1, -1], [0, 0], [1, -2]]}", "springs.s.law.2: the law must be monotone"),
    ("{between: [ground, m], law: [[0, 0], [0, 1]]}", "springs.s.law.1: the deflections must increase"),
    ("{between: [ground, m], law: [[-1, 0], [1, 2]]}", "must pass through (0, 0)"),
    ("{between: [ground, m], law: [[0, 0]]}", "at least two rows"),
    ("{between: [ground, m], law: [[0, 0], [1]]}", "springs.s.law.1: must be a row"),
    ("{between: [ground, m], k: 5, law: [[0, 0], [1, 1]]}", "springs.s.k: a spring with a law"),
    ("{between: [ground, m], k: 5, cubic: 1, gap: {clearance: 1}}", "one nonlinear law"),
])
def test_a_bad_gap_or_law_is_one_line(spring, message):
    with pytest.raises(vibcli.VibError, match=message.replace("(", r"\(").replace(")", r"\)")):
        vibcli.loads(f"masses: {{m: 1}}\nsprings: {{s: {spring}, k: {{between: [ground, m], k: 1}}}}\n")


def test_a_gap_on_a_shaft_or_a_structures_spring_is_refused(tmp_path, run, assert_one_line_error):
    path = tmp_path / "shaft.yaml"
    path.write_text("inertias: {J: 1}\nshafts: {s: {between: [ground, J], k: 100, gap: {clearance: 0.1}}}\n")
    assert_one_line_error(run("response", str(path)), 1, "shafts.s.gap: 'gap' is a translational spring's")


def test_vib_response_integrates_a_gap_and_reports_its_energy_balance(tmp_path, run):
    import csv
    import io

    path = tmp_path / "gap.yaml"
    path.write_text(f"masses: {{m: {M_}}}\nsprings: {{g: {{between: [ground, m], k: {K_GAP}, "
                    "gap: {clearance: 1 mm}}, s: {between: [ground, m], k: 100}}\n")
    quarter = quarter_period(100.0, 3e-3)
    result = run("response", str(path), "--x", "m=3 mm", "--t-end", repr(2 * quarter), "--samples", "20001",
                 "--rtol", "1e-12", "--atol", "1e-16")
    assert result.exit_code == 0, result.stderr
    assert "2 switches" in result.stderr
    rows = np.array([[float(v) for v in row] for row in list(csv.reader(io.StringIO(result.stdout)))[1:]])
    assert first_zero(rows[:, 0], rows[:, 1]) == pytest.approx(quarter, rel=1e-8)


@pytest.mark.parametrize(("example", "old", "new", "message"), [
    ("cantilever_tip_mass.yaml", "k: 5 kN/m,", "k: 5 kN/m, gap: {clearance: 1 mm},",
     "springs.k1.gap: 'gap' (a nonlinear spring) is for masses and springs (the network form); a structure"),
    ("bounce_pitch.yaml", "k: 18000,", "k: 18000, cubic: 1e6,",
     "springs.front.cubic: 'cubic' (a nonlinear spring) is for masses and springs (the network form); a "
     "model of bodies"),
    ("den_hartog.yaml", None, None, None),
])
def test_a_nonlinear_key_outside_the_network_form_is_one_line(examples, tmp_path, run, assert_one_line_error,
                                                              example, old, new, message):
    if old is None:  # a network file keeps its dampers linear: vib modes still reads it
        assert run("modes", str(examples / example)).exit_code == 0
        return
    text = (examples / example).read_text()
    assert old in text
    path = tmp_path / example
    path.write_text(text.replace(old, new, 1))
    assert_one_line_error(run("modes", str(path)), 1, message)
