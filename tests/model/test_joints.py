"""Bodies on pivots (pin joints): pendulums against their closed forms, and the general tree of pins
against an independent derivation (sympy: the exact kinetic and potential energies of the pinned
bodies at finite angles, differentiated at the drawn configuration)."""

from __future__ import annotations

# ruff: noqa: E741 - l is the pendulum's length, as the textbooks write it
import json
import math

import numpy as np
import pytest
import sympy as sp

import vibcli
from vibcli.analysis.hand import rayleigh
from vibcli.model.gravity import weights
from vibcli.model.joints import gravity_stiffness_of

G = 9.80665


def omegas(text: str) -> np.ndarray:
    return vibcli.modes(vibcli.loads(text)).omega_n


@pytest.mark.parametrize("length", [0.25, 1.0, 3.7])
def test_a_point_mass_on_a_pivot_swings_at_root_g_over_l(length):
    text = f"bodies:\n  bob: {{mass: 2, position: [0, -{length}], pivot: [0, 0]}}\ngravity: true\n"
    assert omegas(text)[0] == pytest.approx(math.sqrt(G / length), rel=1e-12)


def test_a_compound_pendulum_swings_at_root_mgd_over_its_inertia_about_the_pivot():
    """ω² = m g d/(J + m d²), the pivot off the centre of mass by d = 0.5 at an angle: d = |c − p|
    below the pivot (c − p = (0.3, −0.4))."""
    m, J = 2.0, 0.01
    text = (f"bodies:\n  bar: {{mass: {m}, inertia: {J}, position: [1.3, 0.6], pivot: [1.0, 1.0]}}\n"
            "gravity: 9.81\n")
    # gravity's stiffness is m g⃗·(c − p) = m·9.81·0.4, the inertia J + m·0.5²
    assert omegas(text)[0] == pytest.approx(math.sqrt(m * 9.81 * 0.4 / (J + m * 0.25)), rel=1e-12)


def test_springs_at_points_of_a_pendulum_move_with_its_rotation_about_the_pivot():
    """A bob of length l held by a horizontal spring k at its centre and a torsion spring kr at the
    pin: ω² = (k l² + kr + m g l)/(m l²)."""
    m, l, k, kr = 1.5, 0.8, 40.0, 3.0
    text = (f"bodies:\n  bob: {{mass: {m}, position: [0, -{l}], pivot: [0, 0]}}\n"
            f"springs:\n  side: {{between: [ground, bob], k: {k}, at: [0, -{l}], direction: x}}\n"
            f"  pin: {{between: [ground, bob], kr: {kr}}}\ngravity: true\n")
    assert omegas(text)[0] == pytest.approx(math.sqrt((k * l * l + kr + m * G * l) / (m * l * l)), rel=1e-12)


def test_a_pendulum_above_its_pivot_held_by_a_spring_has_gravity_softening_it():
    """An inverted pendulum on a torsion spring kr > m g l: ω² = (kr − m g l)/(m l²)."""
    m, l, kr = 1.0, 0.5, 20.0
    text = (f"bodies:\n  stick: {{mass: {m}, position: [0, {l}], pivot: [0, 0]}}\n"
            f"springs:\n  pin: {{between: [ground, stick], kr: {kr}}}\ngravity: true\n")
    s = vibcli.loads(text)
    assert gravity_stiffness_of(s) == {"stick.rz": pytest.approx(-m * G * l, rel=1e-15)}
    assert vibcli.modes(s).omega_n[0] == pytest.approx(math.sqrt((kr - m * G * l) / (m * l * l)), rel=1e-12)


DOUBLE = """bodies:
  upper: {mass: 1.5, position: [0, -L], pivot: [0, 0]}
  lower: {mass: 1.5, position: [0, -2L], pivot: {on: upper, at: [0, -L]}}
gravity: true
"""


@pytest.mark.parametrize("length", [0.5, 2.0])
def test_the_double_pendulum_of_equal_masses_and_lengths(length):
    """Absolute angles: M = m l² [[2, 1], [1, 1]], K = m g l diag(2, 1), ω² = (g/l)(2 ∓ √2)."""
    text = DOUBLE.replace("2L", str(2 * length)).replace("L", str(length))
    s = vibcli.loads(text)
    np.testing.assert_allclose(s.mass_matrix, 1.5 * length**2 * np.array([[2, 1], [1, 1]]), rtol=1e-14)
    np.testing.assert_allclose(s.stiffness_matrix, 1.5 * G * length * np.diag([2, 1]), rtol=1e-14)
    expected = np.sqrt(G / length * np.array([2 - math.sqrt(2), 2 + math.sqrt(2)]))
    np.testing.assert_allclose(vibcli.modes(s).omega_n, expected, rtol=1e-12)


ABSORBER = """name: Pendulum absorber
bodies:
  cart: {{mass: {M}, position: [0, 0], dofs: [x]}}
  bob: {{mass: {m}, position: [0, -{l}], pivot: {{on: cart, at: [0, 0]}}}}
springs:
  k: {{between: [ground, cart], k: {k}, at: [0, 0], direction: x}}
gravity: {g}
"""


def test_the_pendulum_absorbers_frequencies_are_the_roots_of_its_characteristic_equation():
    """T = ½Mẋ² + ½m(ẋ + lθ̇)², V = ½kx² + ½mglθ²: det = (k − ω²(M + m))(mgl − ω²ml²) − ω⁴m²l² = 0,
    a quadratic in ω²: M l ω⁴ − ((M + m) g + k l) ω² + k g = 0."""
    M, m, l, k, g = 10.0, 1.0, 0.5, 196.2, 9.81
    s = vibcli.loads(ABSORBER.format(M=M, m=m, l=l, k=k, g=g))
    a, b, c = M * l, -((M + m) * g + k * l), k * g
    disc = math.sqrt(b * b - 4 * a * c)
    roots = np.sort([(-b - disc) / (2 * a), (-b + disc) / (2 * a)])
    np.testing.assert_allclose(vibcli.modes(s).omega_n, np.sqrt(roots), rtol=1e-12)


def test_the_tuned_pendulum_absorber_holds_the_mass_still_at_root_g_over_l():
    """X/F = (mgl − Ω²ml²)/det: zero at Ω = √(g/l) = √(k/M), the bob's force balancing the push;
    then the bob's angle is −F/(m g) per unit force (its moment m g l θ balances F·l)."""
    M, m, l, g = 10.0, 1.0, 0.5, 9.81
    k = M * g / l  # √(k/M) = √(g/l)
    s = vibcli.loads(ABSORBER.format(M=M, m=m, l=l, k=k, g=g))
    omega = math.sqrt(g / l)
    H = vibcli.frf(s, input="cart.x", f_hz=[omega / (2 * math.pi)])[0]
    theta_static = 1 / (k * l)  # a scale of the response: the cart's static compliance over l
    assert abs(H[0]) < 1e-9 * (1 / k)
    assert H[1].real == pytest.approx(-1 / (m * g), rel=1e-9)
    assert abs(H[1].imag) < 1e-9 * theta_static


def test_vib_frf_finds_the_absorbers_zero_of_the_mass_at_root_g_over_l(vib, tmp_path):
    """vib frf's exact antiresonance of the cart at √(g/l) (and none of the bob), and its resonances the
    two roots of the characteristic equation."""
    M, m, l, g = 10.0, 1.0, 0.5, 9.81
    k = M * g / l
    path = tmp_path / "absorber.yaml"
    path.write_text(ABSORBER.format(M=M, m=m, l=l, k=k, g=g))
    result = vib("frf", str(path), "--input", "cart.x", "--f-min", "0.3", "--f-max", "0.9",
                 "--format", "json")
    assert result.exit_code == 0, result.stderr
    extrema = json.loads(result.stdout)["extrema"]
    zeros = [e for e in extrema if e["type"] == "antiresonance"]
    assert [e["dof"] for e in zeros] == ["cart.x"]
    assert zeros[0]["omega_rad_s"] == pytest.approx(math.sqrt(g / l), rel=1e-9)
    a, b, c = M * l, -((M + m) * g + k * l), k * g
    roots = sorted(math.sqrt((-b + s * math.sqrt(b * b - 4 * a * c)) / (2 * a)) for s in (-1, 1))
    peaks = [e["omega_rad_s"] for e in extrema if e["type"] == "resonance" and e["dof"] == "cart.x"]
    np.testing.assert_allclose(peaks, roots, rtol=1e-9)


# -- the general tree, against the energies ---------------------------------------------------------

TREE = """bodies:
  cart: {mass: 3, inertia: 0.2, position: [0.1, 0.2], dofs: [x, y, rz]}
  arm: {mass: 1.5, inertia: 0.05, position: [0.7, -0.3], pivot: {on: cart, at: [0.4, 0]}}
  tip: {mass: 0.8, position: [1.2, -1.0], pivot: {on: arm, at: [0.9, -0.6]}}
  bob: {mass: 0.5, inertia: 0.01, position: [-1.2, -0.4], pivot: [-1, 0]}
springs:
  cx: {between: [ground, cart], k: 1000, at: [0.1, 0.2], direction: x}
  cy: {between: [ground, cart], k: 2000, at: [0.1, 0.2], direction: y}
  cr: {between: [ground, cart], kr: 50}
  ar: {between: [cart, arm], kr: 7}
  tr: {between: [arm, tip], kr: 3}
  br: {between: [ground, bob], kr: 2}
"""


def _energies():
    """M = ∂²T/∂q̇², K_g = ∂²V/∂q² and −∂V/∂q at q = 0 from the exact positions at finite angles."""
    x, y, phi, ta, tt, tb = q = sp.symbols("x y phi ta tt tb")

    def R(a):
        return sp.Matrix([[sp.cos(a), -sp.sin(a)], [sp.sin(a), sp.cos(a)]])

    def P(*v):
        return sp.Matrix([sp.Rational(str(c)) for c in v])

    c_cart, a_arm, c_arm = P(0.1, 0.2), P(0.4, 0), P(0.7, -0.3)
    a_tip, c_tip, a_bob, c_bob = P(0.9, -0.6), P(1.2, -1.0), P(-1, 0), P(-1.2, -0.4)
    r_cart = c_cart + sp.Matrix([x, y])
    r_arm = r_cart + R(phi) * (a_arm - c_cart) + R(ta) * (c_arm - a_arm)
    r_tip = r_arm + R(ta) * (a_tip - c_arm) + R(tt) * (c_tip - a_tip)
    r_bob = a_bob + R(tb) * (c_bob - a_bob)
    bodies = [(3, sp.Rational("0.2"), r_cart, phi), (sp.Rational("1.5"), sp.Rational("0.05"), r_arm, ta),
              (sp.Rational("0.8"), 0, r_tip, tt), (sp.Rational("0.5"), sp.Rational("0.01"), r_bob, tb)]
    zero = {s: 0 for s in q}
    M = sp.zeros(6, 6)
    for m, J, r, angle in bodies:
        Jr = r.jacobian(q).subs(zero)
        Ja = sp.Matrix([[sp.diff(angle, s) for s in q]])
        M += m * Jr.T * Jr + J * Ja.T * Ja
    g = sp.Matrix([sp.Rational("1.5"), sp.Rational("-9")])
    V = -sum(m * (g.T * r)[0] for m, _, r, _ in bodies)
    H = sp.hessian(V, q).subs(zero)
    grad = [-sp.diff(V, s).subs(zero) for s in q]
    as_float = lambda A: np.array(A.tolist(), dtype=float)  # noqa: E731
    return as_float(M), as_float(H), np.array(grad, dtype=float)


def test_a_tree_of_pins_has_the_mass_matrix_and_gravity_stiffness_of_its_exact_energies():
    """Absolute angles, a pendulum on a pendulum on a free cart that translates and turns, and one on
    ground; non-vertical gravity: M, the Hessian of V (K with gravity − K without) and the weights'
    load −∂V/∂q, each to 1e-12 of its largest entry."""
    M, H, grad = _energies()
    with_gravity = vibcli.loads(TREE + "gravity: [1.5, -9]\n")
    without = vibcli.loads(TREE)
    assert with_gravity.dofs == ("cart.x", "cart.y", "cart.rz", "arm.rz", "tip.rz", "bob.rz")
    np.testing.assert_allclose(with_gravity.mass_matrix, M, rtol=0, atol=1e-12 * np.abs(M).max())
    np.testing.assert_allclose(without.mass_matrix, M, rtol=0, atol=1e-12 * np.abs(M).max())
    added = with_gravity.stiffness_matrix - without.stiffness_matrix
    np.testing.assert_allclose(added, H, rtol=0, atol=1e-12 * np.abs(H).max())
    np.testing.assert_allclose(weights(with_gravity), grad, rtol=0, atol=1e-12 * np.abs(grad).max())
    assert np.count_nonzero(H - np.diag(np.diag(H))) == 0  # no cross terms between the angles


def test_a_pendulums_static_deflection_under_gravity_balances_its_weights_moment():
    """A bob off the vertical below its pin held by a torsion spring: kr·θ + m g d θ… linearised,
    (kr + m g·0.4)θ = −m g·0.3 (the weight's moment about the pin)."""
    text = ("bodies:\n  bob: {mass: 2, position: [0.3, -0.4], pivot: [0, 0]}\n"
            "springs:\n  s: {between: [ground, bob], kr: 50}\ngravity: true\n")
    r = vibcli.static(vibcli.loads(text))
    assert r.displacement[0] == pytest.approx(-2 * G * 0.3 / (50 + 2 * G * 0.4), rel=1e-12)
    assert any("through the pins" in note for note in r.notes)


def test_a_force_at_a_point_of_a_pendulum_pushes_it_about_the_pivot():
    """F along x at the bob of the lower of two pendulums: generalised forces F·l on both angles."""
    text = DOUBLE.replace("2L", "2").replace("L", "1") + \
        "forces:\n  push: {on: lower, at: [0, -2], direction: x, step: 3}\n"
    s = vibcli.loads(text)
    np.testing.assert_allclose(s.loads[0].vector(s), [1.0, 1.0], rtol=1e-15)  # the unit direction's share
    x = vibcli.static(s).displacement
    np.testing.assert_allclose(x, np.linalg.solve(s.stiffness_matrix, [3.0, 3.0]), rtol=1e-12)


# -- Rayleigh ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("length", [0.3, 2.0])
def test_rayleighs_estimate_of_a_pendulum_is_root_g_over_l(length):
    """Gravity's stiffness is the pendulum's potential m g l (1 − cos θ) ≈ ½ m g l θ²: one coordinate,
    the quotient is exact."""
    s = vibcli.loads(f"bodies:\n  bob: {{mass: 2, position: [0, -{length}], pivot: [0, 0]}}\ngravity: true\n")
    assert rayleigh(s).estimate_rad_s[0] == pytest.approx(math.sqrt(G / length), rel=1e-12)


def test_rayleighs_estimate_of_the_double_pendulum_bounds_its_lower_frequency():
    s = vibcli.loads(DOUBLE.replace("2L", "2").replace("L", "1"))
    estimate = rayleigh(s)
    exact = math.sqrt(G * (2 - math.sqrt(2)))
    assert estimate.exact_rad_s[0] == pytest.approx(exact, rel=1e-12)
    # the shape under the turned weights: θ = K⁻¹·m g (2l, l) = (1, 1); ω² = xᵀKx/xᵀMx = 3 m g l/(5 m l²)
    assert estimate.estimate_rad_s[0] == pytest.approx(math.sqrt(3 * G / 5), rel=1e-12)
    assert estimate.estimate_rad_s[0] >= exact


def test_rayleighs_estimate_without_gravity_takes_the_weights_through_the_pins():
    """A bob off the vertical on a torsion spring, no gravity in the file: the weights along −y
    (standard g) load its angle by −m g·0.3 (its moment about the pin), and one coordinate makes the
    quotient exact: ω² = kr/(m d²)."""
    s = vibcli.loads("bodies:\n  bob: {mass: 2, position: [0.3, -0.4], pivot: [0, 0]}\n"
                     "springs:\n  s: {between: [ground, bob], kr: 50}\n")
    estimate = rayleigh(s)
    assert estimate.estimate_rad_s[0] == pytest.approx(math.sqrt(50 / (2 * 0.25)), rel=1e-12)
    assert "through the pins" in estimate.notes[0]
