"""Exact linear algebra on the values a system was given: the nullity of K, exact Rayleigh–Ritz.

Whether K has a null space (rigid-body modes) cannot be decided in floating point: an eigenvalue
of 1e-3 next to one of 1e13 is below the rounding level of the largest.  A double is an exact
binary fraction, so the question has an exact answer for the matrix as given:

* :func:`exact_nullity` — dim ker K, from the rank of K modulo two primes near 2³¹ (exact integer
  arithmetic on the exact values, O(n³) vectorized; the rank modulo p never exceeds the rational
  rank and equals it unless p divides every maximal non-zero minor — for two random-looking primes
  of this size, a chance far below 1e-12).
* :func:`rayleigh_ritz_exact` — eigenvalues of K φ = λ M φ in a given subspace with the projected
  matrices formed exactly (``fractions.Fraction``), so an eigenvalue far below the rounding level
  of ‖K‖ comes out as accurately as the subspace allows.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

import numpy as np

__all__ = ["EXACT_RANK_MAX", "exact_nullity", "rayleigh_ritz_exact", "exact_residuals", "exact_solve",
           "exact_inverse"]

#: Largest n for which :func:`exact_nullity` runs (O(n³) integer work: ~0.6 s at 500).
EXACT_RANK_MAX = 500
_PRIMES = (2_147_483_629, 2_147_483_587)  # primes below 2³¹: products of residues fit in int64


def _residues_of_floats(a: np.ndarray, p: int) -> np.ndarray:
    """Each row of a float matrix scaled by a power of two to integers, modulo p (int64).

    A double is mant·2^e with |mant| < 2⁵³; scaling row i by 2^(−min e in row i) keeps the rank.
    """
    mant, exp = np.frexp(a)
    ints = np.round(mant * 2.0**53).astype(np.int64)  # exact: |mant| < 1, 53-bit mantissas
    exp = exp.astype(np.int64) - 53
    big = np.iinfo(np.int64).max
    low = np.where(ints != 0, exp, big).min(axis=1, keepdims=True)
    low = np.where(low == big, 0, low)
    shift = np.where(ints != 0, exp - low, 0)
    table = np.ones(int(shift.max(initial=0)) + 1, dtype=np.int64)
    for s in range(1, len(table)):
        table[s] = table[s - 1] * 2 % p
    return (ints % p) * table[shift] % p


def _residues_of_fractions(a: Sequence[Sequence[Fraction]], p: int) -> np.ndarray:
    return np.array([[v.numerator % p * pow(v.denominator % p, p - 2, p) % p for v in row] for row in a],
                    dtype=np.int64)


def _rank_mod(a: np.ndarray, p: int) -> int:
    """Rank of an integer matrix (entries in [0, p)) over the field of p elements."""
    a = a.copy()
    rows, cols = a.shape
    rank = 0
    for col in range(cols):
        if rank == rows:
            break
        nz = np.flatnonzero(a[rank:, col])
        if nz.size == 0:
            continue
        pivot = rank + int(nz[0])
        if pivot != rank:
            a[[rank, pivot]] = a[[pivot, rank]]
        inv = pow(int(a[rank, col]), p - 2, p)
        a[rank, col:] = a[rank, col:] * inv % p
        below = a[rank + 1:, col].copy()
        hit = np.flatnonzero(below)
        if hit.size:
            idx = rank + 1 + hit
            a[idx, col:] = (a[idx, col:] - below[hit, None] * a[rank, col:]) % p
        rank += 1
    return rank


def exact_nullity(matrix: np.ndarray | Sequence[Sequence[Fraction]]) -> int:
    """dim ker A of a square matrix, exactly, for the values as given (floats or Fractions).

    Parameters
    ----------
    matrix : ndarray of float, shape (n, n), or (n, n) nested sequence of Fraction
        n ≤ ``EXACT_RANK_MAX``.
    """
    n = len(matrix)
    if n > EXACT_RANK_MAX:
        raise ValueError(f"exact_nullity is limited to {EXACT_RANK_MAX} rows, got {n}")
    rank = 0
    for p in _PRIMES:
        residues = _residues_of_floats(matrix, p) if isinstance(matrix, np.ndarray) else \
            _residues_of_fractions(matrix, p)
        rank = max(rank, _rank_mod(residues, p))  # rank mod p ≤ rank over ℚ: the larger is right
    return n - rank


def _as_fractions(a: np.ndarray | Sequence[Sequence[Fraction]]) -> list[list[Fraction]]:
    if isinstance(a, np.ndarray):
        return [[Fraction(float(v)) for v in row] for row in a]
    return [list(row) for row in a]


def _products(a: list[list[Fraction]], vecs: list[list[Fraction]]) -> list[list[Fraction]]:
    """A·v for each v (exact)."""
    return [[sum((x * y for x, y in zip(row, v) if x and y), Fraction(0)) for row in a] for v in vecs]


def _dot(u: list[Fraction], v: list[Fraction]) -> Fraction:
    return sum((x * y for x, y in zip(u, v) if x and y), Fraction(0))


def rayleigh_ritz_exact(K: np.ndarray | Sequence[Sequence[Fraction]],
                        M: np.ndarray | Sequence[Sequence[Fraction]],
                        basis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ritz values and vectors of K φ = λ M φ in span(basis), the projections formed exactly.

    Parameters
    ----------
    K, M : (n, n) float arrays or nested sequences of Fraction (the exact input)
    basis : ndarray, shape (n, m)
        Float columns spanning the subspace (e.g. eigh's eigenvectors of a cluster).

    Returns
    -------
    lam : ndarray, shape (m,), ascending
    vectors : ndarray, shape (n, m), M-orthonormal to double precision
    """
    Kf, Mf = _as_fractions(K), _as_fractions(M)
    cols = [[Fraction(float(v)) for v in basis[:, j]] for j in range(basis.shape[1])]
    k_cols, m_cols = _products(Kf, cols), _products(Mf, cols)
    m = len(cols)
    Kp = np.array([[float(_dot(cols[i], k_cols[j])) for j in range(m)] for i in range(m)])
    Mp = np.array([[float(_dot(cols[i], m_cols[j])) for j in range(m)] for i in range(m)])
    Kp, Mp = (Kp + Kp.T) / 2, (Mp + Mp.T) / 2
    L = np.linalg.cholesky(Mp)
    Linv = np.linalg.inv(L)
    lam, w = np.linalg.eigh(Linv @ Kp @ Linv.T)
    return lam, basis @ (Linv.T @ w)


def exact_residuals(K: np.ndarray | Sequence[Sequence[Fraction]],
                    M: np.ndarray | Sequence[Sequence[Fraction]],
                    lam: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """K φⱼ − λⱼ M φⱼ per column, formed exactly and rounded once, shape (n, m)."""
    Kf, Mf = _as_fractions(K), _as_fractions(M)
    cols = [[Fraction(float(v)) for v in vectors[:, j]] for j in range(vectors.shape[1])]
    k_cols, m_cols = _products(Kf, cols), _products(Mf, cols)
    out = np.empty(vectors.shape)
    for j, (kc, mc) in enumerate(zip(k_cols, m_cols)):
        lj = Fraction(float(lam[j]))
        out[:, j] = [float(a - lj * b) for a, b in zip(kc, mc)]
    return out


def exact_solve(a: Sequence[Sequence[Fraction]], b: Sequence[float] | np.ndarray) -> list[Fraction]:
    """x with a·x = b exactly (Gauss–Jordan on Fractions; b's doubles taken exactly), for a system
    singular to double precision but not in fact (a spring of 1e-154 N/m beside one of 1 N/m).

    Raises
    ------
    ZeroDivisionError
        ``a`` is singular.
    """
    aug = [[Fraction(v) for v in row] + [Fraction(float(bi))] for row, bi in zip(a, b)]
    return [row[-1] for row in _gauss_jordan(aug, len(a))]


def exact_inverse(a: Sequence[Sequence[Fraction | float]]) -> list[list[Fraction]]:
    """a⁻¹ exactly (Gauss–Jordan on Fractions, each double taken exactly): the stiffness matrix of
    the flexibility (influence-coefficient) matrix a system was given.

    >>> exact_inverse([[Fraction(2), Fraction(1)], [Fraction(1), Fraction(1)]])
    [[Fraction(1, 1), Fraction(-1, 1)], [Fraction(-1, 1), Fraction(2, 1)]]

    Raises
    ------
    ZeroDivisionError
        ``a`` is singular.
    """
    n = len(a)
    aug = [[Fraction(v) for v in row] + [Fraction(int(i == j)) for j in range(n)] for i, row in enumerate(a)]
    return [row[n:] for row in _gauss_jordan(aug, n)]


def _gauss_jordan(aug: list[list[Fraction]], n: int) -> list[list[Fraction]]:
    """Reduce the augmented rows [a | b] in place to [I | a⁻¹b] (partial pivoting by magnitude;
    ZeroDivisionError when ``a`` (n × n) is singular)."""
    for col in range(n):
        pivot = max(range(col, n), key=lambda r: abs(aug[r][col]))
        if aug[pivot][col] == 0:
            raise ZeroDivisionError("singular matrix")
        aug[col], aug[pivot] = aug[pivot], aug[col]
        p = aug[col][col]
        aug[col] = [v / p for v in aug[col]]
        for r in range(n):
            if r != col and aug[r][col] != 0:
                f = aug[r][col]
                aug[r] = [v - f * w for v, w in zip(aug[r], aug[col])]
    return aug
