"""Numerical edge cases: wide spans, near-singular M, N = 1, (nearly) repeated and rigid modes.

The oracle for ill-conditioned cases is mpmath at 60 digits.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from vibcli import Spring, matrix_system, network_system
from vibcli.analysis.modal import ACCURACY_TOL, modal_analysis

mpmath.mp.dps = 60


def exact_eigenvalues(M: np.ndarray, K: np.ndarray) -> list[float]:
    """ω² of K φ = ω² M φ in 60-digit arithmetic."""
    Mm, Km = mpmath.matrix(M.tolist()), mpmath.matrix(K.tolist())
    L = mpmath.cholesky(Mm)
    Li = mpmath.inverse(L)
    C = Li * Km * Li.T
    return sorted(float(mpmath.re(e)) for e in mpmath.eigsy(C, eigvals_only=True))


def test_masses_and_stiffnesses_spanning_1e9_to_1e_minus_9(relative_residual):
    masses = {"a": 1e-9, "b": 1.0, "c": 1e9, "d": 3e3, "e": 7e-4}
    springs = [Spring("s1", ("ground", "a"), 1e9), Spring("s2", ("a", "b"), 1.0),
               Spring("s3", ("b", "c"), 1e-9), Spring("s4", ("c", "d"), 1e5),
               Spring("s5", ("d", "e"), 2.0), Spring("s6", ("e", "ground"), 5e-3)]
    s = network_system("wide", masses, springs)
    r = modal_analysis(s)
    exact = exact_eigenvalues(s.mass_matrix, s.stiffness_matrix)
    error = np.abs(r.omega_n**2 - exact) / np.array(exact)
    # the estimate bounds the true error, and whatever is not flagged is accurate
    assert np.all(error <= np.maximum(r.accuracy, 1e-15) * 1.01)
    flagged = {int(w.split()[1].rstrip(":")) - 1 for w in r.warnings if w.startswith("mode ")}
    for j in range(s.n):
        if j not in flagged:
            assert error[j] < ACCURACY_TOL
    for j in range(s.n):
        assert relative_residual(s.stiffness_matrix, s.mass_matrix, r.omega_n[j],
                                 r.mode_shapes[:, j]) < 1e-12


def test_soft_spring_below_the_resolution_of_the_stiffness_matrix():
    # Two 1 kg masses joined by 1e9 N/m, held to ground by 1e-9 N/m: in the assembled K
    # the soft spring is lost (1e9 + 1e-9 == 1e9 in float64), but K·φ is evaluated from
    # the spring forces, so the Rayleigh quotient recovers the soft mode.
    s = network_system("stiff pair", {"a": 1.0, "b": 1.0},
                       [Spring("hard", ("a", "b"), 1e9), Spring("soft", ("ground", "a"), 1e-9)])
    r = modal_analysis(s)
    hard, soft = mpmath.mpf("1e9"), mpmath.mpf("1e-9")
    K = mpmath.matrix([[hard + soft, -hard], [-hard, hard]])
    exact = sorted(float(e) for e in mpmath.eigsy(K, eigvals_only=True))
    np.testing.assert_allclose(r.omega_n**2, exact, rtol=1e-9)
    assert np.all(r.accuracy < ACCURACY_TOL) and not r.warnings


def test_matrix_form_singular_to_rounding_reports_a_rigid_mode():
    # The same lost spring inside a matrix-form system: K really is singular to rounding,
    # the soft mode cannot be resolved, and vib must say so.
    K = [[1e9 + 1e-9, -1e9], [-1e9, 1e9]]
    r = modal_analysis(matrix_system("stiff pair", ["a", "b"], [[1.0, 0.0], [0.0, 1.0]], K))
    assert r.omega_n[1] == pytest.approx(math.sqrt(2e9), rel=1e-12)  # the stiff mode is right
    assert r.omega_n[0] == 0.0  # K is singular to rounding: a rigid-body mode, and a note says so
    assert any("rigid-body" in note for note in r.notes)


def test_near_singular_mass_matrix():
    eps = 1e-12
    M = np.array([[1.0, 1 - eps], [1 - eps, 1.0]])  # positive definite, condition ~2e12
    K = np.array([[2.0, -1.0], [-1.0, 2.0]])
    s = matrix_system("near-singular M", ["x", "y"], M.tolist(), K.tolist())
    r = modal_analysis(s)
    exact = exact_eigenvalues(M, K)
    error = np.abs(r.omega_n**2 - exact) / np.array(exact)
    assert np.all(error <= np.maximum(r.accuracy, 1e-15) * 1.01)
    assert any("uncertain" in w for w in r.warnings) or np.all(error < ACCURACY_TOL)


def test_single_dof():
    s = network_system("one", {"m": 2.0}, [Spring("k", ("ground", "m"), 18.0)])
    r = modal_analysis(s)
    assert r.omega_n.tolist() == [3.0]
    assert r.mode_shapes.tolist() == [[1.0]]
    assert r.characteristic_polynomial == (-1.0, 1.0) or list(r.characteristic_polynomial) == [-1, 1]


@pytest.mark.parametrize("split", [0.0, 1e-12, 1e-8, 1e-4])
def test_repeated_and_nearly_repeated_frequencies(relative_residual, split):
    # Three oscillators with k, k(1 + split) and k, a and c weakly coupled: ω (nearly) equal.
    springs = [Spring("ka", ("ground", "a"), 4.0), Spring("kb", ("ground", "b"), 4.0 * (1 + split)),
               Spring("kc", ("ground", "c"), 4.0)]
    if split:
        springs.append(Spring("ac", ("a", "c"), 1e-3 * split))
    s = network_system("twins", {"a": 1.0, "b": 1.0, "c": 1.0}, springs)
    r = modal_analysis(s, "mass")
    np.testing.assert_allclose(r.mode_shapes.T @ s.mass_matrix @ r.mode_shapes, np.eye(3), atol=1e-12)
    for j in range(3):
        assert relative_residual(s.stiffness_matrix, s.mass_matrix, r.omega_n[j],
                                 r.mode_shapes[:, j]) < 1e-14
    exact = exact_eigenvalues(s.mass_matrix, s.stiffness_matrix)
    np.testing.assert_allclose(r.omega_n**2, exact, rtol=1e-14)
    assert not r.warnings


def test_several_rigid_body_modes():
    masses = {f"m{i}": float(i + 1) for i in range(6)}
    springs = [Spring("a", ("m0", "m1"), 3.0), Spring("b", ("m2", "m3"), 5.0), Spring("c", ("m4", "m5"), 7.0)]
    r = modal_analysis(network_system("three free pairs", masses, springs))
    assert r.rigid_body_modes == 3 and r.omega_n[:3].tolist() == [0.0, 0.0, 0.0]
    expected = sorted(math.sqrt(k * (ma + mb) / (ma * mb)) for k, ma, mb in ((3, 1, 2), (5, 3, 4), (7, 5, 6)))
    np.testing.assert_allclose(r.omega_n[3:], expected, rtol=1e-13)
    # matrix form, no topology: a free–free 3-mass chain plus a free single DOF = 2 rigid modes
    K = np.zeros((4, 4))
    K[:3, :3] = [[1, -1, 0], [-1, 2, -1], [0, -1, 1]]
    s = matrix_system("free", ["a", "b", "c", "d"], np.eye(4).tolist(), K.tolist())
    r = modal_analysis(s)
    assert r.rigid_body_modes == 2 and r.omega_n[:2].tolist() == [0.0, 0.0]
    np.testing.assert_allclose(r.omega_n[2:], [1.0, math.sqrt(3)], rtol=1e-13)


@pytest.mark.parametrize("n, ends", [(1000, "fixed-free"), (1500, "fixed-fixed")])
def test_sparse_lowest_modes_match_the_chain_closed_form(chain, n, ends):
    r = modal_analysis(chain(n, ends, 2.0, 50.0), count=6)
    assert r.method == "sparse" and r.mode_shapes.shape == (n, 6)
    j = np.arange(1, 7)
    if ends == "fixed-free":
        expected = 2 * 5.0 * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))
    else:
        expected = 2 * 5.0 * np.sin(j * np.pi / (2 * (n + 1)))
    np.testing.assert_allclose(r.omega_n, expected, rtol=1e-10)
    assert not r.warnings


def test_sparse_free_chain_keeps_its_rigid_mode():
    n = 800
    names = [f"m{i}" for i in range(n)]
    springs = [Spring(f"k{i}", (names[i], names[i + 1]), 1.0) for i in range(n - 1)]
    r = modal_analysis(network_system("free chain", dict.fromkeys(names, 1.0), springs), count=4)
    assert r.omega_n[0] == 0.0 and r.rigid_body_modes == 1
    # free–free chain: ω_j = 2 sin(jπ/(2n)), j = 0 … n−1
    np.testing.assert_allclose(r.omega_n[1:], 2 * np.sin(np.arange(1, 4) * np.pi / (2 * n)), rtol=1e-9)


def test_a_remembered_eigen_solve_is_the_solve_of_the_same_matrix_and_only_of_it():
    from vibcli.analysis import numerics

    rng = np.random.default_rng(8)
    a = rng.standard_normal((numerics.REMEMBER_FROM, numerics.REMEMBER_FROM))
    a = a + a.T
    w, v = numerics.symmetric_eigen(a)
    reference = np.linalg.eigh(a)
    assert np.array_equal(w, reference[0]) and np.array_equal(v, reference[1])
    v[:] = 0.0  # the caller's arrays are its own
    again = numerics.symmetric_eigen(a.copy())
    assert np.array_equal(again[0], reference[0]) and np.array_equal(again[1], reference[1])
    b = a.copy()
    b[3, 5] = b[5, 3] = b[3, 5] + 1e-13  # one entry's last bits: solved anew
    np.testing.assert_array_equal(numerics.symmetric_eigen(b)[0], np.linalg.eigh(b)[0])
    small = a[:10, :10]
    np.testing.assert_array_equal(numerics.symmetric_eigen(small)[1], np.linalg.eigh(small)[1])
