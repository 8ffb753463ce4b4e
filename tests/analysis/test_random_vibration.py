"""Random vibration against closed forms (white force noise, Miles) and a long simulated record."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

import vibcli
from vibcli import ModelError, ParameterError
from vibcli.analysis.random_vibration import (
    adaptive_integral,
    davenport_peak_factor,
    interpolate_psd,
    random_response,
)
from vibcli.analysis.srs import oscillator_response


def _sdof(m, k, c=None, ratio=None):
    damping = f"dampers: {{c: {{between: [ground, m], c: {c!r}}}}}\n" if c is not None else \
        f"damping: {{ratio: {ratio!r}}}\n"
    return vibcli.loads(f"masses: {{m: {m!r}}}\nsprings: {{k: {{between: [ground, m], k: {k!r}}}}}\n"
                        + damping)


def test_white_force_noise_on_an_sdof():
    # One-sided G (N²/Hz), |H|² = 1/((k − mω²)² + c²ω²): ∫₀^∞ dω/(…) = π/(2kc) and ∫₀^∞ ω²dω/(…) =
    # π/(2mc), so with df = dω/2π: σ_x² = G/(4kc), σ_v² = G/(4mc) and ν₀⁺ = √(k/m)/(2π) = fₙ.
    m, k, c, G, f_top = 2.0, 8000.0, 12.0, 3.0, 2000.0
    r = random_response(_sdof(m, k, c), [0.0, f_top], [G, G], input="m")
    tail = G / (3 * m * m * (2 * np.pi) ** 4 * f_top**3) / (G / (4 * k * c))  # the band's end, bounded
    assert r.m0[0] == pytest.approx(G / (4 * k * c), rel=tail + 1e-8)
    assert r.m0[0] <= G / (4 * k * c)
    # the velocity's tail above f_top is ∫ ω²G/(m²ω⁴) df = G/(m²(2π)²f_top) to first order
    tail_v = G / (m * m * (2 * np.pi) ** 2 * f_top)
    assert abs(r.m2[0] - (G / (4 * m * c) - tail_v)) <= 1e-3 * tail_v + 1e-8 * G / (4 * m * c)
    assert r.upcrossing_rate[0] == pytest.approx(math.sqrt(k / m) / (2 * np.pi), rel=2e-4)
    assert r.rms_displacement[0] == pytest.approx(math.sqrt(r.m0[0]), rel=1e-15)


def test_miles_equation_for_white_base_noise():
    fn, zeta, W = 50.0, 0.05, 0.04 * 9.80665**2  # 0.04 g²/Hz
    m = 5.0
    s = _sdof(m, m * (2 * np.pi * fn) ** 2, ratio=zeta)
    f_a, f_b = 0.5, 20000.0
    r = random_response(s, [f_a, f_b], [W, W], base=True)
    # independent: the band integral of the closed-form transmissibility
    # |T|² = (1 + (2ζρ)²)/((1 − ρ²)² + (2ζρ)²), ρ = f/fₙ
    def t2(f):
        rho = f / fn
        return (1 + (2 * zeta * rho) ** 2) / ((1 - rho * rho) ** 2 + (2 * zeta * rho) ** 2)

    band = sum(quad(t2, a, b, epsabs=0, epsrel=1e-12, limit=500)[0]
               for a, b in [(f_a, fn * 0.9), (fn * 0.9, fn * 1.1), (fn * 1.1, f_b)])
    assert r.rms_acceleration[0] ** 2 == pytest.approx(W * band, rel=1e-7)
    # Miles: G_rms = √(π/2·fₙ·Q·W), exact for white noise over 0..∞ up to the factor 1 + 4ζ²
    Q = 1 / (2 * zeta)
    miles = math.sqrt(math.pi / 2 * fn * Q * W)
    assert r.rms_acceleration[0] == pytest.approx(miles * math.sqrt(1 + 4 * zeta**2), rel=5e-4)


def test_variance_of_a_long_simulated_record():
    # iid samples a_k (σ_s) joined linearly, step Δ: the triangle kernel gives the one-sided PSD
    # G(f) = 2σ_s²Δ·sinc⁴(fΔ) exactly; the exact response of the oscillator (tests/analysis/test_srs.py
    # checks it against DOP853) gives the sample variances.
    rng = np.random.default_rng(20261215)
    fn, zeta, dt, sigma_s, n = 10.0, 0.05, 0.005, 3.0, 400_000
    t = dt * np.arange(n)
    a = sigma_s * rng.standard_normal(n)
    acc, z = oscillator_response(t, a, fn, zeta)
    keep = t > 20.0  # past the start-up transient (e^{−ζω·20 s} ≈ 1e-27)
    f = np.linspace(0.0, 2.0 / dt, 40_001)
    G = 2 * sigma_s**2 * dt * np.sinc(f * dt) ** 4
    s = _sdof(1.0, (2 * np.pi * fn) ** 2, ratio=zeta)
    r = random_response(s, f, G, base=True)
    # batch means: 40 batches of 50 s (≫ the correlation time 1/(ζω) = 0.32 s) give the standard error
    for series, theory in ((acc[keep], r.rms_acceleration[0] ** 2), (z[keep], r.m0[0])):
        batches = series[: len(series) // 40 * 40].reshape(40, -1)
        var = (batches**2).mean(axis=1)
        error = var.std(ddof=1) / math.sqrt(40)
        assert error < 0.03 * theory  # the test can tell a 10 % error
        assert abs(var.mean() - theory) < 4 * error


def test_gauss_kronrod_rule_is_exact_for_polynomials():
    # K15 integrates degree 22 exactly, G7 degree 13: x²² on [0, 2] is 2²³/23
    value, error = adaptive_integral(lambda x: np.stack([x**22, np.cos(x)], axis=1),
                                     np.array([0.0, 1.0, 2.0]))
    assert value[0] == pytest.approx(2.0**23 / 23, rel=1e-14)
    assert value[1] == pytest.approx(math.sin(2.0), rel=1e-13)
    assert error <= 1e-8


def test_loglog_interpolation_and_zero_outside():
    f = np.array([10.0, 100.0])
    g = np.array([1.0, 100.0])  # slope 2 in log-log
    np.testing.assert_allclose(interpolate_psd(f, g, np.array([5.0, 31.6227766, 150.0]), loglog=True),
                               [0.0, 10.0, 0.0], rtol=1e-8)
    np.testing.assert_allclose(interpolate_psd(f, g, np.array([55.0])), [50.5], rtol=1e-15)


def test_davenport_peak_factor():
    # k = √(2 ln νT) + γ/√(2 ln νT): νT = 1000 → √(13.8155) = 3.7169 → 3.7169 + 0.5772/3.7169 = 3.8722
    assert davenport_peak_factor(np.array([100.0]), 10.0)[0] == pytest.approx(3.8722, abs=1e-4)
    assert np.isnan(davenport_peak_factor(np.array([0.5]), 1.0)[0])


def test_refusals(examples):
    frame = vibcli.load(examples / "shear_frame.yaml")
    with pytest.raises(ParameterError, match="never negative"):
        random_response(frame, [1.0, 2.0], [1.0, -1.0], base=True)
    with pytest.raises(ParameterError, match="one of them"):
        random_response(frame, [1.0, 2.0], [1.0, 1.0])
    with pytest.raises(ModelError, match="undamped"):
        random_response(vibcli.load(examples / "two_dof.yaml"), [1.0, 2.0], [1.0, 1.0], base=True)
    with pytest.raises(ParameterError, match="log-log"):
        random_response(frame, [0.0, 2.0], [1.0, 1.0], base=True, loglog=True)


def test_a_free_system_under_force_down_to_zero_hz_is_refused():
    free = vibcli.loads("masses: {a: 1, b: 1}\nsprings: {k: {between: [a, b], k: 100}}\n"
                        "dampers: {c: {between: [a, b], c: 1}}\n")
    with pytest.raises(ModelError, match="drift without bound"):
        random_response(free, [0.0, 100.0], [1.0, 1.0], input="a")
    r = random_response(free, [20.0, 100.0], [1.0, 1.0], input="a")  # above 0 Hz: finite
    assert np.isfinite(r.m0).all() and r.f_hz[0] == 20.0


def test_an_ungrounded_part_does_not_move_under_base_noise():
    s = vibcli.loads("masses: {a: 1, b: 1, c: 2}\nsprings: {k: {between: [a, b], k: 100}, "
                     "g: {between: [ground, c], k: 400}}\ndampers: {c1: {between: [a, b], c: 1}, "
                     "c2: {between: [ground, c], c: 2}}\n")
    r = random_response(s, [0.0, 100.0], [1.0, 1.0], base=True)
    np.testing.assert_array_equal(r.rms_acceleration[:2], 0.0)
    assert r.f_hz[0] > 0  # Z(0) is singular: the response PSDs start above 0 Hz
    # c alone: an SDOF (m 2, k 400, c 2) under base noise: the same as that SDOF by itself
    alone = random_response(_sdof(2.0, 400.0, c=2.0), [0.0, 100.0], [1.0, 1.0], base=True)
    assert r.rms_acceleration[2] == pytest.approx(alone.rms_acceleration[0], rel=1e-9)


def test_davenport_by_logs_for_any_duration():
    """ν₀⁺T overflowed for T = 1e308 (a peak factor of inf): ln ν₀⁺T = ln ν₀⁺ + ln T."""
    x = math.sqrt(2 * (math.log(50.0) + math.log(1e308)))  # 37.77
    assert davenport_peak_factor(np.array([50.0]), 1e308)[0] == pytest.approx(x + 0.5772156649015329 / x,
                                                                              rel=1e-15)
    assert np.isnan(davenport_peak_factor(np.array([0.0]), 1e308)[0])  # no crossings: it does not apply


def test_a_zero_psd_is_refused(examples):
    with pytest.raises(ParameterError, match="zero on every row"):
        random_response(vibcli.load(examples / "isolated_box.yaml"), [20.0, 2000.0], [0.0, 0.0], base=True)


def test_a_dof_that_does_not_move_has_no_crossings(run):
    """The ungrounded a and b: m0 = m2 = 0 made ν₀⁺ = 0/0 (nan in the CSV); now 0, and no peak
    factor (an empty cell), with a note."""
    text = ("masses: {a: 1, b: 1, c: 2}\nsprings: {k: {between: [a, b], k: 100}, "
            "g: {between: [ground, c], k: 400}}\ndampers: {c1: {between: [a, b], c: 1}, "
            "c2: {between: [ground, c], c: 2}}\n")
    r = random_response(vibcli.loads(text), [0.0, 100.0], [1.0, 1.0], base=True)
    np.testing.assert_array_equal(r.upcrossing_rate[:2], 0.0)
    assert np.isnan(r.peak_factor[:2]).all() and np.isfinite(r.peak_factor[2])
    assert any(n.startswith("a, b does not move") for n in r.notes)
