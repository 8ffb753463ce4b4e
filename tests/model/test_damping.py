"""What C is: Rayleigh and modal damping matrices, and their validation.

Expected values come from textbook formulas (ζⱼ = (α/ωⱼ + βωⱼ)/2), scipy.linalg.eigh of
matrices built here, and the damped modes of the result (vibcli.analysis.damped, tested on its
own in tests/analysis/test_damped.py).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

import vibcli
from vibcli import VibError
from vibcli.analysis.damped import OVERDAMPED, RIGID, UNDERDAMPED, damped_modes
from vibcli.model.damping import ModalDamping, modal_damping, rayleigh_damping


def test_rayleigh_damping_gives_the_textbook_ratios_and_real_modes(chain_matrices):
    M, _, K = chain_matrices([1.0, 2.0, 1.5], [40.0, 30.0, 20.0], [0, 0, 0])
    alpha, beta = 0.3, 0.004
    C = rayleigh_damping(M, K, alpha, beta)
    np.testing.assert_allclose(C, alpha * M + beta * K, rtol=1e-15)
    w2, phi = scipy.linalg.eigh(K, M)
    omega = np.sqrt(w2)
    modes = damped_modes(M, C, K)
    assert modes.proportional
    np.testing.assert_allclose(modes.omega_n, omega, rtol=1e-13)
    np.testing.assert_allclose(modes.damping_ratio, (alpha / omega + beta * omega) / 2, rtol=1e-12)
    assert np.all(modes.mode_shapes.imag == 0)
    np.testing.assert_allclose(modes.mode_shapes.real, phi / phi[-1], rtol=1e-10, atol=1e-12)
    np.testing.assert_array_equal(modes.mode_shapes[-1], np.ones(3))
    assert set(modes.kind) == {UNDERDAMPED}


def test_modal_damping_diagonalizes_with_the_requested_ratios(random_system):
    rng = np.random.default_rng(7)
    M, _, K = random_system(rng, 4)
    w2, phi = scipy.linalg.eigh(K, M)  # mass-normalized
    omega = np.sqrt(w2)
    ratios = np.array([0.02, 0.1, 0.5, 1.7])
    scaled = phi * np.array([3.0, -0.2, 11.0, -1.0])  # any scaling and sign
    C = modal_damping(M, scaled, omega, ratios)
    np.testing.assert_allclose(phi.T @ C @ phi, np.diag(2 * ratios * omega), rtol=0,
                               atol=1e-12 * np.abs(C).max())
    modes = damped_modes(M, C, K)
    assert modes.proportional
    np.testing.assert_allclose(modes.damping_ratio, ratios, rtol=1e-10)
    assert modes.kind == (UNDERDAMPED, UNDERDAMPED, UNDERDAMPED, OVERDAMPED)
    # scalar ratio
    C1 = modal_damping(M, phi, omega, 0.05)
    np.testing.assert_allclose(damped_modes(M, C1, K).damping_ratio, 0.05, rtol=1e-10)


def test_modal_damping_leaves_rigid_body_modes_undamped():
    # free-free pair: rigid translation (ω = 0) and one elastic mode
    M = np.diag([1.0, 3.0])
    K = np.array([[12.0, -12.0], [-12.0, 12.0]])
    shapes = np.array([[1.0, -3.0], [1.0, 1.0]])
    omega = np.array([0.0, math.sqrt(12.0 * 4.0 / 3.0)])
    C = modal_damping(M, shapes, omega, 0.1)
    np.testing.assert_allclose(C @ [1.0, 1.0], 0.0, atol=1e-14)
    modes = damped_modes(M, C, K)
    assert modes.kind[0] == RIGID
    np.testing.assert_array_equal(modes.roots[0], [0, 0])
    assert math.isnan(modes.damping_ratio[0])
    np.testing.assert_allclose(modes.damping_ratio[1], 0.1, rtol=1e-12)



# ---------------------------------------------------------------------------------------------
# What a file says C is


CHAIN = "masses: {a: 2, b: 1}\nsprings: {s1: {between: [ground, a], k: 300}, s2: {between: [a, b], k: 100}}\n"
M_CHAIN, K_CHAIN = np.diag([2.0, 1.0]), np.array([[400.0, -100.0], [-100.0, 100.0]])


def test_each_kind_of_damping_gives_its_matrix():
    # dampers are links like the springs: c·(e_a − e_b)(e_a − e_b)ᵀ, ground dropped
    s = vibcli.loads(CHAIN + "dampers: {d1: {between: [ground, a], c: 3}, d2: {between: [b, a], c: 0.5}}\n")
    assert s.damping.kind == "dampers"
    np.testing.assert_array_equal(vibcli.damping_matrix(s), [[3.5, -0.5], [-0.5, 0.5]])
    # Rayleigh: αM + βK
    s = vibcli.loads(CHAIN + "damping: {alpha: 0.4, beta: 0.002}\n")
    assert s.damping.kind == "rayleigh"
    np.testing.assert_allclose(vibcli.damping_matrix(s), 0.4 * M_CHAIN + 0.002 * K_CHAIN, rtol=1e-15)
    # modal: ΦᵀCΦ = diag(2ζⱼωⱼ) for the mass-normalized undamped modes (scipy's eigh here)
    w2, phi = scipy.linalg.eigh(K_CHAIN, M_CHAIN)
    for block, zeta in (("{ratio: 0.05}", [0.05, 0.05]), ("{ratios: [0.01, 0.2]}", [0.01, 0.2])):
        s = vibcli.loads(CHAIN + f"damping: {block}\n")
        assert s.damping.kind == "modal"
        C = vibcli.damping_matrix(s)
        np.testing.assert_allclose(phi.T @ C @ phi, np.diag(2 * np.array(zeta) * np.sqrt(w2)), rtol=0,
                                   atol=1e-12 * np.abs(C).max())
    # a damping matrix is taken as given (matrix form)
    s = vibcli.loads("dofs: [x, y]\nmass_matrix: [[1, 0], [0, 1]]\nstiffness_matrix: [[2, -1], [-1, 1]]\n"
                     "damping_matrix: [[0.3, -0.1], [-0.1, 0.2]]\n")
    assert s.damping.kind == "matrix"
    np.testing.assert_array_equal(vibcli.damping_matrix(s), [[0.3, -0.1], [-0.1, 0.2]])
    assert vibcli.damping_matrix(vibcli.loads(CHAIN)) is None  # undamped


# ---------------------------------------------------------------------------------------------
# Bad input


@pytest.mark.parametrize("alpha, beta", [(-0.1, 0.0), (0.0, -1e-3), (math.nan, 0.0)])
def test_negative_rayleigh_coefficients_are_refused(alpha, beta):
    with pytest.raises(VibError, match="must be a finite number ≥ 0"):
        rayleigh_damping(np.eye(2), np.eye(2), alpha, beta)



def test_bad_modal_damping_input_is_refused():
    M = np.eye(2)
    phi = np.array([[1.0, 1.0], [1.0, -1.0]])
    with pytest.raises(VibError, match="damping ratios must be ≥ 0"):
        modal_damping(M, phi, [1.0, 2.0], [0.1, -0.1])
    with pytest.raises(VibError, match="omega_n must be ≥ 0"):
        modal_damping(M, phi, [-1.0, 2.0], 0.1)
    with pytest.raises(VibError, match="not M-orthogonal"):
        modal_damping(M, [[1.0, 1.0], [0.0, 1.0]], [1.0, 2.0], 0.1)
    with pytest.raises(VibError, match=r"mode_shapes must have shape \(2, m\)"):
        modal_damping(M, np.ones((3, 2)), [1.0, 2.0], 0.1)


def test_modal_damping_without_a_ratio_is_refused_by_key():
    # `ratios: null` read as no ratios at all: the matrix was built from None ("ratios has
    # non-finite entries", with no key); the reader names the key, the model refuses the empty kind
    with pytest.raises(VibError, match=r"damping\.ratios.*must be a list of ratios, got nothing \(null\)"):
        vibcli.loads(CHAIN + "damping: {ratios: null}\n")
    with pytest.raises(VibError, match="modal damping needs 'ratio' or 'ratios'") as caught:
        ModalDamping().checked(2)
    assert caught.value.key == "damping"


# -- Rayleigh damping fixed by two modes ------------------------------------------------------------

FRAME = ("masses: {floor1: 10000, floor2: 10000, floor3: 10000}\n"
         "springs:\n  k1: {between: [ground, floor1], k: 2.0e7}\n"
         "  k2: {between: [floor1, floor2], k: 2.0e7}\n"
         "  k3: {between: [floor2, floor3], k: 2.0e7}\n")


@pytest.mark.parametrize(("spec", "modes", "ratios"), [
    ("{modes: [1, 3], ratio: 0.05}", (1, 3), (0.05, 0.05)),
    ("{modes: [1, 2], ratios: [0.02, 0.05]}", (1, 2), (0.02, 0.05)),
    ("{modes: [3, 2], ratios: [0.04, 0.03]}", (3, 2), (0.04, 0.03)),
])
def test_rayleigh_damping_from_two_modes_gives_them_their_ratios(spec, modes, ratios):
    """α, β from the 2 × 2 system ζ = α/(2ω) + βω/2 at the two modes (numpy.linalg.solve here); the
    damped eigenproblem then gives exactly those two ratios, and the third mode its own."""
    import vibcli

    system = vibcli.loads(FRAME + f"damping: {{rayleigh: {spec}}}\n")
    omega = vibcli.modes(vibcli.loads(FRAME)).omega_n
    (i, j), (zi, zj) = modes, ratios
    a = np.array([[1 / (2 * omega[i - 1]), omega[i - 1] / 2], [1 / (2 * omega[j - 1]), omega[j - 1] / 2]])
    alpha, beta = np.linalg.solve(a, [zi, zj])
    C = vibcli.damping_matrix(system)
    np.testing.assert_allclose(C, alpha * system.mass_matrix + beta * system.stiffness_matrix, rtol=1e-12,
                               atol=1e-9 * np.abs(C).max())
    zeta = vibcli.damped_modes(system).damping_ratio
    expected = alpha / (2 * omega) + beta * omega / 2
    np.testing.assert_allclose(zeta, expected, rtol=1e-10)
    assert zeta[i - 1] == pytest.approx(zi, rel=1e-10) and zeta[j - 1] == pytest.approx(zj, rel=1e-10)


@pytest.mark.parametrize(("spec", "message"), [
    ("{modes: [2, 2], ratio: 0.05}", "damping.rayleigh.modes: two different modes fix α and β, got mode 2"),
    ("{modes: [1, 4], ratio: 0.05}", "damping.rayleigh.modes: mode 4 is not one of the system's 3 (1…3)"),
    ("{modes: [1, 3], ratios: [0.05, 0.001]}", "damping.rayleigh.ratios: ζ = 0.05 at mode 1"),
    ("{modes: [1, 3], ratios: [0.001, 0.2]}", "a negative α gives some modes negative damping"),
    ("{modes: 1, ratio: 0.05}", "damping.rayleigh.modes: must be two mode numbers, such as [1, 3]"),
    ("{modes: [1, 3]}", "damping.rayleigh: give 'ratio' (one ζ for both modes) or 'ratios'"),
    ("{modes: [1, 3], ratio: -0.05}", "damping.rayleigh.ratios.0"),
])
def test_rayleigh_damping_from_modes_refuses_in_one_line(spec, message):
    import vibcli

    with pytest.raises(vibcli.VibError) as caught:  # on reading, or (α, β need the modes) when C is formed
        vibcli.damping_matrix(vibcli.loads(FRAME + f"damping: {{rayleigh: {spec}}}\n"))
    assert message in str(caught.value)
