"""Time-domain loads against independent truths: textbook closed forms written here by hand (Rao's
shock tables), code_aster's SDLD102, solve_ivp at rtol 1e-12 restarted at every breakpoint, a
Fourier-series steady state, and the identities of superposition and of base motion."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import vibcli
from vibcli import BaseAcceleration, BaseDisplacement, Force, Impulse, Periodic, Pulse, Ramp, Step, Table
from vibcli.model.build import with_loads_and_damping

SDOF = "masses: {m: 2}\nsprings: {k: {between: [ground, m], k: 50}}\n"
DAMPER = "dampers: {c: {between: [ground, m], c: 1.5}}\n"
M, K, C = 2.0, 50.0, 1.5
WN = math.sqrt(K / M)
ZETA = C / (2 * math.sqrt(K * M))
WD = WN * math.sqrt(1 - ZETA**2)
T = np.linspace(0.0, 6.0, 1201)


def loaded(text: str, *loads):
    return with_loads_and_damping(vibcli.loads(text), loads=list(loads))


def x_of(system, t=T, **kw):
    return vibcli.response(system, t, **kw).displacement


def shifted(f, t0):
    return lambda t: np.where(t >= t0, f(np.maximum(t - t0, 0.0)), 0.0)


# -- Rao's shock tables, one DOF, written by hand ------------------------------------------------------

def step_undamped(f0):
    return lambda t: f0 / K * (1 - np.cos(WN * t))


def step_damped(f0):
    return lambda t: f0 / K * (1 - np.exp(-ZETA * WN * t) * (np.cos(WD * t) + ZETA / math.sqrt(1 - ZETA**2)
                                                             * np.sin(WD * t)))


def impulse_response(i0, damped):
    if damped:
        return lambda t: i0 / (M * WD) * np.exp(-ZETA * WN * t) * np.sin(WD * t)
    return lambda t: i0 / (M * WN) * np.sin(WN * t)


def sine_from_rest(f0, w, damped):
    """x of m ẍ + c ẋ + k x = f0 sin(wt) from rest."""
    c = C if damped else 0.0
    amp = f0 / math.hypot(K - M * w * w, c * w)
    lag = math.atan2(c * w, K - M * w * w)
    s, wd = (ZETA * WN, WD) if damped else (0.0, WN)
    a = amp * math.sin(lag)
    b = (s * a - amp * w * math.cos(lag)) / wd
    return lambda t: amp * np.sin(w * t - lag) + np.exp(-s * t) * (a * np.cos(wd * t) + b * np.sin(wd * t))


@pytest.mark.parametrize("damped", [False, True], ids=["undamped", "damped"])
def test_sdof_step_impulse_and_pulses_match_the_shock_tables(damped):
    text = SDOF + (DAMPER if damped else "")
    step = step_damped if damped else step_undamped
    f0, t0, d = 10.0, 0.5, 0.3
    cases = {
        "step": (Step(f0, t0), shifted(step(f0), t0)),
        "impulse": (Impulse(0.2, 1.0), shifted(impulse_response(0.2, damped), 1.0)),
        # a rectangular pulse is a step up at t0 and a step down at t0 + d
        "rectangular": (Pulse(f0, d, "rectangular", t0),
                        lambda t: shifted(step(f0), t0)(t) - shifted(step(f0), t0 + d)(t)),
        # a half-sine F0 sin(πτ/d) on [0, d) is F0 sin(Ωτ)H(τ) + F0 sin(Ω(τ − d))H(τ − d)
        "half-sine": (Pulse(f0, d, "half-sine", t0),
                      lambda t: shifted(sine_from_rest(f0, math.pi / d, damped), t0)(t)
                      + shifted(sine_from_rest(f0, math.pi / d, damped), t0 + d)(t)),
    }
    for name, (signal, exact) in cases.items():
        x = x_of(loaded(text, Force("f", "m", signal)))[:, 0]
        truth = exact(T)
        np.testing.assert_allclose(x, truth, rtol=0, atol=1e-13 * np.abs(truth).max(), err_msg=name)


def test_sdof_ramp_and_critical_damping_closed_forms():
    ramp = lambda t: np.where(t > 0, t - np.sin(WN * t) / WN, 0.0) * 2.0 / K  # noqa: E731
    x = x_of(loaded(SDOF, Force("f", "m", Ramp(2.0, 0.0, 3.0))))[:, 0]
    np.testing.assert_allclose(x, ramp(T) - ramp(T - 3.0), rtol=0, atol=1e-14)
    critical = "masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 4}}\n" \
               "dampers: {c: {between: [ground, m], c: 4}}\n"  # ζ = 1, ωₙ = 2
    x = x_of(loaded(critical, Force("f", "m", Step(4.0, 0.0))))[:, 0]
    np.testing.assert_allclose(x, 1 - np.exp(-2 * T) * (1 + 2 * T), rtol=0, atol=1e-14)


# -- code_aster SDLD102 -------------------------------------------------------------------------------

SDLD102 = ("masses: {x1: 1, x2: 1, x3: 1}\nsprings:\n  k1: {between: [ground, x1], k: 1}\n"
           "  k2: {between: [x1, x2], k: 1}\n  k3: {between: [x2, x3], k: 1}\n"
           "  k4: {between: [x3, ground], k: 1}\n"
           "forces:\n  f1: {on: x1, step: 1.0}\n")


def test_sdld102_static_deflection_and_step_response():
    s = vibcli.loads(SDLD102)
    np.testing.assert_allclose(vibcli.static(s).displacement, [0.75, 0.5, 0.25], rtol=1e-15)
    # modes of the fixed-fixed 3-mass chain by hand: ω² = 2 − √2, 2, 2 + √2
    r2 = math.sqrt(2)
    w = np.sqrt([2 - r2, 2.0, 2 + r2])
    phi = np.array([[0.5, r2 / 2, 0.5], [1 / r2, 0.0, -1 / r2], [0.5, -r2 / 2, 0.5]]).T  # columns
    q_static = phi.T @ np.array([1.0, 0.0, 0.0]) / w**2
    exact = (q_static * (1 - np.cos(np.outer(T, w)))) @ phi.T
    np.testing.assert_allclose(x_of(s), exact, rtol=0, atol=2e-15)


# -- tables ---------------------------------------------------------------------------------------------

def test_a_table_equal_to_a_step_and_a_ramp_gives_their_closed_forms():
    """Held after its last row, a table is the step or the held ramp; as a force (0 after its last
    row) it is that load switched off there: a rectangular pulse, the ramp minus a step."""
    t = np.linspace(0.0, 12.0, 2401)  # past the tables' ends (9 s and 4 s)
    for signal, rows, off in ((Step(10.0, 0.5), ([0.5, 9.0], [10.0, 10.0]), [Step(-10.0, 9.0)]),
                              (Ramp(2.0, 0.0, 3.0), ([0.0, 3.0, 4.0], [0.0, 6.0, 6.0]), [Step(-6.0, 4.0)])):
        times, values = np.array(rows[0]), np.array(rows[1])
        for text in (SDOF, SDOF + DAMPER):
            a = x_of(loaded(text, Force("f", "m", signal)), t)
            b = x_of(loaded(text, Force("f", "m", Table(times, values, hold=True))), t)
            np.testing.assert_allclose(b, a, rtol=0, atol=1e-14 * np.abs(a).max())
            switched_off = x_of(loaded(text, Force("f", "m", signal), *(Force(f"g{i}", "m", s)
                                                                       for i, s in enumerate(off))), t)
            c = x_of(loaded(text, Force("f", "m", Table(times, values))), t)
            np.testing.assert_allclose(c, switched_off, rtol=0, atol=1e-14 * np.abs(a).max())
            assert np.abs(c - a).max() > 0.1 * np.abs(a).max()  # the rules differ after the end


def test_a_table_is_zero_after_its_last_row_except_a_support_displacement():
    times, values = np.array([0.0, 1.0, 2.0]), np.array([0.0, 4.0, 3.0])
    force = Table(times, values)
    np.testing.assert_allclose(force.value([1.5, 2.0, 2.0 + 1e-12, 5.0]), [3.5, 3.0, 0.0, 0.0], atol=1e-12)
    assert force.held() == 0.0 and force.drops
    support = BaseDisplacement(Table(times, values))
    assert support.signal.hold and support.signal.held() == 3.0
    np.testing.assert_allclose(support.signal.value([2.0, 5.0]), [3.0, 3.0])
    s = loaded(SDOF, Force("f", "m", force))
    assert len(s.warnings) == 1 and "forces.f.table: <table> ends at 3 N, not 0, at t = 2 s" in s.warnings[0]
    assert loaded(SDOF, support).warnings == ()
    assert loaded(SDOF, Force("f", "m", Table(times, np.array([0.0, 4.0, 0.0])))).warnings == ()


CHAIN = ("masses: {a: 1, b: 2, c: 1.5}\nsprings:\n  s1: {between: [ground, a], k: 40}\n"
         "  s2: {between: [a, b], k: 30}\n  s3: {between: [b, c], k: 20}\n"
         "dampers:\n  d1: {between: [ground, a], c: 0.8}\n  d2: {between: [b, c], c: 0.3}\n")


def _ivp_segments(system, breakpoints, force, t_end):
    """solve_ivp at rtol 1e-12 restarted at each breakpoint (the force is smooth inside each)."""
    Mm, Kk = system.mass_matrix, system.stiffness_matrix
    Cc = vibcli.damping_matrix(system)
    n = system.n
    Mi = np.linalg.inv(Mm)
    y = np.zeros(2 * n)
    edges = [0.0, *[b for b in breakpoints if 0 < b < t_end], t_end]
    out = [y[:n].copy()]
    for a, b in zip(edges, edges[1:]):
        sol = solve_ivp(lambda t, z: np.concatenate([z[n:], Mi @ (force(t) - Cc @ z[n:] - Kk @ z[:n])]),
                        (a, b), y, method="DOP853", rtol=1e-12, atol=1e-15)
        y = sol.y[:, -1]
        out.append(y[:n].copy())
    return np.array(edges), np.array(out)


def test_a_table_against_solve_ivp_on_its_breakpoints():
    rng = np.random.default_rng(7)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.02, 0.3, 40))])  # unequal spacing
    f = rng.normal(size=t.size) * 5
    table = Table(t, f)
    s = loaded(CHAIN, Force("f", "b", table))
    edges, truth = _ivp_segments(s, t, lambda tt: np.array([0.0, float(table.value([tt])[0]), 0.0]), t[-1])
    x = x_of(s, edges)
    np.testing.assert_allclose(x, truth, rtol=0, atol=1e-10 * np.abs(truth).max())  # non-proportional


def test_equally_and_unequally_spaced_tables_agree():
    t = np.linspace(0.0, 5.0, 3001)
    f = np.sin(3 * t) * np.exp(-0.2 * t)
    uneven = np.sort(np.concatenate([t, t[:-1] + 1e-3]))  # a row between rows: same piecewise-linear f
    stiff = "masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 100}}\n" \
            "dampers: {c: {between: [ground, m], c: 2000}}\n"  # a root of −2000/s: e^{−20} per row
    free = "masses: {m: 1, n: 2}\nsprings: {k: {between: [m, n], k: 30}}\n"  # a free rigid-body mode
    for text in (SDOF, SDOF + DAMPER, CHAIN, stiff, free):
        dof = "c" if text == CHAIN else "m"
        a = x_of(loaded(text, Force("f", dof, Table(t, f))))
        b = x_of(loaded(text, Force("f", dof, Table(uneven, np.interp(uneven, t, f)))))
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-12 * np.abs(a).max())


# -- periodic ---------------------------------------------------------------------------------------------

def test_square_wave_steady_state_matches_its_fourier_series():
    """After the transient has decayed, the exact periodic response equals the steady state of the
    square wave's Fourier series (4A/π Σ sin(nΩt)/n over odd n), each harmonic solved here."""
    A, f = 3.0, 0.7
    W = 2 * math.pi * f
    s = loaded(SDOF + DAMPER, Force("f", "m", Periodic(W, "square", A)))
    t = np.linspace(60.0, 64.0, 201)  # e^{−ζωₙ·60} ≈ 1e-20
    x = x_of(s, t)[:, 0]
    n = np.arange(1, 8001, 2)
    H = 1 / (K - M * (n * W) ** 2 + 1j * C * n * W)
    series = ((4 * A / (math.pi * n) * H)[None, :] * np.exp(1j * np.outer(t, n * W))).imag.sum(axis=1)
    np.testing.assert_allclose(x, series, rtol=0, atol=1e-7 * np.abs(series).max())


@pytest.mark.parametrize("shape", ["square", "triangle", "sawtooth"])
def test_periodic_waves_equal_their_time_domain_tables(shape):
    """The one-period transition (steady state less its transient) against the march over the same
    wave written as a table of many periods, on a damped and on a free (rigid-body) system."""
    wave = Periodic(2 * math.pi * 1.3, shape, 2.0)
    T_ = wave.period
    w = wave.wave().pieces
    times, values = [], []
    for k in range(12):
        for i in range(len(w.times)):
            a = k * T_ + w.times[i]
            b = k * T_ + (w.times[i + 1] if i + 1 < len(w.times) else T_)
            times += [a, b - 1e-13]
            values += [w.values[i], w.values[i] + w.slopes[i] * (b - 1e-13 - a)]
    table = Table(np.array(times), np.array(values))
    t = np.linspace(0, 12 * T_ * 0.999, 700)
    free = ("masses: {a: 1, b: 2}\nsprings: {s: {between: [a, b], k: 30}}\n")
    for text, dof in ((SDOF + DAMPER, "m"), (free, "a"), (CHAIN, "c")):
        a = x_of(loaded(text, Force("f", dof, wave)), t)
        b = x_of(loaded(text, Force("f", dof, table)), t)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-10 * np.abs(b).max(), err_msg=text[:20])


# -- superposition, rigid bodies, base motion ----------------------------------------------------------------

def test_superposition_of_loads():
    f1 = Force("f1", "a", Pulse(4.0, 0.4, "half-sine", 0.3))
    f2 = Force("f2", "c", Table(np.array([0.0, 0.5, 1.5]), np.array([0.0, 2.0, -1.0])))
    f3 = Force("f3", "b", Impulse(0.7, 0.9))
    both = x_of(loaded(CHAIN, f1, f2, f3))
    parts = x_of(loaded(CHAIN, f1)) + x_of(loaded(CHAIN, f2)) + x_of(loaded(CHAIN, f3))
    np.testing.assert_allclose(both, parts, rtol=0, atol=1e-14 * np.abs(both).max())


def test_a_free_system_under_a_step_moves_its_centre_of_mass_as_f_t2_over_2m():
    free = "masses: {a: 1, b: 3}\nsprings: {s: {between: [a, b], k: 12}}\n"
    x = x_of(loaded(free, Force("f", "a", Step(2.0, 1.0))))
    centre = (1 * x[:, 0] + 3 * x[:, 1]) / 4
    np.testing.assert_allclose(centre, np.where(T > 1, 2.0 * (T - 1) ** 2 / 8, 0.0), rtol=0, atol=1e-13)


QUAKE = ("masses: {m1: 1, m2: 2}\n"
         "springs: {k1: {between: [ground, m1], k: 100}, k2: {between: [m1, m2], k: 60}}\n"
         "dampers: {c1: {between: [ground, m1], c: 0.5}, c2: {between: [m1, m2], c: 0.2}}\n")


def test_base_acceleration_equals_the_effective_force_problem():
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 4.0, 801)
    a = rng.normal(size=t.size)
    record = Table(t, a)
    s = loaded(QUAKE, BaseAcceleration(record))
    tt = np.linspace(0.0, 6.0, 1501)
    rel = vibcli.solve(s).evaluate(tt, relative=True).displacement
    effective = loaded(QUAKE, Force("e1", "m1", Table(t, -1.0 * a)), Force("e2", "m2", Table(t, -2.0 * a)))
    np.testing.assert_allclose(rel, x_of(effective, tt), rtol=0, atol=1e-13 * np.abs(rel).max())
    # absolute = relative + y, y the exact double integral of the record (checked on a step)
    step = loaded(QUAKE, BaseAcceleration(Step(3.0, 0.5)))
    r = vibcli.solve(step)
    y = np.where(tt > 0.5, 3.0 * (tt - 0.5) ** 2 / 2, 0.0)
    diff = r.evaluate(tt).displacement - r.evaluate(tt, relative=True).displacement
    np.testing.assert_allclose(diff, np.column_stack([y, y]), rtol=1e-13, atol=1e-15)


def test_base_displacement_step_of_a_damped_sdof_by_hand():
    """Ground steps by Y at t = 0: x is continuous, the damper's impulse gives ẋ(0+) = cY/m, and
    the relative motion u = x − Y decays freely from (−Y, cY/m)."""
    Y = 0.01
    s = loaded(SDOF + DAMPER, BaseDisplacement(Step(Y, 0.0)))
    t = T[1:]
    u0, v0 = -Y, C * Y / M
    s_ = ZETA * WN
    u = np.exp(-s_ * t) * (u0 * np.cos(WD * t) + (v0 + s_ * u0) / WD * np.sin(WD * t))
    sol = vibcli.solve(s)
    np.testing.assert_allclose(sol.evaluate(t, relative=True).displacement[:, 0], u, rtol=0, atol=1e-15)
    np.testing.assert_allclose(sol.evaluate(t).displacement[:, 0], u + Y, rtol=0, atol=1e-15)


def test_initial_state_and_loads_add():
    s = loaded(SDOF + DAMPER, Force("f", "m", Step(10.0, 0.5)))
    x = x_of(s, x0=[0.02], v0=[0.1])[:, 0]
    free = np.exp(-ZETA * WN * T) * (0.02 * np.cos(WD * T) + (0.1 + ZETA * WN * 0.02) / WD * np.sin(WD * T))
    np.testing.assert_allclose(x, free + shifted(step_damped(10.0), 0.5)(T), rtol=0, atol=1e-15)


def test_printed_closed_form_equals_the_samples():
    from vibcli.analysis.intervals import intervals

    s = loaded(CHAIN, Force("f", "a", Pulse(4.0, 0.4, "half-sine", 0.3)),
               Force("g", "c", Ramp(1.0, 0.2, 1.0)), Force("h", "b", Impulse(0.5, 1.2)))
    sol = vibcli.solve(s, x0=[0.01, 0, 0])
    found = intervals(sol)
    assert [iv.start for iv in found] == [0.0, 0.2, 0.3, 0.7, 1.0, 1.2]
    for iv in found:
        t = np.linspace(iv.start, min(iv.end, iv.start + 3), 40)[:-1]
        exact = sol.evaluate(t).displacement
        np.testing.assert_allclose(iv.displacement(t), exact, rtol=0, atol=1e-12 * np.abs(exact).max())


def test_static_refuses_rigid_bodies_and_unbounded_ramps():
    free = "masses: {a: 1, b: 3}\nsprings: {s: {between: [a, b], k: 12}}\nforces: {f: {on: a, step: 1}}\n"
    with pytest.raises(vibcli.ModelError, match="rigid-body mode"):
        vibcli.static(vibcli.loads(free))
    ramp = SDOF + "forces: {f: {on: m, ramp: {slope: 2}}}\n"
    with pytest.raises(vibcli.ParameterError, match="grows without bound"):
        vibcli.static(vibcli.loads(ramp))
    assert vibcli.static(vibcli.loads(ramp), at=2.0).displacement.tolist() == [4.0 / 50]


def test_periodic_and_pulsed_base_displacement_equal_the_same_motions_as_tables():
    """The derivatives a damper sees (periodic impulses of a square wave, the cosine window of a
    half-sine) against the same ground motions written as tables (a table's own derivative)."""
    wave = Periodic(2 * math.pi * 0.8, "square", 0.01)
    period = wave.period
    times, values = [], []
    for k in range(10):
        for a, v in ((0.0, 0.01), (period / 2, -0.01)):
            start = k * period + a
            times += [start, start + period / 2 - 1e-12]
            values += [v, v]
    t = np.linspace(0.0, 10 * period * 0.999, 500)
    a = x_of(loaded(SDOF + DAMPER, BaseDisplacement(wave)), t)
    b = x_of(loaded(SDOF + DAMPER, BaseDisplacement(Table(np.array(times), np.array(values)))), t)
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * np.abs(b).max())
    d, y0 = 0.4, 0.02
    pulse = Pulse(y0, d, "half-sine", 0.3)
    rows = np.linspace(0.3, 0.3 + d, 4001)
    table = Table(rows, y0 * np.sin(math.pi * (rows - 0.3) / d))
    a = x_of(loaded(SDOF + DAMPER, BaseDisplacement(pulse)))
    b = x_of(loaded(SDOF + DAMPER, BaseDisplacement(table)))
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-6 * np.abs(b).max())  # the table's chords


def test_phi_functions_against_60_digit_arithmetic():
    import mpmath as mp

    from vibcli.analysis.first_order import phi_functions

    mp.mp.dps = 40
    rng = np.random.default_rng(11)
    scale = 10 ** rng.uniform(-9, 1.7, 80)
    z = -np.abs(rng.normal(size=80)) * scale + 1j * rng.normal(size=80) * scale
    z = np.concatenate([z, [0.0, -1e-300, -0.999, 0.999j, -1.0001, -50.0 + 3j]])
    phis = phi_functions(z, 4)
    for k in range(5):
        for zi, value in zip(z, phis[k]):
            w = mp.mpc(zi.real, zi.imag)
            exact = (mp.exp(w) - sum(w**j / mp.factorial(j) for j in range(k))) / w**k if abs(w) > 0.5 \
                else sum(w**j / mp.factorial(j + k) for j in range(60))
            assert abs(complex(exact) - value) <= 1e-14 * abs(complex(exact)), (k, zi)


DEFECTIVE = ("dofs: [a, b]\nmass_matrix: [[1, 0], [0, 1]]\nstiffness_matrix: [[1, 0], [0, 4]]\n"
             "damping_matrix: [[1.9799556562322875, 0.3], [0.3, 0.5]]\n")  # a double real root: cond V ~ 8e7


def test_defective_modes_take_the_matrix_exponential_and_match_solve_ivp():
    rng = np.random.default_rng(5)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 0.3, 12))])
    table = Table(t, rng.normal(size=t.size))
    loads = [Force("f", "a", table), Force("g", "b", Pulse(2.0, 0.5, "half-sine", 0.4)),
             Force("h", "a", Impulse(0.3, 1.1))]
    s = loaded(DEFECTIVE, *loads)
    assert type(vibcli.solve(s).loading).__name__ == "DenseLoadResponse"
    breaks = sorted({*t.tolist(), 0.4, 0.9, 1.1})

    def force(tt):
        return sum(load.force_at(s, tt) for load in loads)

    edges, truth = _ivp_segments(s, breaks, force, 4.0)
    # the impulse: solve_ivp restarted at 1.1 does not see it; add its free response by superposition
    x = x_of(s, edges) - x_of(loaded(DEFECTIVE, loads[2]), edges)
    np.testing.assert_allclose(x, truth, rtol=0, atol=1e-9 * np.abs(truth).max())


def test_the_dense_path_equals_the_modal_one():
    from vibcli.analysis.damped import analyze, make_core
    from vibcli.analysis.first_order import first_order
    from vibcli.analysis.loading import load_response
    from vibcli.analysis.loading_dense import dense_load_response

    s = vibcli.loads(CHAIN)
    M, K, Cm = s.mass_matrix, s.stiffness_matrix, vibcli.damping_matrix(s)
    table = Table(np.array([0.0, 0.3, 0.8]), np.array([1.0, -2.0, 0.5])).pieces()[0]
    terms = [(np.array([1.0, 0, 0]), g) for g in (table, Periodic(2 * math.pi * 1.7, "triangle", 1.0).wave())]
    terms += [(np.array([0, 0, 1.0]), g) for g in Pulse(3.0, 0.25, "half-sine", 0.1).pieces()]
    t = np.linspace(0.0, 3.0, 61)
    core = make_core(M, Cm, K)
    a = load_response(first_order(core, analyze(core)[1]), terms).evaluate(t)
    b = dense_load_response(M, Cm, K, terms).evaluate(t)
    for u, w in zip(a, b):
        np.testing.assert_allclose(u, w, rtol=0, atol=1e-11 * np.abs(w).max())


# -- long tables: the blocked march, every kind of damping, against the first-order hold -------------

def _long_chain(damping: str, grounded: bool = True, n: int = 12) -> str:
    """n unit masses on springs of 50 N/m (the first to ground when ``grounded``), and ``damping``."""
    masses = "".join(f"  m{i + 1}: 1.0\n" for i in range(n))
    springs = "".join(f"  k{i + 1}: {{between: [{'ground' if i == 0 else f'm{i}'}, m{i + 1}], k: 50}}\n"
                      for i in range(0 if grounded else 1, n))
    return f"masses:\n{masses}springs:\n{springs}{damping}"


LONG_DAMPING = {
    "modal": "damping: {ratio: 0.02}\n",
    "Rayleigh": "damping: {alpha: 0.05, beta: 0.002}\n",
    "dampers": "dampers:\n" + "".join(f"  c{i}: {{between: [ground, m{i}], c: 0.5}}\n" for i in (1, 5, 9)),
    "free, dampers": "dampers:\n" + "".join(f"  c{i}: {{between: [m{i}, m{i + 1}], c: 0.5}}\n"
                                             for i in (2, 6)),
}


def _first_order_hold(system, t: np.ndarray, f: np.ndarray, offset: float = 0.0) -> np.ndarray:
    """x at t + offset (0 ≤ offset < h) under the force f on the last DOF, linear between the equally
    spaced rows t (step h): the recurrence of scipy.signal.lsim's first-order hold, s ← Φs + Γ₀fₖ + Γ₁fₖ₊₁,
    its matrices from one scipy.linalg.expm of the augmented matrix, the state in extended precision."""
    from scipy.linalg import expm

    n = system.n
    Mi = np.linalg.inv(system.mass_matrix)
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-Mi @ system.stiffness_matrix, -Mi @ vibcli.damping_matrix(system)]])
    B = np.concatenate([np.zeros(n), Mi[:, -1]])

    def hold(tau: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Φ(τ) and Γ₀, Γ₁ for a force f₀ + (f₁ − f₀)·s/h over 0 ≤ s ≤ τ."""
        aug = np.zeros((2 * n + 2, 2 * n + 2))
        aug[:2 * n, :2 * n], aug[:2 * n, 2 * n], aug[2 * n, 2 * n + 1] = A * tau, B * tau, tau / h
        E = expm(aug)
        return E[:2 * n, :2 * n], E[:2 * n, 2 * n] - E[:2 * n, 2 * n + 1], E[:2 * n, 2 * n + 1]

    h = t[1] - t[0]
    Phi, G0, G1 = (m.astype(np.longdouble) for m in hold(h))
    s = np.zeros(2 * n, dtype=np.longdouble)
    out = np.empty((len(t), n))
    part = hold(offset) if offset else None
    for k in range(len(t)):
        if part is None:
            out[k] = s[:n]
        else:
            f1 = f[k + 1] if k + 1 < len(f) else f[k]
            out[k] = (part[0] @ s + part[1] * f[k] + part[2] * f1)[:n]
        if k + 1 < len(t):
            s = Phi @ s + G0 * f[k] + G1 * f[k + 1]
    return out


@pytest.mark.parametrize("kind", list(LONG_DAMPING))
def test_a_long_table_on_and_between_its_rows_matches_the_first_order_hold(kind):
    # 5000 equally spaced rows: the march in blocks of rows with checkpoints, the conjugate roots of
    # non-proportional damping counted once, the free rigid-body mode's Jordan chain; sampled at the
    # rows (the march's states themselves), a third of a step after them, out of order, in two calls.
    rng = np.random.default_rng(11)
    t = np.arange(5000) * 0.01
    f = np.sin(0.3 * t) * np.exp(-t / 30) + 0.2 * rng.standard_normal(t.size)
    system = loaded(_long_chain(LONG_DAMPING[kind], grounded=not kind.startswith("free")),
                    Force("f", "m12", Table(t, f)))
    solution = vibcli.solve(system)
    on = solution.evaluate(t, derivatives=0).displacement
    truth = _first_order_hold(system, t, f)
    np.testing.assert_allclose(on, truth, rtol=0, atol=2e-12 * np.abs(truth).max())
    between = t[:-1] + 0.01 / 3
    truth = _first_order_hold(system, t[:-1], f, 0.01 / 3)
    x = solution.evaluate(between, derivatives=0).displacement
    np.testing.assert_allclose(x, truth, rtol=0, atol=2e-12 * np.abs(truth).max())
    order = rng.permutation(t.size)
    np.testing.assert_array_equal(solution.evaluate(t[order], derivatives=0).displacement, on[order])
    later = vibcli.solve(system)  # a march resumed from its checkpoints, as the grid's blocks do
    parts = [later.evaluate(t[a:b], derivatives=0).displacement for a, b in ((0, 2500), (2500, 5000))]
    np.testing.assert_allclose(np.vstack(parts), on, rtol=0, atol=1e-13 * np.abs(on).max())


@pytest.mark.parametrize("formed", [False, True], ids=["array", "formed per block"])
def test_the_blocked_march_is_the_recurrence(formed):
    # y_{k+1} = e^z y_k + u_k over 1500 rows (three blocks), for coordinates decaying by nothing, a
    # little, e^{-1} and e^{-20} per row (summed directly), against the recurrence in extended precision.
    from vibcli.analysis.loading import _Drive, _geometric

    rng = np.random.default_rng(5)
    z = np.array([0.3j, -1e-4 + 0.05j, -1.0 + 2.0j, -20.0, -1e-3, -9.0 + 1.0j])
    rows = 1500
    pieces = rng.standard_normal((rows, 3))
    coef = rng.standard_normal((3, z.size)) + 1j * rng.standard_normal((3, z.size))
    u = pieces @ coef
    y0 = rng.standard_normal(z.size) + 1j * rng.standard_normal(z.size)
    y = _geometric(z, _Drive(pieces, coef), y0, rows) if formed else _geometric(z, u.copy(), y0)
    e = np.exp(z.astype(np.clongdouble))
    truth = np.empty((rows, z.size), dtype=np.clongdouble)
    state = y0.astype(np.clongdouble)
    for k in range(rows):
        state = e * state + u[k]
        truth[k] = state
    scale = np.abs(truth).max(axis=0)
    assert (np.abs(y - truth.astype(complex)).max(axis=0) <= 1e-13 * scale).all()


@pytest.mark.parametrize("hold", [False, True])
def test_table_value_inside_a_near_step_is_its_rise_over_the_piece(hold):
    """A table rising 1e10 in 1e-310 s has a slope beyond double range: interpolating by it gave
    ∞ halfway up the rise (and vib static --at there printed it, or refused it as overflowing); the
    value is the rise over the piece times the fraction of it, as the response marches it."""
    table = Table(np.array([0.0, 1e-310, 1.0]), np.array([0.0, 1e10, 1e10]), hold=hold)
    values = table.value([0.0, 5e-311, 1e-310, 0.5, 1.0, 2.0])
    np.testing.assert_allclose(values, [0.0, 5e9, 1e10, 1e10, 1e10, 1e10 if hold else 0.0], rtol=1e-12)


def _pulse_value(shape: str, a: float, d: float, s: float, rise: float | None = None):
    """The pulses of the shock-test standards written here by hand: value at time t."""
    r = d / 10 if rise is None else rise

    def value(t: float) -> float:
        tau = t - s
        if not 0 <= tau < d:
            return 0.0
        return {"haversine": a * (1 - math.cos(2 * math.pi * tau / d)) / 2,
                "terminal-peak-sawtooth": a * tau / d,
                "initial-peak-sawtooth": a * (1 - tau / d),
                "trapezoidal": a * min(1.0, tau / r, (d - tau) / r)}[shape]
    return value


@pytest.mark.parametrize(("shape", "rise"), [("haversine", None), ("terminal-peak-sawtooth", None),
                                             ("initial-peak-sawtooth", None), ("trapezoidal", None),
                                             ("trapezoidal", 0.15)])
def test_shock_pulses_against_solve_ivp(shape, rise):
    """Each pulse on the damped three-mass chain, from rest, against DOP853 at rtol 1e-12 restarted at
    the pulse's corners, at the corners and past the end of the pulse."""
    a, d, s = 4.0, 0.4, 0.3
    pulse = Pulse(a, d, shape, s, rise)
    value = _pulse_value(shape, a, d, s, rise)
    t_probe = np.linspace(0.01, 3.0, 23)
    assert [float(pulse.value([t])[0]) for t in t_probe] == pytest.approx([value(t) for t in t_probe],
                                                                          rel=1e-13, abs=1e-13)
    system = loaded(CHAIN, Force("f", "b", pulse))
    r = pulse.rise_time
    corners = [s, s + d] if shape != "trapezoidal" else [s, s + r, s + d - r, s + d]
    edges, truth = _ivp_segments(system, [*corners, 1.0, 1.7, 2.4], lambda t: np.array([0.0, value(t), 0.0]),
                                 3.0)
    np.testing.assert_allclose(x_of(system, edges), truth, rtol=0, atol=1e-10 * np.abs(truth).max())


def test_a_pulse_from_yaml_with_a_rise_time_in_ms(tmp_path):
    text = SDOF + ("forces: {f: {on: m, pulse: {amplitude: 2 kN, duration: 11 ms, shape: trapezoidal, "
                   "rise: 2 ms}}}\n")
    system = vibcli.loads(text)
    (force,) = system.loads
    assert force.signal.rise_time == pytest.approx(0.002, rel=1e-15)
    assert float(force.signal.value([0.005])[0]) == pytest.approx(2000.0, rel=1e-15)
    assert float(force.signal.value([0.001])[0]) == pytest.approx(1000.0, rel=1e-12)
    with pytest.raises(vibcli.VibError, match=r":3: forces.f.pulse.rise: the rise and the fall \(0.6 s"):
        vibcli.loads(SDOF + "forces: {f: {on: m, pulse: {amplitude: 1, duration: 1, shape: trapezoidal, "
                            "rise: 0.6}}}\n")
    with pytest.raises(vibcli.VibError, match="forces.f.pulse.rise: a rise time is a trapezoidal pulse.s"):
        vibcli.loads(SDOF + "forces: {f: {on: m, pulse: {amplitude: 1, duration: 1, shape: haversine, "
                            "rise: 0.1}}}\n")
