"""The MAC and the pairing of test modes with a model's (analysis/mac.py): a model against itself is the
identity (equal masses: its shapes orthogonal), against a 2-DOF network's modes worked by hand the
closed-form values, the pairs follow the largest MAC even when the frequencies are out of order."""

from __future__ import annotations

import numpy as np
import pytest

import vibcli
from vibcli.analysis.mac import mac, pair_modes
from vibcli.errors import ParameterError

CHAIN = """masses: {m1: 2, m2: 2, m3: 2}
springs: {k1: {between: [ground, m1], k: 500}, k2: {between: [m1, m2], k: 500},
          k3: {between: [m2, m3], k: 500}}
"""


def test_a_model_against_itself_is_the_identity():
    modes = vibcli.modes(vibcli.loads(CHAIN))
    M = mac(modes.mode_shapes, modes.mode_shapes)
    np.testing.assert_allclose(M, np.eye(3), atol=1e-12)
    pairs = pair_modes(modes.mode_shapes, modes.f_hz, modes.mode_shapes, modes.f_hz)
    assert pairs.model.tolist() == [0, 1, 2]
    np.testing.assert_allclose(pairs.frequency_difference, 0.0, atol=1e-15)


def test_against_a_two_dof_network_by_hand():
    """ground –k– m –k– m: ω² = (3 ∓ √5)k/(2m), shapes (1, φ) and (1, 1 − φ), φ the golden ratio.  A test
    shape (1, 1) has MAC (1 + φ)²/(2(1 + φ²)) with the first and (2 − φ)²/(2(1 + (1 − φ)²)) with the
    second; (1, −1) the reverse pair of values (the shapes are orthogonal, so the two MACs sum to 1)."""
    phi = (1 + 5**0.5) / 2
    modes = vibcli.modes(vibcli.loads("masses: {m1: 1, m2: 1}\nsprings: {k1: {between: [ground, m1], "
                                      "k: 1000}, k2: {between: [m1, m2], k: 1000}}\n"))
    np.testing.assert_allclose(modes.omega_n**2, np.array([3 - 5**0.5, 3 + 5**0.5]) / 2 * 1000, rtol=1e-12)
    test = np.array([[1.0, 1.0], [1.0, -1.0]])  # columns: (1, 1), (1, −1)
    first = (1 + phi) ** 2 / (2 * (1 + phi**2))
    second = (2 - phi) ** 2 / (2 * (1 + (1 - phi) ** 2))
    assert first + second == pytest.approx(1.0, rel=1e-12)
    np.testing.assert_allclose(mac(test, modes.mode_shapes), [[first, second], [second, first]], rtol=1e-12)
    pairs = pair_modes(test, [3.2, 8.0], modes.mode_shapes, modes.f_hz)
    assert pairs.model.tolist() == [0, 1]
    np.testing.assert_allclose(pairs.frequency_difference, np.array([3.2, 8.0]) / modes.f_hz - 1, rtol=1e-12)


def test_pairs_follow_the_mac_not_the_order():
    """Two test modes found in the other order than the model's: each pairs with the shape it matches; a
    third test mode pairs with nothing when the model has two."""
    model = np.array([[1.0, 1.0], [1.0, -1.0]])
    test = np.array([[1.0, 0.98, 0.7], [-1.0, 1.02, 0.1]])
    pairs = pair_modes(test, [5.0, 2.0, 9.0], model, [2.1, 4.9])
    assert pairs.test.tolist() == [0, 1] and pairs.model.tolist() == [1, 0]
    np.testing.assert_allclose(pairs.frequency_difference, [5.0 / 4.9 - 1, 2.0 / 2.1 - 1], rtol=1e-12)


def test_complex_shapes_and_a_zero_shape():
    """The MAC of complex shapes is |aᴴb|²/((aᴴa)(bᴴb)): a shape times e^{iθ} has MAC 1; a zero column 0."""
    a = np.array([1.0, 2.0, -0.5])
    assert mac(a * np.exp(0.7j), a)[0, 0] == pytest.approx(1.0, rel=1e-12)
    assert mac(np.zeros(3), a)[0, 0] == 0.0
    with pytest.raises(ParameterError, match="same points"):
        mac(np.ones(2), np.ones(3))
