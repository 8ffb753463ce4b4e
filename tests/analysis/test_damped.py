"""Damped modes and the exact damped free response (the damping matrices: tests/model/test_damping.py).

Every expected number comes from an independent source: textbook single-DOF closed forms,
scipy.linalg.eig / eigh of matrices built here, Vieta's formulas, the energy balance, momentum
conservation, or scipy.integrate.solve_ivp (DOP853, rtol 1e-12, atol 1e-14).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from vibcli import VibError
from vibcli.analysis.damped import CRITICALLY_DAMPED, OVERDAMPED, RIGID, UNDERDAMPED, damped_modes
from vibcli.analysis.transient import damped_free_response

# ---------------------------------------------------------------------------------------------
# Independent helpers (chain_matrices, random_system and ivp are fixtures of tests/conftest.py)


def state_matrix(M, C, K):
    """A = [[0, I], [−M⁻¹K, −M⁻¹C]], built here without vibcli."""
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])


def match(actual, expected):
    """Reorder ``actual`` (1-D complex) to the nearest entries of ``expected``."""
    actual = list(actual)
    out = []
    for e in expected:
        j = int(np.argmin([abs(a - e) for a in actual]))
        out.append(actual.pop(j))
    return np.array(out)


# ---------------------------------------------------------------------------------------------
# Damped modes


@pytest.mark.parametrize("zeta", [0.01, 0.2, 0.7, 0.999])
def test_sdof_underdamped_closed_forms(zeta):
    m, k = 2.5, 90.0
    wn = math.sqrt(k / m)
    c = 2 * zeta * math.sqrt(k * m)
    modes = damped_modes([[m]], [[c]], [[k]])
    wd = wn * math.sqrt(1 - zeta**2)
    assert modes.kind == (UNDERDAMPED,)
    np.testing.assert_allclose(modes.omega_n, [wn], rtol=1e-14)
    np.testing.assert_allclose(modes.damping_ratio, [zeta], rtol=1e-13)
    np.testing.assert_allclose(modes.omega_d, [wd], rtol=1e-12)
    np.testing.assert_allclose(modes.roots[0], [-zeta * wn + 1j * wd, -zeta * wn - 1j * wd], rtol=1e-12)
    np.testing.assert_allclose(modes.eigenvalue, [[-zeta * wn, wd]], rtol=1e-12)
    np.testing.assert_allclose(modes.decay_rate, [zeta * wn], rtol=1e-13)


def test_sdof_critical_and_overdamped_roots():
    m, k = 1.0, 16.0
    crit = damped_modes([[m]], [[8.0]], [[k]])  # c = 2√(km)
    assert crit.kind == (CRITICALLY_DAMPED,)
    np.testing.assert_allclose(crit.roots[0], [-4.0, -4.0], rtol=1e-14)
    assert crit.omega_d[0] == 0
    zeta = 2.5
    over = damped_modes([[m]], [[2 * zeta * 4.0]], [[k]])
    assert over.kind == (OVERDAMPED,)
    s = math.sqrt(zeta**2 - 1)
    np.testing.assert_allclose(over.roots[0], [(-zeta + s) * 4.0, (-zeta - s) * 4.0], rtol=1e-14)
    np.testing.assert_allclose(over.omega_n, [4.0], rtol=1e-14)
    np.testing.assert_allclose(over.damping_ratio, [zeta], rtol=1e-14)


@pytest.mark.parametrize("seed", range(5))
def test_complex_eigenvalues_match_scipy_eig_of_the_state_matrix(random_system, seed):
    rng = np.random.default_rng(100 + seed)
    n = 2 + seed % 4
    M, C, K = random_system(rng, n)
    modes = damped_modes(M, C, K)
    assert not modes.proportional
    expected = scipy.linalg.eigvals(state_matrix(M, C, K))
    ours = modes.roots.ravel()
    scale = np.abs(expected).max()
    np.testing.assert_allclose(match(ours, expected), expected, rtol=0, atol=1e-10 * scale)
    # each shape solves the quadratic eigenproblem (λ²M + λC + K)φ = 0
    for j in range(n):
        pairs = ((modes.roots[j, 0], modes.mode_shapes[:, j]), (modes.roots[j, 1], modes.second_shapes[:, j]))
        for lam, phi in pairs:
            res = (lam**2 * M + lam * C + K) @ phi
            norm = (abs(lam) ** 2 * np.linalg.norm(M, 2) + abs(lam) * np.linalg.norm(C, 2)
                    + np.linalg.norm(K, 2)) * np.linalg.norm(phi)
            assert np.linalg.norm(res) <= 1e-10 * norm
    assert np.all(np.diff(modes.omega_n) >= 0)
    np.testing.assert_allclose(modes.omega_n, np.abs(modes.roots[:, 0] * modes.roots[:, 1]) ** 0.5,
                               rtol=1e-12)


def test_damper_on_one_mass_gives_complex_shapes(chain_matrices):
    # ground–k–m1–k–m2, damper from m1 to ground only: C ∝ e1e1ᵀ is not proportional
    M, C, K = chain_matrices([1.0, 1.0], [1.0, 1.0], [0.4, 0.0])
    modes = damped_modes(M, C, K)
    assert not modes.proportional
    np.testing.assert_array_equal(modes.mode_shapes[-1], [1, 1])
    assert np.abs(modes.mode_shapes.imag).max() > 1e-2  # genuinely complex
    # phase of m1 relative to m2 is neither 0 nor π
    ph = modes.shape_phase[0]
    assert np.all(np.minimum(np.abs(ph), np.pi - np.abs(ph)) > 1e-2)
    np.testing.assert_allclose(modes.shape_magnitude, np.abs(modes.mode_shapes), rtol=0)
    expected = scipy.linalg.eigvals(state_matrix(M, C, K))
    np.testing.assert_allclose(match(modes.roots.ravel(), expected), expected, atol=1e-12)
    # a Rayleigh damper gives real shapes
    real = damped_modes(M, 0.1 * M + 0.01 * K, K)
    assert real.proportional and np.all(real.mode_shapes.imag == 0)


def test_overdamped_nonproportional_modes_are_pairs_of_real_roots(chain_matrices):
    M, C, K = chain_matrices([1.0, 1.0], [1.0, 1.0], [30.0, 0.0])
    modes = damped_modes(M, C, K)
    expected = scipy.linalg.eigvals(state_matrix(M, C, K))
    np.testing.assert_allclose(match(modes.roots.ravel(), expected), expected, rtol=1e-12, atol=1e-13)
    assert OVERDAMPED in modes.kind and UNDERDAMPED in modes.kind
    j = modes.kind.index(OVERDAMPED)
    la, lb = modes.roots[j]
    assert la.imag == 0 and lb.imag == 0 and abs(la) < abs(lb)
    np.testing.assert_allclose(modes.omega_n[j], math.sqrt(la.real * lb.real), rtol=1e-15)
    np.testing.assert_allclose(modes.damping_ratio[j], -(la.real + lb.real) / (2 * modes.omega_n[j]),
                               rtol=1e-15)


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 5), st.integers(0, 2**32 - 1), st.booleans())
def test_roots_obey_vieta(random_system, n, seed, proportional):
    # Σλ = −tr(M⁻¹C) and Πλ = det(K)/det(M): independent of any eigen-solver
    rng = np.random.default_rng(seed)
    M, C, K = random_system(rng, n, proportional)
    roots = damped_modes(M, C, K).roots.ravel()
    trace = np.trace(np.linalg.solve(M, C))
    np.testing.assert_allclose(roots.sum().real, -trace, rtol=1e-9, atol=1e-12)
    assert abs(roots.sum().imag) <= 1e-9 * np.abs(roots).sum()
    np.testing.assert_allclose(np.prod(roots).real, np.linalg.det(K) / np.linalg.det(M), rtol=1e-8)


def test_free_free_system_with_a_damper_between_masses():
    # rigid translation is free; the damper acts only on the relative motion
    M = np.diag([1.0, 2.0, 1.0])
    K = np.array([[5.0, -5.0, 0.0], [-5.0, 8.0, -3.0], [0.0, -3.0, 3.0]])
    C = np.array([[0.0, 0.0, 0.0], [0.0, 0.7, -0.7], [0.0, -0.7, 0.7]])
    modes = damped_modes(M, C, K)
    assert not modes.proportional
    assert modes.kind[0] == RIGID and modes.rigid_body_modes == 1
    np.testing.assert_array_equal(modes.roots[0], [0, 0])
    np.testing.assert_allclose(modes.mode_shapes[:, 0], [1, 1, 1], rtol=1e-12)
    expected = scipy.linalg.eigvals(state_matrix(M, C, K))
    nonzero = expected[np.abs(expected) > 1e-6]
    np.testing.assert_allclose(match(modes.roots[1:].ravel(), nonzero), nonzero, atol=1e-11)


# ---------------------------------------------------------------------------------------------
# Free response


@pytest.mark.parametrize("zeta", [0.05, 0.6])
def test_sdof_underdamped_response_is_the_textbook_one(zeta):
    m, k, x0, v0 = 2.0, 50.0, 0.03, -0.4
    wn = math.sqrt(k / m)
    wd = wn * math.sqrt(1 - zeta**2)
    sol = damped_free_response([[m]], [[2 * zeta * math.sqrt(k * m)]], [[k]], [x0], [v0])
    assert sol.method == "modal"
    t = np.linspace(0, 8, 401)
    x = np.exp(-zeta * wn * t) * (x0 * np.cos(wd * t) + (v0 + zeta * wn * x0) / wd * np.sin(wd * t))
    r = sol.evaluate(t)
    np.testing.assert_allclose(r.displacement[:, 0], x, rtol=0, atol=1e-15)
    np.testing.assert_allclose(sol.closed_form.displacement(t)[:, 0], x, rtol=0, atol=1e-15)
    cf = sol.closed_form
    assert -math.pi / 2 < cf.phase[0, 0] <= math.pi / 2
    np.testing.assert_allclose(cf.decay_rate, [zeta * wn], rtol=1e-13)
    np.testing.assert_allclose(cf.omega_d, [wd], rtol=1e-12)
    np.testing.assert_allclose(abs(cf.amplitude[0, 0]), math.hypot(x0, (v0 + zeta * wn * x0) / wd),
                               rtol=1e-13)


def test_sdof_critically_damped_response():
    m, k, x0, v0 = 1.0, 16.0, 0.2, 1.5
    wn = 4.0
    sol = damped_free_response([[m]], [[8.0]], [[k]], [x0], [v0])
    t = np.linspace(0, 6, 301)
    x = (x0 + (v0 + wn * x0) * t) * np.exp(-wn * t)
    v = (v0 - wn * (v0 + wn * x0) * t) * np.exp(-wn * t)
    r = sol.evaluate(t)
    np.testing.assert_allclose(r.displacement[:, 0], x, rtol=0, atol=1e-15)
    np.testing.assert_allclose(r.velocity[:, 0], v, rtol=0, atol=1e-14)
    np.testing.assert_allclose(r.acceleration[:, 0], -(8.0 * v + 16.0 * x), rtol=0, atol=1e-13)
    np.testing.assert_allclose(sol.closed_form.displacement(t)[:, 0], x, rtol=0, atol=1e-15)
    np.testing.assert_allclose(sol.closed_form.rate_amplitude, [[v0 + wn * x0]], rtol=1e-15)


@pytest.mark.parametrize("zeta", [1.0 + 1e-7, 1.3, 40.0])
def test_sdof_overdamped_response(zeta):
    m, k, x0, v0 = 3.0, 27.0, -0.1, 2.0
    wn = 3.0
    s2 = (-zeta - math.sqrt(zeta**2 - 1)) * wn
    s1 = wn**2 / s2  # = (−ζ + √(ζ²−1))ωₙ (s1·s2 = ωₙ²), without the cancellation at large ζ
    a1 = (v0 - s2 * x0) / (s1 - s2)
    a2 = (s1 * x0 - v0) / (s1 - s2)
    sol = damped_free_response([[m]], [[2 * zeta * math.sqrt(k * m)]], [[k]], [x0], [v0])
    t = np.linspace(0, 10, 201)
    x = a1 * np.exp(s1 * t) + a2 * np.exp(s2 * t)
    # near ζ = 1 the textbook form loses ~|a1|·eps to cancellation; allow for it
    tol = 1e-14 * (1 + abs(a1) + abs(a2))
    np.testing.assert_allclose(sol.evaluate(t).displacement[:, 0], x, rtol=0, atol=tol)
    if zeta > 1.01:
        assert sol.modes.kind == (OVERDAMPED,)
        np.testing.assert_allclose(sol.closed_form.decay_rate, [-s1, -s2], rtol=1e-12)
        np.testing.assert_allclose(sol.closed_form.displacement(t)[:, 0], x, rtol=0, atol=tol)
    else:
        assert sol.modes.kind == (CRITICALLY_DAMPED,)


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("proportional", [False, True])
def test_free_response_agrees_with_solve_ivp(ivp, random_system, seed, proportional):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 6))
    M, C, K = random_system(rng, n, proportional)
    x0, v0 = rng.normal(size=n), rng.normal(size=n)
    sol = damped_free_response(M, C, K, x0, v0)
    assert sol.method == ("modal" if proportional else "eigen")
    t = np.linspace(0, 15, 151)
    x, v = ivp(M, C, K, x0, v0, t)
    r = sol.evaluate(t)
    scale = np.abs(x).max() + np.abs(v).max()
    np.testing.assert_allclose(r.displacement, x, rtol=0, atol=1e-10 * scale)
    np.testing.assert_allclose(r.velocity, v, rtol=0, atol=1e-10 * scale)
    np.testing.assert_array_equal(r.displacement[0], x0)
    np.testing.assert_array_equal(r.velocity[0], v0)
    np.testing.assert_allclose(r.acceleration @ M.T + r.velocity @ C.T + r.displacement @ K.T, 0,
                               atol=1e-11 * scale * np.abs(K).max())
    np.testing.assert_allclose(sol.closed_form.displacement(t), x, rtol=0, atol=1e-9 * scale)
    # the matrix-exponential path, a different algorithm, on the same problem
    np.testing.assert_allclose(damped_free_response(M, C, K, x0, v0, method="expm").evaluate(t).displacement,
                               x, rtol=0, atol=1e-9 * scale)


def test_energy_balance_dE_dt_equals_minus_dissipated_power(random_system):
    # E(T) − E(0) = −∫₀ᵀ ẋᵀCẋ dt, the integral by 12-point Gauss–Legendre on 200 panels
    # (error ≪ 1e-14 for this smooth integrand); documented tolerance 1e-11·E(0).
    rng = np.random.default_rng(3)
    M, C, K = random_system(rng, 3)
    x0, v0 = rng.normal(size=3), rng.normal(size=3)
    sol = damped_free_response(M, C, K, x0, v0)
    T = 12.0
    nodes, weights = np.polynomial.legendre.leggauss(12)
    edges = np.linspace(0, T, 201)
    h = np.diff(edges)[:, None]
    tq = (edges[:-1, None] + h * (nodes + 1) / 2).ravel()
    wq = (h * weights / 2).ravel()
    v = sol.evaluate(tq).velocity
    dissipated = np.sum(wq * np.einsum("ti,ij,tj->t", v, C, v))
    r = sol.evaluate([0.0, T])

    def energy(i):
        return 0.5 * r.velocity[i] @ M @ r.velocity[i] + 0.5 * r.displacement[i] @ K @ r.displacement[i]

    e0 = energy(0)
    assert dissipated > 0.01 * e0  # the test is not vacuous
    assert abs((energy(1) - e0) + dissipated) <= 1e-11 * e0


def test_free_free_damped_system_conserves_momentum_and_matches_solve_ivp(ivp):
    M = np.diag([1.0, 2.0, 1.0])
    K = np.array([[5.0, -5.0, 0.0], [-5.0, 8.0, -3.0], [0.0, -3.0, 3.0]])
    C = np.array([[0.0, 0.0, 0.0], [0.0, 0.7, -0.7], [0.0, -0.7, 0.7]])
    x0, v0 = np.array([0.1, -0.2, 0.3]), np.array([1.0, 0.0, -0.5])
    sol = damped_free_response(M, C, K, x0, v0)
    assert sol.method == "eigen"
    t = np.linspace(0, 20, 201)
    r = sol.evaluate(t)
    p0 = np.diag(M) @ v0
    np.testing.assert_allclose(r.displacement @ np.diag(M), np.diag(M) @ x0 + p0 * t, rtol=0, atol=1e-13)
    x, v = ivp(M, C, K, x0, v0, t)
    np.testing.assert_allclose(r.displacement, x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(sol.closed_form.displacement(t), x, rtol=0, atol=1e-9)


def test_repeated_frequencies_with_commuting_damping():
    # two uncoupled unit oscillators of equal ω = 1 but different dampers: K = I commutes with
    # any C, and the modes must be the two DOFs with ζ = c/2, whatever basis eigh picks
    C = np.diag([0.1, 0.5])
    modes = damped_modes(np.eye(2), C, np.eye(2))
    assert modes.proportional
    np.testing.assert_allclose(np.sort(modes.damping_ratio), [0.05, 0.25], rtol=1e-14)
    shapes = np.abs(modes.mode_shapes)
    np.testing.assert_allclose(np.sort(shapes, axis=0), [[0, 0], [1, 1]], atol=1e-14)
    x0, v0 = np.array([1.0, 2.0]), np.array([0.0, 1.0])
    t = np.linspace(0, 10, 101)
    r = damped_free_response(np.eye(2), C, np.eye(2), x0, v0).evaluate(t)
    for i, c in enumerate((0.1, 0.5)):
        s, wd = c / 2, math.sqrt(1 - c**2 / 4)
        x = np.exp(-s * t) * (x0[i] * np.cos(wd * t) + (v0[i] + s * x0[i]) / wd * np.sin(wd * t))
        np.testing.assert_allclose(r.displacement[:, i], x, rtol=0, atol=1e-14)


def test_heavily_damped_nonproportional_chain_against_a_stiff_solver(chain_matrices):
    # dampers of 50 and 40 N·s/m on the end masses: two over-damped modes, a stiff ODE, so the
    # reference is solve_ivp's Radau at rtol 1e-11 (DOP853 loses accuracy here); measured
    # agreement 7e-13
    M, C, K = chain_matrices([1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [50.0, 0.0, 40.0])
    modes = damped_modes(M, C, K)
    assert modes.kind.count(OVERDAMPED) == 2
    x0, v0 = np.array([1.0, 0.0, -1.0]), np.array([0.0, 1.0, 0.0])
    sol = damped_free_response(M, C, K, x0, v0)
    t = np.linspace(0, 10, 101)
    A = state_matrix(M, C, K)
    ode = solve_ivp(lambda _, y: A @ y, (0, 10), np.concatenate([x0, v0]), t_eval=t, method="Radau",
                    rtol=1e-11, atol=1e-14, jac=A)
    np.testing.assert_allclose(sol.evaluate(t).displacement, ode.y[:3].T, rtol=0, atol=1e-10)
    np.testing.assert_allclose(sol.closed_form.displacement(t), ode.y[:3].T, rtol=0, atol=1e-10)
    assert np.all(sol.closed_form.omega_d[sol.closed_form.mode != 0] == 0)


def test_graded_system_keeps_the_slow_mode_accurate(chain_matrices):
    # stiffness 1e4 next to a 1 g mass: ω from 0.7 to 3180 rad/s.  eig's absolute error on the
    # fast scale would put a relative 1e-10 error into the slow root (a phase error growing with
    # t: 6e-10 by t = 20); the Rayleigh-quotient refinement keeps it near rounding.  Reference:
    # the roots and exp(At)·y0 in 40-digit arithmetic (mpmath), A built here.
    M, C, K = chain_matrices([1.0, 1e-3, 1.0], [1.0, 1e4, 1e2], [0.01, 0.0, 0.5])
    x0, v0 = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    sol = damped_free_response(M, C, K, x0, v0)
    assert sol.method == "eigen"
    mpmath.mp.dps = 40
    A = mpmath.matrix(state_matrix(M, C, K).tolist())
    exact = np.array([complex(e) for e in mpmath.eig(A)[0]])
    # measured: 8e-13 (without the refinement the slow root is off by 9e-11)
    np.testing.assert_allclose(match(sol.modes.roots.ravel(), exact), exact, rtol=2e-12)
    t = [2.5, 5.0, 10.0, 20.0]
    y0 = mpmath.matrix(np.concatenate([x0, v0]).tolist())
    x = np.array([[float(v) for v in (mpmath.expm(A * tt) * y0)[:3]] for tt in t])
    # measured: 5.6e-12 at t = 20 (6e-10 without the refinement)
    np.testing.assert_allclose(sol.evaluate(t).displacement, x, rtol=0, atol=2e-11)


def test_rigid_body_mode_with_a_damper_to_ground(ivp):
    # m1 held by a damper to ground only, m2 hangs on a spring from m1: K singular, C·[1,1] ≠ 0
    M = np.diag([1.0, 0.5])
    K = np.array([[4.0, -4.0], [-4.0, 4.0]])
    C = np.array([[0.8, 0.0], [0.0, 0.0]])
    modes = damped_modes(M, C, K)
    assert modes.kind[0] == RIGID and modes.roots[0, 0] == 0
    expected = scipy.linalg.eigvals(state_matrix(M, C, K))
    np.testing.assert_allclose(match(modes.roots.ravel(), expected), expected, atol=1e-12)
    x0, v0 = np.array([0.0, 0.1]), np.array([1.0, 0.0])
    sol = damped_free_response(M, C, K, x0, v0)
    t = np.linspace(0, 20, 201)
    x, _ = ivp(M, C, K, x0, v0, t)
    np.testing.assert_allclose(sol.evaluate(t).displacement, x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(sol.closed_form.displacement(t), x, rtol=0, atol=1e-9)


def critical_damper(chain_matrices):
    """c* at which the damper on m1 of ground–k–m1–k–m2 makes a non-proportional mode
    critically damped (two roots coalesce): found by brentq on the discriminant-like
    (λa − λb)² of the pair that meets, from scipy eigenvalues of the state matrix."""
    def gap(c):
        M, C, K = chain_matrices([1.0, 1.0], [1.0, 1.0], [c, 0.0])
        lam = scipy.linalg.eigvals(state_matrix(M, C, K))
        real = np.sort(lam[lam.imag == 0].real)
        if real.size == 2:
            return (real[1] - real[0]) ** 2
        cplx = lam[lam.imag > 0]
        return -(2 * cplx[np.argmin(cplx.imag)].imag) ** 2

    lo, hi = 0.5, 10.0
    assert gap(lo) < 0 < gap(hi)
    return brentq(gap, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps)


def test_defective_critically_damped_mode_uses_expm_and_stays_exact(chain_matrices, ivp):
    c = critical_damper(chain_matrices)
    M, C, K = chain_matrices([1.0, 1.0], [1.0, 1.0], [c, 0.0])
    modes = damped_modes(M, C, K)
    assert CRITICALLY_DAMPED in modes.kind
    x0, v0 = np.array([0.3, -0.1]), np.array([0.0, 0.5])
    sol = damped_free_response(M, C, K, x0, v0)
    assert sol.method == "expm" and sol.condition > 1e6 and sol.closed_form is None
    t = np.linspace(0, 15, 151)
    r = sol.evaluate(t)
    np.testing.assert_array_equal(r.displacement[0], x0)
    np.testing.assert_array_equal(r.velocity[0], v0)
    x, v = ivp(M, C, K, x0, v0, t)
    np.testing.assert_allclose(r.displacement, x, rtol=0, atol=1e-10)
    np.testing.assert_allclose(r.velocity, v, rtol=0, atol=1e-10)


def test_evaluate_unpacks_as_a_tuple():
    sol = damped_free_response([[1.0]], [[0.1]], [[1.0]], [1.0], [0.0])
    x, v, a = sol.evaluate(np.linspace(0, 1, 5))
    assert x.shape == v.shape == a.shape == (5, 1)


# ---------------------------------------------------------------------------------------------
# Bad input


def test_bad_damping_matrices_are_refused():
    M, K = np.eye(2), np.array([[2.0, -1.0], [-1.0, 1.0]])
    with pytest.raises(VibError, match="damping matrix C must be symmetric"):
        damped_modes(M, [[1.0, 0.5], [0.0, 1.0]], K)
    with pytest.raises(VibError, match="damping matrix C must be positive semi-definite.*negative damping"):
        damped_modes(M, [[1.0, 0.0], [0.0, -0.2]], K)
    with pytest.raises(VibError, match="damping matrix C must be 2×2"):
        damped_free_response(M, np.eye(3), K, [0, 0], [0, 0])
    with pytest.raises(VibError, match="mass matrix M must be positive definite"):
        damped_modes([[1.0, 0.0], [0.0, 0.0]], np.eye(2), K)
    with pytest.raises(VibError, match="stiffness matrix K must be positive semi-definite"):
        damped_modes(M, np.eye(2), [[-1.0, 0.0], [0.0, 1.0]])
    with pytest.raises(VibError, match=r"x0 must have shape \(2,\)"):
        damped_free_response(M, np.eye(2), K, [0, 0, 0], [0, 0])
    with pytest.raises(VibError, match="unknown method"):
        damped_free_response(M, np.eye(2), K, [0, 0], [0, 0], method="rk4")


@pytest.mark.parametrize("diagonal_mass", [True, False])
def test_the_mass_scaled_matrices_are_the_matrix_products(diagonal_mass):
    # A diagonal M is scaled row by row: each entry is the matrix products' one nonzero term, exactly.
    from vibcli.analysis.core import make_core
    from vibcli.analysis.damped import _is_proportional

    rng = np.random.default_rng(21)
    n = 40
    M = np.diag(rng.uniform(0.1, 10.0, n))
    if not diagonal_mass:
        M[0, 1] = M[1, 0] = 0.05
    K = np.diag(rng.uniform(1.0, 3.0, n)) * 3 - np.diag(np.ones(n - 1), 1) - np.diag(np.ones(n - 1), -1)
    for C, rayleigh in ((np.diag(rng.uniform(0.0, 0.2, n)), False), (0.01 * K + 0.02 * M, True)):
        core = make_core(M, C, K)
        Linv = np.linalg.inv(np.linalg.cholesky(M))
        assert np.array_equal(core.Linv, Linv)
        assert np.array_equal(core.Khat, (Linv @ K @ Linv.T + (Linv @ K @ Linv.T).T) / 2)
        assert np.array_equal(core.Chat, (Linv @ C @ Linv.T + (Linv @ C @ Linv.T).T) / 2)
        Z = rng.standard_normal((n, 3))
        assert np.array_equal(core.unscaled(Z), Linv.T @ Z)
        Kh, Ch = core.Khat, core.Chat  # the commutator test either way: Ĉ diagonal or not
        proportional = bool(np.linalg.norm(Ch @ Kh - Kh @ Ch)
                            <= 1e-9 * np.linalg.norm(Ch) * np.linalg.norm(Kh))
        assert _is_proportional(core) == proportional == rayleigh
