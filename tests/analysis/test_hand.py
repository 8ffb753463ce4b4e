"""The hand methods (Rao ch. 7) against closed forms, Rao's worked examples and the bounds they must
keep; every exact value here comes from a closed form or an independent scipy eigensolver."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st

import vibcli
from vibcli import Spring, network_system
from vibcli.analysis import hand
from vibcli.errors import ParameterError, VibError


def _fixed_free(n):
    j = np.arange(1, n + 1)
    return 2 * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))  # equal m = k = 1


def _free_free(n):
    return 2 * np.sin(np.arange(n) * np.pi / (2 * n))


def _fixed_fixed(n):
    return 2 * np.sin(np.arange(1, n + 1) * np.pi / (2 * (n + 1)))


def _free_chain(n, m=1.0, k=1.0):
    names = [f"m{i + 1}" for i in range(n)]
    springs = [Spring(f"k{i + 1}", (a, b), k) for i, (a, b) in enumerate(zip(names, names[1:]))]
    return network_system("free", dict.fromkeys(names, m), springs)


# -- Rao's worked examples: the 3-mass chain m, k (Dunkerley, Rayleigh, matrix iteration) ---------

def test_dunkerley_of_the_three_mass_chain_is_one_over_root_six(chain):
    # a_ii = i/k (the flexibility of i springs in series): Σ a_ii m = 6m/k, ω₁ ≈ √(k/6m) = 0.40825 √(k/m)
    e = hand.dunkerley(chain(3, "fixed-free"))
    assert e.estimate_rad_s[0] == pytest.approx(1 / math.sqrt(6), rel=1e-14)
    assert e.estimate_rad_s[0] == pytest.approx(0.40825, abs=5e-6)  # Rao's printed figure
    assert [row[1] for row in e.steps] == pytest.approx([1.0, 2.0, 3.0], rel=1e-14)
    assert e.bound == "lower" and e.estimate_rad_s[0] < e.exact_rad_s[0]


def test_rayleigh_with_the_static_deflection_of_the_three_mass_chain(chain):
    # static deflection under the weights: x = (3, 5, 6)·mg/k; ω² = k(9 + 4 + 1)/m(9 + 25 + 36) = 0.2 k/m
    e = hand.rayleigh(chain(3, "fixed-free"))
    x = np.array([row[1] for row in e.steps])
    np.testing.assert_allclose(x / x[0], [1, 5 / 3, 2], rtol=1e-14)
    assert e.estimate_rad_s[0] == pytest.approx(math.sqrt(0.2), rel=1e-14)
    assert e.estimate_rad_s[0] == pytest.approx(0.44721, abs=5e-6)
    assert e.exact_rad_s[0] == pytest.approx(0.44504, abs=5e-6)  # Rao's exact ω₁ = 0.44504 √(k/m)


def test_matrix_iteration_of_the_three_mass_chain_gives_every_mode(chain):
    e = hand.matrix_iteration(chain(3, "fixed-free"))
    np.testing.assert_allclose(e.estimate_rad_s, _fixed_free(3), rtol=1e-10)
    # Rao's printed values: 0.44504, 1.2471, 1.8025 (the last from a hand-rounded sweep) √(k/m)
    np.testing.assert_allclose(e.estimate_rad_s, [0.44504, 1.2471, 1.8025], rtol=1e-3)
    first = [row for row in e.steps if row[0] == 1]
    assert first[0][3:] != pytest.approx(first[-1][3:])  # the iterates converge from [1, 1, 1]
    np.testing.assert_allclose(first[-1][3:], np.array([1.0, 1.8019377, 2.2469796]) / 2.2469796, rtol=1e-6)


def test_holzer_free_free_three_discs_are_0_1_and_root_3():
    s = vibcli.loads("inertias: {d1: 1, d2: 1, d3: 1}\n"
                     "shafts: {s1: {between: [d1, d2], k: 1}, s2: {between: [d2, d3], k: 1}}\n")
    e = hand.holzer(s)
    np.testing.assert_allclose(e.estimate_rad_s, [0.0, 1.0, math.sqrt(3)], rtol=1e-10, atol=1e-12)
    assert e.mode_numbers == (1, 2, 3)
    assert e.columns[-1] == "residual torque"
    # the table: at ω = 0 the discs turn together and nothing is left over
    assert e.steps[0][1:4] == pytest.approx([1.0, 1.0, 1.0]) and e.steps[0][-1] == 0.0


@pytest.mark.parametrize("ends, closed", [("fixed-free", _fixed_free), ("fixed-fixed", _fixed_fixed)])
@pytest.mark.parametrize("n", [1, 2, 3, 7, 20])
def test_holzer_roots_are_the_closed_form_frequencies(chain, ends, closed, n):
    e = hand.holzer(chain(n, ends))
    np.testing.assert_allclose(e.estimate_rad_s, closed(n), rtol=1e-10)
    np.testing.assert_allclose(e.estimate_rad_s, e.exact_rad_s, rtol=1e-10)


def test_holzer_on_a_free_chain_finds_the_rigid_mode_and_every_other():
    e = hand.holzer(_free_chain(6))
    np.testing.assert_allclose(e.estimate_rad_s, _free_free(6), rtol=1e-10, atol=1e-12)


def test_holzer_residual_vanishes_only_at_the_roots_and_changes_sign_through_them(chain):
    e = hand.holzer(chain(3, "fixed-free"), points=200)
    w = np.array([row[0] for row in e.steps])
    r = np.array([row[-1] for row in e.steps])
    crossings = w[:-1][np.sign(r[:-1]) != np.sign(r[1:])]
    assert len(crossings) == 3
    for root in e.estimate_rad_s:
        assert abs(hand._march(root, np.ones(3), np.ones(2), np.array([1.0, 0, 0]))[1]) < 1e-12


def test_holzer_range_restricts_the_roots(chain):
    e = hand.holzer(chain(3, "fixed-free"), omega_range=(1.0, 1.5), points=8)
    np.testing.assert_allclose(e.estimate_rad_s, [_fixed_free(3)[1]], rtol=1e-10)
    assert e.mode_numbers == (2,)
    assert e.steps[0][0] == 1.0 and e.steps[-1][0] == 1.5 and len(e.steps) == 8


def test_holzer_on_the_torsional_example(examples):
    s = vibcli.load(examples / "torsional_shaft.yaml")
    # two discs: J1 = 0.4, J2 = 0.1; kt1 = 1.2e4 (to ground), kt2 = 3e3: the quadratic in ω² by hand
    a, b, c = 0.4 * 0.1, -(0.4 * 3e3 + 0.1 * 1.5e4), 1.2e4 * 3e3
    w2 = np.sort(np.roots([a, b, c]))
    np.testing.assert_allclose(hand.holzer(s).estimate_rad_s, np.sqrt(w2), rtol=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(0.1, 10.0), st.floats(0.1, 10.0)), min_size=1, max_size=6),
       st.floats(0.0, 5.0), st.booleans())
def test_bounds_hold_and_holzer_is_exact_on_random_chains(pairs, end_spring, grounded_end):
    """Dunkerley ≤ ω₁ ≤ Rayleigh on any positive-definite chain; Holzer's roots are every
    frequency; the exact values from scipy's symmetric eigensolver on matrices built here."""
    n = len(pairs)
    names = [f"m{i + 1}" for i in range(n)]
    bodies = ["ground", *names]
    springs = [Spring(f"k{i + 1}", (a, b), k)
               for i, ((_, k), a, b) in enumerate(zip(pairs, bodies, bodies[1:]))]
    if grounded_end and end_spring > 0:
        springs.append(Spring("kend", (names[-1], "ground"), end_spring))
    s = network_system("random", {nm: m for nm, (m, _) in zip(names, pairs)}, springs)
    M = np.diag([m for m, _ in pairs])
    K = np.zeros((n, n))
    for i, (_, k) in enumerate(pairs):
        K[i, i] += k
        if i:
            K[i - 1, i - 1] += k
            K[i - 1, i] -= k
            K[i, i - 1] -= k
    if grounded_end and end_spring > 0:
        K[-1, -1] += end_spring
    exact = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True))
    d, r, h = hand.dunkerley(s), hand.rayleigh(s), hand.holzer(s)
    assert d.estimate_rad_s[0] <= exact[0] * (1 + 1e-12)
    assert r.estimate_rad_s[0] >= exact[0] * (1 - 1e-12)
    np.testing.assert_allclose(h.estimate_rad_s, exact, rtol=1e-10)


# -- Rayleigh with the static deflection: the weights along −y, on translations only ------------

G = 9.80665


def _rayleigh_quotient(K, M, load):
    x = np.linalg.solve(K, load)
    return math.sqrt(x @ K @ x / (x @ M @ x)), x


def test_rayleigh_of_rao_car_takes_the_weight_along_minus_y_on_the_bounce_only(examples):
    """Rao's car (Example 5.4) drawn as a bar: its weight m·g acts down (−y) at the centre of mass,
    no weight on the pitch rz.  K from Rao's data, the quotient by numpy: 5.9377 rad/s (J·g on the
    rotation as well gave 5.982)."""
    s = vibcli.load(examples / "bounce_pitch.yaml")
    m, J, k1, k2, l1, l2 = 1000.0, 810.0, 18000.0, 22000.0, 1.0, 1.5
    K = np.array([[k1 + k2, k1 * l1 - k2 * l2], [k1 * l1 - k2 * l2, k1 * l1**2 + k2 * l2**2]])
    omega, x = _rayleigh_quotient(K, np.diag([m, J]), np.array([-m * G, 0.0]))
    e = hand.rayleigh(s)
    assert e.estimate_rad_s[0] == pytest.approx(omega, rel=1e-13)
    assert omega == pytest.approx(5.93771, abs=5e-6)
    np.testing.assert_allclose([row[1] for row in e.steps], x, rtol=1e-13)  # the car sinks: y < 0
    assert e.steps[0][1] < 0 and e.estimate_rad_s[0] >= e.exact_rad_s[0]
    assert any("−y" in note for note in e.notes)


def test_rayleigh_of_the_rigid_rotor_loads_its_weight_along_minus_y(examples):
    """The rotor in two bearings: y, z, ry, rz; a bearing at x = a moves along y with y + a·rz and
    along z with z − a·ry.  The weight loads y only (no z, no tilt)."""
    s = vibcli.load(examples / "rotor_bearings.yaml")
    a, b = -0.30, 0.40
    ya, yb, za, zb = 2.0e6, 1.2e6, 3.0e6, 2.5e6
    K = np.zeros((4, 4))  # y, z, ry, rz
    K[np.ix_([0, 3], [0, 3])] = [[ya + yb, ya * a + yb * b], [ya * a + yb * b, ya * a * a + yb * b * b]]
    K[np.ix_([1, 2], [1, 2])] = [[za + zb, -(za * a + zb * b)], [-(za * a + zb * b), za * a * a + zb * b * b]]
    M = np.diag([25.0, 25.0, 0.80, 0.80])
    omega, x = _rayleigh_quotient(K, M, np.array([-25.0 * G, 0.0, 0.0, 0.0]))
    e = hand.rayleigh(s)
    assert e.estimate_rad_s[0] == pytest.approx(omega, rel=1e-12)
    exact = math.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True)[0])
    assert e.exact_rad_s[0] == pytest.approx(exact, rel=1e-12)
    assert exact <= omega < 1.01 * exact  # within 1 % (the weights on every coordinate: 8.9 % high)
    np.testing.assert_allclose([row[1] for row in e.steps], x, rtol=1e-12, atol=1e-25)


def test_rayleigh_of_bodies_that_do_not_translate_along_y_is_refused():
    s = vibcli.loads("bodies:\n  b: {mass: 2, position: [0, 0], dofs: [x]}\n"
                     "springs:\n  s: {between: [ground, b], k: 100, at: [0, 0], direction: x}\n")
    with pytest.raises(VibError, match="−y"):
        hand.rayleigh(s)
    assert hand.rayleigh(s, np.array([1.0])).estimate_rad_s[0] == pytest.approx(math.sqrt(50.0))


def test_rayleigh_of_a_torsional_shaft_says_it_loads_the_inertias(examples):
    """Discs carry no weight: the trial shape is the deflection under torques J·1 (any scale)."""
    s = vibcli.load(examples / "torsional_shaft.yaml")
    omega, _ = _rayleigh_quotient(s.stiffness_matrix, s.mass_matrix, s.mass_matrix @ np.ones(s.n))
    e = hand.rayleigh(s)
    assert e.estimate_rad_s[0] == pytest.approx(omega, rel=1e-13)
    assert any("torques" in note and "no weight" in note for note in e.notes)


def test_rayleigh_of_the_matrix_form_says_what_it_loads(examples):
    e = hand.rayleigh(vibcli.load(examples / "bounce_pitch_matrix.yaml"))
    assert any("matrix form" in note for note in e.notes)


# -- Rayleigh with a given shape -------------------------------------------------------------

def test_rayleigh_with_the_shape_1_2_3_on_the_shear_frame_by_hand(examples):
    s = vibcli.load(examples / "shear_frame.yaml")
    # K/k = [[5,−2,0],[−2,3,−1],[0,−1,1]]: K·(1,2,3) = k(1,1,1), xᵀKx = 6k; xᵀMx = m(2 + 8 + 9) = 19m
    e = hand.rayleigh(s, np.array([1.0, 2.0, 3.0]))
    assert e.estimate_rad_s[0] == pytest.approx(math.sqrt(6 / 19 * 2e7 / 1e4), rel=1e-14)


def test_rayleigh_of_an_exact_mode_shape_is_its_frequency(examples):
    s = vibcli.load(examples / "shear_frame.yaml")
    r = vibcli.modes(s)
    for j in range(3):
        e = hand.rayleigh(s, r.mode_shapes[:, j])
        assert e.estimate_rad_s[0] == pytest.approx(r.omega_n[j], rel=1e-12)


@pytest.mark.parametrize("shape", [[1.0, 2.0], [0.0, 0.0, 0.0], [1.0, float("nan"), 1.0]])
def test_rayleigh_refuses_a_shape_that_is_not_one(examples, shape):
    with pytest.raises(ParameterError, match="shape"):
        hand.rayleigh(vibcli.load(examples / "shear_frame.yaml"), np.array(shape))


# -- matrix iteration and Jacobi ---------------------------------------------------------------

@pytest.mark.parametrize("n", [3, 4, 10])
def test_matrix_iteration_on_symmetric_chains_misses_no_mode(chain, n):
    """[1, 1, …] has no part of an antisymmetric mode of a fixed–fixed chain: the Sylvester count
    catches the skipped mode and another start vector finds it."""
    e = hand.matrix_iteration(chain(n, "fixed-fixed"))
    np.testing.assert_allclose(e.estimate_rad_s, _fixed_fixed(n)[:12], rtol=1e-10)
    assert not any("missed" in note or "not converged" in note for note in e.notes)


def test_matrix_iteration_count_and_its_limits(chain):
    e = hand.matrix_iteration(chain(5, "fixed-free"), count=2)
    np.testing.assert_allclose(e.estimate_rad_s, _fixed_free(5)[:2], rtol=1e-10)
    with pytest.raises(ParameterError, match="count"):
        hand.matrix_iteration(chain(5, "fixed-free"), count=6)


@pytest.mark.parametrize("n", [1, 2, 5, 30])
def test_jacobi_gives_every_frequency(chain, n):
    e = hand.jacobi(chain(n, "fixed-fixed"))
    np.testing.assert_allclose(e.estimate_rad_s, _fixed_fixed(n), rtol=1e-10)
    off = [row[1] for row in e.steps]
    assert off[-1] <= 1e-12 and off == sorted(off, reverse=True)  # each sweep reduces the off-diagonal


def test_jacobi_on_a_matrix_system_with_coupled_mass(examples):
    s = vibcli.loads("dofs: [a, b]\nmass_matrix: [[2, 0.5], [0.5, 1]]\n"
                     "stiffness_matrix: [[3, -1], [-1, 2]]\n")
    exact = np.sqrt(scipy.linalg.eigh([[3, -1], [-1, 2]], [[2, 0.5], [0.5, 1]], eigvals_only=True))
    np.testing.assert_allclose(hand.jacobi(s).estimate_rad_s, exact, rtol=1e-12)
    np.testing.assert_allclose(hand.matrix_iteration(s).estimate_rad_s, exact, rtol=1e-10)
    d = hand.dunkerley(s)  # trace(K⁻¹M) with the coupled mass
    flexibility_times_mass = np.linalg.solve([[3, -1], [-1, 2]], [[2, 0.5], [0.5, 1]])
    assert d.estimate_rad_s[0] == pytest.approx(1 / math.sqrt(np.trace(flexibility_times_mass)))


# -- what does not apply, said so -------------------------------------------------------------

def test_methods_that_need_a_restrained_system_refuse_a_free_one():
    s = _free_chain(3)
    for method in ("dunkerley", "rayleigh", "iteration"):
        with pytest.raises(VibError, match="rigid-body mode"):
            hand.estimate(s, method)
    np.testing.assert_allclose(hand.estimate(s, "jacobi").estimate_rad_s, _free_free(3), atol=1e-7)
    assert hand.rayleigh(s, np.array([1.0, 0.0, -1.0])).estimate_rad_s[0] == pytest.approx(1.0)


def test_holzer_refuses_what_is_not_a_chain(examples):
    with pytest.raises(VibError, match="chain"):
        hand.holzer(vibcli.load(examples / "bounce_pitch.yaml"))  # matrices
    ring = network_system("ring", {"a": 1.0, "b": 1.0, "c": 1.0},
                          [Spring("k1", ("a", "b"), 1.0), Spring("k2", ("b", "c"), 1.0),
                           Spring("k3", ("c", "a"), 1.0), Spring("k0", ("a", "ground"), 1.0)])
    with pytest.raises(VibError, match="ring"):
        hand.holzer(ring)
    star = network_system("star", {"a": 1.0, "b": 1.0, "c": 1.0, "d": 1.0},
                          [Spring("k1", ("a", "b"), 1.0), Spring("k2", ("a", "c"), 1.0),
                           Spring("k3", ("a", "d"), 1.0)])
    with pytest.raises(VibError, match="at most two"):
        hand.holzer(star)


def test_unknown_method_and_bad_holzer_parameters(chain):
    with pytest.raises(ParameterError, match="unknown method"):
        hand.estimate(chain(2, "fixed-free"), "guess")
    with pytest.raises(ParameterError, match="omega_range"):
        hand.holzer(chain(2, "fixed-free"), omega_range=(2.0, 1.0))
    with pytest.raises(ParameterError, match="points"):
        hand.holzer(chain(2, "fixed-free"), points=3)


def test_error_percent_is_the_relative_error():
    e = hand.Estimate("x", np.array([1.1, 0.0, 0.5]), np.array([1.0, 0.0, 0.0]), (1, 2, 3))
    np.testing.assert_allclose(e.error_percent, [10.0, 0.0, np.inf])
