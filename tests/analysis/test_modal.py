"""Modal analysis against closed forms, textbook values and invariants."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vibcli import Spring, default_system, load, matrix_system, network_system
from vibcli.analysis.modal import modal_analysis

SQRT5 = math.sqrt(5)


def test_lecture_notes_two_mass_chain():
    r = modal_analysis(default_system())
    # ω/ω₀ = √((3 ∓ √5)/2) = (√5 ∓ 1)/2 = 0.618 and 1.618 (notes, Rao ch. 5)
    np.testing.assert_allclose(r.ratio, [(SQRT5 - 1) / 2, (SQRT5 + 1) / 2], rtol=1e-13)
    np.testing.assert_allclose(r.omega_n, r.ratio, rtol=0)  # ω₀ = √(1 N/m / 1 kg) = 1 rad/s
    # A1/A2 with A2 = 1: 0.618 and -1.618
    np.testing.assert_allclose(r.mode_shapes[:, 0], [(SQRT5 - 1) / 2, 1.0], rtol=1e-13)
    np.testing.assert_allclose(r.mode_shapes[:, 1], [-(SQRT5 + 1) / 2, 1.0], rtol=1e-13)
    assert [round(x, 3) for x in r.ratio] == [0.618, 1.618]
    assert round(r.mode_shapes[0, 0], 3) == 0.618 and round(r.mode_shapes[0, 1], 3) == -1.618
    np.testing.assert_allclose(r.f_hz, r.omega_n / (2 * math.pi), rtol=1e-15)
    np.testing.assert_allclose(r.period_s, 2 * math.pi / r.omega_n, rtol=1e-15)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 10, 25, 50])
def test_fixed_free_chain_closed_form(chain, n):
    m, k = 2.5, 400.0
    r = modal_analysis(chain(n, "fixed-free", m, k))
    j = np.arange(1, n + 1)
    expected = 2 * math.sqrt(k / m) * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))
    np.testing.assert_allclose(r.omega_n, expected, rtol=1e-10)


@pytest.mark.parametrize("n", [1, 2, 3, 7, 20, 50])
def test_fixed_fixed_chain_closed_form(chain, n):
    m, k = 0.3, 12.0
    r = modal_analysis(chain(n, "fixed-fixed", m, k))
    j = np.arange(1, n + 1)
    expected = 2 * math.sqrt(k / m) * np.sin(j * np.pi / (2 * (n + 1)))
    np.testing.assert_allclose(r.omega_n, expected, rtol=1e-10)
    # Fixed-fixed mode shapes are sin(i·jπ/(n+1)) (up to scale).
    i = np.arange(1, n + 1)[:, None]
    exact = np.sin(i * j[None, :] * np.pi / (n + 1))
    for col in range(n):
        phi, ref = r.mode_shapes[:, col], exact[:, col]
        np.testing.assert_allclose(phi / np.abs(phi).max(), ref / np.abs(ref).max()
                                   * np.sign(ref[np.argmax(np.abs(phi))] * phi[np.argmax(np.abs(phi))]),
                                   atol=1e-9)


def test_bounce_pitch_against_rao_example_5_4():
    # Rao, Mechanical Vibrations, Example 5.4: ω = 5.8593 and 9.4341 rad/s,
    # mode ratios x/θ = -2.6461 and 0.3061.
    s = matrix_system("car", ["x", "theta"], [[1000, 0], [0, 810]],
                      [[40000, 15000], [15000, 67500]])
    r = modal_analysis(s)
    np.testing.assert_allclose(r.omega_n, [5.8593, 9.4341], rtol=1e-4)
    np.testing.assert_allclose(r.mode_shapes[0], [-2.6461, 0.3061], rtol=1e-4)


def two_dof_closed_form(m1, m2, k1, k2):
    """Roots of (k1+k2-m1ω²)(k2-m2ω²) - k2² = 0 (the notes' determinant), quadratic formula.

    Uses the cancellation-free form of the formula, and for A1/A2 whichever of the notes'
    two expressions, k2/(k1+k2-m1ω²) or (k2-m2ω²)/k2, is better conditioned.
    """
    a, b, c = m1 * m2, -((k1 + k2) * m2 + k2 * m1), k1 * k2
    q = -(b - math.sqrt(b * b - 4 * a * c)) / 2  # b < 0: no cancellation
    lam = sorted([q / a, c / q])
    ratios = []
    for x in lam:
        d1 = k1 + k2 - m1 * x
        cond1 = (k1 + k2) / abs(d1)
        cond2 = m2 * x / abs(k2 - m2 * x) if k2 != m2 * x else math.inf
        ratios.append(k2 / d1 if cond1 < cond2 else (k2 - m2 * x) / k2)
    return [math.sqrt(x) for x in lam], ratios


@given(m1=st.floats(0.1, 10), m2=st.floats(0.1, 10), k1=st.floats(0.1, 1e3), k2=st.floats(0.1, 1e3))
def test_two_dof_chain_matches_quadratic_formula(m1, m2, k1, k2):
    s = network_system("c", {"a": m1, "b": m2},
                       [Spring("k1", ("ground", "a"), k1), Spring("k2", ("a", "b"), k2)])
    r = modal_analysis(s)
    omega, ratios = two_dof_closed_form(m1, m2, k1, k2)
    np.testing.assert_allclose(r.omega_n, omega, rtol=1e-9)
    np.testing.assert_allclose(r.mode_shapes[0], ratios, rtol=1e-8)
    np.testing.assert_allclose(r.mode_shapes[1], [1.0, 1.0], rtol=0)


@st.composite
def networks(draw):
    n = draw(st.integers(1, 8))
    names = [f"d{i}" for i in range(n)]
    masses = {nm: draw(st.floats(0.01, 100)) for nm in names}
    springs = []
    for i in range(n):  # every body gets at least one spring
        other = draw(st.sampled_from(["ground", *[x for x in names if x != names[i]]]))
        springs.append(Spring(f"s{i}", (names[i], other), draw(st.floats(0.01, 1e4))))
    for extra in range(draw(st.integers(0, 6))):
        a, b = draw(st.sampled_from(names)), draw(st.sampled_from(["ground", *names]))
        if a != b:
            springs.append(Spring(f"x{extra}", (a, b), draw(st.floats(0.01, 1e4))))
    return network_system("random", masses, springs)


def check_invariants(r, relative_residual):
    s = r.system
    K, M, phi = s.stiffness_matrix, s.mass_matrix, r.mode_shapes
    for j in range(s.n):
        assert relative_residual(K, M, r.omega_n[j], phi[:, j]) < 1e-10
    modal = phi.T @ M @ phi
    off = modal - np.diag(np.diag(modal))
    scale = np.sqrt(np.outer(np.diag(modal), np.diag(modal)))
    assert np.all(np.abs(off) <= 1e-10 * scale)
    assert np.all(np.diff(r.omega_n) >= 0)
    assert np.all(r.omega_n >= 0) and np.all(np.isfinite(r.omega_n))


@settings(max_examples=150, deadline=None)
@given(networks(), st.sampled_from(["last", "max", "mass"]))
def test_random_networks_satisfy_eigen_equation_and_orthogonality(relative_residual, system, normalization):
    r = modal_analysis(system, normalization)
    check_invariants(r, relative_residual)
    rigid = r.rigid_body_modes
    assert np.all(r.omega_n[:rigid] == 0.0)


@settings(max_examples=100, deadline=None)
@given(st.integers(1, 7), st.integers(0, 2**32 - 1))
def test_random_matrix_systems(relative_residual, n, seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, n))
    b = rng.normal(size=(n, n))
    M = a @ a.T + n * np.eye(n)
    K = b @ b.T + 0.1 * np.eye(n)
    s = matrix_system("m", [f"q{i}" for i in range(n)], M.tolist(), K.tolist())
    r = modal_analysis(s)
    check_invariants(r, relative_residual)
    # Independent oracle: eigenvalues of M⁻¹K.
    ref = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    np.testing.assert_allclose(r.omega_n**2, ref, rtol=1e-9)


def test_free_free_rigid_body_modes_are_exactly_zero(relative_residual):
    # Two separate free pairs: two rigid-body modes, each a rigid translation of one pair.
    s = network_system("two pairs", {"a": 1.0, "b": 2.0, "c": 3.0, "d": 4.0},
                       [Spring("ab", ("a", "b"), 10.0), Spring("cd", ("c", "d"), 20.0)])
    r = modal_analysis(s)
    assert r.rigid_body_modes == 2
    assert r.omega_n[0] == 0.0 and r.omega_n[1] == 0.0
    np.testing.assert_allclose(sorted(r.omega_n[2:]),
                               sorted([math.sqrt(10 * 3 / 2), math.sqrt(20 * 7 / 12)]), rtol=1e-12)
    check_invariants(r, relative_residual)
    assert r.period_s[0] == math.inf


def test_matrix_form_rigid_mode_detected_without_topology():
    s = matrix_system("pair", ["x1", "x2"], [[1, 0], [0, 1]], [[5, -5], [-5, 5]])
    r = modal_analysis(s)
    assert r.omega_n[0] == 0.0 and r.rigid_body_modes == 1
    np.testing.assert_allclose(r.omega_n[1], math.sqrt(10), rtol=1e-12)


def test_repeated_frequencies_give_m_orthogonal_shapes(relative_residual):
    # Two identical, uncoupled oscillators and a symmetric star: repeated ω.
    s = network_system("twins", {"a": 2.0, "b": 2.0},
                       [Spring("ka", ("ground", "a"), 8.0), Spring("kb", ("ground", "b"), 8.0)])
    r = modal_analysis(s)
    np.testing.assert_allclose(r.omega_n, [2.0, 2.0], rtol=1e-14)
    check_invariants(r, relative_residual)
    star = network_system("star", {"hub": 1.0, "a": 1.0, "b": 1.0, "c": 1.0},
                          [Spring(f"k{x}", ("hub", x), 1.0) for x in "abc"]
                          + [Spring("kg", ("ground", "hub"), 1.0)])
    r = modal_analysis(star)
    assert np.sum(np.isclose(r.omega_n, 1.0, rtol=1e-12)) == 2  # leaf modes with the hub still
    check_invariants(r, relative_residual)


def test_normalizations():
    s = network_system("c", {"a": 1.0, "b": 3.0, "c": 2.0},
                       [Spring("k1", ("ground", "a"), 5.0), Spring("k2", ("a", "b"), 2.0),
                        Spring("k3", ("b", "c"), 7.0)])
    last = modal_analysis(s, "last").mode_shapes
    mx = modal_analysis(s, "max").mode_shapes
    mass = modal_analysis(s, "mass").mode_shapes
    np.testing.assert_array_equal(last[-1], 1.0)
    np.testing.assert_allclose(np.abs(mx).max(axis=0), 1.0, rtol=0)
    assert np.all(mx[np.argmax(np.abs(mx), axis=0), range(3)] == 1.0)
    np.testing.assert_allclose(np.diag(mass.T @ s.mass_matrix @ mass), 1.0, rtol=1e-12)
    # All three describe the same shapes.
    for col in range(3):
        np.testing.assert_allclose(mass[:, col] / mass[-1, col], last[:, col], rtol=1e-10)
        np.testing.assert_allclose(mx[:, col] / mx[-1, col], last[:, col], rtol=1e-10)


def test_last_normalization_falls_back_when_last_dof_is_at_a_node():
    # Symmetric fixed-fixed chain listed as (m1, m3, m2): mode 2 has its node at m2.
    s = network_system("sym", {"m1": 1.0, "m3": 1.0, "m2": 1.0},
                       [Spring("a", ("ground", "m1"), 1.0), Spring("b", ("m1", "m2"), 1.0),
                        Spring("c", ("m2", "m3"), 1.0), Spring("d", ("m3", "ground"), 1.0)])
    r = modal_analysis(s)
    assert r.mode_shapes[2, 1] == 0.0  # the node is exactly zero, not 1e-16
    assert r.reference_dof[1] == 0 and r.mode_shapes[0, 1] == 1.0
    assert any("m2 sits at a node" in note for note in r.notes)
    np.testing.assert_allclose(r.mode_shapes[:, 1], [1.0, -1.0, 0.0], atol=1e-14)


def test_torsional_example_matches_two_dof_closed_form(examples):
    s = load(str(examples / "torsional_shaft.yaml"))
    omega, ratios = two_dof_closed_form(0.4, 0.1, 1.2e4, 3.0e3)
    r = modal_analysis(s)
    np.testing.assert_allclose(r.omega_n, omega, rtol=1e-12)
    np.testing.assert_allclose(r.mode_shapes[0], ratios, rtol=1e-10)
    assert s.units.coordinate == "rad" and s.units.mass == "kg·m²"


def test_residuals_reported_small_for_well_conditioned_system(chain):
    r = modal_analysis(chain(30, "fixed-free"))
    assert np.all(r.residuals < 1e-13) and not r.warnings


def test_the_mass_norm_of_a_sparse_model_is_the_dense_cholesky_one(tmp_path):
    """The accuracy estimate's ‖r‖ in the M⁻¹-norm, from scipy's sparse LU of a large model's consistent
    (non-diagonal) M, equals √(rᵀM⁻¹r) from the dense Cholesky factor, to 1e-13 (it took 26 s of a
    6000-DOF beam's vib modes, three dense factorizations and general solves)."""
    from vibcli.analysis.modal import _inverse_mass_norms, _scaled_norm
    from vibcli.model.matrices import Sparse

    path = tmp_path / "beam.yaml"
    path.write_text("materials: {steel: {E: 200 GPa, density: 7850 kg/m^3, poisson: 0.3}}\n"
                    "sections: {flat: {shape: rectangle, b: 50 mm, h: 10 mm}}\n"
                    "nodes: {A: [0, 0], B: [1.2, 0]}\n"
                    "beams: {arm: {from: A, to: B, material: steel, section: flat, elements: 300}}\n"
                    "supports: {A: clamped}\n")
    system = load(str(path))
    assert isinstance(system.mass, Sparse) and system.mass_diagonal is None
    rng = np.random.default_rng(1)
    r = rng.standard_normal((system.n, 4)) * 10.0 ** rng.integers(-5, 5, (1, 4))
    dense = _scaled_norm(np.linalg.solve(np.linalg.cholesky(system.mass_matrix), r))
    np.testing.assert_allclose(_inverse_mass_norms(system)(r), dense, rtol=1e-13)
