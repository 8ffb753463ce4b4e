"""Harmonic balance (analysis/harmonic_balance.py) against independent truth: a linear model's exact FRF,
the Duffing backbone (first order for small k₃A²/k, the elliptic-integral period for a large one), the
classic one-harmonic frequency–response equation's folds, long time integrations to steady state, the
Floquet multipliers of the time-domain monodromy, slow stepped sweeps up and down, and the convergence in
the number of harmonics."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, optimize
from scipy.special import ellipk

import vibcli
from vibcli.analysis.harmonic_balance import (
    HARMONICS,
    backbone_curve,
    nonlinear_frf,
    periodic_peak,
    samples_for,
)
from vibcli.errors import ParameterError

# The Duffing oscillator of the tests: ẍ + c ẋ + k x + k₃ x³ = F cos ωt (m = 1).
M_, K_, C_, K3_, F_ = 1.0, 1.0, 0.1, 1.0, 0.3


def duffing(k3: float = K3_, c: float = C_, k: float = K_, m: float = M_) -> vibcli.System:
    damper = f"dampers: {{c: {{between: [ground, m], c: {c!r}}}}}\n" if c else ""
    return vibcli.loads(f"masses: {{m: {m!r}}}\nsprings: {{k: {{between: [ground, m], k: {k!r}, "
                        f"cubic: {k3!r}}}}}\n" + damper)


@pytest.fixture(scope="module")
def curve():
    return nonlinear_frf(duffing(), 0, F_, 0.5, 3.0, points=300)


def steady(omega: float, x0: float, v0: float, periods: int, k3: float = K3_, rtol: float = 1e-10):
    """The state after ``periods`` forcing periods from (x0, v0), and the peak |x| over the last one."""
    T = 2 * math.pi / omega

    def rhs(t, y):
        x, v = y
        return [v, F_ * math.cos(omega * t) - C_ * v - K_ * x - k3 * x**3]

    sol = integrate.solve_ivp(rhs, (0.0, periods * T), [x0, v0], method="DOP853", rtol=rtol, atol=1e-13,
                              dense_output=True)
    last = np.linspace((periods - 1) * T, periods * T, 4001)
    return sol.y[:, -1], float(np.max(np.abs(sol.sol(last)[0])))


def test_a_linear_model_gives_its_exact_frf_times_the_force():
    s = vibcli.loads("masses: {a: 1, b: 2}\nsprings: {k1: {between: [ground, a], k: 100}, "
                     "k2: {between: [a, b], k: 50}}\ndampers: {c: {between: [ground, a], c: 0.8}}\n")
    r = nonlinear_frf(s, 1, 10.0, 2.0, 20.0, points=200)
    H = vibcli.frf(s, input=1, f_hz=r.omega / (2 * np.pi))
    np.testing.assert_allclose(r.amplitude, 10.0 * np.abs(H), rtol=1e-9)
    np.testing.assert_allclose(r.peak, 10.0 * np.abs(H), rtol=1e-9)
    assert r.omega[0] == 2.0 and r.omega[-1] == 20.0 and np.all(np.diff(r.omega) > 0)
    assert r.stable.all() and not r.folds
    assert 100 <= len(r.omega) <= 400  # the nominal 200: the step control's


def test_the_backbone_at_small_amplitude_is_the_first_order_formula():
    """ω² = ω₀² + ¾(k₃/m)A² for ε = k₃A²/k = 0.01 at the largest amplitude (the next term ~ ε²)."""
    s = duffing(k3=100.0, c=0.0, k=100.0)
    bb = backbone_curve(s, 10.0, 0.1, count=10)
    assert bb is not None and len(bb.omega) == 10
    A = bb.amplitude[:, 0]
    np.testing.assert_allclose(bb.omega**2, 100.0 + 0.75 * 100.0 * A**2, rtol=1e-5)
    assert A[-1] == pytest.approx(0.1, rel=1e-12)


@pytest.mark.parametrize(("harmonics", "tolerance"), [(5, 5e-5), (9, 5e-8), (13, 1e-10)])
def test_the_backbone_at_a_large_amplitude_is_the_elliptic_period(harmonics, tolerance):
    """k₃A²/k ≈ 4: x = A cn(Ωt, m), Ω² = ω₀² + k₃A²/m, m = k₃A²/(2mΩ²); T = 4K(m)/Ω, A the peak."""
    s = duffing(k3=1e4, c=0.0, k=100.0)
    bb = backbone_curve(s, 10.0, 0.2, harmonics=harmonics, count=8)
    A = bb.peak[:, 0]
    Om2 = 100.0 + 1e4 * A**2
    exact = 2 * np.pi / (4 * ellipk(1e4 * A**2 / (2 * Om2)) / np.sqrt(Om2))
    np.testing.assert_allclose(bb.omega, exact, rtol=tolerance)


def test_the_number_of_harmonics_converges():
    """The peak response at 1.2 rad/s (one periodic solution there; k₃A²/k ≈ 0.9) with H = 1, 3, 5, 7, 9:
    each step's change at most a fifth of the last (a smooth periodic response's series converges
    geometrically), and the last one the time integration's from rest."""
    peaks = []
    for H in (1, 3, 5, 7, 9):
        r = nonlinear_frf(duffing(), 0, F_, 1.1, 1.2, harmonics=H, points=5, backbone=False)
        peaks.append(r.peak[-1, 0])
    changes = np.abs(np.diff(peaks))
    assert np.all(changes[1:] <= 0.2 * changes[:-1]), changes
    _, integrated = steady(1.2, 0.0, 0.0, 300)
    assert peaks[-1] == pytest.approx(integrated, rel=1e-8)


def test_the_one_harmonic_folds_are_the_frequency_response_equations():
    """With H = 1 the balance is the textbook equation [(k − mω² + ¾k₃A²)² + (cω)²]A² = F²: its folds
    (∂/∂A = 0 on it), solved here by scipy, are the refined folds to 1e-9."""
    r = nonlinear_frf(duffing(), 0, F_, 0.5, 3.0, harmonics=1, points=200, backbone=False)

    def equations(p):
        A, w = p
        g = (K_ - M_ * w**2 + 0.75 * K3_ * A**2)
        magnitude = g**2 + (C_ * w) ** 2
        return [magnitude * A**2 - F_**2, 2 * g * 1.5 * K3_ * A * A**2 + 2 * magnitude * A]

    assert [f.sweep for f in r.folds] == ["up", "down"]
    for fold in r.folds:
        A, w = optimize.fsolve(equations, [fold.amplitude[0] * 1.01, fold.omega * 1.001], xtol=1e-12)
        assert fold.omega == pytest.approx(w, rel=1e-9)
        assert fold.amplitude[0] == pytest.approx(A, rel=1e-6)  # flat in ω there: A is less well-conditioned


def test_the_peak_is_a_long_integrations_steady_state(curve):
    """On the resonant branch below its fold and off resonance: HB (H = 5) against solve_ivp (rtol 1e-10)
    run 300 periods (decay e^{−cT·300/2} ≈ e^{−50}) from the HB state 10 % off, or from rest."""
    for omega, start in ((1.0, "rest"), (1.6, "upper"), (2.5, "rest")):
        i = np.flatnonzero(np.abs(curve.omega - omega) < 0.05)
        i = i[np.argmax(curve.amplitude[i, 0])] if start == "upper" else i[0]
        w = float(curve.omega[i])
        c = curve.coefficients[i, :, 0]
        x0 = 0.0 if start == "rest" else 1.1 * (c[0] + c[1::2].sum())
        v0 = 0.0 if start == "rest" else 1.1 * w * np.sum(np.arange(1, HARMONICS + 1) * c[2::2])
        _, integrated = steady(w, x0, v0, 300)
        assert curve.stable[i]
        assert curve.peak[i, 0] == pytest.approx(integrated, rel=5e-3)   # the brief's 0.5 %
        assert curve.peak[i, 0] == pytest.approx(integrated, rel=1e-4)   # H = 5 here (k₃A²/k ≈ 2.5)


def test_the_middle_branch_is_unstable_and_an_integration_leaves_it(curve):
    assert len(curve.folds) == 2
    # the points between the two folds along the curve are unstable, the rest stable (the turning points
    # themselves, within a step of the fold, either)
    turn = [i for i in range(1, len(curve.omega) - 1)
            if (curve.omega[i] - curve.omega[i - 1]) * (curve.omega[i + 1] - curve.omega[i]) < 0]
    assert len(turn) == 2
    index = np.arange(len(curve.omega))
    middle = (index > turn[0]) & (index < turn[1])
    assert not curve.stable[middle].any()
    assert curve.stable[(index < turn[0]) | (index > turn[1])].all()
    # started on the middle branch at 1.55 rad/s, the integration leaves it for the upper or lower branch
    j = np.flatnonzero(middle)[np.argmin(np.abs(curve.omega[middle] - 1.55))]
    w = float(curve.omega[j])
    c = curve.coefficients[j, :, 0]
    x0, v0 = c[0] + c[1::2].sum(), w * np.sum(np.arange(1, HARMONICS + 1) * c[2::2])
    _, integrated = steady(w, x0, v0, 200)
    assert abs(integrated - curve.peak[j, 0]) > 0.1 * curve.peak[j, 0]
    upper, lower = index < turn[0], index > turn[1]  # ω ascending on the first, descending on the last
    others = [np.interp(w, curve.omega[upper], curve.peak[upper, 0]),
              np.interp(w, curve.omega[lower][::-1], curve.peak[lower, 0][::-1])]
    assert np.min(np.abs(np.array(others) - integrated)) < 1e-4 * integrated


def monodromy_growth(omega: float, coefficients: np.ndarray) -> float:
    """max log|μ|/T of the Floquet multipliers μ of the variational equation about the HB solution,
    integrated over one period by solve_ivp (rtol 1e-12): the largest Floquet exponent's real part."""
    H = (len(coefficients) - 1) // 2
    h = np.arange(1, H + 1)
    T = 2 * math.pi / omega

    def x(t):
        return coefficients[0] + coefficients[1::2] @ np.cos(h * omega * t) + coefficients[2::2] @ np.sin(
            h * omega * t)

    def rhs(t, y):
        Y = y.reshape(2, 2)
        A = np.array([[0.0, 1.0], [-(K_ + 3 * K3_ * x(t) ** 2), -C_]])
        return (A @ Y).reshape(-1)

    sol = integrate.solve_ivp(rhs, (0.0, T), np.eye(2).reshape(-1), method="DOP853", rtol=1e-12, atol=1e-14)
    mu = np.linalg.eigvals(sol.y[:, -1].reshape(2, 2))
    return float(np.max(np.log(np.abs(mu))) / T)


@pytest.mark.parametrize(("harmonics", "tolerance"), [(5, 2e-3), (9, 1e-7)])
def test_hills_exponents_are_the_monodromys(curve, harmonics, tolerance):
    """The largest Floquet exponent's real part of the same periodic solution by solve_ivp's monodromy
    (rtol 1e-12), by the module's Magnus monodromy (which gives the curve's verdicts: to 1e-6) and by
    Hill's method (its truncation: 2e-3 at H = 5 near the folds, 1e-7 at H = 9), on the three
    branches; and the curve's verdicts agree."""
    from vibcli.analysis.harmonic_balance import _Balance, hill_exponents

    balance = _Balance(duffing(), harmonics, samples_for(harmonics))
    r = curve if harmonics == HARMONICS else nonlinear_frf(duffing(), 0, F_, 0.5, 3.0, points=300,
                                                           harmonics=harmonics, backbone=False)
    P = 2 * harmonics + 1
    D = np.zeros((P, P))
    for h in range(1, harmonics + 1):
        D[2 * h - 1, 2 * h], D[2 * h, 2 * h - 1] = h, -h
    checked = 0
    for i in range(0, len(r.omega), 7):
        w = float(r.omega[i])
        c = r.coefficients[i, :, 0]
        # J = K + cω D + ω² D² M + Γ⁺ 3k₃x² Γ (the law's force is −k₃x³), built from the series here
        tau = 2 * np.pi * np.arange(256) / 256
        basis = np.column_stack([np.ones(256)] + [f(h * tau) for h in range(1, harmonics + 1)
                                                  for f in (np.cos, np.sin)])
        project = basis.T * (2 / 256)
        project[0] /= 2
        stiff = project @ (3 * K3_ * (basis @ c) ** 2 * basis.T).T
        J = K_ * np.eye(P) + C_ * w * D + w**2 * D @ D + stiff
        hill = float(np.max(hill_exponents(J, np.zeros((P, P)), w, np.eye(1), np.full((1, 1), C_), D).real))
        floquet = monodromy_growth(w, c)
        assert hill == pytest.approx(floquet, abs=tolerance), (i, w)
        # the curve's own verdicts come from its Magnus monodromy: against solve_ivp's to 1e-6
        magnus = float(np.max(balance.floquet(r.coefficients[i], w).real))
        assert magnus == pytest.approx(floquet, abs=1e-6), (i, w)
        if abs(floquet) > 1e-2:
            assert r.stable[i] == (floquet < 0)
            checked += 1
    assert checked > 10


def state_on(curve, omega: float, branch: str) -> tuple[float, float]:
    """(x, ẋ) at t = 0 of the HB solution nearest ``omega`` on the ``"upper"`` or ``"lower"`` branch."""
    near = np.flatnonzero(np.abs(curve.omega - omega) < 0.01 * omega)
    pick = max if branch == "upper" else min
    i = pick(near, key=lambda j: curve.amplitude[j, 0])
    c = curve.coefficients[i, :, 0]
    return float(c[0] + c[1::2].sum()), float(curve.omega[i] * np.sum(np.arange(1, HARMONICS + 1) * c[2::2]))


def stepped_sweep(omegas: np.ndarray, start: tuple[float, float], periods: int = 40) -> np.ndarray:
    """A slow stepped sine from the state ``start`` (300 periods at the first frequency), then at each
    frequency ``periods`` periods from the last state: the peak over the last one.  Each dwell is whole
    periods of its cosine, so it ends at phase 0, where the next one starts: the force is continuous."""
    state = steady(float(omegas[0]), *start, 300, rtol=1e-9)[0]
    peaks = []
    for w in omegas:
        state, peak = steady(float(w), float(state[0]), float(state[1]), periods, rtol=1e-9)
        peaks.append(peak)
    return np.array(peaks)


def test_the_jumps_are_those_of_slow_stepped_sweeps(curve):
    """A sweep up falls at the upper fold, a sweep down rises at the lower one.  Each sweep starts on
    the branch that ends at the fold, 5 % before it (from HB's state there: only its basin matters, a
    state off that branch would not stay), steps by 1 % of ω, then 0.1 % from 1 % before the fold,
    dwelling 40 periods (the transient decays as e^{−cT/2} per period, 0.17 at 1.8 rad/s: 1e-3 of it is
    left).  The jump is seen at the first step past the fold or the next (past it the state lingers
    near the saddle-node's ghost): the fold lies within two steps below (up) or above (down) the first
    frequency where the peak falls by a fifth or rises by a quarter (the branches' own steps are less),
    and the peak before it is within 1 % of HB's there."""
    up, down = curve.folds
    assert (up.sweep, up.jump, down.sweep, down.jump) == ("up", "down", "down", "up")
    for fold, direction, branch in ((up, 1, "upper"), (down, -1, "lower")):
        w0 = fold.omega
        coarse = w0 * (1 + direction * np.arange(-0.05, -0.0099, 0.01))
        fine = w0 * (1 + direction * np.arange(-0.009, 0.006, 0.001))
        omegas = np.concatenate([coarse, fine])
        peaks = stepped_sweep(omegas, state_on(curve, float(omegas[0]), branch))
        ratio = peaks[1:] / peaks[:-1]
        jumped = np.flatnonzero(ratio < 0.8) if direction > 0 else np.flatnonzero(ratio > 1.25)
        assert len(jumped) >= 1 and np.all(np.diff(jumped) == 1), peaks  # one fall (or rise), in steps
        at = omegas[jumped[0] + 1]
        assert 0 <= direction * (at - w0) <= 2 * 0.001 * w0 + 1e-12, (at, w0)
        assert peaks[jumped[0]] == pytest.approx(fold.peak[0], rel=0.01)


def test_a_softening_spring_bends_left_and_its_folds_swap():
    r = nonlinear_frf(duffing(k3=-0.02), 0, 0.3, 0.5, 1.5, points=300)
    i = int(np.argmax(r.amplitude[:, 0]))
    assert r.omega[i] < 1.0
    assert [f.sweep for f in r.folds] == ["up", "down"]
    assert r.folds[0].jump == "up" and r.folds[1].jump == "down"
    bb = r.backbone
    assert bb is not None and np.all(np.diff(bb.omega) < 0)


def test_periodic_peak_is_the_maximum_of_the_series():
    rng = np.random.default_rng(3)
    c = rng.normal(size=(4, 11, 2))
    tau = np.linspace(0, 2 * np.pi, 200001)
    h = np.arange(1, 6)
    x = c[:, :1, :] + np.einsum("th,khn->ktn", np.cos(np.outer(tau, h)), c[:, 1::2]) + np.einsum(
        "th,khn->ktn", np.sin(np.outer(tau, h)), c[:, 2::2])
    sampled = np.max(np.abs(x), axis=1)  # 2e5 samples: low by up to ~(2π·5/2e5)²/2·|x''|/|x| ≈ 5e-9
    assert np.all(periodic_peak(c) >= sampled) and np.all(periodic_peak(c) <= sampled * (1 + 1e-8))


@pytest.mark.parametrize(("args", "parameter"), [
    ((0, 1.0, 2.0, 1.0), "f-min"), ((3, 1.0, 0.5, 2.0), "input"), ((0, -1.0, 0.5, 2.0), "amplitude"),
    ((0, 1.0, 0.0, 2.0), "f-min")])
def test_bad_arguments_are_refused(args, parameter):
    with pytest.raises(ParameterError, match=parameter):
        nonlinear_frf(duffing(), *args)
    with pytest.raises(ParameterError, match="harmonics"):
        nonlinear_frf(duffing(), 0, 1.0, 0.5, 2.0, harmonics=0)


def test_the_samples_alias_no_harmonic_of_a_cubic():
    for H in range(1, 30):
        assert samples_for(H) >= 4 * H + 1


@pytest.mark.parametrize("harmonics", [3, 9])
def test_the_middle_branch_is_unstable_with_other_harmonics(harmonics):
    """The verdicts do not hang on H (Hill's central-exponent sorting, which the curve used first, with a
    copy tolerance of 1e-3ω took one exponent's copies twice at H = 3 and called this branch stable)."""
    r = nonlinear_frf(duffing(), 0, F_, 0.5, 3.0, points=300, harmonics=harmonics, backbone=False)
    turn = [i for i in range(1, len(r.omega) - 1)
            if (r.omega[i] - r.omega[i - 1]) * (r.omega[i + 1] - r.omega[i]) < 0]
    assert len(turn) == 2
    index = np.arange(len(r.omega))
    assert not r.stable[(index > turn[0]) & (index < turn[1])].any()
    assert r.stable[(index < turn[0]) | (index > turn[1])].all()
