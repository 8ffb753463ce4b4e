"""The nonlinear frequency response by harmonic balance: M ẍ + C ẋ + K x = F cos(ωt) e_in + Σ f_nl(x, ẋ).

The periodic response is the truncated Fourier series x(t) = a₀ + Σ_{h=1}^{H} (a_h cos hωt + b_h sin hωt)
(``H`` harmonics, default :data:`HARMONICS` = 5), its coefficients the unknowns: z, shape (2H+1, n),
rows a₀, a₁, b₁, a₂, b₂, … (m).  The balance of each harmonic is R(z, ω) = L(ω) z − F − F_nl(z) = 0, L the
linear part's dynamic stiffness (K − h²ω²M on a_h and b_h, ± hωC between them).  The nonlinear
forces' coefficients F_nl come by alternating frequency–time (AFT): x and ẋ sampled at N equally spaced
instants of one period (N ≥ 4H + 1: :func:`samples_for`, exact for a cubic law), every law's
``force(x, v)`` evaluated there (the :class:`~vibcli.model.protocols.NonlinearForce` protocol, so any law
works), and the samples' FFT taken; the Jacobian ∂F_nl/∂z from the laws' ∂f/∂x and ∂f/∂v sampled at the
same instants (Γ⁺ diag(∂f) Γ, Γ the samples of the basis).  Newton's method uses that analytic Jacobian.

The curve is followed in ω by pseudo-arclength continuation (Keller): a tangent predictor and a corrector
normal to it, so the curve is traced through its folds; the arclength is measured in scaled variables
(ω over the span ω_max − ω_min, z over the largest coefficient met so far) and its step adapted to the
corrector's iterations.  Each fold of ω along the curve is refined (the tangent's ω-component brought to
zero by the secant method): those are the jump frequencies of a slow sweep.

Stability is by Floquet theory on the time-domain monodromy: the variational equation about each
periodic solution, ẏ = A(t) y with A = [[0, I], [M⁻¹(∂f/∂x − K), M⁻¹(∂f/∂v − C)]] (the laws' Jacobians
at the solution), integrated over one period by the fourth-order Magnus method (two Gauss points per
step, a matrix exponential each: exact for the linear part however stiff), the steps at least 8(2H+1)
and h·ω_top ≤ 2; the point is stable when every multiplier μ (the monodromy's eigenvalues) has
log|μ| ≤ :data:`FLOQUET_TOLERANCE`.  The monodromy is computed at every :data:`STABILITY_STRIDE`-th
point, on each side of every fold, and by bisection where two computed points disagree; the points
between two that agree, with no fold between them, take their verdict (an instability entered and left
between two computed points would be missed).  Hill's method (:func:`hill_exponents`: the quadratic
eigenproblem (Δ₂λ² + Δ₁λ + J) q = 0 of a perturbation e^{λt} p(t) with the same H harmonics, the 2n
"central" exponents — eigenvectors weighing most on the constant block, one of each family λ + ikω:
a copy whose real part equals a taken one's to 1e-6 and whose imaginary part is within 0.02ω of a
multiple of ω away is skipped) is given too; its sorting fails at H = 1 (the constant block is then
spurious), which is why the curve's verdicts are Floquet's.

The backbone is the free undamped response's amplitude–frequency (C and the laws' odd-in-time
velocity parts drop out): the even solution x(t) = Σ a_h cos hωt, by continuation in the first harmonic's
amplitude at the mode's largest DOF, from the linear mode at ω_n.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, VibError
from ..model.system import System
from .damped import damping_matrix

__all__ = ["HARMONICS", "STABILITY_STRIDE", "MAX_UNKNOWNS", "Fold", "Backbone", "NonlinearFRF",
           "nonlinear_frf", "samples_for", "periodic_peak", "backbone_curve", "hill_exponents"]

#: The default number of harmonics.
HARMONICS = 5
#: Hill's eigenproblem is solved at every STABILITY_STRIDE-th point (and where stability may change).
STABILITY_STRIDE = 16
#: A point is stable when every Floquet multiplier has log|μ| ≤ this (per period).
FLOQUET_TOLERANCE = 1e-7
#: The most unknowns n(2H+1) a balance takes (its dense Jacobian and Hill matrix are held).
MAX_UNKNOWNS = 2000
#: The most points of a curve.
MAX_POINTS = 100_000
#: The corrector's convergence: the step and the residual, relative.
_TOL = 1e-11
_MAX_ITERATIONS = 12


def samples_for(harmonics: int) -> int:
    """The AFT's samples per period: the power of two ≥ 4H + 1 (at least 16), so the cubic of an
    H-harmonic motion (harmonics up to 3H) aliases onto none of the first H."""
    return max(16, 1 << (4 * harmonics).bit_length())


@dataclass(frozen=True, eq=False)
class Fold:
    """A fold of the curve (a saddle-node: the end of a branch in a slow sweep).

    Attributes
    ----------
    omega : float
        Its frequency (rad/s), refined.
    amplitude, peak : ndarray, shape (n,)
        First-harmonic amplitude and peak |x(t)| of each DOF there (m).
    sweep : str
        ``"up"`` when ω is a local maximum along the curve (a sweep up in frequency ends here),
        ``"down"`` when a minimum.
    jump : str or None
        ``"down"`` or ``"up"``: whether the response falls or rises onto the stable branch at the same
        frequency (compared by the norm of the first-harmonic amplitudes); None when no other stable
        branch is found there in the curve's range.
    """

    omega: float
    amplitude: np.ndarray
    peak: np.ndarray
    sweep: str
    jump: str | None


@dataclass(frozen=True, eq=False)
class Backbone:
    """The backbone curve of one mode: the free undamped periodic response.

    Attributes
    ----------
    mode : int
        The mode (0-based, of the linear part) it starts from.
    omega : ndarray, shape (B,)
        Its frequency (rad/s) at each amplitude.
    amplitude, peak : ndarray, shape (B, n)
        First-harmonic amplitude and peak |x(t)| of each DOF (m).
    """

    mode: int
    omega: np.ndarray
    amplitude: np.ndarray
    peak: np.ndarray


@dataclass(frozen=True, eq=False)
class NonlinearFRF:
    """A harmonic-balance frequency response curve, in the order the continuation traced it.

    Attributes
    ----------
    omega : ndarray, shape (P,)
        Forcing frequency (rad/s) of each point (not monotone through folds).
    coefficients : ndarray, shape (P, 2H+1, n)
        The Fourier coefficients a₀, a₁, b₁, … of each DOF's displacement (m).
    amplitude : ndarray, shape (P, n)
        First-harmonic amplitude √(a₁² + b₁²) (m).
    peak : ndarray, shape (P, n)
        Peak of the periodic response max_t |x(t)| (m).
    stable : ndarray of bool, shape (P,)
        Hill's method's verdict.
    folds : tuple of Fold
        The folds, in the curve's order.
    backbone : Backbone or None
        The backbone of the mode nearest the curve's largest response (None if not asked).
    harmonics, samples : int
        H and the AFT's samples per period.
    input : int
        The DOF the force acts on; ``force``: its amplitude (N), F cos ωt.
    """

    omega: np.ndarray
    coefficients: np.ndarray
    amplitude: np.ndarray
    peak: np.ndarray
    stable: np.ndarray
    folds: tuple[Fold, ...]
    backbone: Backbone | None
    harmonics: int
    samples: int
    input: int
    force: float


class _Balance:
    """The harmonic balance of one system: its matrices, the AFT's bases, R and its Jacobians."""

    def __init__(self, system: System, harmonics: int, samples: int, damped: bool = True) -> None:
        n, H, N = system.n, harmonics, samples
        self.n, self.H, self.N, self.P = n, H, N, 2 * H + 1
        self.M = np.asarray(system.mass_matrix, dtype=float)
        self.K = np.asarray(system.stiffness_matrix, dtype=float)
        C = damping_matrix(system) if (damped and system.is_damped) else None
        self.C = np.zeros((n, n)) if C is None else np.asarray(C, dtype=float)
        self.forces = tuple(system.nonlinear)
        tau = 2 * np.pi * np.arange(N) / N
        basis = np.empty((N, self.P))
        basis[:, 0] = 1.0
        D = np.zeros((self.P, self.P))
        for h in range(1, H + 1):
            basis[:, 2 * h - 1] = np.cos(h * tau)
            basis[:, 2 * h] = np.sin(h * tau)
            D[2 * h - 1, 2 * h] = h   # d/dτ (a cos hτ + b sin hτ) = h b cos hτ − h a sin hτ
            D[2 * h, 2 * h - 1] = -h
        self.basis = basis                     # (N, P): samples of the basis
        self.dbasis = basis @ D                # (N, P): samples of its τ-derivative
        self.project = basis.T * (2.0 / N)     # (P, N): samples → coefficients (exact for N ≥ 2H+1)
        self.project[0] /= 2.0
        self.D = D
        eye = np.eye(self.P)
        self.L0 = np.kron(eye, self.K)
        self.L1 = np.kron(D, self.C)
        self.L2 = np.kron(D @ D, self.M)

    def linear(self, omega: float) -> np.ndarray:
        """L(ω), (Pn, Pn)."""
        return self.L0 + omega * self.L1 + omega**2 * self.L2

    def nonlinear(self, Z: np.ndarray, omega: float, jacobians: bool = True):
        """The nonlinear forces' coefficients (P, n) by AFT; with ``jacobians`` also ∂/∂z (Pn, Pn), the
        harmonics of ∂f/∂v alone B̃ (Pn, Pn), and ∂/∂ω (Pn,).  Each law's blocks are formed on its own
        DOFs (P·k rows) and added at their rows."""
        n, P, N = self.n, self.P, self.N
        X = self.basis @ Z                      # (N, n)
        V = omega * (self.dbasis @ Z)
        samples = np.zeros((N, n))
        Jnl = np.zeros((P * n, P * n)) if jacobians else None
        Jv = np.zeros((P * n, P * n)) if jacobians else None
        dw = np.zeros((P, n)) if jacobians else None
        for law in self.forces:
            idx = list(law.indices)
            if not idx:
                continue
            f, fx, fv = law.force(X[:, idx].T, V[:, idx].T)
            samples[:, idx] += np.asarray(f, dtype=float).T
            if jacobians:
                assert Jnl is not None and Jv is not None and dw is not None
                k = len(idx)
                rows = (np.arange(P)[:, None] * n + np.asarray(idx)[None, :]).reshape(-1)
                at = np.ix_(rows, rows)
                block = np.einsum("pj,ilj,jq->piql", self.project, np.asarray(fx, dtype=float), self.basis)
                fv = np.asarray(fv, dtype=float)
                if np.any(fv):
                    bv = np.einsum("pj,ilj,jq->piql", self.project, fv, self.basis)
                    Jv[at] += bv.reshape(P * k, P * k)
                    block = block + omega * np.einsum("pirl,rq->piql", bv, self.D)   # ∂v/∂z = ω D
                    dw[:, idx] += self.project @ np.einsum("ilj,jl->ji", fv, self.dbasis @ Z[:, idx])
                Jnl[at] += block.reshape(P * k, P * k)
        spectrum = np.fft.rfft(samples, axis=0) / N      # the FFT of the sampled forces
        F = np.empty((P, n))
        F[0] = spectrum[0].real
        F[1::2] = 2 * spectrum[1:self.H + 1].real
        F[2::2] = -2 * spectrum[1:self.H + 1].imag
        if not jacobians:
            return F, None, None, None
        assert dw is not None
        return F, Jnl, Jv, dw.reshape(-1)

    def residual(self, z: np.ndarray, omega: float, load: np.ndarray):
        """R (Pn,), ∂R/∂z (Pn, Pn), ∂R/∂ω (Pn,), B̃ (Pn, Pn) at (z, ω)."""
        Z = z.reshape(self.P, self.n)
        F, Jnl, Jv, dw = self.nonlinear(Z, omega)
        L = self.linear(omega)
        R = L @ z - load - F.reshape(-1)
        Rw = (self.L1 + 2 * omega * self.L2) @ z - dw
        return R, L - Jnl, Rw, Jv

    def hill(self, J: np.ndarray, Jv: np.ndarray, omega: float) -> np.ndarray:
        """The 2n physical Floquet exponents (complex, rad/s) by Hill's method (see the module)."""
        return hill_exponents(J, Jv, omega, self.M, self.C, self.D)

    def monodromy(self, Z: np.ndarray, omega: float) -> np.ndarray:
        """The monodromy matrix Φ(T) (2n, 2n) of the motion about the periodic solution Z (P, n): the
        variational equation ẏ = A(t) y, A = [[0, I], [M⁻¹(∂f/∂x − K), M⁻¹(∂f/∂v − C)]], over one period
        by the fourth-order Magnus integrator (two Gauss points a step, one matrix exponential) in
        :meth:`steps` steps."""
        from scipy.linalg import expm

        n = self.n
        S = self.steps(omega)
        T = 2 * np.pi / omega
        h = T / S
        nodes = (np.arange(S)[:, None] + np.array([0.5 - math.sqrt(3) / 6, 0.5 + math.sqrt(3) / 6])).ravel()
        tau = 2 * np.pi * nodes / S                                  # (2S,)
        basis = np.empty((2 * S, self.P))
        dbasis = np.empty((2 * S, self.P))
        basis[:, 0], dbasis[:, 0] = 1.0, 0.0
        for k in range(1, self.H + 1):
            c, s_ = np.cos(k * tau), np.sin(k * tau)
            basis[:, 2 * k - 1], basis[:, 2 * k] = c, s_
            dbasis[:, 2 * k - 1], dbasis[:, 2 * k] = -k * s_, k * c
        X, V = basis @ Z, omega * (dbasis @ Z)                       # (2S, n)
        stiff = np.broadcast_to(-self.K, (2 * S, n, n)).copy()
        damp = np.broadcast_to(-self.C, (2 * S, n, n)).copy()
        for law in self.forces:
            idx = list(law.indices)
            if not idx:
                continue
            _, fx, fv = law.force(X[:, idx].T, V[:, idx].T)
            at = np.ix_(range(2 * S), idx, idx)
            stiff[at] += np.moveaxis(np.asarray(fx, dtype=float), -1, 0)
            damp[at] += np.moveaxis(np.asarray(fv, dtype=float), -1, 0)
        minv = np.linalg.inv(self.M)
        A = np.zeros((2 * S, 2 * n, 2 * n))
        A[:, :n, n:] = np.eye(n)
        A[:, n:, :n] = minv @ stiff
        A[:, n:, n:] = minv @ damp
        A1, A2 = A[0::2], A[1::2]
        omega_steps = 0.5 * h * (A1 + A2) + (math.sqrt(3) / 12) * h**2 * (A2 @ A1 - A1 @ A2)
        E = expm(omega_steps)
        while len(E) > 1:                                            # Φ = E_{S−1} ⋯ E₁ E₀, pairwise
            odd = E[-1:] if len(E) % 2 else None
            E = E[1::2] @ E[0:len(E) - (len(E) % 2):2]
            if odd is not None:
                E = np.concatenate([E, odd])
        return E[0]

    def steps(self, omega: float) -> int:
        """Magnus steps per period: at least 8(2H+1) and 64, and h·ω_top ≤ 2 (ω_top the linear part's
        fastest frequency; the exponential takes the linear part exactly, the steps resolve only the
        laws' variation: on a 10-DOF chain the exponents agree with 4 times the steps to 1e-8), up to
        2048."""
        if not hasattr(self, "_top"):
            lam = np.linalg.eigvals(np.linalg.solve(self.M, self.K))
            self._top = float(np.sqrt(np.max(np.abs(lam)))) + float(np.max(np.abs(np.linalg.eigvals(
                np.linalg.solve(self.M, self.C)))) if self.n else 0.0)
        T = 2 * np.pi / omega
        return int(min(2048, max(64, 8 * self.P, math.ceil(T * self._top / 2))))

    def floquet(self, Z: np.ndarray, omega: float) -> np.ndarray:
        """The 2n Floquet exponents log(μ)/T (complex, principal logarithm; rad/s) of the monodromy's
        multipliers μ, sorted by real part descending."""
        mu = np.linalg.eigvals(self.monodromy(Z, omega))
        with np.errstate(divide="ignore"):
            exponents = np.log(mu.astype(complex)) * omega / (2 * np.pi)
        return exponents[np.argsort(-exponents.real, kind="stable")]


def hill_exponents(J: np.ndarray, Jv: np.ndarray, omega: float, M: np.ndarray, C: np.ndarray,
                   D: np.ndarray) -> np.ndarray:
    """The 2n physical Floquet exponents of a periodic solution by Hill's method.

    Parameters
    ----------
    J : ndarray, shape (Pn, Pn)
        The balance's Jacobian ∂R/∂z (harmonic-major: P = 2H + 1 blocks of n).
    Jv : ndarray, shape (Pn, Pn)
        The harmonics of the laws' ∂f/∂v (B̃).
    omega : float
        The solution's frequency (rad/s).
    M, C : ndarray, shape (n, n)
        Mass and damping matrices.
    D : ndarray, shape (P, P)
        The τ-derivative on the coefficients.

    Returns
    -------
    ndarray, shape (2n,), complex
        The exponents λ whose eigenvectors weigh most on the constant block, one of each family
        λ + ikω, sorted by Re λ descending.
    """
    n = M.shape[0]
    P = D.shape[0]
    minv = np.kron(np.eye(P), np.linalg.inv(M))
    D1 = 2 * omega * np.kron(D, M) + np.kron(np.eye(P), C) - Jv
    size = P * n
    A = np.zeros((2 * size, 2 * size))
    A[:size, size:] = np.eye(size)
    A[size:, :size] = -minv @ J
    A[size:, size:] = -minv @ D1
    values, vectors = np.linalg.eig(A)
    q = vectors[:size]
    weight = np.sum(np.abs(q[:n]) ** 2, axis=0) / np.maximum(np.sum(np.abs(q) ** 2, axis=0), 1e-300)
    chosen: list[complex] = []
    for j in np.argsort(-weight, kind="stable"):  # the central ones, one of each family λ + ikω
        lam = complex(values[j])
        tol = 1e-6 * (abs(lam) + omega)
        if not any(abs(lam.real - mu.real) <= tol and round((lam.imag - mu.imag) / omega) != 0
                   and abs((lam.imag - mu.imag) / omega - round((lam.imag - mu.imag) / omega)) <= 0.02
                   for mu in chosen):
            chosen.append(lam)
        if len(chosen) == 2 * n:
            break
    exponents = np.array(chosen)
    return exponents[np.argsort(-exponents.real, kind="stable")]


def periodic_peak(coefficients: np.ndarray) -> np.ndarray:
    """max_τ |x(τ)| of Fourier series with coefficients (..., 2H+1, n) (a₀, a₁, b₁, …): sampled on
    16(2H+1) points per period, then refined by Newton's method on x'(τ) = 0 (to ~1e-14); shape (..., n)."""
    c = np.asarray(coefficients, dtype=float)
    P = c.shape[-2]
    H = (P - 1) // 2
    h = np.arange(1, H + 1)
    G = 16 * P
    tau = 2 * np.pi * np.arange(G) / G
    a, b = c[..., 1::2, :], c[..., 2::2, :]                     # (..., H, n)
    cos, sin = np.cos(np.outer(tau, h)), np.sin(np.outer(tau, h))  # (G, H)
    x = c[..., :1, :] + np.einsum("gh,...hn->...gn", cos, a) + np.einsum("gh,...hn->...gn", sin, b)
    best = np.argmax(np.abs(x), axis=-2)                          # (..., n)
    t = tau[best]
    for _ in range(4):
        ht = t[..., None, :] * h[:, None]                         # (..., H, n)
        ch, sh = np.cos(ht), np.sin(ht)
        d1 = np.sum(h[:, None] * (b * ch - a * sh), axis=-2)
        d2 = -np.sum(h[:, None] ** 2 * (a * ch + b * sh), axis=-2)
        step = np.where(np.abs(d2) > 0, d1 / np.where(d2 == 0, 1.0, d2), 0.0)
        t = t - np.clip(step, -np.pi / G, np.pi / G)
    ht = t[..., None, :] * h[:, None]
    refined = np.abs(c[..., 0, :] + np.sum(a * np.cos(ht) + b * np.sin(ht), axis=-2))
    return np.maximum(refined, np.max(np.abs(x), axis=-2))


def _check(system: System, input: int, force: float, omega_min: float, omega_max: float, harmonics: int,
           points: int) -> None:
    if not (isinstance(input, (int, np.integer)) and 0 <= input < system.n):
        raise ParameterError("input", f"must be a DOF index 0…{system.n - 1}, got {input!r}")
    if not (math.isfinite(force) and force > 0):
        raise ParameterError("amplitude", f"must be a positive force (N), got {force!r}")
    if not (math.isfinite(omega_min) and math.isfinite(omega_max) and 0 < omega_min < omega_max):
        raise ParameterError("f-min", f"must be positive and below f-max (got {omega_min / (2 * math.pi):g} "
                             f"and {omega_max / (2 * math.pi):g} Hz)")
    if not (isinstance(harmonics, (int, np.integer)) and 1 <= harmonics <= 50):
        raise ParameterError("harmonics", f"must be an integer 1…50, got {harmonics!r}")
    if not (isinstance(points, (int, np.integer)) and 2 <= points <= MAX_POINTS):
        raise ParameterError("points", f"must be an integer 2…{MAX_POINTS:,}, got {points!r}")
    if system.n * (2 * harmonics + 1) > MAX_UNKNOWNS:
        raise ParameterError("harmonics", f"{system.n} DOFs × {2 * harmonics + 1} coefficients are more "
                             f"than the {MAX_UNKNOWNS:,} unknowns a balance takes: fewer harmonics")
    if any(getattr(load, "support", False) for load in system.loads):
        raise ParameterError("base", "the nonlinear frequency response is for a force: support motion is "
                             "not taken")
    if system.gyroscopic is not None:
        raise ParameterError("spin", "the nonlinear frequency response does not take gyroscopic terms")


class _Continuation:
    """Pseudo-arclength continuation of R(z, ω) = 0 in scaled variables y = (z/zs, ω/ws)."""

    def __init__(self, balance: _Balance, load: np.ndarray, ws: float) -> None:
        self.b, self.load, self.ws = balance, load, ws
        self.zs: float = 1.0

    def scaled(self, z: np.ndarray, omega: float) -> np.ndarray:
        return np.append(z / self.zs, omega / self.ws)

    def physical(self, t: np.ndarray) -> np.ndarray:
        """A scaled direction in physical units (its ω-component's sign kept)."""
        d = t.copy()
        d[:-1] *= self.zs
        d[-1] *= self.ws
        return d

    def from_physical(self, d: np.ndarray) -> np.ndarray:
        """A physical direction as a unit vector in the current scale."""
        t = d.copy()
        t[:-1] /= self.zs
        t[-1] /= self.ws
        return t / np.linalg.norm(t)

    def tangent(self, J: np.ndarray, Rw: np.ndarray, previous: np.ndarray | None) -> np.ndarray:
        """The unit tangent of the curve in scaled variables, along ``previous`` (ω increasing if None)."""
        size = len(Rw)
        A = np.empty((size + 1, size + 1))
        A[:size, :size] = J * self.zs
        A[:size, size] = Rw * self.ws
        A[size] = previous if previous is not None else np.append(np.zeros(size), 1.0)
        rhs = np.zeros(size + 1)
        rhs[size] = 1.0
        t = np.linalg.solve(A, rhs)
        t /= np.linalg.norm(t)
        if previous is not None and t @ previous < 0:
            t = -t
        return t

    def fixed(self, z: np.ndarray, omega: float, load: np.ndarray | None = None):
        """Newton at fixed ω from ``z``: (z, J, Rw, Jv) or None when it does not converge."""
        load = self.load if load is None else load
        scale = max(float(np.linalg.norm(load)), 1e-300)
        for _ in range(4 * _MAX_ITERATIONS):
            R, J, Rw, Jv = self.b.residual(z, omega, load)
            try:
                dz = np.linalg.solve(J, -R)
            except np.linalg.LinAlgError:
                return None
            if not np.isfinite(dz).all():
                return None
            z = z + dz
            if np.linalg.norm(dz) <= _TOL * max(float(np.linalg.norm(z)), 1e-300) and \
                    np.linalg.norm(R) <= 1e3 * _TOL * scale:
                R, J, Rw, Jv = self.b.residual(z, omega, load)
                return z, J, Rw, Jv
        return None

    def correct(self, y_pred: np.ndarray, t: np.ndarray):
        """Newton on R = 0 and t·(y − y_pred) = 0: (y, J, Rw, Jv, iterations) or None."""
        size = len(y_pred) - 1
        y = y_pred.copy()
        scale = max(float(np.linalg.norm(self.load)), 1e-300)
        A = np.empty((size + 1, size + 1))
        rhs = np.empty(size + 1)
        for iteration in range(1, _MAX_ITERATIONS + 1):
            z, omega = y[:size] * self.zs, y[size] * self.ws
            if omega <= 0:
                return None
            R, J, Rw, Jv = self.b.residual(z, omega, self.load)
            A[:size, :size] = J * self.zs
            A[:size, size] = Rw * self.ws
            A[size] = t
            rhs[:size] = -R
            rhs[size] = -t @ (y - y_pred)
            try:
                dy = np.linalg.solve(A, rhs)
            except np.linalg.LinAlgError:
                return None
            if not np.isfinite(dy).all():
                return None
            y = y + dy
            small = np.linalg.norm(R) <= 1e3 * _TOL * max(scale, float(np.linalg.norm(J @ z)))
            if np.linalg.norm(dy) <= _TOL * max(float(np.linalg.norm(y)), 1.0) and small:
                return y, J, Rw, Jv, iteration  # the Jacobians of the last iterate, 1e-11 away
        return None


def _start(cont: _Continuation, omega: float) -> tuple:
    """The first point at ``omega``: Newton from the linear part's response; if that fails, the force
    ramped up from 1/1000 in geometric steps (each solution the next one's guess, the step halved
    where Newton fails)."""
    b = cont.b
    z_lin = np.linalg.solve(b.linear(omega), cont.load)
    found = cont.fixed(z_lin, omega)
    if found is not None:
        return found
    fraction, factor = 1e-3, 2.0
    step = cont.fixed(z_lin * fraction, omega, cont.load * fraction)
    while step is not None and factor > 1.0001:
        target = min(1.0, fraction * factor)
        trial = cont.fixed(step[0] * (target / fraction), omega, cont.load * target)
        if trial is None:
            factor = math.sqrt(factor)
            continue
        step, fraction = trial, target
        if fraction == 1.0:
            return step
    raise VibError(f"the harmonic balance finds no periodic response at {omega / (2 * math.pi):.6g} Hz "
                   "(Newton's method does not converge): a lower force, or more harmonics")


def nonlinear_frf(system: System, input: int, force: float, omega_min: float, omega_max: float, *,
                  harmonics: int = HARMONICS, points: int = 200, backbone: bool = True) -> NonlinearFRF:
    """The periodic response to F cos ωt on one DOF from ``omega_min`` to ``omega_max``, by harmonic
    balance with arclength continuation; its stability (Hill), folds and backbone.

    Parameters
    ----------
    system : System
        Linear or not (its nonlinear laws: ``system.nonlinear``); support motion is not taken.
    input : int
        The DOF (0-based) the force acts on.
    force : float
        Its amplitude F (N, or N·m on a rotation).
    omega_min, omega_max : float
        The range (rad/s), 0 < omega_min < omega_max; the curve starts at one and ends at the other.
    harmonics : int
        H, the harmonics kept (default :data:`HARMONICS`).
    points : int
        The nominal number of points: the arclength step is the curve's estimated length over it
        (the step control takes smaller ones where the corrector needs them, so a curve with a sharp
        resonance has more).
    backbone : bool
        Also the backbone of the mode nearest the largest response.

    Returns
    -------
    NonlinearFRF

    Examples
    --------
    >>> import vibcli
    >>> s = vibcli.loads("masses: {m: 1}\\nsprings: {k: {between: [ground, m], k: 1, cubic: 1}}\\n"
    ...                  "dampers: {c: {between: [ground, m], c: 0.1}}\\n")
    >>> r = nonlinear_frf(s, 0, 0.3, 0.5, 3.0, backbone=False)
    >>> [(round(f.omega, 4), f.sweep, f.jump) for f in r.folds]   # the jumps of sweeps up and down
    [(1.7797, 'up', 'down'), (1.3242, 'down', 'up')]
    """
    force, omega_min, omega_max = float(force), float(omega_min), float(omega_max)
    _check(system, input, force, omega_min, omega_max, harmonics, points)
    H = int(harmonics)
    b = _Balance(system, H, samples_for(H))
    load = np.zeros(b.P * b.n)
    load[1 * b.n + input] = force     # F cos ωt: the a₁ row of the input DOF
    span = omega_max - omega_min
    cont = _Continuation(b, load, span)
    z, J, Rw, Jv = _start(cont, omega_min)
    cont.zs = float(max(float(np.max(np.abs(z))), 1e-300))
    # the curve's length in scaled variables: 1 along ω, about 2 + 2·ln(peak/start) in z at a resonance;
    # estimated from the linear part's response on a coarse grid (a nonlinear peak is lower, not higher)
    grid = np.linspace(omega_min, omega_max, 64)
    linear = [np.max(np.abs(np.linalg.solve(b.linear(w) + 1e-12 * np.eye(len(load)) * np.abs(b.L0).max(),
                                            load))) for w in grid]
    ratio = max(max(linear) / cont.zs, 1.0)
    length = 1.0 + 2.0 * min(math.log(ratio), 12.0) + 1.0
    ds_max = length / (points - 1)
    ds = ds_max
    ds_min = ds_max * 1e-6
    t = cont.tangent(J, Rw, None)
    y = cont.scaled(z, omega_min)
    # every point (physical z, ω), its Jacobians, and its tangent's direction in physical units
    ys, Js, Rws, ts = [np.append(z, omega_min)], [J], [Rw], [cont.physical(t)]
    limit = 20 * points + 1000
    while len(ys) < limit:
        step = cont.correct(y + ds * t, t)
        if step is None or step[0][-1] * cont.ws > omega_max:
            if step is not None and ds > ds_min * 10:  # beyond the end: land on it exactly
                end = cont.fixed(step[0][:-1] * cont.zs, omega_max)
                if end is not None and np.linalg.norm(end[0] / cont.zs - y[:-1]) <= 2 * ds:
                    zE, JE, RwE, _ = end
                    ys.append(np.append(zE, omega_max))
                    Js.append(JE)
                    Rws.append(RwE)
                    ts.append(cont.physical(cont.tangent(JE, RwE, t)))
                    break
            ds /= 2
            if ds < ds_min:
                omega_at = y[-1] * cont.ws
                raise VibError(f"the continuation stops at {omega_at / (2 * math.pi):.6g} Hz (the corrector "
                               "does not converge with the smallest step): a lower force, or more harmonics")
            continue
        y_new, J, Rw, _, iterations = step
        t_new = cont.tangent(J, Rw, t)
        if t_new @ t < 0.9 and ds > ds_min * 10:  # too sharp a turn for one step: a smaller one
            ds /= 2
            continue
        z_new = y_new[:-1] * cont.zs
        omega_new = y_new[-1] * cont.ws
        if omega_new < omega_min and t_new[-1] < 0:
            raise VibError(f"the curve returns below f-min ({omega_min / (2 * math.pi):.6g} Hz) without "
                           "reaching f-max: an isolated branch or a force too large for its start")
        direction = cont.physical(t_new)
        ys.append(np.append(z_new, omega_new))
        Js.append(J)
        Rws.append(Rw)
        ts.append(direction)
        cont.zs = float(max(cont.zs, float(np.max(np.abs(z_new)))))  # the tangent re-expressed in it
        y, t = cont.scaled(z_new, omega_new), cont.from_physical(direction)
        ds = min(ds * 1.5, ds_max) if iterations <= 3 else (ds * 0.6 if iterations > 6 else ds)
    else:
        raise VibError(f"the continuation took more than {limit:,} steps without reaching f-max")
    Y = np.array(ys)
    omega = Y[:, -1]
    coefficients = Y[:, :-1].reshape(len(Y), b.P, b.n)
    # the folds: sign changes of dω/ds along the curve (ts in the scale of their step; the sign is kept)
    tw = np.array([tt[-1] for tt in ts])
    folds_at = [i for i in range(len(tw) - 1) if tw[i] * tw[i + 1] < 0]
    stable = _stability(b, coefficients, omega, folds_at)
    amplitude = np.hypot(coefficients[:, 1], coefficients[:, 2])
    peak = periodic_peak(coefficients)
    folds = tuple(_fold(cont, Y, Js, Rws, ts, i, amplitude, stable, omega) for i in folds_at)
    bb = None
    if backbone:
        i_max = int(np.argmax(np.linalg.norm(amplitude, axis=1)))
        bb = backbone_curve(system, float(omega[i_max]), float(np.max(amplitude)) * 1.1,
                            harmonics=H, near=float(omega[i_max]))
    return NonlinearFRF(omega, coefficients, amplitude, peak, stable, folds, bb, H, b.N, int(input), force)


def _stability(b: _Balance, coefficients: np.ndarray, omega: np.ndarray, folds_at: list[int]) -> np.ndarray:
    """The Floquet verdict at every point: computed at every STABILITY_STRIDE-th, on each side of each
    fold, and by bisection between two evaluated points that disagree; the rest take their neighbours'."""
    count = len(omega)
    known: dict[int, bool] = {}

    def at(i: int) -> bool:
        if i not in known:
            exponents = b.floquet(coefficients[i], float(omega[i]))
            known[i] = bool(np.max(exponents.real) * 2 * np.pi / omega[i] <= FLOQUET_TOLERANCE)
        return known[i]

    marks = set(range(0, count, STABILITY_STRIDE)) | {count - 1}
    for i in folds_at:
        marks |= {i, i + 1}
    marks_sorted = sorted(marks)
    for i in marks_sorted:
        at(i)
    stack = [(lo, hi) for lo, hi in zip(marks_sorted, marks_sorted[1:])]
    while stack:
        lo, hi = stack.pop()
        if hi - lo <= 1 or at(lo) == at(hi):
            continue
        mid = (lo + hi) // 2
        at(mid)
        stack += [(lo, mid), (mid, hi)]
    verdict = np.empty(count, dtype=bool)
    current = known[0]
    for i in range(count):
        current = known.get(i, current)
        verdict[i] = current
    return verdict


def _fold(cont: _Continuation, Y: np.ndarray, Js: list, Rws: list, ts: list, i: int, amplitude: np.ndarray,
          stable: np.ndarray, omega: np.ndarray) -> Fold:
    """The fold between points i and i+1, refined: the arclength s from point i along its tangent
    where the corrected point's tangent has no ω-component (the Illinois variant of regula falsi)."""
    y0 = cont.scaled(Y[i, :-1], float(Y[i, -1]))
    t0 = cont.tangent(Js[i], Rws[i], cont.from_physical(ts[i]))
    s1 = float(np.linalg.norm(cont.scaled(Y[i + 1, :-1], float(Y[i + 1, -1])) - y0))

    def g(s: float):
        if s == 0.0:
            return t0[-1], y0
        step = cont.correct(y0 + s * t0, t0)
        if step is None:
            return None
        y, J, Rw, _, _ = step
        return cont.tangent(J, Rw, t0)[-1], y

    lo, hi = 0.0, s1
    glo, ghi = g(lo), g(hi)
    best = y0
    if glo is not None and ghi is not None and glo[0] * ghi[0] < 0:
        flo, fhi = glo[0], ghi[0]
        best = ghi[1]
        for _ in range(60):
            s = (lo * fhi - hi * flo) / (fhi - flo)
            got = g(s)
            if got is None:
                break
            fs, best = got
            if abs(fs) < 1e-13 or abs(hi - lo) < 1e-14 * s1:
                break
            if fs * fhi < 0:
                lo, flo = hi, fhi
            else:
                flo /= 2
            hi, fhi = s, fs
    z = best[:-1] * cont.zs
    w = float(best[-1] * cont.ws)
    Z = z.reshape(cont.b.P, cont.b.n)
    amp = np.hypot(Z[1], Z[2])
    sweep = "up" if ts[i][-1] > 0 else "down"
    return Fold(w, amp, periodic_peak(Z), sweep, _jump(w, amp, i, amplitude, stable, omega))


def _jump(w: float, amp: np.ndarray, i: int, amplitude: np.ndarray, stable: np.ndarray,
          omega: np.ndarray) -> str | None:
    """Whether a sweep that ends at the fold (ω = w, first-harmonic amplitudes ``amp``) falls or rises:
    the stable segments of the curve away from the fold that cross ω = w, the nearest in amplitude."""
    norm = np.linalg.norm(amplitude, axis=1)
    here = float(np.linalg.norm(amp))
    landing = []
    for j in range(len(omega) - 1):
        if abs(j - i) <= 1 or not (stable[j] and stable[j + 1]):
            continue
        if (omega[j] - w) * (omega[j + 1] - w) <= 0 and omega[j] != omega[j + 1]:
            f = (w - omega[j]) / (omega[j + 1] - omega[j])
            value = norm[j] + f * (norm[j + 1] - norm[j])
            if abs(value - here) > 1e-6 * max(here, 1e-300):
                landing.append(value)
    if not landing:
        return None
    target = min(landing, key=lambda v: abs(v - here))
    return "down" if target < here else "up"


def backbone_curve(system: System, omega_hint: float, amplitude_max: float, *, harmonics: int = HARMONICS,
                   near: float | None = None, count: int = 40) -> Backbone | None:
    """The backbone of the mode of the linear part nearest ``near`` (rad/s; default ``omega_hint``):
    the free undamped even periodic response x(t) = Σ a_h cos hωt (its conservative part: C and the
    laws' odd-in-time velocity parts drop out of the cosine balance), by natural continuation in the
    first-harmonic amplitude A of the mode's largest DOF from A_max/count to ``amplitude_max`` in
    ``count`` equal steps.  None when the linear part has no elastic mode; the curve stops where Newton
    no longer converges (a softening spring near its turning point)."""
    from scipy.linalg import eigh

    H = int(harmonics)
    b = _Balance(system, H, samples_for(H), damped=False)
    values, shapes = eigh(b.K, b.M)
    elastic = [j for j in range(len(values)) if values[j] > 1e-12 * max(abs(values).max(), 1e-300)]
    if not elastic or not (amplitude_max > 0 and math.isfinite(amplitude_max)):
        return None
    target = omega_hint if near is None else near
    mode = min(elastic, key=lambda j: abs(math.sqrt(values[j]) - target))
    phi = shapes[:, mode]
    ref = int(np.argmax(np.abs(phi)))
    phi = phi / phi[ref]
    n, P = b.n, b.P
    cos_rows = [0, *range(1, P, 2)]                                # a₀, a₁, …, a_H
    rows = [p * n + i for p in cos_rows for i in range(n)]
    fixed = 1 * n + ref                                            # a₁ at the reference DOF
    unknown = [r for r in rows if r != fixed]
    zero = np.zeros(P * n)
    omega = math.sqrt(values[mode])
    z = zero.copy()
    omegas: list[float] = []
    coefs: list[np.ndarray] = []
    for A in np.linspace(amplitude_max / count, amplitude_max, count):
        if not coefs:
            z[n:2 * n] = A * phi
        else:
            z = z * (A / z[fixed])                                  # the last shape, scaled
        z[fixed] = A
        ok = False
        for _ in range(4 * _MAX_ITERATIONS):
            R, J, Rw, _ = b.residual(z, omega, zero)
            Jr = np.column_stack([J[np.ix_(rows, unknown)], Rw[rows]])
            try:
                d = np.linalg.solve(Jr, -R[rows])
            except np.linalg.LinAlgError:
                break
            if not np.isfinite(d).all():
                break
            z[unknown] += d[:-1]
            omega += d[-1]
            if omega <= 0:
                break
            if np.linalg.norm(d[:-1]) <= _TOL * np.linalg.norm(z) and abs(d[-1]) <= _TOL * omega:
                ok = True
                break
        if not ok:
            break
        omegas.append(omega)
        coefs.append(z.reshape(P, n).copy())
    if not coefs:
        return None
    C = np.array(coefs)
    return Backbone(mode, np.array(omegas), np.hypot(C[:, 1], C[:, 2]), periodic_peak(C))
