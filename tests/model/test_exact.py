"""Exact linear algebra on the values as given: the nullity of K against sympy's exact rank.

(Reliability round two, issue 17: real modes reported as rigid.)
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from vibcli.model.exact import exact_nullity


def _rank_sympy(rows):
    import sympy

    return sympy.Matrix(rows).rank()


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 7), st.integers(0, 6), st.integers(0, 2**32 - 1))
def test_exact_nullity_matches_sympy_on_integer_matrices(n, deficit, seed):
    rng = np.random.default_rng(seed)
    rank = max(n - deficit, 0)
    B = rng.integers(-9, 10, size=(n, rank)) * rng.choice([1, 10**5, 3], size=(1, rank))
    A = (B @ B.T).astype(float)
    assert np.all(np.abs(A) < 2**53)  # the doubles hold the integers exactly
    assert exact_nullity(A) == n - _rank_sympy(A.astype(np.int64).tolist())


def test_exact_nullity_sees_binary_rounding():
    # 0.3 - 0.1 - 0.2 is not 0 in binary: as given in doubles the matrix is regular; as decimals
    # (Fractions) it is singular.
    from fractions import Fraction as F

    rows = [["0.3", "-0.1", "-0.2"], ["-0.1", "0.1", "0"], ["-0.2", "0", "0.2"]]
    assert exact_nullity([[F(v) for v in r] for r in rows]) == 1
    assert exact_nullity(np.array([[float(v) for v in r] for r in rows])) == 0
