"""Coulomb friction with true stick (model/friction.py, integrated by analysis/nonlinear.py) and
quadratic damping against independent truth: the free decay of 4F/k per cycle and the rest inside
|x| ≤ F/k in closed form, a forced stick–slip response against an event-driven integration written
here, the velocity-squared decrement per half cycle and a tight solve_ivp; bad input one line each."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate, optimize

import vibcli
from vibcli.analysis.nonlinear import nonlinear_response

M_, K_, F_ = 2.0, 200.0, 5.0
OMEGA = math.sqrt(K_ / M_)


def friction_model(extra: str = "", damper: str = f"friction: {F_} N") -> vibcli.System:
    return vibcli.loads(f"masses: {{m: {M_}}}\nsprings: {{s: {{between: [ground, m], k: {K_}}}}}\n"
                        f"dampers: {{f: {{between: [ground, m], {damper}}}}}\n" + extra)


def free_decay(t: np.ndarray, x0: float) -> tuple[np.ndarray, list[float], float]:
    """The closed form: each half cycle a harmonic motion about ±F/k (the friction opposes the motion),
    its turning points x_n = (−1)ⁿ(x0 − 2nF/k) while |x_n| > F/k; then at rest at x_N for ever."""
    turning, d = [x0], F_ / K_
    while abs(turning[-1]) > d:
        turning.append(-(abs(turning[-1]) - 2 * d) * math.copysign(1.0, turning[-1]))
    stop = (len(turning) - 1) * math.pi / OMEGA
    x = np.empty_like(t)
    for i, ti in enumerate(t):
        n = min(int(ti // (math.pi / OMEGA)), len(turning) - 1)
        if ti >= stop:
            x[i] = turning[-1]
            continue
        centre = math.copysign(d, turning[n])
        x[i] = centre + (turning[n] - centre) * math.cos(OMEGA * (ti - n * math.pi / OMEGA))
    return x, turning, stop


@pytest.mark.parametrize("x0", [0.23, -0.17, 0.26])
def test_free_decay_loses_4f_over_k_a_cycle_and_rests_inside_f_over_k(x0):
    t = np.linspace(0.0, 12 * math.pi / OMEGA, 6001)
    r = nonlinear_response(friction_model(), t, x0=[x0], v0=[0.0], rtol=1e-12, atol=1e-15)
    x, turning, stop = free_decay(t, x0)
    np.testing.assert_allclose(r.displacement[:, 0], x, rtol=0, atol=1e-9 * abs(x0))
    assert abs(turning[-1]) <= F_ / K_
    # the turning points the program reached: 2F/k less each half cycle (4F/k a cycle) while it crosses 0
    reached = turning_points(r)
    crossing = [a for a in turning[1:] if abs(a) >= F_ / K_]
    np.testing.assert_allclose(reached[:len(crossing)], np.abs(crossing), rtol=1e-9)
    np.testing.assert_allclose(-np.diff(np.abs([x0, *crossing])), 2 * F_ / K_, rtol=1e-8)
    after = t > stop
    assert np.all(r.displacement[after, 0] == r.displacement[-1, 0])  # stuck: not a creep
    assert np.all(r.velocity[after, 0] == 0.0)
    assert r.displacement[-1, 0] == pytest.approx(turning[-1], rel=1e-9)
    assert r.switches == len(turning) - 1  # one arrest a half cycle, the last one sticks
    # what friction dissipated: the energy lost, F·(path length)
    path = sum(abs(a - b) for a, b in zip(turning, turning[1:]))
    assert r.dissipated[-1] == pytest.approx(F_ * path, rel=1e-9)
    assert r.balance_drift < 1e-9


def test_mu_times_the_normal_force_is_the_friction_force():
    """mu: 0.3 with normal: 19.62 N is F = 5.886 N: the same response as friction: 5.886 N."""
    t = np.linspace(0.0, 2.0, 201)
    a = nonlinear_response(friction_model(damper="mu: 0.3, normal: 19.62 N"), t, x0=[0.2], v0=[0.0])
    b = nonlinear_response(friction_model(damper="friction: 5.886"), t, x0=[0.2], v0=[0.0])
    np.testing.assert_allclose(a.displacement, b.displacement, rtol=0, atol=1e-12)


P_, W_ = 8.0, 3.0  # a slow harmonic load above the friction force: stick–slip every half period


def forced_reference(t_end: float) -> tuple[list[tuple[float, float]], object]:
    """An independent event-driven integration of m ẍ + k x + F·sgn ẋ = P sin Ωt from rest at 0: a
    stuck phase ends where |P sin Ωt − k x_s| = F (brentq on the closed form), a sliding one where
    ẋ = 0 (scipy's event on the smooth law of that direction, rtol 1e-13).  Returns the phases'
    (start, end) and x(t)."""
    pieces = []   # (start, end, kind, data)
    time, x, v, loose = 0.0, 0.0, 0.0, False

    def net(tt: float, xx: float) -> float:
        return P_ * math.sin(W_ * tt) - K_ * xx

    while time < t_end:
        if v == 0.0 and not loose and abs(net(time, x)) <= F_:
            # stuck until |net| reaches F: scan for the first crossing, then brentq
            def g(tt: float, x=x) -> float:
                return abs(net(tt, x)) - F_
            grid = np.linspace(time, t_end, 20001)
            values = np.array([g(tt) for tt in grid])
            above = np.flatnonzero(values[1:] > 0)
            end = t_end if not len(above) else optimize.brentq(g, grid[above[0]], grid[above[0] + 1],
                                                               xtol=1e-15, rtol=1e-15)
            pieces.append((time, end, "stuck", x))
            time, loose = end, True  # |net| = F there: it slides off the way the net force pushes
            continue
        s = math.copysign(1.0, v) if v else math.copysign(1.0, net(time, x))

        def rhs(tt, z, s=s):
            return [z[1], (net(tt, z[0]) - F_ * s) / M_]

        def stop(tt, z, s=s):
            return z[1]
        stop.terminal, stop.direction = True, -s
        sol = integrate.solve_ivp(rhs, (time, t_end), [x, v], method="DOP853", rtol=1e-13, atol=1e-16,
                                  events=stop, dense_output=True)
        pieces.append((time, float(sol.t[-1]), "slide", sol.sol))
        time, x, v, loose = float(sol.t[-1]), float(sol.y[0, -1]), 0.0, False

    def x_of(tt: np.ndarray) -> np.ndarray:
        out = np.empty_like(tt)
        for i, ti in enumerate(tt):
            for start, end, kind, data in pieces:
                if start <= ti <= end:
                    out[i] = data if kind == "stuck" else data(ti)[0]
                    break
        return out
    return [(a, b) for a, b, _, _ in pieces], x_of


def test_a_forced_stick_slip_response_is_the_independent_event_driven_one():
    t_end = 3 * 2 * math.pi / W_
    phases, reference = forced_reference(t_end)
    assert len(phases) > 6  # it sticks and slides several times
    t = np.linspace(0.0, t_end, 3001)
    r = nonlinear_response(friction_model(f"forces: {{p: {{on: m, amplitude: {P_}, omega_rad_s: {W_}}}}}\n"),
                           t, x0=[0.0], v0=[0.0], rtol=1e-12, atol=1e-15)
    x = reference(t)
    np.testing.assert_allclose(r.displacement[:, 0], x, rtol=0, atol=1e-9 * float(np.max(np.abs(x))))
    assert r.switches == len(phases) - 1
    assert r.balance_drift < 1e-9


def test_two_masses_stuck_by_friction_move_as_one():
    """Friction between m1 and m2, each on a spring to ground (k1 = 400, k2 = 300): stuck, they swing at
    ω² = (k1 + k2)/(m1 + m2) and the friction carries m2 with λ = (k2 − m2ω²)x, at most 22.5 N at
    0.1 m, below F = 40 N: they never slide."""
    s = vibcli.loads("masses: {m1: 1, m2: 3}\nsprings: {s: {between: [ground, m1], k: 400}, "
                     "s2: {between: [ground, m2], k: 300}}\n"
                     "dampers: {f: {between: [m1, m2], friction: 40}}\n")
    w = math.sqrt(700 / 4)
    t = np.linspace(0.0, 2 * math.pi / w, 101)
    r = nonlinear_response(s, t, x0=[0.1, 0.1], v0=[0.0, 0.0], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(r.displacement[:, 0], 0.1 * np.cos(w * t), rtol=0, atol=1e-11)
    np.testing.assert_allclose(r.displacement[:, 1], r.displacement[:, 0], rtol=0, atol=1e-13)


C2 = 0.002  # N·s²/m²: c₂A/m = 1e-3 at A = 1 m


def quadratic_model() -> vibcli.System:
    return vibcli.loads(f"masses: {{m: {M_}}}\nsprings: {{s: {{between: [ground, m], k: {K_}}}}}\n"
                        f"dampers: {{q: {{between: [ground, m], quadratic: {C2}}}}}\n")


def turning_points(r) -> np.ndarray:
    """|x| where ẋ changes sign: ẋ's root by its chord, x by its Taylor series there."""
    v, x, a = r.velocity[:, 0], r.displacement[:, 0], r.acceleration[:, 0]
    i = np.flatnonzero(np.sign(v[1:]) != np.sign(v[:-1]))
    i = i[v[i] != 0]
    tau = -v[i] / a[i]
    return np.abs(x[i] + v[i] * tau + 0.5 * a[i] * tau**2)


def test_quadratic_damping_loses_its_closed_form_decrement_a_half_cycle():
    """Energy loss over a half cycle ∫c₂|ẋ|³dt = (4/3)c₂ω²A³ for small damping, so ΔA = (4/3)(c₂/m)A²:
    1/A grows by 4c₂/(3m) a half cycle (the next order is c₂A/m = 1e-3 relative)."""
    t = np.linspace(0.0, 10.25 * 2 * math.pi / OMEGA, 20001)
    r = nonlinear_response(quadratic_model(), t, x0=[1.0], v0=[0.0], rtol=1e-12, atol=1e-15)
    amplitudes = np.concatenate([[1.0], turning_points(r)])
    assert len(amplitudes) == 21
    growth = np.diff(1 / amplitudes)
    np.testing.assert_allclose(growth, 4 * C2 / (3 * M_), rtol=3e-3)
    assert r.switches == 20  # one event a half cycle where ẋ changes sign
    assert r.balance_drift < 1e-9


def test_quadratic_damping_is_the_tight_smooth_integration():
    """Against solve_ivp on m ẍ = −kx − c₂ẋ|ẋ| at rtol 1e-13 (the law is C¹: a smooth integrator
    converges on it, more slowly near ẋ = 0)."""
    t = np.linspace(0.0, 2.0, 401)
    r = nonlinear_response(quadratic_model(), t, x0=[0.5], v0=[3.0], rtol=1e-12, atol=1e-15)
    ref = integrate.solve_ivp(lambda tt, z: [z[1], (-K_ * z[0] - C2 * z[1] * abs(z[1])) / M_], (0, 2.0),
                              [0.5, 3.0], method="DOP853", t_eval=t, rtol=1e-13, atol=1e-16)
    np.testing.assert_allclose(r.displacement[:, 0], ref.y[0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.velocity[:, 0], ref.y[1], rtol=0, atol=1e-8)


@pytest.mark.parametrize(("damper", "message"), [
    ("{between: [ground, m], friction: 0}", "dampers.f.friction: the friction force must be positive"),
    ("{between: [ground, m], friction: -5 N}", "dampers.f.friction: the friction force must be positive"),
    ("{between: [ground, m], mu: 0.3}", "dampers.f.mu: 'mu' needs 'normal'"),
    ("{between: [ground, m], normal: 10 N}", "dampers.f.normal: 'normal' needs 'mu'"),
    ("{between: [ground, m], mu: 0, normal: 10}", "the friction coefficient must be positive"),
    ("{between: [ground, m], friction: 5, mu: 0.3, normal: 10}", "not both"),
    ("{between: [ground, m], quadratic: -1}", "the quadratic damping coefficient must be positive"),
    ("{between: [ground, m]}", "damper 'f' needs 'c'"),
    ("{between: [ground, nobody], friction: 5}", "dampers.f.between: unknown body 'nobody'"),
])
def test_a_bad_friction_or_quadratic_damper_is_one_line(damper, message):
    with pytest.raises(vibcli.VibError, match=message):
        vibcli.loads(f"masses: {{m: 1}}\nsprings: {{s: {{between: [ground, m], k: 1}}}}\n"
                     f"dampers: {{f: {damper}}}\n")


def test_friction_on_a_torsional_damper_is_refused(tmp_path, run, assert_one_line_error):
    path = tmp_path / "shaft.yaml"
    path.write_text("inertias: {J: 1}\nshafts: {s: {between: [ground, J], k: 100}}\n"
                    "dampers: {f: {between: [ground, J], friction: 1}}\n")
    assert_one_line_error(run("response", str(path)), 1, "dampers.f.friction: 'friction' is a translational")
