"""Free response against the closed form, the equations of motion, energy and solve_ivp."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from vibcli import (
    HarmonicForce,
    ParameterError,
    Spring,
    VibError,
    default_system,
    initial_state,
    matrix_system,
    network_system,
    response,
)
from vibcli.analysis.free import free_vibration
from vibcli.analysis.grid import default_time_grid, time_grid
from vibcli.analysis.modal import modal_analysis
from vibcli.model.build import with_loads_and_damping
from vibcli.model.system import Initial

W1, W2 = (math.sqrt(5) - 1) / 2, (math.sqrt(5) + 1) / 2


def default_solution(x0=(0.0, 1.0), v0=(0.0, 0.0)):
    modal = modal_analysis(default_system())
    return modal, free_vibration(modal, np.array(x0), np.array(v0))


def test_default_system_matches_the_closed_form():
    modal, sol = default_solution()
    # long times too: there a 1-ulp difference in ω (of the oracle's float W1 as much as
    # ours) moves the phase by t·1e-16, hence the looser tolerance
    for t, atol in ((default_time_grid(modal).times(), 1e-12), (np.array([1e3, 12345.678]), 1e-11)):
        r = sol.evaluate(t)
        x1 = (np.cos(W1 * t) - np.cos(W2 * t)) / math.sqrt(5)
        x2 = ((5 + math.sqrt(5)) * np.cos(W1 * t) + (5 - math.sqrt(5)) * np.cos(W2 * t)) / 10
        np.testing.assert_allclose(r.displacement[:, 0], x1, rtol=0, atol=atol)
        np.testing.assert_allclose(r.displacement[:, 1], x2, rtol=0, atol=atol)
        v1 = (-W1 * np.sin(W1 * t) + W2 * np.sin(W2 * t)) / math.sqrt(5)
        np.testing.assert_allclose(r.velocity[:, 0], v1, rtol=0, atol=atol)


def test_notes_amplitudes_and_phases():
    # x1 = 0.447 sin(0.618t + π/2) − 0.447 sin(1.618t + π/2): A = ±1/√5
    _, sol = default_solution()
    np.testing.assert_allclose(sol.amplitudes[0], [1 / math.sqrt(5), -1 / math.sqrt(5)], rtol=1e-14)
    np.testing.assert_allclose(sol.amplitudes[1], [(5 + math.sqrt(5)) / 10, (5 - math.sqrt(5)) / 10],
                               rtol=1e-14)
    np.testing.assert_allclose(sol.phases, [math.pi / 2, math.pi / 2], rtol=1e-15)


@st.composite
def systems_and_states(draw):
    n = draw(st.integers(1, 6))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    names = [f"d{i}" for i in range(n)]
    free = draw(st.booleans())
    springs = [Spring(f"s{i}", (names[i], names[i + 1]), float(rng.uniform(0.5, 50)))
               for i in range(n - 1)]
    if not free or n == 1:
        springs.append(Spring("g", ("ground", names[0]), float(rng.uniform(0.5, 50))))
    system = network_system("r", {nm: float(rng.uniform(0.2, 5)) for nm in names}, springs)
    return system, rng.normal(size=n), rng.normal(size=n)


def representation_sum(sol, t):
    """x(t) rebuilt from the printed form Σ A sin(ωt + φ) + offset + drift·t."""
    x = np.sin(np.multiply.outer(t, sol.omega_n) + sol.phases) @ sol.amplitudes.T
    return x + sol.offset.sum(axis=1) + np.multiply.outer(t, sol.drift.sum(axis=1))


@settings(max_examples=60, deadline=None)
@given(systems_and_states())
def test_invariants_on_random_systems(case):
    system, x0, v0 = case
    modal = modal_analysis(system)
    sol = free_vibration(modal, x0, v0)
    t = np.linspace(0, 30, 301)
    r = sol.evaluate(t)
    M, K = system.mass_matrix, system.stiffness_matrix
    # initial conditions reproduced exactly at t = 0
    np.testing.assert_array_equal(r.displacement[0], x0)
    np.testing.assert_array_equal(r.velocity[0], v0)
    # energy ½ẋᵀMẋ + ½xᵀKx is constant
    energy = 0.5 * np.einsum("ti,ij,tj->t", r.velocity, M, r.velocity) \
        + 0.5 * np.einsum("ti,ij,tj->t", r.displacement, K, r.displacement)
    np.testing.assert_allclose(energy, energy[0], rtol=1e-9, atol=1e-12 * max(energy[0], 1))
    # the equation of motion M ẍ + K x = 0
    residual = r.acceleration @ M.T + r.displacement @ K.T
    scale = np.abs(r.displacement @ K.T).max() + np.abs(r.acceleration @ M.T).max() + 1e-300
    assert np.abs(residual).max() <= 1e-10 * scale
    # the printed representation gives the same motion
    np.testing.assert_allclose(representation_sum(sol, t), r.displacement, rtol=0,
                               atol=1e-10 * (np.abs(r.displacement).max() + 1))
    # momentum of a free system: M-weighted mean velocity is constant
    if modal.rigid_body_modes:
        p = r.velocity @ M.diagonal()
        np.testing.assert_allclose(p, p[0], rtol=0, atol=1e-10 * (np.abs(r.velocity).max() + 1))


@pytest.mark.parametrize("seed", range(6))
def test_agrees_with_solve_ivp_at_tight_tolerance(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 7))
    a = rng.normal(size=(n, n))
    b = rng.normal(size=(n, n))
    M = a @ a.T + n * np.eye(n)
    K = b @ b.T + 0.5 * np.eye(n)
    system = matrix_system("r", [f"q{i}" for i in range(n)], M.tolist(), K.tolist())
    x0, v0 = rng.normal(size=n), rng.normal(size=n)
    sol = free_vibration(modal_analysis(system), x0, v0)
    t = np.linspace(0, 20, 201)
    minv_k = np.linalg.solve(M, K)

    def rhs(_, y):
        return np.concatenate([y[n:], -minv_k @ y[:n]])

    ode = solve_ivp(rhs, (0, 20), np.concatenate([x0, v0]), t_eval=t, rtol=1e-12, atol=1e-14,
                    method="DOP853")
    r = sol.evaluate(t)
    scale = np.abs(ode.y).max()
    np.testing.assert_allclose(r.displacement, ode.y[:n].T, rtol=0, atol=1e-8 * scale)
    np.testing.assert_allclose(r.velocity, ode.y[n:].T, rtol=0, atol=1e-8 * scale)


def test_free_pair_translates_and_vibrates():
    system = network_system("pair", {"a": 1.0, "b": 3.0}, [Spring("k", ("a", "b"), 12.0)])
    modal = modal_analysis(system)
    sol = free_vibration(modal, np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    t = np.linspace(0, 10, 101)
    r = sol.evaluate(t)
    v_cm = 1.0 / 4.0  # momentum 1 kg·m/s over 4 kg
    x_cm = (r.displacement @ [1.0, 3.0]) / 4.0
    np.testing.assert_allclose(x_cm, v_cm * t, atol=1e-14)
    w = math.sqrt(12.0 * 4.0 / 3.0)
    relative = r.displacement[:, 0] - r.displacement[:, 1]  # (1 − 0)/w sin ωt
    np.testing.assert_allclose(relative, np.sin(w * t) / w, atol=1e-14)


ABC_MASSES = {"a": 1.0, "b": 1.0, "c": 1.0}
ABC_SPRINGS = [Spring("s1", ("ground", "a"), 1.0), Spring("s2", ("a", "b"), 1.0),
               Spring("s3", ("b", "c"), 1.0)]


def test_initial_state_precedence():
    # a file's initial block sets the DOFs it names, the others start at 0; x0/v0 {name: value}
    # override entries of that default
    given = network_system("abc", ABC_MASSES, ABC_SPRINGS, initial=Initial({"b": 0.5}, {"c": 2.0}, True))
    x0, v0 = initial_state(given, {"a": 0.0}, {"c": -1.0})
    np.testing.assert_array_equal(x0, [0.0, 0.5, 0.0])
    np.testing.assert_array_equal(v0, [0.0, 0.0, -1.0])
    x0, v0 = initial_state(given)
    np.testing.assert_array_equal(x0, [0.0, 0.5, 0.0])
    np.testing.assert_array_equal(v0, [0.0, 0.0, 2.0])
    with pytest.raises(VibError, match="unknown DOF 'z'"):
        initial_state(given, {"z": 1.0})


def test_initial_state_defaults_without_an_initial_block():
    # free vibration: every DOF displaced by 1, at rest (the notes' case) ...
    free = network_system("abc", ABC_MASSES, ABC_SPRINGS)
    x0, v0 = initial_state(free)
    np.testing.assert_array_equal(x0, [1.0, 1.0, 1.0])
    np.testing.assert_array_equal(v0, [0.0, 0.0, 0.0])
    x0, v0 = initial_state(free, {"a": 0.0}, {"b": 0.5})
    np.testing.assert_array_equal(x0, [0.0, 1.0, 1.0])
    np.testing.assert_array_equal(v0, [0.0, 0.5, 0.0])
    # ... under loads: at rest
    forced = with_loads_and_damping(free, loads=[HarmonicForce("f", "a", 1.0, 0.5)])
    x0, v0 = initial_state(forced)
    np.testing.assert_array_equal(x0, [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(v0, [0.0, 0.0, 0.0])
    x0, _ = initial_state(forced, {"b": 0.25})
    np.testing.assert_array_equal(x0, [0.0, 0.25, 0.0])
    # full arrays in DOF order replace the defaults
    x0, v0 = initial_state(free, [1.0, 2.0, 3.0], np.array([4.0, 5.0, 6.0]))
    np.testing.assert_array_equal(x0, [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(v0, [4.0, 5.0, 6.0])
    for bad in ([1.0, 2.0], {"a": float("nan")}):
        with pytest.raises(ParameterError) as info:
            initial_state(free, bad)
        assert info.value.parameter == "x0"


def test_public_response_is_the_closed_form():
    t = np.linspace(0.0, 30.0, 301)
    r = response(default_system(), t, x0=[0.0, 1.0])
    np.testing.assert_array_equal(r.displacement[0], [0.0, 1.0])
    np.testing.assert_allclose(r.displacement[:, 0], (np.cos(W1 * t) - np.cos(W2 * t)) / math.sqrt(5),
                               rtol=0, atol=1e-13)
    # M ẍ + K x = 0 with M = I, K = [[2, −1], [−1, 1]]
    K = np.array([[2.0, -1.0], [-1.0, 1.0]])
    np.testing.assert_allclose(r.acceleration, -(r.displacement @ K.T), rtol=0, atol=1e-13)


def test_default_time_grid_resolves_every_mode(chain):
    for system in (default_system(), chain(7, "fixed-fixed", 2.0, 30.0)):
        modal = modal_analysis(system)
        grid = default_time_grid(modal)
        assert grid.t_end >= 20 * 2 * math.pi / modal.omega_n.min() * (1 - 1e-12)
        assert grid.dt <= 2 * math.pi / modal.omega_n.max() / 20 * (1 + 1e-12)


def test_time_grid_options():
    modal = modal_analysis(default_system())
    g = time_grid(modal, t_end=10.0, dt=0.1)
    assert g.samples == 101 and g.t_end == pytest.approx(10.0)
    g = time_grid(modal, t_end=10.0, samples=11)
    np.testing.assert_allclose(g.times(), np.linspace(0, 10, 11), rtol=1e-15)
    g = time_grid(modal, t_end=1.0, dt=0.3)
    np.testing.assert_allclose(g.times(), [0, 0.3, 0.6, 0.9], rtol=1e-15)
    with pytest.raises(VibError, match="not both"):
        time_grid(modal, t_end=1.0, dt=0.1, samples=5)
    with pytest.raises(VibError, match="positive"):
        time_grid(modal, dt=-1.0)
    with pytest.raises(VibError, match="longer than"):
        time_grid(modal, t_end=1.0, dt=2.0)


def test_grid_times_are_the_doubles_nearest_the_decimal_grid():
    from decimal import Decimal
    from fractions import Fraction

    from vibcli.analysis.grid import TimeGrid

    modal = modal_analysis(default_system())
    for grid, step in ((time_grid(modal, t_end=30.0, dt=0.1), "0.1"),
                       (time_grid(modal, t_end=0.3, samples=4), "0.1"),
                       (time_grid(modal, t_end=2.0, dt=0.013), "0.013")):
        t = grid.times()
        assert [Decimal(repr(float(x))) for x in t] == [k * Decimal(step) for k in range(grid.samples)]
        assert [float(Fraction(k) * Fraction(step)) for k in range(grid.samples)] == t.tolist()
        assert np.concatenate(list(grid.blocks(size=7))).tolist() == t.tolist()
        assert grid.t_end == t[-1]
    irrational = TimeGrid(math.pi / 10, 50)  # no short decimal: k·dt as before
    assert irrational.times().tolist() == (np.arange(50) * (math.pi / 10)).tolist()


@pytest.mark.parametrize("kwargs, parameter", [
    ({"t_end": 1.0, "dt": 0.1, "samples": 5}, "samples"), ({"dt": -1.0}, "dt"), ({"t_end": 0.0}, "t_end"),
    ({"t_end": 1.0, "dt": 2.0}, "dt"), ({"samples": 1}, "samples"), ({"t_end": 1e-300, "samples": 3}, "dt"),
])
def test_time_grid_errors_name_the_parameter(kwargs, parameter):
    with pytest.raises(ParameterError) as info:
        time_grid(modal_analysis(default_system()), **kwargs)
    assert info.value.parameter == parameter


def test_blocks_equal_one_evaluation():
    modal, sol = default_solution((0.3, -0.2), (0.1, 0.0))
    grid = time_grid(modal, t_end=100.0, samples=1001)
    whole = sol.evaluate(grid.times()).displacement
    parts = np.vstack([sol.evaluate(t).displacement for t in grid.blocks(size=97)])
    # two trigonometry paths: equal up to the rounding of the angle ωt (eps·ωt)
    np.testing.assert_allclose(parts, whole, rtol=0, atol=1e-15 + 8e-16 * 100 * sol.omega_n.max())


def test_uniform_grid_trigonometry_matches_direct_evaluation():
    from vibcli.analysis.free import _sin_and_cos_minus_one

    rng = np.random.default_rng(7)
    w = rng.uniform(0.01, 50, size=13)
    for n, t0, dt in ((256, 0.0, 0.01), (10_001, 3.7, 0.0123), (65_536, 1e4, 0.5)):
        t = t0 + dt * np.arange(n)
        s, cm1 = _sin_and_cos_minus_one(t, w)
        wt = np.multiply.outer(t, w)
        atol = 1e-15 + 8 * np.finfo(float).eps * np.abs(wt).max()  # the rounding of ωt itself
        np.testing.assert_allclose(s, np.sin(wt), rtol=0, atol=atol)
        np.testing.assert_allclose(cm1, np.cos(wt) - 1, rtol=0, atol=atol)
