"""The symbolic derivation against the numeric model, the exact characteristic polynomial, the
modal analysis and the seed's hand derivation (ground–k–m–k–m)."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import vibcli
from vibcli import Reference, Spring, network_system
from vibcli.analysis.charpoly import exact_characteristic_polynomial
from vibcli.analysis.derive import OMEGA, derive
from vibcli.errors import VibError

EXAMPLES = ["two_dof.yaml", "shear_frame.yaml", "quarter_car.yaml", "bounce_pitch.yaml",
            "torsional_shaft.yaml", "free_free_pair.yaml", "tuned_absorber.yaml", "unequal_masses.yaml",
            "three_mass_fixed_fixed.yaml"]


def _numbers(d, matrix):
    return np.array(matrix.subs(d.values).evalf(), dtype=float)


def test_the_seed_derivation_symbol_by_symbol():
    d = derive(vibcli.load())
    m1, m2, k1, k2 = (d.symbols[n] for n in ("m1", "m2", "k1", "k2"))
    assert d.mass_matrix == sp.Matrix([[m1, 0], [0, m2]])
    assert d.stiffness_matrix == sp.Matrix([[k1 + k2, -k2], [-k2, k2]])
    # (k1 + k2 − m1ω²)(k2 − m2ω²) − k2², expanded by hand
    w = OMEGA
    assert sp.expand(d.determinant - ((k1 + k2 - m1 * w**2) * (k2 - m2 * w**2) - k2**2)) == 0
    assert d.normalized == (Fraction(1), Fraction(-3), Fraction(1))
    golden = (1 + math.sqrt(5)) / 2
    assert [float(r) for r in d.exact_roots] == pytest.approx([1 / golden, golden], rel=1e-15)
    assert sp.simplify(d.exact_roots[0] - (sp.sqrt(5) - 1) / 2) == 0
    assert sp.simplify(d.ratio_formulas[0] - k2 / (k1 + k2 - m1 * w**2)) == 0
    np.testing.assert_allclose(d.ratio_values[0], [1 / golden, -golden], rtol=1e-14)


@pytest.mark.parametrize("name", EXAMPLES)
def test_symbolic_matrices_are_the_numeric_model(examples, name):
    s = vibcli.load(examples / name)
    d = derive(s)
    np.testing.assert_allclose(_numbers(d, d.mass_matrix), s.mass_matrix, rtol=1e-15)
    np.testing.assert_allclose(_numbers(d, d.stiffness_matrix), s.stiffness_matrix, rtol=1e-15)
    if d.damping_matrix is not None:
        np.testing.assert_allclose(_numbers(d, d.damping_matrix), vibcli.damping_matrix(s), rtol=1e-15)


@pytest.mark.parametrize("name", EXAMPLES)
def test_the_characteristic_polynomial_has_the_natural_frequencies_as_roots(examples, name):
    s = vibcli.load(examples / name)
    d = derive(s)
    coefficients = [float(sp.sympify(c).subs(d.values)) for c in d.polynomial]
    roots = np.sort(np.roots(coefficients).real)
    np.testing.assert_allclose(np.sqrt(np.maximum(roots, 0)), vibcli.modes(s).omega_n, rtol=1e-8, atol=1e-9)


@pytest.mark.parametrize("name", EXAMPLES)
def test_the_normalized_polynomial_is_the_exact_one_of_vib_modes(examples, name):
    s = vibcli.load(examples / name)
    d = derive(s)
    if s.exact_mass_ratio is None:
        pytest.skip("inputs not exact")
    assert d.normalized == exact_characteristic_polynomial(s.exact_mass_ratio, s.exact_stiffness_ratio)


@pytest.mark.parametrize("name", EXAMPLES)
def test_amplitude_ratios_are_the_mode_shapes(examples, name):
    s = vibcli.load(examples / name)
    d = derive(s)
    shapes = vibcli.modes(s).mode_shapes  # last DOF = 1
    finite = np.isfinite(d.ratio_values)
    np.testing.assert_allclose(d.ratio_values[finite], shapes[finite], rtol=1e-8, atol=1e-10)


def test_closed_form_roots_are_the_frequencies_over_omega0(examples):
    for name in EXAMPLES:
        s = vibcli.load(examples / name)
        d = derive(s)
        if d.exact_roots is not None:
            np.testing.assert_allclose([float(r) for r in d.exact_roots], d.omega_n / s.omega0, rtol=1e-12,
                                       atol=1e-15)


def test_damped_characteristic_polynomial_roots_are_the_damped_eigenvalues(examples):
    s = vibcli.load(examples / "quarter_car.yaml")
    d = derive(s)
    coefficients = [complex(sp.sympify(c).subs(d.values)) for c in d.damped_polynomial]
    roots = np.roots(coefficients)
    eigen = vibcli.damped_modes(s).eigenvalues
    eigen = np.concatenate([eigen, np.conj(eigen)])
    for r in roots:
        assert np.min(np.abs(eigen - r)) <= 1e-8 * abs(r)


def test_base_motion_and_forces_on_the_right_hand_side(examples):
    d = derive(vibcli.load(examples / "quarter_car.yaml"))
    t = sp.Symbol("t")
    assert d.forcing[0] == 0
    assert d.forcing[1] == d.symbols["tyre"] * sp.Function("y")(t)
    assert d.load_definitions[0][0] == "y(t)"
    forced = vibcli.loads("masses: {m1: 1}\nsprings: {k1: {between: [ground, m1], k: 4}}\n"
                          "forces: {push: {on: m1, amplitude: 2, frequency_hz: 1}}\n")
    d = derive(forced)
    assert str(d.forcing[0]) == "F_push(t)"
    assert d.load_definitions[0][1].startswith("2·sin(6.28319")


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.integers(1, 9), st.integers(1, 9)), min_size=1, max_size=4))
def test_random_exact_chains_round_trip(pairs):
    n = len(pairs)
    names = [f"m{i + 1}" for i in range(n)]
    bodies = ["ground", *names]
    springs = [Spring(f"k{i + 1}", (a, b), Fraction(k)) for i, ((_, k), a, b) in
               enumerate(zip(pairs, bodies, bodies[1:]))]
    s = network_system("c", {nm: Fraction(m) for nm, (m, _) in zip(names, pairs)}, springs,
                       reference=Reference(1, 1))
    d = derive(s)
    np.testing.assert_allclose(_numbers(d, d.stiffness_matrix), s.stiffness_matrix, rtol=1e-15)
    lam = np.sort(np.roots([float(c) for c in d.normalized]).real)
    np.testing.assert_allclose(np.sqrt(lam), vibcli.modes(s).omega_n, rtol=1e-8)


def test_beyond_four_dofs_numbers_and_beyond_twelve_an_error(chain):
    d = derive(chain(6, "fixed-free"))
    assert d.determinant is None and d.ratio_formulas is None
    assert any("up to 4 DOFs" in note for note in d.notes)
    assert d.normalized is not None and len(d.normalized) == 7
    with pytest.raises(VibError, match="at most 12 DOFs"):
        derive(chain(13, "fixed-free"))


def test_matrix_systems_are_derived_with_their_numbers(examples):
    d = derive(vibcli.load(examples / "bounce_pitch_matrix.yaml"))
    assert d.coordinates == ("x", "theta") and not d.symbols
    assert d.mass_matrix == sp.Matrix([[1000, 0], [0, 810]])
    assert any("matrices" in note for note in d.notes)


def test_a_model_of_bodies_is_derived_in_its_coordinates(examples):
    # Rao Example 5.4: K = [[k1 + k2, −(k1·l1 − k2·l2)], [., k1·l1² + k2·l2²]] with k1 = 18000 at
    # l1 = 1.0, k2 = 22000 at l2 = 1.5, in the body's coordinates car.y, car.rz.
    from vibcli.output.derivation import equations

    d = derive(vibcli.load(examples / "bounce_pitch.yaml"))
    assert d.coordinates == ("car.y", "car.rz")
    assert d.stiffness_matrix == sp.Matrix([[40000, -15000], [-15000, 67500]])
    assert d.omega_n == pytest.approx([5.8593, 9.4341], rel=1e-4)  # Rao's values
    ratio = float(d.exact_roots[1] / d.exact_roots[0])  # closed forms in ω/ω₀
    assert ratio == pytest.approx(9.4341 / 5.8593, rel=1e-4)
    assert equations(d)[0].startswith("1000·car.ÿ + ")


def test_a_name_that_is_a_coordinate_gets_a_prefix():
    s = vibcli.loads("masses: {x1: 1, x2: 1}\nsprings: {k: {between: [ground, x1], k: 1}, "
                     "x3: {between: [x1, x2], k: 1}}\n")
    d = derive(s)
    assert [sym.name for sym in d.symbols.values()] == ["m_x1", "m_x2", "k", "x3"]
