"""Response-spectrum analysis against closed forms: an SDOF, the shear frame by hand, CQC's limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vibcli
from vibcli import ModelError, ParameterError
from vibcli.analysis.rsa import combine, cqc_correlation, rsa

PERIODS = np.array([0.0, 0.1, 0.5, 1.0, 2.0, 4.0])
SA = np.array([2.5, 6.0, 6.0, 3.0, 1.5, 0.75])  # examples/design_spectrum.csv


def _sdof(m, k, extra=""):
    return vibcli.loads(f"masses: {{m: {m!r}}}\nsprings: {{k: {{between: [ground, m], k: {k!r}}}}}\n{extra}")


def test_sdof_peak_is_sa_over_omega_squared():
    m, k = 3.0, 1200.0
    omega = math.sqrt(k / m)
    T = 2 * math.pi / omega  # 0.314 s: on the plateau
    r = rsa(_sdof(m, k), PERIODS, SA)
    assert r.sa[0] == 6.0
    assert r.combined_displacement[0] == pytest.approx(6.0 / omega**2, rel=1e-13)
    assert r.combined_spring_forces[0] == pytest.approx(m * 6.0, rel=1e-13)  # k·Sa/ω² = m·Sa
    assert r.combined_base_shear == pytest.approx(m * 6.0, rel=1e-13)
    # on the ramp: Sa is linear in period
    k2 = m * (2 * math.pi / 0.05) ** 2
    r2 = rsa(_sdof(m, k2), PERIODS, SA)
    assert r2.sa[0] == pytest.approx(2.5 + 3.5 * 0.5, rel=1e-13)
    assert r2.combined_displacement[0] == pytest.approx(r2.sa[0] * m / k2, rel=1e-13)
    assert T > 0.1


def test_shear_frame_by_hand(examples):
    # M = m·diag(2, 2, 1), K = k·[[5, −2, 0], [−2, 3, −1], [0, −1, 1]], m = 1e4 kg, k = 2e7 N/m:
    # det(K − λ(k/m)M) ∝ (λ − 3/2)(−4λ² + 14λ − 4), so λ = (7 − √33)/4, 3/2, (7 + √33)/4 (ω² = λ·k/m);
    # the shapes (φ₃ = 1) are φ₂ = 1 − λ, φ₁ = ((3 − 2λ)(1 − λ) − 1)/2 (rows 3 and 2 of the problem).
    m, k = 1e4, 2e7
    s = vibcli.load(examples / "shear_frame.yaml")
    r = rsa(s, PERIODS, SA, combination="srss")
    M = m * np.diag([2.0, 2.0, 1.0])
    lam = np.array([(7 - math.sqrt(33)) / 4, 1.5, (7 + math.sqrt(33)) / 4])
    omega = np.sqrt(lam * k / m)
    T = 2 * np.pi / omega
    sa = np.interp(T, PERIODS, SA)
    assert sa[0] == sa[1] == 6.0 and sa[2] == pytest.approx(2.5 + 35 * T[2], rel=1e-14)
    u_modes, shear = [], []
    for j, lj in enumerate(lam):
        phi = np.array([((3 - 2 * lj) * (1 - lj) - 1) / 2, 1 - lj, 1.0])
        gamma = phi @ M @ np.ones(3) / (phi @ M @ phi)
        u = phi * gamma * sa[j] / omega[j] ** 2
        u_modes.append(u)
        shear.append(3 * k * u[0])  # the ground storey's spring
        assert shear[-1] == pytest.approx((phi @ M @ np.ones(3)) ** 2 / (phi @ M @ phi) * sa[j], rel=1e-12)
    u_modes = np.array(u_modes)
    np.testing.assert_allclose(r.period_s, T, rtol=1e-12)
    np.testing.assert_allclose(r.displacement, u_modes, rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(r.base_shear, shear, rtol=1e-10)
    np.testing.assert_allclose(r.combined_displacement, np.sqrt((u_modes**2).sum(axis=0)), rtol=1e-10)
    drift = np.diff(np.column_stack([np.zeros(3), u_modes]), axis=1) * np.array([3 * k, 2 * k, k])
    np.testing.assert_allclose(r.combined_spring_forces, np.sqrt((drift**2).sum(axis=0)), rtol=1e-10)
    # mode 2 by hand: φ = (−1/2, −1/2, 1), Γ = −1, q·φ = −Sa/ω² φ with ω² = 3000: u = (0.5, 0.5, −1) mm
    np.testing.assert_allclose(r.displacement[1], [0.0005, 0.0005, -0.001], rtol=1e-12)
    assert r.base_shear[1] == pytest.approx(5000 * 6.0, rel=1e-12)  # effective mass 5000 kg × Sa


def test_cqc_correlation_closed_forms():
    # equal damping (Chopra, Dynamics of Structures, eq. 13.7.10): ρ = 8ζ²(1 + β)β^{3/2} /
    # ((1 − β²)² + 4ζ²β(1 + β)²)
    zeta = 0.05
    beta = np.array([0.3, 0.8, 0.95, 1.0])
    rho = cqc_correlation(np.concatenate([[1.0], beta]), np.full(5, zeta))[0, 1:]
    den = (1 - beta**2) ** 2 + 4 * zeta**2 * beta * (1 + beta) ** 2
    expected = 8 * zeta**2 * (1 + beta) * beta**1.5 / den
    np.testing.assert_allclose(rho, expected, rtol=1e-13)
    assert rho[-1] == pytest.approx(1.0, rel=1e-15)
    assert cqc_correlation(np.array([5.0, 5.0]), np.array([0.02, 0.07]))[0, 1] < 1  # unequal ζ: ρ < 1


def test_cqc_limits():
    x = np.array([[3.0, -1.0], [4.0, 2.0]])
    far = cqc_correlation(np.array([1.0, 30.0]), np.array([0.02, 0.02]))
    np.testing.assert_allclose(combine(x, "cqc", far), combine(x, "srss"), rtol=1e-4)
    same = cqc_correlation(np.array([7.0, 7.0]), np.array([0.03, 0.03]))
    np.testing.assert_allclose(combine(np.abs(x), "cqc", same), combine(x, "abs"), rtol=1e-14)


def test_identical_oscillators_cqc_is_exact():
    # two independent equal oscillators: ω repeated, ρ = 1; every DOF's exact peak is Sa/ω²
    s = vibcli.loads("masses: {a: 2, b: 2}\nsprings:\n  ka: {between: [ground, a], k: 800}\n"
                     "  kb: {between: [ground, b], k: 800}\ndamping: {ratio: 0.05}\n")
    exact = 6.0 / 400.0
    cqc = rsa(s, PERIODS, SA, combination="cqc")
    np.testing.assert_allclose(cqc.combined_displacement, [exact, exact], rtol=1e-12)
    assert cqc.combined_base_shear == pytest.approx(4 * 6.0, rel=1e-12)


def test_well_separated_modes_cqc_equals_srss(chain):
    s = vibcli.loads("masses: {a: 1, b: 0.001}\nsprings:\n  ka: {between: [ground, a], k: 400}\n"
                     "  kb: {between: [a, b], k: 40}\ndamping: {ratio: 0.02}\n")
    periods = np.array([0.0, 10.0])
    sa = np.array([5.0, 5.0])
    srss = rsa(s, periods, sa, combination="srss")
    cqc = rsa(s, periods, sa, combination="cqc")
    assert srss.omega_n[1] / srss.omega_n[0] > 5
    np.testing.assert_allclose(cqc.combined_displacement, srss.combined_displacement, rtol=2e-3)


def test_undamped_cqc_takes_five_percent(chain):
    r = rsa(chain(3, "fixed-free"), np.array([0.0, 100.0]), np.array([1.0, 1.0]), combination="cqc")
    np.testing.assert_array_equal(r.damping_ratio, 0.05)
    assert any("ζ = 0.05" in n for n in r.notes)


def test_refusals(examples, chain):
    s = vibcli.load(examples / "shear_frame.yaml")
    with pytest.raises(ParameterError, match="never negative"):
        rsa(s, np.array([-0.1, 1.0]), np.array([1.0, 1.0]))
    with pytest.raises(ParameterError, match="outside the spectrum"):
        rsa(s, np.array([0.1, 1.0]), np.array([1.0, 1.0]))  # mode 3 at 0.079 s
    with pytest.raises(ModelError, match="matrix model"):
        rsa(vibcli.load(examples / "bounce_pitch_matrix.yaml"), PERIODS, SA)
    with pytest.raises(ModelError, match="no DOF is tied to ground"):
        rsa(vibcli.load(examples / "free_free_pair.yaml"), PERIODS, SA)


@pytest.mark.parametrize("size", [1e-200, 1e200])
@pytest.mark.parametrize("method", ["srss", "cqc", "abs"])
def test_combination_is_scaled_before_squaring(method, size):
    """(1e200)² overflowed to inf and (1e-200)² underflowed to 0: each column is scaled by its
    largest magnitude first, so the combination is homogeneous of degree 1 to rounding."""
    values = np.array([[3.0, -1.0], [4.0, 2.0], [0.5, 0.0]])
    rho = cqc_correlation(np.array([1.0, 1.5, 4.0]), np.array([0.05, 0.05, 0.05]))
    np.testing.assert_allclose(combine(values * size, method, rho), combine(values, method, rho) * size,
                               rtol=1e-14)
    assert combine(values, "srss")[0] == pytest.approx(math.sqrt(9 + 16 + 0.25), rel=1e-15)


def test_responses_beyond_double_precision_are_refused():
    with pytest.raises(ParameterError, match="beyond double range"):
        rsa(_sdof(10.0, 1e9), PERIODS, np.full(PERIODS.size, 1e308))  # m·Sa = 1e309
    with pytest.raises(ParameterError, match="beyond double range"):
        combine(np.array([[1e308], [1e308]]), "abs")


def test_cqc_without_its_correlation_matrix_is_refused_by_name():
    # combine(values, "cqc") without rho failed inside np.einsum ("too many subscripts")
    with pytest.raises(ParameterError, match="rho") as caught:
        combine(np.ones((2, 1)), "cqc")
    assert "cqc_correlation" in str(caught.value)
