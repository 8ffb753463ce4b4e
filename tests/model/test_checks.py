"""The validation of matrices: the semi-definiteness test's shortcut (diagonal dominance, by
Gershgorin's theorem) accepts only what the eigenvalue test accepts."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vibcli.errors import ModelError
from vibcli.model import checks


def _by_eigenvalues(a: np.ndarray) -> bool:
    eig = np.linalg.eigvalsh(a)
    return bool(eig[0] >= -1e-10 * max(float(np.abs(eig).max()), 1e-300))


@settings(max_examples=300, deadline=None)
@given(st.integers(1, 8), st.integers(0, 2**32 - 1), st.floats(0.0, 2.0))
def test_semidefinite_agrees_with_the_eigenvalues(n, seed, margin):
    # Symmetric matrices around the diagonally dominant ones (margin 1: just dominant), and beyond.
    rng = np.random.default_rng(seed)
    off = rng.standard_normal((n, n))
    off = (off + off.T) / 2
    np.fill_diagonal(off, 0.0)
    a = off + np.diag(margin * np.abs(off).sum(axis=1) + rng.uniform(-0.1, 0.1, n) * (seed % 3 == 0))
    accepted = True
    try:
        checks.semidefinite(a, "K")
    except ModelError:
        accepted = False
    assert accepted == _by_eigenvalues(a)


@pytest.mark.parametrize("a", [np.zeros((3, 3)), np.diag([0.0, 2.0, 5.0]),
                               np.array([[1.0, -1.0], [-1.0, 1.0]]),  # a free spring: singular, dominant
                               np.array([[2.0, 3.0], [3.0, 5.0]])])  # not dominant, but definite
def test_spring_and_damper_matrices_pass(a):
    checks.semidefinite(a, "K")


def test_a_negative_stiffness_is_refused_with_its_eigenvalue():
    with pytest.raises(ModelError, match="positive semi-definite .*eigenvalue -1"):
        checks.semidefinite(np.array([[1.0, 2.0], [2.0, 1.0]]), "stiffness matrix K", "negative stiffness")
