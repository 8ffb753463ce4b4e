"""A pendulum's large angle (large_angle: true): its exact moment m g d sin θ integrated, against the
exact period 4√(l/g)·K(sin(θ₀/2)) (K the complete elliptic integral of the first kind, scipy's
ellipk of the parameter m = k²) and the exact energy; the models it is refused on."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import ellipk

import vibcli
from vibcli.analysis.nonlinear import nonlinear_response

G = 9.81


def _pendulum(length: float, inertia: str = "", extra: str = "") -> str:
    return (f"bodies:\n  bob: {{mass: 2, position: [0, -{length}], pivot: [0, 0], large_angle: true"
            f"{inertia}}}\n{extra}gravity: {G}\n")


def _exact_period(equivalent_length: float, theta0: float) -> float:
    return 4 * math.sqrt(equivalent_length / G) * float(ellipk(math.sin(theta0 / 2) ** 2))


@pytest.mark.parametrize("theta0", [0.1, 1.0, 2.5, 3.0])
def test_a_large_swing_keeps_the_exact_period(theta0):
    """Released from rest at θ₀: θ(T/4) = 0 and θ(T/2) = −θ₀, θ(T) = θ₀ at the exact period T. The
    crossing at T/4 is off by |θ(T/4)|/|θ̇| in time (θ̇ there 2√(g/l) sin(θ₀/2)): within 1e-8·T."""
    length = 0.8
    s = vibcli.loads(_pendulum(length))
    T = _exact_period(length, theta0)
    r = nonlinear_response(s, [0.0, T / 4, T / 2, T], x0=[theta0], v0=[0.0], rtol=1e-12, atol=1e-14)
    theta, omega = r.displacement[:, 0], r.velocity[:, 0]
    speed = 2 * math.sqrt(G / length) * math.sin(theta0 / 2)
    assert abs(omega[1]) == pytest.approx(speed, rel=1e-8)
    assert abs(theta[1]) / speed < 1e-8 * T
    assert theta[2] == pytest.approx(-theta0, rel=1e-8)
    assert theta[3] == pytest.approx(theta0, rel=1e-8)
    # and it is not the linear period 2π√(l/g), which is 1.7e-2 (θ₀ = 1) … 1.6 (θ₀ = 3) shorter
    assert abs(T - 2 * math.pi * math.sqrt(length / G)) > 1e-4 * T


def test_a_compound_pendulums_large_swing_has_the_period_of_its_equivalent_length():
    """l_eq = (J + m d²)/(m d): J = 0.05, m = 2, d = 0.5 gives 0.55 m."""
    s = vibcli.loads(_pendulum(0.5, ", inertia: 0.05"))
    theta0 = 2.0
    T = _exact_period((0.05 + 2 * 0.25) / (2 * 0.5), theta0)
    r = nonlinear_response(s, [0.0, T / 2, T], x0=[theta0], v0=[0.0], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(r.displacement[1:, 0], [-theta0, theta0], rtol=1e-8)


def test_the_energy_of_a_large_swing_is_the_exact_one_and_is_kept():
    """E = ½ J_p θ̇² + m g d (1 − cos θ): at release m g d (1 − cos θ₀), drifting by less than 1e-10."""
    length, theta0 = 1.2, 2.2
    s = vibcli.loads(_pendulum(length))
    r = nonlinear_response(s, np.linspace(0, 5, 201), x0=[theta0], v0=[0.0], rtol=1e-12, atol=1e-14)
    assert r.energy[0] == pytest.approx(2 * G * length * (1 - math.cos(theta0)), rel=1e-14)
    assert r.energy_drift < 1e-10


def test_a_torsion_spring_at_the_pin_adds_linearly_at_large_angles():
    """kr at the pin: J_p θ̈ + kr θ + m g l sin θ = 0 against scipy on that equation (rtol 1e-12)."""
    from scipy.integrate import solve_ivp

    length, kr, theta0 = 0.6, 15.0, 1.8
    s = vibcli.loads(_pendulum(length, extra=f"springs:\n  pin: {{between: [ground, bob], kr: {kr}}}\n"))
    t = np.linspace(0, 3, 31)
    r = nonlinear_response(s, t, x0=[theta0], v0=[0.0], rtol=1e-12, atol=1e-14)
    Jp, mgl = 2 * length**2, 2 * G * length
    ode = solve_ivp(lambda _, z: [z[1], -(kr * z[0] + mgl * math.sin(z[0])) / Jp], (0, 3), [theta0, 0.0],
                    t_eval=t, method="DOP853", rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(r.displacement[:, 0], ode.y[0], rtol=0, atol=1e-9)


def test_vib_response_integrates_the_large_angle(vib, tmp_path):
    """The command line: θ at the exact half period, −θ₀, to 1e-8 with --rtol 1e-12."""
    length, theta0 = 0.8, 2.0
    path = tmp_path / "large.yaml"
    path.write_text(_pendulum(length, extra=f"initial:\n  displacement: {{bob.rz: {theta0}}}\n"))
    T = _exact_period(length, theta0)
    out = tmp_path / "r.csv"
    result = vib("response", str(path), "--t-end", repr(T / 2), "--samples", "3", "--rtol", "1e-12",
                 "--atol", "1e-14", "-o", str(out))
    assert result.exit_code == 0, result.stderr
    assert "nonlinear" in result.stderr
    last = out.read_text().splitlines()[-1].split(",")
    assert float(last[0]) == pytest.approx(T / 2, rel=1e-15)
    assert float(last[1]) == pytest.approx(-theta0, rel=1e-8)


BAD = {
    "a double pendulum": ("bodies:\n  upper: {mass: 1, position: [0, -1], pivot: [0, 0], large_angle: true}\n"
                          "  lower: {mass: 1, position: [0, -2], pivot: {on: upper, at: [0, -1]}}\n"
                          "gravity: true\n", ["bodies.upper.large_angle", "'lower' hangs from it"]),
    "a pendulum on a pendulum": ("bodies:\n  upper: {mass: 1, position: [0, -1], pivot: [0, 0]}\n"
                                 "  lower: {mass: 1, position: [0, -2], pivot: {on: upper, at: [0, -1]}, "
                                 "large_angle: true}\ngravity: true\n",
                                 ["bodies.lower.large_angle", "its pin is on 'upper'"]),
    "no gravity": ("bodies:\n  bob: {mass: 1, position: [0, -1], pivot: [0, 0], large_angle: true}\n"
                   "springs:\n  pin: {between: [ground, bob], kr: 3}\n",
                   ["bodies.bob.large_angle", "gravity"]),
    "no pivot": ("bodies:\n  bob: {mass: 1, position: [0, -1], large_angle: true}\n"
                 "springs:\n  s: {between: [ground, bob], k: 3, direction: y}\n",
                 ["bodies.bob.large_angle", "needs a 'pivot'"]),
    "a spring at a point": ("bodies:\n  bob: {mass: 1, position: [0, -1], pivot: [0, 0], "
                            "large_angle: true}\n"
                            "springs:\n  side: {between: [ground, bob], k: 30, at: [0, -1], direction: x}\n"
                            "gravity: true\n", ["bodies.bob.large_angle", "spring 'side'"]),
    "drawn off the vertical": ("bodies:\n  bob: {mass: 1, position: [0.3, -1], pivot: [0, 0], "
                               "large_angle: true}\ngravity: true\n", ["bodies.bob.large_angle", "below"]),
    "a force at a point": ("bodies:\n  bob: {mass: 1, position: [0, -1], pivot: [0, 0], large_angle: true}\n"
                           "gravity: true\nforces:\n  push: {on: bob, direction: x, step: 1}\n",
                           ["forces.push.on", "torque"]),
    "not a boolean": ("bodies:\n  bob: {mass: 1, position: [0, -1], pivot: [0, 0], large_angle: 3}\n"
                      "gravity: true\n", ["bodies.bob.large_angle", "true or false"]),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_large_angle_where_it_does_not_hold_is_one_line_exit_1(vib, tmp_path, assert_one_line_error, case):
    text, fragments = BAD[case]
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    assert_one_line_error(vib("response", str(path), "--t-end", "1"), 1, *fragments)


def test_the_linear_analyses_refuse_a_large_angle_in_one_line(vib, tmp_path, assert_one_line_error):
    path = tmp_path / "large.yaml"
    path.write_text(_pendulum(1.0))
    assert_one_line_error(vib("modes", str(path)), (1, 2), "bodies.bob", "nonlinear")
