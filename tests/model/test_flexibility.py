"""A system given by its flexibility (influence coefficients): K = a⁻¹, exact for a small file."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

import vibcli
from vibcli.model.dense import stiffness_of_flexibility
from vibcli.model.exact import exact_inverse


def _beam_flexibility(L: float, EI: float, points: list[float]) -> np.ndarray:
    """Influence coefficients of a simply supported beam (Roark): the deflection at x under a unit
    load at a (b = L − a), b·x·(L² − b² − x²)/(6 EI L) for x ≤ a, and its mirror image."""
    n = len(points)
    a = np.zeros((n, n))
    for i, x in enumerate(points):
        for j, load in enumerate(points):
            near, far = (x, load) if x <= load else (load, x)
            b = L - far
            a[i, j] = b * near * (L**2 - b**2 - near**2) / (6 * EI * L)
    return a


def test_three_masses_on_a_simply_supported_beam_have_raos_frequencies(tmp_path):
    """Rao (ex. 6.11 / Thomson): masses m at L/4, L/2, 3L/4: ω√(mL³/EI) = 4.9333, 19.5959, 41.6064."""
    L, EI, m = 2.0, 3.0e4, 5.0
    a = _beam_flexibility(L, EI, [L / 4, L / 2, 3 * L / 4])
    assert a * 768 * EI / L**3 == pytest.approx(np.array([[9, 11, 7], [11, 16, 11], [7, 11, 9]]), rel=1e-12)
    rows = ", ".join("[" + ", ".join(repr(float(v)) for v in row) + "]" for row in a)
    path = tmp_path / "beam.yaml"
    path.write_text(f"name: beam\ndofs: [x1, x2, x3]\nmass_matrix: [[{m}, 0, 0], [0, {m}, 0], [0, 0, {m}]]\n"
                    f"flexibility_matrix: [{rows}]\n")
    omega = vibcli.modes(vibcli.load(str(path))).omega_n
    scaled = omega * math.sqrt(m * L**3 / EI)
    assert scaled == pytest.approx([4.9333, 19.5959, 41.6064], rel=2e-5)  # the textbook's 5 digits


def test_the_example_file_is_the_same_system_as_its_stiffness_matrix(examples):
    given = vibcli.load(str(examples / "beam_three_masses.yaml"))
    K = np.linalg.inv(np.array([[9, 11, 7], [11, 16, 11], [7, 11, 9]], dtype=float))
    assert np.asarray(given.stiffness_matrix) == pytest.approx(K, rel=1e-13)
    omega = vibcli.modes(given).omega_n
    expected = np.sqrt(np.linalg.eigvalsh(K))
    assert omega == pytest.approx(expected, rel=1e-12)


def test_a_small_flexibility_is_inverted_exactly():
    a = [[Fraction(9), Fraction(11), Fraction(7)], [Fraction(11), Fraction(16), Fraction(11)],
         [Fraction(7), Fraction(11), Fraction(9)]]
    K = exact_inverse(a)
    product = [[sum(K[i][k] * a[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    assert product == [[Fraction(int(i == j)) for j in range(3)] for i in range(3)]
    assert stiffness_of_flexibility(a, 3) == K
    assert K[0][0] == Fraction(23, 28)  # cofactor (16·9 − 11²) = 23 over det = 28


def test_a_singular_flexibility_is_refused_naming_its_key():
    with pytest.raises(vibcli.ModelError, match="must be positive definite") as caught:
        stiffness_of_flexibility([[1.0, 1.0], [1.0, 1.0]], 2)
    assert caught.value.key == "flexibility_matrix"
