"""The circle fit (analysis/circle_fit.py) against closed forms: the Kåsa circle through points of a known
circle, Ewins' pair damping on the exact angle law, one mode of each FRF type exactly, and the issue's
three-mode FRF with 1 % noise (frequencies within 1e-3, ζ within 5 %)."""

from __future__ import annotations

import numpy as np
import pytest
from modal_synthesis import FN, ZETA, noisy, synthesised, unit_shapes

from vibcli.analysis.circle_fit import circle_fit, fit_circle, pair_damping


def test_a_circle_through_its_points():
    rng = np.random.default_rng(1)
    for _ in range(20):
        c, r = complex(*rng.normal(size=2) * 10), float(rng.uniform(0.1, 5))
        z = c + r * np.exp(1j * rng.uniform(0, 2 * np.pi, 12))
        centre, radius = fit_circle(z)
        assert abs(centre - c) < 1e-9 * (abs(c) + r) and radius == pytest.approx(r, rel=1e-9)


def test_pair_damping_on_the_angle_law():
    """θ = 2·atan((ωₙ² − ω²)/(2ζωₙω)) exactly: every pair gives ζ, so the mean is ζ to 1e-12."""
    wn, zeta = 30.0, 0.03
    w = np.linspace(27.0, 33.0, 41)
    w = w[w != wn]
    theta = 2 * np.arctan((wn**2 - w**2) / (2 * zeta * wn * w))
    assert pair_damping(w, theta, wn) == pytest.approx(zeta, rel=1e-12)


@pytest.mark.parametrize("kind", ["receptance", "mobility", "accelerance"])
@pytest.mark.parametrize("zeta", [0.005, 0.02, 0.1])
def test_one_mode_exactly(kind, zeta):
    """H = (iω)^p·C/(ωₙ² − ω² + 2iζωₙω): one mode's mobility is exactly a circle, so ωₙ to 1e-9, ζ to 1e-7 and
    C (complex: a phase of 0.3 rad) to 1e-7."""
    f = np.linspace(2.0, 20.0, 9001)
    w, wn = 2 * np.pi * f, 2 * np.pi * 10.0
    C = 3.0 * wn**2 * np.exp(0.3j)
    power = ["receptance", "mobility", "accelerance"].index(kind)
    H = C / (wn**2 - w**2 + 2j * zeta * wn * w) * (1j * w) ** power
    fit = circle_fit(f, H, kind=kind)
    assert fit.f_hz == pytest.approx([10.0], rel=1e-9)
    assert fit.damping_ratio == pytest.approx([zeta], rel=1e-7)
    assert fit.modal_constants is not None
    assert abs(fit.modal_constants[0, 0] - C) / abs(C) < 1e-7


def test_three_modes_with_one_percent_noise():
    """The issue's check on the LSCF test's FRF: frequencies within 1e-3, ζ within 5 %, shapes within 0.05 and
    the constants within 2 % (the other modes tilt each circle a little: 0.7 % noise-free)."""
    f = np.linspace(0.5, 40.0, 4001)
    H, C = synthesised(f)
    fit = circle_fit(f, noisy(H))
    np.testing.assert_allclose(fit.f_hz, FN, rtol=1e-3)
    np.testing.assert_allclose(fit.damping_ratio, ZETA, rtol=0.05)
    expected = unit_shapes()
    np.testing.assert_allclose(fit.mode_shapes, expected, atol=0.05)
    assert fit.modal_constants is not None
    assert np.max(np.abs(fit.modal_constants - C) / np.abs(C).max(axis=0)) < 0.02
