"""Matrices of many design points at once: stacks (P, n, n) of M and K, as sweeps and tuning use them."""

from __future__ import annotations

import numpy as np

from ..errors import ModelError

__all__ = ["mass_scaled"]


def mass_scaled(M: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(A, Linv): A = L⁻¹KL⁻ᵀ with M = LLᵀ, each (P, n, n)."""
    try:
        L = np.linalg.cholesky(M)
    except np.linalg.LinAlgError:
        raise ModelError("the mass matrix is not positive definite at some point of the sweep") from None
    Linv = np.linalg.inv(L)
    A = Linv @ K @ np.swapaxes(Linv, 1, 2)
    return 0.5 * (A + np.swapaxes(A, 1, 2)), Linv
