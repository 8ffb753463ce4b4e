"""Test modes against a model's: the modal assurance criterion (MAC) and modes paired by it.

MAC(a, b) = |aᴴb|²/((aᴴa)(bᴴb)) (Allemang & Brown 1982): 1 for proportional shapes, 0 for shapes
orthogonal in the plain (unweighted) inner product.  The test and model modes are paired greedily,
the largest MAC first, each mode at most once (so a test mode pairs with the model mode it resembles
most unless a better pair took it); each pair's frequency difference is (f_test − f_model)/f_model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

__all__ = ["mac", "ModePairs", "pair_modes"]


def mac(a, b) -> np.ndarray:
    """The MAC of each column of ``a`` with each column of ``b``, shape (a's columns, b's columns).

    ``a`` (c, K) and ``b`` (c, m) real or complex, or one vector each; a zero column's MAC is 0.

    >>> mac([[1.0], [1.0]], [[1.0, 1.0], [1.0, -1.0]]).round(12).tolist()
    [[1.0, 0.0]]
    """
    A = np.asarray(a)
    B = np.asarray(b)
    A = A[:, None] if A.ndim == 1 else A
    B = B[:, None] if B.ndim == 1 else B
    if A.shape[0] != B.shape[0]:
        raise ParameterError("shapes", f"{A.shape[0]} components against {B.shape[0]}: MAC compares "
                             "shapes at the same points")
    num = np.abs(A.conj().T @ B) ** 2
    den = np.outer(np.sum(np.abs(A) ** 2, axis=0), np.sum(np.abs(B) ** 2, axis=0))
    return np.where(den > 0, num / np.where(den > 0, den, 1.0), 0.0)


@dataclass(frozen=True, eq=False)
class ModePairs:
    """Test modes paired with model modes.

    Attributes
    ----------
    mac : ndarray, shape (K, m)
        MAC of test mode i (row) with model mode j (column).
    test, model : ndarray of int, shape (P,)
        The pairs' 0-based test and model modes, in the test's order.
    f_test_hz, f_model_hz : ndarray, shape (P,)
    frequency_difference : ndarray, shape (P,)
        (f_test − f_model)/f_model.
    """

    mac: np.ndarray
    test: np.ndarray
    model: np.ndarray
    f_test_hz: np.ndarray
    f_model_hz: np.ndarray
    frequency_difference: np.ndarray


def pair_modes(test_shapes, test_f_hz, model_shapes, model_f_hz) -> ModePairs:
    """The MAC matrix of the test modes against the model's, and the pairs it gives (module docstring).

    Parameters
    ----------
    test_shapes : array_like, shape (c, K)
    test_f_hz : array_like, shape (K,)
    model_shapes : array_like, shape (c, m)
        The model's shapes at the test's points, in the same order.
    model_f_hz : array_like, shape (m,)

    Examples
    --------
    >>> p = pair_modes([[1.0, 1.0], [1.0, -1.0]], [2.1, 0.95], [[1.0, 1.0], [-1.0, 1.0]], [1.0, 2.0])
    >>> p.model.tolist(), p.frequency_difference.round(12).tolist()
    ([1, 0], [0.05, -0.05])
    """
    M = mac(test_shapes, model_shapes)
    ft = np.asarray(test_f_hz, dtype=float)
    fm = np.asarray(model_f_hz, dtype=float)
    pairs: dict[int, int] = {}
    taken: set[int] = set()
    for flat in np.argsort(-M, axis=None, kind="stable"):
        i, j = divmod(int(flat), M.shape[1])
        if i not in pairs and j not in taken:
            pairs[i] = j
            taken.add(j)
    test = np.array(sorted(pairs), dtype=int)
    model = np.array([pairs[i] for i in test], dtype=int)
    with np.errstate(divide="ignore", invalid="ignore"):
        diff = np.where(fm[model] > 0, (ft[test] - fm[model]) / np.where(fm[model] > 0, fm[model], 1.0), 0.0)
    return ModePairs(M, test, model, ft[test], fm[model], diff)
