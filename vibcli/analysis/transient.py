"""The exact damped free response of M ẍ + C ẋ + K x = 0: closed forms, eigen-expansion or expm.

Conventions (see :mod:`vibcli.analysis.damped` for the modes): the free response is
y(t) − y(0) = Re V (e^{Λt} − 1) V⁻¹ y(0) in the (mass-scaled) state space, with the free
rigid-body motion split off exactly (x₀ + v₀t), so x(0), ẋ(0) come out exactly; proportional
damping uses the per-mode single-DOF closed forms.  When the eigenvector matrix is
ill-conditioned (cond V > ``COND_LIMIT``), each sample is computed as expm(A t) y(0) instead.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ..errors import VibError
from ..model import checks
from .damped import (
    COND_LIMIT,
    CRITICALLY_DAMPED,
    RIGID,
    UNDERDAMPED,
    Core,
    DampedModes,
    ProportionalBasis,
    StateSpaceBasis,
    analyze,
    make_core,
)
from .free import TimeResponse, fold_phase

__all__ = ["ClosedForm", "DampedResponse", "DampedSolution", "damped_free_response", "free_solution"]

_Evaluator = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]  # t → (x, ẋ), each (N, n)
_ROUNDING = 1e-12  # parts below this fraction of the largest are rounding noise


@dataclass(frozen=True, eq=False)
class DampedResponse(TimeResponse):
    """A :class:`~vibcli._response.TimeResponse` that also unpacks as (x, ẋ, ẍ), each (N, n)."""

    if TYPE_CHECKING:  # always computed
        velocity: np.ndarray
        acceleration: np.ndarray

    def __iter__(self) -> Iterator[np.ndarray]:
        return iter((self.displacement, self.velocity, self.acceleration))


@dataclass(frozen=True, eq=False)
class ClosedForm:
    """The free response as a sum of terms, for printing.

        xᵢ(t) = Σⱼ (Aᵢⱼ + Bᵢⱼ t) e^{−σⱼ t} sin(ω_dⱼ t + φᵢⱼ)

    One term per under-damped mode (with non-proportional damping φᵢⱼ differs between DOFs),
    one per real root of an over-damped mode (ω_d = 0, φ = π/2, Aᵢⱼ signed), one
    (Aᵢⱼ + Bᵢⱼt)e^{−σt} term per critically damped mode of a proportionally damped system, and
    one Aᵢⱼ + Bᵢⱼt term (σ = 0) per free rigid-body mode.  Phases are in (−π/2, π/2], the sign
    going to the amplitude.  Bᵢⱼ is 0 except for critically damped and free rigid-body terms.
    With non-proportional damping every complex pair gives one oscillating term and every real
    root one exponential term (exact; a mode within CRITICAL_TOL of critical damping then shows
    large, nearly cancelling amplitudes or a very small ω_d).
    A proportional mode reported as critically damped while |ζ − 1| ≤ CRITICAL_TOL but ζ ≠ 1
    is written with σ = ζωₙ in the critical form: that term deviates from the exact response
    by a relative ~|ζ − 1| (``DampedSolution.evaluate`` stays exact).

    Attributes
    ----------
    mode : ndarray of int, shape (T,)
        The 0-based mode (column of ``DampedModes``) each term belongs to.
    decay_rate : ndarray, shape (T,)
        σⱼ in 1/s (≥ 0).
    omega_d : ndarray, shape (T,)
        ω_dⱼ in rad/s (0 for non-oscillating terms).
    amplitude : ndarray, shape (n, T)
        Aᵢⱼ in m (rad).
    rate_amplitude : ndarray, shape (n, T)
        Bᵢⱼ in m/s (rad/s).
    phase : ndarray, shape (n, T)
        φᵢⱼ in rad, in (−π/2, π/2].
    """

    mode: np.ndarray
    decay_rate: np.ndarray
    omega_d: np.ndarray
    amplitude: np.ndarray
    rate_amplitude: np.ndarray
    phase: np.ndarray

    def displacement(self, t: object) -> np.ndarray:
        """Σ of the terms at times ``t`` (s), shape (N, n): for checking the description."""
        t = checks.times(t)[:, None]
        env = np.exp(-self.decay_rate * t)  # (N, T)
        out = np.zeros((t.shape[0], self.amplitude.shape[0]))
        for i in range(self.amplitude.shape[0]):
            s = np.sin(self.omega_d * t + self.phase[i])
            out[:, i] = ((self.amplitude[i] + self.rate_amplitude[i] * t) * env * s).sum(axis=1)
        return out


def _signed(amplitude: np.ndarray, phase: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Fold phases into (−π/2, π/2], moving the sign into the amplitude."""
    return fold_phase(amplitude, np.mod(phase + np.pi, 2 * np.pi) - np.pi)  # from [−π, π)


def _clean(a: np.ndarray) -> np.ndarray:
    peak = np.abs(a).max() if a.size else 0.0
    return np.where(np.abs(a) <= _ROUNDING * peak, 0.0, a) + 0.0


def _term_arrays(cols: list[tuple]) -> ClosedForm:
    """cols: (mode, sigma, omega_d, A (n,), B (n,), phase (n,)) → ClosedForm."""
    mode = np.array([c[0] for c in cols], dtype=int)
    sigma = np.array([c[1] for c in cols], dtype=float) + 0.0
    wd = np.array([c[2] for c in cols], dtype=float)
    A = _clean(np.column_stack([c[3] for c in cols]))
    B = _clean(np.column_stack([c[4] for c in cols]))
    ph = np.column_stack([c[5] for c in cols])
    oscillating = wd > 0
    ph = np.where(oscillating & (A == 0), 0.0, ph)
    return ClosedForm(mode, sigma, wd, A, B, ph)


def _modal_closed_form(modes: DampedModes, basis: ProportionalBasis, q0: np.ndarray,
                       qd0: np.ndarray) -> ClosedForm:
    n = basis.phi.shape[0]
    zero = np.zeros(n)
    half_pi = np.full(n, np.pi / 2)
    cols: list[tuple] = []
    for j, kind in enumerate(modes.kind):
        phi, s = basis.phi[:, j], basis.sigma[j]
        la, lb = modes.roots[j, 0].real, modes.roots[j, 1].real
        if kind == UNDERDAMPED:
            wd = modes.omega_d[j]
            b = (qd0[j] + s * q0[j]) / wd
            c, psi = math.hypot(q0[j], b), math.atan2(q0[j], b)
            amp, ph = _signed(phi * c, np.full(n, psi))
            cols.append((j, s, wd, amp, zero, ph))
        elif kind == CRITICALLY_DAMPED or (kind == RIGID and s == 0):
            cols.append((j, s, 0.0, phi * q0[j], phi * (qd0[j] + s * q0[j]), half_pi))
        else:  # over-damped, or rigid with a damper: two real roots
            a1 = (qd0[j] - lb * q0[j]) / (la - lb)
            cols.append((j, -la, 0.0, phi * a1, zero, half_pi))
            cols.append((j, -lb, 0.0, phi * (q0[j] - a1), zero, half_pi))
    return _term_arrays(cols)


def _state_closed_form(modes: DampedModes, basis: StateSpaceBasis, a0: np.ndarray, ad0: np.ndarray,
                       z: np.ndarray) -> ClosedForm:
    n = basis.T.shape[0]
    m = basis.S.shape[0]
    zero = np.zeros(n)
    half_pi = np.full(n, np.pi / 2)
    g = basis.T @ (basis.V[:m] / basis.S[:, None] * z)  # (n, 2m) per-eigenvalue displacement
    cols: list[tuple] = []
    for j, term in enumerate(basis.terms):
        if term[0] == "free":
            col = basis.Tf[:, term[1]]
            cols.append((j, 0.0, 0.0, col * a0[term[1]], col * ad0[term[1]], half_pi))
            continue
        _, ka, kb = term
        if basis.lam[ka].imag > 0:
            amp, ph = _signed(2 * np.abs(g[:, ka]), np.angle(g[:, ka]) + np.pi / 2)
            cols.append((j, -basis.lam[ka].real, basis.lam[ka].imag, amp, zero, ph))
        else:
            for k in dict.fromkeys((ka, kb)):
                at_zero = k == ka and modes.roots[j, 0] == 0  # the root 0 of a damped rigid mode
                rate = 0.0 if at_zero else max(-basis.lam[k].real, 0.0)
                cols.append((j, rate, 0.0, g[:, k].real, zero, half_pi))
    return _term_arrays(cols)


def _modal_evaluator(basis: ProportionalBasis, q0: np.ndarray, qd0: np.ndarray, x0: np.ndarray,
                     v0: np.ndarray) -> _Evaluator:
    omega, sigma, phi = basis.omega, basis.sigma, basis.phi
    mu = (sigma - omega) * (sigma + omega)
    under, over = mu < 0, mu > 0
    root = np.sqrt(np.abs(mu))  # ω_d (under) or δ (over)
    safe = np.where(root > 0, root, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        slow = np.where(sigma + root > 0, -(omega**2) / (sigma + root), 0.0)
    b = qd0 + sigma * q0

    def evaluate(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        tt = t[:, None]
        # e^{−σt}·c(t) − 1 and e^{−σt}·s(t), c = cos/1/cosh, s = sin(ω_d t)/ω_d, t, sinh(δt)/δ.
        ec_m1 = np.expm1(-sigma * tt)
        es = tt * np.exp(-sigma * tt)
        if under.any():
            wt = root * tt
            e = np.exp(-sigma * tt)
            half = np.sin(0.5 * wt)
            u_ec_m1 = ec_m1 * np.cos(wt) - 2 * half * half
            u_es = e * np.sin(wt) / safe
            ec_m1 = np.where(under, u_ec_m1, ec_m1)
            es = np.where(under, u_es, es)
        if over.any():
            e1 = np.exp(slow * tt)
            x = np.expm1(-2 * root * tt)
            o_ec_m1 = np.expm1(slow * tt) + e1 * x / 2
            o_es = e1 * (-x) / (2 * safe)
            ec_m1 = np.where(over, o_ec_m1, ec_m1)
            es = np.where(over, o_es, es)
        dq = q0 * ec_m1 + b * es
        dqd = qd0 * ec_m1 - (omega**2 * q0 + sigma * qd0) * es
        return x0 + dq @ phi.T, v0 + dqd @ phi.T

    return evaluate


def _eigen_evaluator(basis: StateSpaceBasis, ad0: np.ndarray, z: np.ndarray, x0: np.ndarray,
                     v0: np.ndarray) -> _Evaluator:
    m = basis.S.shape[0]
    VT = basis.V.T

    def evaluate(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dp = ((np.expm1(np.multiply.outer(t, basis.lam)) * z) @ VT).real  # p(t) − p(0), (N, 2m)
        dw, dwd = dp[:, :m] / basis.S, dp[:, m:]
        x = x0 + dw @ basis.T.T + np.multiply.outer(t, basis.Tf @ ad0)
        return x, v0 + dwd @ basis.T.T

    return evaluate


def _expm_evaluator(core: Core, x0: np.ndarray, v0: np.ndarray) -> _Evaluator:
    import scipy.linalg

    n = core.n
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -core.Khat
    A[n:, n:] = -core.Chat
    L_T = np.linalg.inv(core.Linv.T)  # Lᵀ: z = Lᵀx
    p0 = np.concatenate([L_T @ x0, L_T @ v0])
    back = core.Linv.T
    block = max(1, 2**20 // (4 * n * n))

    def evaluate(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dp = np.empty((t.shape[0], 2 * n))
        for s in range(0, t.shape[0], block):
            E = scipy.linalg.expm(t[s:s + block, None, None] * A)
            dp[s:s + block] = E @ p0 - p0
        return x0 + dp[:, :n] @ back.T, v0 + dp[:, n:] @ back.T

    return evaluate


@dataclass(frozen=True, eq=False)
class DampedSolution:
    """The exact free response of a damped system from one initial state.

    Attributes
    ----------
    modes : DampedModes
    initial_displacement, initial_velocity : ndarray, shape (n,)
        x(0) in m (rad) and ẋ(0) in m/s (rad/s).
    method : str
        ``"modal"`` (proportional damping: a closed form per mode), ``"eigen"`` (state-space
        eigen-expansion) or ``"expm"`` (matrix exponential per sample: defective cases).
    condition : float
        cond₂ of the eigenvector matrix of the (scaled) state matrix; 1.0 for ``"modal"``.
    closed_form : ClosedForm or None
        The response as a sum of terms; None for ``"expm"`` with non-proportional damping
        (a defective mode has no such expansion).
    """

    modes: DampedModes
    initial_displacement: np.ndarray
    initial_velocity: np.ndarray
    method: str
    condition: float
    closed_form: ClosedForm | None
    _evaluator: _Evaluator = field(repr=False)
    _minv_c: np.ndarray = field(repr=False)  # M⁻¹C
    _minv_k: np.ndarray = field(repr=False)  # M⁻¹K

    def evaluate(self, t: object) -> DampedResponse:
        """Displacement, velocity and acceleration at times ``t`` (s), shape (N,).

        Returns a :class:`DampedResponse` (a ``TimeResponse``; ``x, v, a = sol.evaluate(t)``
        also works), each array of shape (N, n); x(0) and ẋ(0) are reproduced exactly, and
        ẍ = −M⁻¹(Cẋ + Kx) from the equation of motion.
        """
        t = checks.times(t)
        x, v = self._evaluator(t)
        return DampedResponse(t, x, v, -(v @ self._minv_c.T + x @ self._minv_k.T))


def free_solution(core: Core, modes: DampedModes, basis: ProportionalBasis | StateSpaceBasis, x0: np.ndarray,
                   v0: np.ndarray, method: str) -> DampedSolution:
    minv = core.Linv.T @ core.Linv
    eom = (minv @ core.C, minv @ core.K)
    if isinstance(basis, ProportionalBasis):
        q0 = basis.phi.T @ (core.M @ x0)
        qd0 = basis.phi.T @ (core.M @ v0)
        closed = _modal_closed_form(modes, basis, q0, qd0)
        if method == "expm":
            return DampedSolution(modes, x0, v0, "expm", 1.0, closed, _expm_evaluator(core, x0, v0), *eom)
        return DampedSolution(modes, x0, v0, "modal", 1.0, closed,
                              _modal_evaluator(basis, q0, qd0, x0, v0), *eom)
    cond = float(np.linalg.cond(basis.V)) if basis.V.size else 1.0
    if method == "expm" or not cond <= COND_LIMIT:
        return DampedSolution(modes, x0, v0, "expm", cond, None, _expm_evaluator(core, x0, v0), *eom)
    mx0, mv0 = core.M @ x0, core.M @ v0
    a0, ad0 = basis.Tf.T @ mx0, basis.Tf.T @ mv0
    w0, wd0 = basis.T.T @ mx0, basis.T.T @ mv0
    z = np.linalg.solve(basis.V, np.concatenate([basis.S * w0, wd0]).astype(complex))
    closed = _state_closed_form(modes, basis, a0, ad0, z)
    return DampedSolution(modes, x0, v0, "eigen", cond, closed, _eigen_evaluator(basis, ad0, z, x0, v0),
                          *eom)


def damped_free_response(M: object, C: object, K: object, x0: object, v0: object,
                         method: str = "auto", rigid: int | None = None) -> DampedSolution:
    """The exact free response of M ẍ + C ẋ + K x = 0 from x(0) = x0, ẋ(0) = v0.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        Mass, damping and stiffness matrices (SI).
    x0, v0 : array_like, shape (n,)
        Initial displacement (m) and velocity (m/s).
    method : {"auto", "expm"}
        ``auto``: per-mode closed forms for proportional damping, else the state-space
        eigen-expansion, or expm when cond(V) > COND_LIMIT.  ``expm`` forces the matrix
        exponential (a cross-check; slower, O(N n³)).
    rigid : int, optional
        The number of rigid-body modes when known (a spring network's free sub-networks);
        by default the exact nullity of K as given.

    Returns
    -------
    DampedSolution
    """
    if method not in ("auto", "expm"):
        raise VibError(f"unknown method '{method}' (valid: auto, expm)")
    core = make_core(M, C, K, rigid)
    x0 = checks.vector(x0, core.n, "x0")
    v0 = checks.vector(v0, core.n, "v0")
    modes, basis = analyze(core)
    return free_solution(core, modes, basis, x0, v0, method)
