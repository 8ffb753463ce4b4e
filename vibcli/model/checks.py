"""The one validation of matrices, vectors and numbers given to vibcli (files and the Python API).

Every function raises :class:`~vibcli.errors.ModelError` (a ``VibError``) whose message starts
with what the value is (``"damping matrix C"``; empty where ``key``, the input's key path, says
it) and which carries ``key`` when the value came from a file.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ModelError

if TYPE_CHECKING:
    from .system import System

__all__ = ["symmetric", "positive_definite", "semidefinite", "vector", "nonnegative", "frequencies",
           "times", "dense_size", "MAX_DENSE_DOF", "scale", "ratio", "finite_number",
           "positive_number"]

_TINY = np.finfo(float).tiny
#: Largest system a dense solve per frequency takes (M, K, C and a factorization: 0.3 GB at 3000 DOFs).
MAX_DENSE_DOF = 3000


def dense_size(system: System, what: str) -> None:
    """Refuse, before any matrix is formed, a system of more than :data:`MAX_DENSE_DOF` DOFs for
    ``what`` (a computation on dense n×n matrices, such as "the frequency response")."""
    n = int(system.n)
    if n > MAX_DENSE_DOF:
        raise ModelError(f"{what} solves dense {n:,}×{n:,} matrices; at most {MAX_DENSE_DOF:,} DOFs "
                         "(vib modes --count K gives the lowest modes of a large system)")


def _subject(name: str) -> str:
    return f"{name} " if name else ""


def symmetric(a: object, name: str = "", n: int | None = None, key: str | None = None,
              match: str = "to match dofs") -> np.ndarray:
    """A symmetric n×n float matrix (symmetrized to rounding) from nested rows or an array.

    Refused: not a matrix of real numbers, ragged rows, not square (or not n×n), empty,
    non-finite entries, asymmetry beyond 1e-12 of the largest entry.
    """
    what = _subject(name)
    if isinstance(a, Sequence) and not isinstance(a, (str, bytes)):
        rows = list(a)
        if not all(isinstance(r, Sequence) and not isinstance(r, (str, bytes)) for r in rows):
            raise ModelError(f"{what}must be a list of rows (a list of lists)", key)
        lengths = sorted({len(r) for r in rows})
        size = n if n is not None else len(rows)
        if len(rows) != size or lengths != [size]:
            shape = f"{len(rows)} rows of lengths {lengths}"
            raise ModelError(f"{what}must be {size}×{size} {match}, got {shape}", key)
    try:
        arr = np.array(a, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ModelError(f"{what}must be a matrix of real numbers", key) from None
    if arr.ndim != 2 or arr.shape[0] != arr.shape[1] or arr.shape[0] == 0:
        raise ModelError(f"{what}must be a non-empty square matrix, got shape {arr.shape}", key)
    if n is not None and arr.shape[0] != n:
        raise ModelError(f"{what}must be {n}×{n} {match}, got {arr.shape[0]}×{arr.shape[1]}", key)
    if not np.isfinite(arr).all():
        raise ModelError(f"{what}has non-finite entries" if name else "entries must be finite", key)
    asym = np.abs(arr - arr.T)
    if asym.max() > 1e-12 * np.abs(arr).max():
        r, c = np.unravel_index(int(np.argmax(asym)), arr.shape)
        raise ModelError(f"{what}must be symmetric: entry [{r}][{c}] = {arr[r, c]:g} "
                         f"but [{c}][{r}] = {arr[c, r]:g}", key)
    return arr / 2 + arr.T / 2  # halves first: (1e308 + 1e308)/2 is inf


def positive_definite(a: np.ndarray, name: str = "", key: str | None = None) -> np.ndarray:
    """The Cholesky factor L of a symmetric positive definite matrix (M = L Lᵀ)."""
    try:
        return np.linalg.cholesky(a)
    except np.linalg.LinAlgError:
        raise ModelError(f"{_subject(name)}must be positive definite", key) from None


def semidefinite(a: np.ndarray, name: str = "", what: str = "", key: str | None = None) -> None:
    """Refuse a symmetric matrix with a negative eigenvalue beyond 1e-10 of the largest.

    A matrix whose every row has aᵢᵢ ≥ Σⱼ≠ᵢ |aᵢⱼ| (to 1e-12 of the largest aᵢᵢ) passes without an
    eigen-solve: by Gershgorin's theorem its eigenvalues are ≥ −1e-12·max aᵢᵢ ≥ −1e-12·max|λ| (a
    spring network's K, dampers' C, any diagonal matrix ≥ 0).
    """
    d = np.diag(a)
    if (d >= 0).all() and (2 * d - np.abs(a).sum(axis=1) >= -1e-12 * float(d.max(initial=0.0))).all():
        return
    eig = np.linalg.eigvalsh(a)
    if eig[0] < -1e-10 * max(float(np.abs(eig).max()), _TINY):
        tail = f": {what}" if what else ""
        raise ModelError(f"{_subject(name)}must be positive semi-definite "
                         f"(it has eigenvalue {eig[0]:.6g}){tail}", key)


def vector(v: object, n: int, name: str, *, complex_ok: bool = False) -> np.ndarray:
    """A finite vector of shape (n,) (a scalar is broadcast)."""
    try:
        arr = np.array(v, dtype=complex if complex_ok else float)
    except (TypeError, ValueError):
        kind = "complex" if complex_ok else "real"
        raise ModelError(f"{name} must be a vector of {kind} numbers") from None
    if arr.ndim == 0:
        arr = np.full(n, arr[()])
    if arr.shape != (n,):
        raise ModelError(f"{name} must have shape ({n},), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise ModelError(f"{name} has non-finite entries")
    return arr


def nonnegative(value: object, name: str) -> float:
    """A finite number ≥ 0."""
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ModelError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v) or v < 0:
        raise ModelError(f"{name} must be a finite number ≥ 0, got {v:g}")
    return v


def frequencies(omega: object, name: str = "ω") -> np.ndarray:
    """A non-empty 1-D array of finite frequencies ≥ 0 (rad/s)."""
    try:
        w = np.atleast_1d(np.array(omega, dtype=float))
    except (TypeError, ValueError):
        raise ModelError(f"the frequencies {name} must be real numbers in rad/s") from None
    if w.ndim != 1 or w.size == 0:
        raise ModelError(f"the frequencies {name} must be a non-empty 1-D array, got shape {w.shape}")
    if not np.isfinite(w).all():
        raise ModelError(f"the frequencies {name} must be finite")
    if (w < 0).any():
        raise ModelError(f"the frequencies {name} must be ≥ 0 rad/s, got {float(w.min()):g}")
    return w


def times(t: object) -> np.ndarray:
    """A 1-D array of finite times (s)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if t.ndim != 1:
        raise ModelError(f"times must be a 1-D array, got shape {t.shape}")
    if not np.isfinite(t).all():
        raise ModelError("times must be finite")
    return t


def finite_number(value: float, key: str, what: str) -> None:
    """Refuse a non-finite parameter ``what`` of the element or load at ``key``."""
    if not math.isfinite(value):
        raise ModelError(f"{what} must be finite, got {value}", key)


def positive_number(value: float, key: str, what: str) -> None:
    """Refuse a parameter ``what`` at ``key`` that is not a positive finite number."""
    finite_number(value, key, what)
    if not value > 0:
        raise ModelError(f"{what} must be positive, got {value:g}", key)


def ratio(k: float, m: float, key: str | None, what: str, units: tuple[str, str] = ("", "")) -> None:
    """Refuse a stiffness-to-mass ratio (an ω²) outside the range of double precision.

    Such a ratio makes ω₀ or a natural frequency ∞ or 0: m = 1e-310 kg (a subnormal) on k = 1 N/m,
    or k = 1e300 N/m on m = 1e-300 kg; springs whose sum is beyond range (1e308 each) say so.
    ``units``: the unit texts of k and m (" N/m", " kg").
    """
    quotient = k / m if m > 0 else math.inf
    if not np.finfo(float).tiny <= quotient < math.inf:
        if not math.isfinite(k):
            raise ModelError(f"{what}: the stiffnesses add up beyond double precision; rescale the units",
                             key)
        way = "overflows" if quotient > 1 else "underflows"
        raise ModelError(f"{what} = ({k:g}{units[0]})/({m:g}{units[1]}) {way} double precision; "
                         "rescale the units", key)


def scale(M: np.ndarray, K: np.ndarray, dofs: Sequence[str], key: str) -> None:
    """Refuse, before any eigensolver sees them, a DOF whose Σⱼ|Kᵢⱼ| / Mᵢᵢ (a bound of its ω²) is
    outside the range of double precision.

    Such a ratio makes the mass-scaled K overflow or a natural frequency ∞ or 0: a mass of 5e-324
    kg (a subnormal) on a bearing, or k = 1e300 N/m on m = 1e-300 kg; stiffnesses whose sum is
    beyond range say so.  ``key``: ``"bodies"`` (the body of the DOF is named) or
    ``"stiffness_matrix"`` (its row).
    """
    rows = np.abs(K).sum(axis=1)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        ratio = rows / np.diag(M)
    bad = (rows > 0) & ~((ratio >= _TINY) & (ratio < np.inf))
    if not bad.any():
        return
    i = int(np.argmax(bad))
    name = f"K[{dofs[i]}]" if key == "bodies" else f"K[{i}][j]"
    where = f"bodies.{dofs[i].rpartition('.')[0]}" if key == "bodies" else f"stiffness_matrix.{i}"
    mass = f"M[{dofs[i]}]" if key == "bodies" else f"M[{i}][{i}]"
    how = "overflows" if ratio[i] > 1 else "underflows"
    if not np.isfinite(rows[i]):
        raise ModelError(f"Σ|{name}|: the stiffnesses add up beyond double precision; rescale the units",
                         where)
    raise ModelError(f"Σ|{name}| / {mass} = ({rows[i]:g})/({M[i, i]:g}) {how} double precision; rescale the "
                     "units", where)
