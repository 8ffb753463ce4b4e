"""A Duffing oscillator integrated (analysis/nonlinear.py) against independent truth: its free period
from the energy integral, the backbone ω² = ω₀² + ¾(k₃/m)A² for small k₃A²/k, the energy it
conserves, a linear spring's exact response; linear analyses refuse it in one line."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

import vibcli
from vibcli.analysis.nonlinear import nonlinear_response

M_, K_ = 1.0, 100.0


def duffing(k3: float, extra: str = "") -> vibcli.System:
    spring = f"{{between: [ground, m], k: {K_}, cubic: {k3!r}}}"
    return vibcli.loads(f"masses: {{m: {M_}}}\nsprings: {{k: {spring}}}\n" + extra)


def exact_period(k3: float, amplitude: float) -> float:
    """T = 4∫₀^A dx/√(2(V(A) − V(x))/m), V = kx²/2 + k₃x⁴/4; with x = A sin θ,
    T = 4∫₀^{π/2} dθ/√((k + k₃A²(1 + sin²θ)/2)/m)."""
    value, _ = integrate.quad(lambda th: 1 / math.sqrt((K_ + k3 * amplitude**2 * (1 + math.sin(th) ** 2) / 2)
                                                        / M_), 0, math.pi / 2, epsabs=0, epsrel=1e-13)
    return 4 * value


def first_zero(r) -> float:
    """The first downward zero of x(t), by linear interpolation (ẍ = 0 there: the chord is exact to
    third order in the step)."""
    x = r.displacement[:, 0]
    i = int(np.argmax((x[:-1] > 0) & (x[1:] <= 0)))
    return float(r.t[i] - x[i] * (r.t[i + 1] - r.t[i]) / (x[i + 1] - x[i]))


@pytest.mark.parametrize(("k3", "amplitude"), [(1e4, 0.1), (-2e3, 0.1), (1e6, 0.05)])
def test_a_duffing_oscillators_free_period_is_the_energy_integrals(k3, amplitude):
    """Hardening (k₃A²/k = 1, 25) and softening (−0.2): released from A at rest, x reaches 0 at T/4."""
    period = exact_period(k3, amplitude)
    t = np.linspace(0.0, period / 2, 20001)
    r = nonlinear_response(duffing(k3), t, x0=[amplitude], v0=[0.0], rtol=1e-12, atol=1e-15)
    assert first_zero(r) == pytest.approx(period / 4, rel=1e-8)
    # the energy it conserves: ½kA² + ¼k₃A⁴ released from rest at A
    assert r.energy[0] == pytest.approx(K_ * amplitude**2 / 2 + k3 * amplitude**4 / 4, rel=1e-14)
    assert r.energy_drift is not None and r.energy_drift < 1e-9


def test_the_backbone_at_small_amplitude():
    """ω² = ω₀² + ¾(k₃/m)A² to first order in ε = k₃A²/k (here 0.01: the next term ~ε²)."""
    k3, amplitude = 1e2, 0.1
    omega = 2 * math.pi / exact_period(k3, amplitude)
    assert omega**2 == pytest.approx(K_ / M_ + 0.75 * k3 / M_ * amplitude**2, rel=1e-4)
    t = np.linspace(0.0, math.pi / omega, 20001)
    r = nonlinear_response(duffing(k3), t, x0=[amplitude], v0=[0.0], rtol=1e-12, atol=1e-15)
    assert 2 * math.pi / (4 * first_zero(r)) == pytest.approx(omega, rel=1e-8)


def test_a_tiny_cubic_term_leaves_the_linear_exact_response():
    """k₃ so small that k₃A²/k = 1e-12: the integration equals the linear spring's closed form."""
    s = duffing(1e-10, "forces: {f: {on: m, step: 5}}\ndampers: {c: {between: [ground, m], c: 0.4}}\n")
    linear = vibcli.loads("masses: {m: 1.0}\nsprings: {k: {between: [ground, m], k: 100.0}}\n"
                          "forces: {f: {on: m, step: 5}}\ndampers: {c: {between: [ground, m], c: 0.4}}\n")
    t = np.linspace(0.0, 3.0, 301)
    r = nonlinear_response(s, t, x0=[0.1], v0=[0.0], rtol=1e-11, atol=1e-14)
    exact = vibcli.response(linear, t, x0=[0.1], v0=[0.0])
    np.testing.assert_allclose(r.displacement, exact.displacement, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.acceleration, exact.acceleration, rtol=0, atol=1e-7)


def test_linear_analyses_refuse_a_duffing_spring_in_one_line(run, tmp_path, assert_one_line_error):
    path = tmp_path / "duffing.yaml"
    path.write_text("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 100, cubic: 1e4}}\n")
    assert_one_line_error(run("modes", str(path)), 1, "springs.k: the modal analysis needs a linear system")


@pytest.mark.parametrize(("spring", "message"), [
    ("{between: [ground, m], k: 100, cubic: 0}", "must be finite and not 0"),
    ("{between: [ground, m], k: 100, cubic: 1e4, eta: 0.1}", "cannot also have a loss factor"),
    ("{between: [ground, m], k: 100, cubic: 5 N/m}", "cubic"),
])
def test_a_bad_cubic_term_is_one_line(spring, message):
    with pytest.raises(vibcli.VibError, match=message):
        vibcli.loads(f"masses: {{m: 1}}\nsprings: {{k: {spring}}}\n")


def test_vib_response_integrates_a_duffing_model_and_says_so(run, tmp_path):
    """The command needs no option: the CSV is the integration's at the grid's times (its first zero at
    the energy integral's T/4), the tolerances and the energy drift on stderr; --summary refused."""
    import csv
    import io

    path = tmp_path / "duffing.yaml"
    path.write_text("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 100, cubic: 1e4}}\n")
    period = exact_period(1e4, 0.1)
    result = run("response", str(path), "--x", "m=0.1", "--t-end", repr(period / 2), "--samples", "20001",
                 "--rtol", "1e-12", "--atol", "1e-15")
    assert result.exit_code == 0, result.stderr
    assert "integrated (scipy's DOP853, rtol 1e-12, atol 1e-15" in result.stderr
    rows = np.array([[float(v) for v in row] for row in list(csv.reader(io.StringIO(result.stdout)))[1:]])

    class Sampled:
        t, displacement = rows[:, 0], rows[:, 1:]
    assert first_zero(Sampled) == pytest.approx(period / 4, rel=1e-8)
    refused = run("response", str(path), "--x", "m=0.1", "--summary")
    assert refused.exit_code == 2 and "the model is nonlinear (springs.k)" in refused.stderr


def test_an_integration_that_cannot_go_on_is_one_line():
    """k₃ = 1e308 released from 0.1 m: the solver's step underflows at t = 0 (an IndexError, exit 70,
    before: the message read the last time reached, of which there was none)."""
    with pytest.raises(vibcli.VibError, match="the integration stopped"):
        nonlinear_response(duffing(1e308), np.linspace(0, 0.2, 21), x0=[0.1], v0=[0.0])


def test_the_energy_balance_is_the_loads_work_less_the_dampers_loss():
    """A step load P from t = 0 does the work W = P·(x(t) − x0); the damper dissipates D = ∫c ẋ² dt,
    here by Simpson's rule on the exact linear response (k₃ = 1e-10 leaves it linear to 1e-12)."""
    from scipy.integrate import simpson

    extra = "forces: {f: {on: m, step: 5}}\ndampers: {c: {between: [ground, m], c: 0.4}}\n"
    s = duffing(1e-10, extra)
    linear = vibcli.loads(f"masses: {{m: {M_}}}\nsprings: {{k: {{between: [ground, m], k: {K_}}}}}\n" + extra)
    t = np.linspace(0.0, 3.0, 30001)
    r = nonlinear_response(s, t, x0=[0.1], v0=[0.0], rtol=1e-12, atol=1e-15)
    exact = vibcli.response(linear, t, x0=[0.1], v0=[0.0])
    np.testing.assert_allclose(r.work_in, 5.0 * (exact.displacement[:, 0] - 0.1), rtol=0, atol=1e-10)
    assert r.dissipated[-1] == pytest.approx(simpson(0.4 * exact.velocity[:, 0] ** 2, x=t), rel=1e-9)
    assert r.initial_energy == pytest.approx(0.5 * K_ * 0.1**2, rel=1e-12)
    assert r.energy[-1] == pytest.approx(r.initial_energy + r.work_in[-1] - r.dissipated[-1], rel=1e-9)
    assert r.balance_drift < 1e-9
    assert r.energy_drift is None  # (driven and damped: E(t) − E(0) is not an error)


def test_vib_response_prints_the_energy_balance_of_a_nonlinear_model(run, tmp_path):
    import re

    path = tmp_path / "duffing.yaml"
    path.write_text("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 100, cubic: 1e4}}\n"
                    "dampers: {c: {between: [ground, m], c: 0.5}}\nforces: {f: {on: m, step: 2}}\n")
    result = run("response", str(path), "--x", "m=0.1", "--t-end", "5", "--dt", "0.01", "--rtol", "1e-11")
    assert result.exit_code == 0, result.stderr
    line = next(x for x in result.stderr.splitlines() if "energy balance" in x)
    e1, e0, work, lost, total, drift = (float(v) for v in re.findall(
        r"E\(end\) = (\S+) J against E\(0\) \+ work in − dissipated = (\S+) \+ (\S+) − (\S+) = (\S+) J; "
        r"its largest drift (\S+) of the energies", line)[0])
    assert e0 == pytest.approx(0.5 * 100 * 0.01 + 0.25 * 1e4 * 1e-4, rel=1e-5)  # (6 digits printed)
    assert e1 == pytest.approx(total, rel=1e-5) and total == pytest.approx(e0 + work - lost, rel=1e-5)
    assert lost > 0 and drift < 1e-8
