"""The exact response to time-domain loads of a system whose damped modes are defective.

When the state matrix A = [[0, I], [−M⁻¹K, −M⁻¹C]] has no well-conditioned eigenvectors (non-
proportional damping at critical: :mod:`vibcli.analysis.first_order` refuses it), the response to
each primitive is computed from matrix exponentials of A augmented with the load's own dynamics
(Van Loan's method): for a piece b·(f + s·u), expm of [[Aτ, Bτ, 0], [0, 0, 1], [0, 0, 0]] gives
e^{Aτ}, ∫e^{A(τ−u)}B du and ∫e^{A(τ−u)}B u/τ du at once (the last times the piece's rise over τ,
s·τ, finite where s is not); for a windowed sine the augmenting block is a rotation.  Exact (no
step-size error), one exponential per distinct step and output offset — O((rows + samples)·n³)
where the rows or the offsets are all different, as the free response of such a system
(:mod:`vibcli.analysis.transient`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model.primitives import PeriodicWave, PiecewiseLinear, WindowedSine

__all__ = ["DenseLoadResponse", "dense_load_response"]


class _Exp:
    """Cached exponentials of the augmented matrices of one input column B (2n,)."""

    def __init__(self, A: np.ndarray, B: np.ndarray) -> None:
        self.A, self.B = A, B
        self.cache: dict[tuple, np.ndarray] = {}

    def _augmented(self, tail: np.ndarray, tau: float) -> np.ndarray:
        import scipy.linalg

        m = self.A.shape[0]
        Z = np.zeros((m + 2, m + 2))
        Z[:m, :m] = self.A
        Z[:m, m] = self.B
        Z[m:, m:] = tail
        return scipy.linalg.expm(Z * tau)

    def ramp(self, tau: float) -> np.ndarray:
        """expm: [:m, :m] = e^{Aτ}, [:m, m] = ∫e^{A(τ−u)}B du and [:m, m+1] = ∫e^{A(τ−u)}B u/τ du,
        the response to a ramp per its rise over τ (s·τ): of [[Aτ, Bτ, 0], [0, 0, 1], [0, 0, 0]] (the
        ramp in u/τ), which neither underflows (τ² of 1e-300 s) nor meets an infinite slope."""
        key = ("ramp", tau)
        if key not in self.cache:
            import scipy.linalg

            m = self.A.shape[0]
            Z = np.zeros((m + 2, m + 2))
            Z[:m, :m] = self.A * tau
            Z[:m, m] = self.B * tau
            Z[m, m + 1] = 1.0
            self.cache[key] = scipy.linalg.expm(Z)
        return self.cache[key]

    def sine(self, omega: float, tau: float) -> np.ndarray:
        """expm with the rotation block: the response to B·(w₁ sin + w₂ cos)(ωu) from w = (w₁, w₂)."""
        key = ("sine", omega, tau)
        if key not in self.cache:
            self.cache[key] = self._augmented(np.array([[0.0, omega], [-omega, 0.0]]), tau)
        return self.cache[key]


def _table_states(ex: _Exp, g: PiecewiseLinear, y0: np.ndarray) -> np.ndarray:
    """The state just after each breakpoint, shape (N, 2n), from y0 just after the first."""
    m = y0.shape[0]
    out = np.empty((len(g.times), m))
    out[0] = y0
    y = y0
    for k, h in enumerate(np.diff(g.times)):
        E = ex.ramp(float(h))
        y = E[:m, :m] @ y + E[:m, m] * g.values[k] + E[:m, m + 1] * g.rises[k] + ex.B * g.impulses[k + 1]
        out[k + 1] = y
    return out


def _table_at(ex: _Exp, g: PiecewiseLinear, states: np.ndarray, t: np.ndarray) -> np.ndarray:
    m = states.shape[1]
    k = np.searchsorted(g.times, t, side="right") - 1
    out = np.zeros((len(t), m))
    for i in np.flatnonzero(k >= 0):
        tau = float(t[i] - g.times[k[i]])
        c, w = g.ramp(k[i:i + 1], np.array([tau]))  # the rise over τ into the piece
        E = ex.ramp(tau)
        out[i] = E[:m, :m] @ states[k[i]] + E[:m, m] * g.values[k[i]] + E[:m, m + 1] * float(c[0] * w[0])
    return out


def _piecewise(ex: _Exp, g: PiecewiseLinear, t: np.ndarray) -> np.ndarray:
    return _table_at(ex, g, _table_states(ex, g, ex.B * g.impulses[0]), t)


def _sine(ex: _Exp, g: WindowedSine, t: np.ndarray) -> np.ndarray:
    m = ex.A.shape[0]
    w = np.array([g.amplitude * math.sin(g.phase), g.amplitude * math.cos(g.phase)])
    width = g.end - g.start
    out = np.zeros((len(t), m))
    at_end = None
    if math.isfinite(width):
        E = ex.sine(g.omega, width)
        at_end = E[:m, m:] @ w
    for i in np.flatnonzero(t >= g.start):
        s = float(t[i] - g.start)
        if at_end is not None and s >= width:
            out[i] = ex.ramp(s - width)[:m, :m] @ at_end
        else:
            out[i] = ex.sine(g.omega, s)[:m, m:] @ w
    return out


def _periodic(ex: _Exp, g: PeriodicWave, t: np.ndarray) -> np.ndarray:
    """After n whole periods y(nT⁻) = Σ_{j<n} Φʲγ (marched period by period), then the period's pieces."""
    m = ex.A.shape[0]
    pieces = g.pieces
    states = _table_states(ex, pieces, ex.B * pieces.impulses[0])
    gamma = _table_at(ex, pieces, states, np.array([pieces.times[-1]]))[0]
    tail = float(g.period - pieces.times[-1])
    last = ex.ramp(tail)
    gamma = (last[:m, :m] @ gamma + last[:m, m] * pieces.values[-1]
             + last[:m, m + 1] * pieces.slopes[-1] * tail)
    phi = ex.ramp(g.period)[:m, :m]
    n = np.floor(np.maximum(t, 0.0) / g.period).astype(int)
    tau = np.maximum(t, 0.0) - n * g.period
    wrap = tau >= g.period
    n, tau = np.where(wrap, n + 1, n), np.where(wrap, tau - g.period, tau)
    ys = [np.zeros(m)]
    for _ in range(int(n.max(initial=0))):
        ys.append(phi @ ys[-1] + gamma)
    rest = _table_at(ex, pieces, states, tau)
    out = np.zeros((len(t), m))
    for i in np.flatnonzero(t >= 0):
        out[i] = ex.ramp(float(tau[i]))[:m, :m] @ ys[n[i]] + rest[i]
    return out


@dataclass(frozen=True, eq=False)
class DenseLoadResponse:
    """The exact response from rest to time-domain loads by augmented matrix exponentials.

    Attributes
    ----------
    A : ndarray, shape (2n, 2n)
        The state matrix, state y = (x, ẋ) in SI units.
    terms : tuple of (vector (n,), primitive)
        f(t) = Σ b·g(t) in N.
    minv, minv_c, minv_k : ndarray, shape (n, n)
        M⁻¹, M⁻¹C, M⁻¹K (ẍ from the equation of motion).
    """

    A: np.ndarray
    terms: tuple
    minv: np.ndarray
    minv_c: np.ndarray
    minv_k: np.ndarray

    def evaluate(self, t: object, derivatives: int = 2) -> tuple[np.ndarray, np.ndarray | None,
                                                                 np.ndarray | None]:
        """x (m), ẋ (m/s), ẍ (m/s²) at times ``t`` (S,), each (S, n), as
        :meth:`vibcli.analysis.loading.LoadResponse.evaluate`."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        n = self.minv.shape[0]
        y = np.zeros((len(t), 2 * n))
        force = np.zeros((len(t), n))
        for vec, g in self.terms:
            ex = _Exp(self.A, np.concatenate([np.zeros(n), self.minv @ vec]))
            kind = _piecewise if isinstance(g, PiecewiseLinear) else _sine if isinstance(g, WindowedSine) \
                else _periodic
            y += kind(ex, g, t)
            force += np.multiply.outer(g.value(t), vec)
        x, v = y[:, :n], y[:, n:]
        a = force @ self.minv.T - v @ self.minv_c.T - x @ self.minv_k.T
        return x, v if derivatives >= 1 else None, a if derivatives >= 2 else None


def dense_load_response(M: np.ndarray, C: np.ndarray, K: np.ndarray, terms: list) -> DenseLoadResponse:
    """The exact response from rest to ``terms`` of M ẍ + C ẋ + K x = f(t), for any M, C, K.

    Parameters
    ----------
    M, C, K : ndarray, shape (n, n)
        SI matrices (M positive definite).
    terms : list of (ndarray (n,), primitive)
        The right-hand side f(t) = Σ b·g(t) in N.
    """
    n = M.shape[0]
    minv = np.linalg.inv(M)
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -minv @ K
    A[n:, n:] = -minv @ C
    return DenseLoadResponse(A, tuple(terms), minv, minv @ C, minv @ K)
