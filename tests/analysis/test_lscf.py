"""LSCF poles, the stability chart and LSFD constants (analysis/lscf.py) against FRFs synthesised from
the closed-form sum of modes: noise-free, the poles to 1e-6 and the modal constants to 1e-6; with 1 %
noise, the frequencies within 1e-3 and ζ within 5 % (the issue's check); each FRF type; modes outside
the band taken up by the residuals; the poles of sdypy-EMA's lscf where it is installed."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from modal_synthesis import FN, ZETA, noisy, synthesised, true_poles, unit_shapes

from vibcli.analysis.lscf import lscf_fit, lscf_poles, lsfd, stability
from vibcli.analysis.modal_fit import reconstruct
from vibcli.errors import InputError, ParameterError


def test_noise_free_poles_are_exact():
    """Three modes, 4 channels, 4001 lines: at orders 10 and 20 the three physical poles to 1e-6 relative."""
    f = np.linspace(0.5, 40.0, 4001)
    H, _ = synthesised(f)
    result = lscf_poles(f, H, 20)
    for n in (10, 20):
        s = result.poles[n - 1]
        for true in true_poles():
            assert np.min(np.abs(s - true)) / abs(true) < 1e-6


@pytest.mark.parametrize("kind", ["receptance", "mobility", "accelerance"])
def test_noise_free_modal_constants_by_lsfd(kind):
    """The chosen poles to 1e-6 (f to 1e-7, ζ to 1e-4) and their constants by LSFD against the synthesised
    C_r = φ_ir φ_jr ω_r² to 1e-5 (relative to each mode's largest), for an FRF of each type; the shapes are
    C's columns over their largest."""
    f = np.linspace(0.5, 40.0, 4001)
    H, C = synthesised(f, kind=kind)
    fit = lscf_fit(f, H, order=20, kind=kind).modes
    assert len(fit.f_hz) == 3
    assert fit.poles is not None
    assert np.max(np.abs(fit.poles - true_poles()) / np.abs(true_poles())) < 1e-6
    np.testing.assert_allclose(fit.f_hz, FN, rtol=1e-7)
    # ζ = −Re s/|s|: a pole's relative error ε is ε/ζ in ζ (1e-6/0.01)
    np.testing.assert_allclose(fit.damping_ratio, ZETA, rtol=1e-4)
    assert fit.modal_constants is not None
    assert np.max(np.abs(fit.modal_constants - C) / np.abs(C).max(axis=0)) < 1e-5  # 1.7e-6 accelerance
    expected = unit_shapes()
    np.testing.assert_allclose(fit.mode_shapes, expected, atol=1e-6)
    # and the FRF rebuilt from them is the one fitted
    rebuilt = reconstruct(fit, f, kind)
    assert np.max(np.abs(rebuilt - H)) / np.max(np.abs(H)) < 1e-6


def test_three_modes_with_one_percent_noise():
    """The issue's check: 1 % complex Gaussian noise (seeded) on every value: frequencies within 1e-3, ζ
    within 5 %, shapes within 0.05, at the default order (30) with the default choice (stable through 5)."""
    f = np.linspace(0.5, 40.0, 4001)
    H, C = synthesised(f)
    fit = lscf_fit(f, noisy(H)).modes
    assert len(fit.f_hz) == 3
    np.testing.assert_allclose(fit.f_hz, FN, rtol=1e-3)
    np.testing.assert_allclose(fit.damping_ratio, ZETA, rtol=0.05)
    expected = unit_shapes()
    np.testing.assert_allclose(fit.mode_shapes, expected, atol=0.05)
    assert fit.modal_constants is not None
    assert np.max(np.abs(fit.modal_constants - C) / np.abs(C).max(axis=0)) < 0.05


def test_modes_outside_the_band_go_to_the_residuals():
    """Five modes (2, 5, 12, 27, 60 Hz), the band 3.5 to 35 Hz, noise-free: the three inside at 1e-6 in f,
    their constants by LSFD with the upper and lower residuals within 1e-2 (4.9e-3 measured: a constant and
    a mass line are only the first terms of the outside modes' tails across the band), the FRF rebuilt within
    1e-2 of its largest |H| (6.0e-3 measured); the same fit without its residuals misses by 3.0e-2."""
    fn = np.array([2.0, 5.0, 12.0, 27.0, 60.0])
    zeta = np.array([0.02, 0.01, 0.02, 0.015, 0.01])
    shapes = np.array([[0.5, 1.0, 0.8, 0.3, 1.0], [1.0, 0.6, -1.0, 0.9, -0.5], [0.7, 0.2, 0.5, -1.0, 0.3]])
    f = np.linspace(0.1, 80.0, 8000)
    H, C = synthesised(f, fn, zeta, shapes)
    band = (f >= 3.5) & (f <= 35)
    fit = lscf_fit(f, H, order=20, f_min=3.5, f_max=35).modes
    np.testing.assert_allclose(fit.f_hz, fn[1:4], rtol=1e-6)
    assert fit.modal_constants is not None
    assert np.max(np.abs(fit.modal_constants - C[:, 1:4]) / np.abs(C[:, 1:4]).max(axis=0)) < 1e-2
    rebuilt = reconstruct(fit, f[band])
    assert np.max(np.abs(rebuilt - H[band])) / np.abs(H[band]).max() < 1e-2
    bare = dataclasses.replace(fit, upper_residual=None, lower_residual=None)
    assert np.max(np.abs(reconstruct(bare, f[band]) - H[band])) / np.abs(H[band]).max() > 2e-2


def test_lsfd_alone_recovers_the_constants_at_the_exact_poles():
    """LSFD at the true poles: the constants to 1e-9 (the model is exact, the residuals zero)."""
    f = np.linspace(0.5, 40.0, 2001)
    H, C = synthesised(f)
    constants, upper, lower = lsfd(f, H, true_poles())
    assert np.max(np.abs(constants - C) / np.abs(C).max(axis=0)) < 1e-9
    assert np.max(np.abs(upper)) < 1e-9 * np.max(np.abs(H))


def test_the_stability_chart_marks_the_physical_poles():
    """With 1 % noise at order 30: the three modes are stable in f, ζ and shape through at least 20 orders,
    and no other pole of order 30 through 5."""
    f = np.linspace(0.5, 40.0, 4001)
    H, _ = synthesised(f)
    chart = stability(lscf_poles(f, noisy(H), 30))
    top = chart.order == 30
    stable = chart.run[top] >= 5
    np.testing.assert_allclose(chart.f_hz[top][stable], FN, rtol=1e-3)
    assert np.all(chart.run[top][stable] >= 20)
    assert np.all(chart.stable_shape <= chart.stable_damping)
    assert np.all(chart.stable_damping <= chart.stable_f)


def test_modes_and_near_choose_the_poles():
    f = np.linspace(0.5, 40.0, 4001)
    H, _ = synthesised(f)
    measured = noisy(H)
    two = lscf_fit(f, measured, count=2).modes
    assert len(two.f_hz) == 2
    near = lscf_fit(f, measured, near=[26.0, 5.2]).modes
    np.testing.assert_allclose(near.f_hz, [5.0, 27.0], rtol=1e-3)


def test_bad_choices_are_errors():
    f = np.linspace(0.5, 40.0, 4001)
    H, _ = synthesised(f)
    with pytest.raises(ParameterError, match="order"):
        lscf_poles(f, H, 1)
    with pytest.raises(ParameterError, match="from 2 to 200"):
        lscf_poles(f, H, 201)
    with pytest.raises(ParameterError, match="outside the band"):
        lscf_fit(f, H, near=[50.0])
    with pytest.raises(InputError, match="needs more than 60"):
        lscf_fit(f[:50], H[:50], order=30)
    with pytest.raises(InputError, match="same pole"):
        lscf_fit(f, H, near=[5.0, 5.01])
    with pytest.raises(InputError, match="only"):
        lscf_fit(f, H, order=3, count=10)


def test_the_same_poles_as_sdypy_ema():
    """sdypy-EMA's Model(…).get_poles() (its lscf) on the same noisy FRF at pol_order_high 60, the FRF of
    four channels × 5000 lines: its three physical poles of the highest order within 1e-3 in frequency and
    5 % in ζ of vib's (sdypy's own stability tolerances: fn_temp 1e-3, xi_temp 0.05) — both of the truth.
    sdypy returns −s (Re > 0, Im < 0) for a physical pole s."""
    EMA = pytest.importorskip("sdypy.EMA")
    f = np.linspace(0.0, 400.0, 5001)[1:]
    H, _ = synthesised(f, FN * 10, ZETA)
    H = noisy(H)
    model = EMA.Model(frf=H.T, freq=f, lower=0, upper=400, pol_order_high=60, frf_form="receptance")
    model.get_poles(show_progress=False)
    theirs = -np.asarray(model.all_poles[-1])
    ours = lscf_poles(f, H, 60).poles[-1]
    for true in true_poles(FN * 10, ZETA):
        a = theirs[np.argmin(np.abs(theirs - true))]
        b = ours[np.argmin(np.abs(ours - true))]
        assert abs(abs(a) / abs(b) - 1) < 1e-3
        assert abs((a.real / abs(a)) / (b.real / abs(b)) - 1) < 0.05
        assert abs(abs(b) / abs(true) - 1) < 1e-3


def test_the_sums_by_chunks_are_the_whole_sums(monkeypatch):
    """The Toeplitz generators and LSFD's QR are accumulated CHUNK frequencies at a time (memory O(CHUNK ×
    order) for a file of any length): with chunks of 97 lines the poles and constants are those of one
    chunk of all 4001 to 1e-9."""
    import vibcli.analysis.lscf as lscf

    f = np.linspace(0.5, 40.0, 4001)
    H, _ = synthesised(f)
    H = noisy(H)
    whole = lscf_fit(f, H, order=12).modes
    monkeypatch.setattr(lscf, "CHUNK", 97)
    chunked = lscf_fit(f, H, order=12).modes
    assert whole.poles is not None and chunked.poles is not None
    np.testing.assert_allclose(chunked.poles, whole.poles, rtol=1e-9)
    assert whole.modal_constants is not None and chunked.modal_constants is not None
    np.testing.assert_allclose(chunked.modal_constants, whole.modal_constants, rtol=1e-9)
