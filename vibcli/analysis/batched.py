"""Matrices of many design points at once: stacks (P, n, n) of M and K, as sweeps and tuning use them."""

from __future__ import annotations

import numpy as np

from ..errors import ModelError, ParameterError

__all__ = ["mass_scaled", "beyond_range"]


def beyond_range() -> ParameterError:
    """The refusal of a range at some of whose values ω² (a stiffness over a mass) is beyond double range."""
    return ParameterError("vary", "ω² (a stiffness over a mass) is beyond double range at some values of the "
                          "range: narrow it")


def mass_scaled(M: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(A, Linv): A = L⁻¹KL⁻ᵀ with M = LLᵀ, each (P, n, n)."""
    try:
        L = np.linalg.cholesky(M)
    except np.linalg.LinAlgError:
        raise ModelError("the mass matrix is not positive definite at some point of the sweep") from None
    Linv = np.linalg.inv(L)
    with np.errstate(over="ignore", invalid="ignore"):
        A = Linv @ K @ np.swapaxes(Linv, 1, 2)
        A = 0.5 * A + 0.5 * np.swapaxes(A, 1, 2)
    if not np.isfinite(A).all():  # a stiffness of 1e308 on a mass of 1: ω² is beyond double range
        raise beyond_range()
    return A, Linv
