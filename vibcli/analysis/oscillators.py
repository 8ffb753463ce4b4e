"""The exact response of single-DOF oscillators on a base acceleration record, or on a floor of a
model driven by the record.

Each oscillator (natural frequency f, damping ratio ζ < 1) obeys z̈ + 2ζω ż + ω² z = −a_in(t), z
the displacement relative to its support and ÿ = z̈ + a_in = −2ζω ż − ω² z its absolute
acceleration.  Its state is the complex modal coordinate η = ż − λ̄z (λ = −ζω + iω_d):
η̇ = λη − a_in, z = Im η/ω_d, ÿ = Re(w η) with w = −2σ + i(ω² − 2σ²)/ω_d.

What drives it (a :class:`Drive`) is the record a(t) itself (linear between its rows, zero after
the last), or the absolute acceleration of one DOF of a damped model the record drives as base
acceleration: a_in = d·a + Re Σ_p c_p w_p, the model's first-order modal coordinates obeying
ẇ_p = ν_p w_p + g_p a(t) (:mod:`vibcli.analysis.first_order`).  Both are exact for the
piecewise-linear record (no time-step error): over a step h with a linear from a₀ to a₁,

* w ← e^{νh}w + g·h((φ₁ − φ₂)(νh)·a₀ + φ₂(νh)·a₁),
* η ← e^{λh}η − d·h((φ₁ − φ₂)(λh)·a₀ + φ₂(λh)·a₁)
  − Σ_q κ_q (h·E₁·w_q + g_q h²((E₂ − E₃)·a₀ + E₃·a₁)),

the sum over the coordinates and their conjugates (κ = c/2, c̄/2), with the divided differences of
the exponential E₁ = exp[λh, νh], E₂ = exp[λh, νh, 0], E₃ = exp[λh, νh, 0, 0] (the cascade of the
mode and the oscillator; Σ_j h_j(x₀, x₁)/(j + k − 1)! over the complete homogeneous polynomials,
stable however close the two roots are).  Uniform steps run as one recursive filter per coordinate
(``scipy.signal.lfilter``), unequal ones by scaled partial sums; for a record on uniform rows the
oscillator's response is also Smallwood's ramp-invariant filter (D. O. Smallwood, "An improved
recursive formula for calculating shock response spectra", Shock and Vibration Bulletin 51,
1981): with E = e^{−ζωh}, K = ω_d h, C = E cos K, S = E sin K, S' = S/K, absolute acceleration
b = (1 − S', 2(S' − C), E² − S'), a = (1, −2C, E²).

The peaks between these samples are certified by :mod:`vibcli.analysis.peaks`; the free decay of a
lone oscillator after the record is maximised in closed form over all later time: a damped
sinusoid R e^{−σt} cos(ω_d t + θ) peaks at ω_d t + θ = −ψ (mod 2π), tan ψ = σ/ω_d, or at t = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from .first_order import phi_functions

__all__ = ["Oscillator", "oscillator", "Drive", "BASE", "Steps", "steps", "march", "outputs",
           "oscillator_response", "subdivide", "smallwood", "residual_peaks", "uniform_step", "check_record",
           "check_damping", "exp_divided_differences", "SAMPLES_PER_PERIOD", "UNIFORM"]

#: Samples per period of each oscillator on its grid (the certification's starting resolution).
SAMPLES_PER_PERIOD = 64
#: Rows whose steps are all within this fraction of their mean are uniform (Smallwood's filters).
UNIFORM = 1e-9
#: Terms of the divided-difference series (|x| ≤ 1: the last is below 1e-25).
_TERMS = 26
#: Largest growth e^{σΔt} of the scaled partial sums of one block (e^300 stays in double range), and
#: most rows of a block.
_SPAN = 300.0
_BLOCK = 4096


def check_record(t: np.ndarray, a: np.ndarray) -> None:
    if t.ndim != 1 or a.shape != t.shape:
        raise ParameterError("a", "{a} must be one value per time (shape (N,))")
    if len(t) < 2:
        raise ParameterError("t", f"a record needs at least 2 rows, got {len(t)}")
    if not (np.isfinite(t).all() and np.isfinite(a).all()):
        raise ParameterError("a", "the record holds a value that is not finite (NaN or inf)")
    if not (np.diff(t) > 0).all():
        raise ParameterError("t", "the times must increase strictly")


def check_damping(damping: float) -> None:
    if not (math.isfinite(damping) and 0 <= damping < 1):
        raise ParameterError("damping", f"must be a damping ratio 0 ≤ ζ < 1, got {damping:g}")


def uniform_step(t: np.ndarray) -> float | None:
    """The step of rows ``t`` when they are uniform (every step within :data:`UNIFORM` of the
    mean: Smallwood's filters apply), else None."""
    h = np.diff(t)
    mean = float(h.mean())
    return mean if np.abs(h - mean).max() <= UNIFORM * mean else None


@dataclass(frozen=True, eq=False)
class Oscillator:
    """One oscillator: f (Hz), ζ, σ = ζω, ω_d, λ = −σ + iω_d, ω², and the weights that give its
    absolute acceleration Re(acc_weight·η) (m/s²) and relative displacement Re(z_weight·η) (m)."""

    f_hz: float
    damping: float
    sigma: float
    omega_d: float
    lam: complex
    omega2: float
    acc_weight: complex
    z_weight: complex


def oscillator(f_hz: float, damping: float) -> Oscillator:
    """The oscillator of natural frequency ``f_hz`` (Hz, > 0) and damping ratio 0 ≤ ζ < 1."""
    omega = 2 * math.pi * float(f_hz)
    return _oscillator(float(f_hz), float(damping), damping * omega, omega * math.sqrt(1 - damping * damping))


def _oscillator(f_hz: float, damping: float, sigma: float, omega_d: float) -> Oscillator:
    omega2 = sigma * sigma + omega_d * omega_d
    acc_weight = complex(-2 * sigma, (omega2 - 2 * sigma * sigma) / omega_d)
    return Oscillator(f_hz, damping, sigma, omega_d, complex(-sigma, omega_d), omega2, acc_weight,
                      complex(0.0, -1.0 / omega_d))


def _empty() -> np.ndarray:
    return np.zeros(0, dtype=complex)


@dataclass(frozen=True, eq=False)
class Drive:
    """What an oscillator stands on: a_in(t) = direct·a(t) + Re Σ_p coupling_p·w_p(t), the
    coordinates obeying ẇ_p = nu_p·w_p + gain_p·a(t) from rest; a(t) the record.

    Attributes
    ----------
    direct : float
        d (1 for the record itself).
    nu, gain, coupling : ndarray of complex, shape (P,)
        ν_p (1/s, Re ν < 0), g_p (per m/s²), c_p (m/s² per unit coordinate); empty for the record.
    """

    direct: float = 1.0
    nu: np.ndarray = field(default_factory=_empty)
    gain: np.ndarray = field(default_factory=_empty)
    coupling: np.ndarray = field(default_factory=_empty)

    @property
    def size(self) -> int:
        return len(self.nu)

    def acceleration(self, a: np.ndarray, w: np.ndarray | None) -> np.ndarray:
        """a_in at samples: the record's values ``a`` (N,) and the coordinates ``w`` (N, P)."""
        out = self.direct * a
        return out if w is None or not self.size else out + (w @ self.coupling).real


#: The record itself: a_in = a.
BASE = Drive()


def exp_divided_differences(x0: np.ndarray, x1: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(exp[x₀, x₁], exp[x₀, x₁, 0], exp[x₀, x₁, 0, 0]) of complex arrays of one shape.

    For |x| ≤ 1 by the series Σ_j h_j(x₀, x₁)/(j + k − 1)! (h_j = Σ_i x₀^i x₁^{j−i}, the complete
    homogeneous polynomial, by h_j = x₀^j + x₁h_{j−1}: no division, exact however close x₀ and x₁
    are); larger arguments by the matrix exponential of the bidiagonal matrix of the points
    (Opitz), whose first row holds them.
    """
    x0, x1 = np.broadcast_arrays(np.asarray(x0, dtype=complex), np.asarray(x1, dtype=complex))
    big = (np.abs(x0) > 1) | (np.abs(x1) > 1)
    out = [np.zeros(x0.shape, dtype=complex) for _ in range(3)]
    hj = np.ones(x0.shape, dtype=complex)
    power = np.ones(x0.shape, dtype=complex)
    for j in range(_TERMS):
        if j:
            power = power * x0
            hj = power + x1 * hj
        for k in range(3):
            out[k] += hj / math.factorial(j + k + 1)
    if big.any():
        from scipy.linalg import expm

        m = np.zeros((int(big.sum()), 4, 4), dtype=complex)
        m[:, 0, 0], m[:, 1, 1] = x0[big], x1[big]
        m[:, 0, 1] = m[:, 1, 2] = m[:, 2, 3] = 1.0
        e = expm(m)
        for k in range(3):
            out[k][big] = e[:, 0, k + 1]
    return out[0], out[1], out[2]


@dataclass(frozen=True, eq=False)
class Steps:
    """The exact step coefficients of one oscillator on one drive for steps of lengths ``h`` (U,):
    η ← e·η + t_w·w + t_c·w̄ + alpha·a₀ + beta·a₁ and w ← e_w·w + p_w·a₀ + q_w·a₁ (a linear from a₀
    to a₁ over the step).  Shapes (U,) and (U, P)."""

    h: np.ndarray
    e: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    t_w: np.ndarray
    t_c: np.ndarray
    e_w: np.ndarray
    p_w: np.ndarray
    q_w: np.ndarray

    def take(self, index: np.ndarray) -> Steps:
        return Steps(*(getattr(self, name)[index] for name in ("h", "e", "alpha", "beta", "t_w", "t_c", "e_w",
                                                              "p_w", "q_w")))

    def advance(self, eta: np.ndarray, w: np.ndarray, a0: np.ndarray, a1: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray]:
        """One step of each (η (K,), w (K, P)) with these coefficients (K rows)."""
        new = self.e * eta + self.alpha * a0 + self.beta * a1
        if w.shape[1]:
            new = new + np.einsum("kp,kp->k", self.t_w, w) + np.einsum("kp,kp->k", self.t_c, w.conj())
            w = self.e_w * w + self.p_w * a0[:, None] + self.q_w * a1[:, None]
        return new, w


def steps(osc: Oscillator, drive: Drive, h: np.ndarray) -> Steps:
    """The exact step coefficients (see the module docstring) for steps ``h`` (U,) s."""
    h = np.asarray(h, dtype=float)
    e, phi1, phi2 = phi_functions(osc.lam * h, 2)
    alpha = -drive.direct * h * (phi1 - phi2)
    beta = -drive.direct * h * phi2
    P = drive.size
    if not P:
        none = np.zeros((len(h), 0), dtype=complex)
        return Steps(h, e, alpha, beta, none, none, none, none, none)
    hh = h[:, None]
    zn = drive.nu[None, :] * hh
    e_w, psi1, psi2 = phi_functions(zn, 2)
    p_w = drive.gain * hh * (psi1 - psi2)
    q_w = drive.gain * hh * psi2
    zo = np.broadcast_to((osc.lam * h)[:, None], zn.shape)
    parts = []
    for nu, gain, kappa in ((zn, drive.gain, drive.coupling / 2), (zn.conj(), drive.gain.conj(),
                                                                    drive.coupling.conj() / 2)):
        E1, E2, E3 = exp_divided_differences(zo, nu)
        parts.append(-kappa * hh * E1)
        alpha = alpha - (kappa * gain * hh * hh * (E2 - E3)).sum(axis=1)
        beta = beta - (kappa * gain * hh * hh * E3).sum(axis=1)
    return Steps(h, e, alpha, beta, parts[0], parts[1], e_w, p_w, q_w)


def _recurrence(lam: np.ndarray, h: np.ndarray, b: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """x_{k+1} = e^{λh_k}·x_k + b_k from x_0 = ``x0``: x_0 … x_K, shape (K + 1, P).

    ``lam`` (P,), ``h`` (K,) s, ``b`` (K, P).  Equal steps: one recursive filter per column;
    unequal ones: x_k = e^{λ(τ_k − τ₀)}(x₀ + Σ_{i<k} e^{−λ(τ_{i+1} − τ₀)} b_i) by blocks whose
    growth e^{σΔτ} stays below e^300 (the rounding of the partial sums is relative to themselves).
    """
    from scipy.signal import lfilter

    K, P = b.shape
    out = np.empty((K + 1, P), dtype=complex)
    out[0] = x0
    if K == 0:
        return out
    if np.ptp(h) <= UNIFORM * float(h.mean()):
        e = np.exp(lam * float(h.mean()))
        for p in range(P):
            out[1:, p] = lfilter([1.0], [1.0, -e[p]], b[:, p], zi=np.array([e[p] * x0[p]]))[0]
        return out
    tau = np.concatenate([[0.0], np.cumsum(h)])
    growth = float(np.max(-lam.real, initial=0.0))
    k = 0
    while k < K:
        end = min(K, k + _BLOCK)
        if growth > 0:
            end = min(end, max(k + 1, int(np.searchsorted(tau, tau[k] + _SPAN / growth, "right")) - 1))
        rel = tau[k + 1:end + 1, None] - tau[k]
        sums = np.cumsum(b[k:end] * np.exp(-lam * rel), axis=0)
        out[k + 1:end + 1] = np.exp(lam * rel) * (out[k] + sums)
        k = end
    return out


def march(osc: Oscillator, drive: Drive, t: np.ndarray, a: np.ndarray, eta0: complex = 0j,
          w0: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The exact state at every row of ``t``, ``a`` (N,) from (η₀, w₀) at ``t[0]`` (default rest):
    η (N,) and the drive's coordinates w (N, P)."""
    h = np.diff(t)
    P = drive.size
    if np.ptp(h) <= UNIFORM * float(h.mean()):
        unique, index = h[:1], np.zeros(len(h), dtype=np.int64)
    else:
        unique, index = np.unique(h, return_inverse=True)
    st = steps(osc, drive, unique)
    w = np.zeros((len(t), P), dtype=complex)
    b = st.alpha[index] * a[:-1] + st.beta[index] * a[1:]
    if P:
        start = np.zeros(P, dtype=complex) if w0 is None else np.asarray(w0, dtype=complex)
        bw = st.p_w[index] * a[:-1, None] + st.q_w[index] * a[1:, None]
        w = _recurrence(drive.nu, h, bw, start)
        b = b + np.einsum("kp,kp->k", st.t_w[index], w[:-1]) + np.einsum("kp,kp->k", st.t_c[index],
                                                                         w[:-1].conj())
    eta = _recurrence(np.array([osc.lam]), h, b[:, None], np.array([complex(eta0)]))[:, 0]
    return eta, w


def outputs(osc: Oscillator, eta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(absolute acceleration, relative displacement) of the coordinate η (real arrays)."""
    return (osc.acc_weight * eta).real, eta.imag / osc.omega_d


def subdivide(t: np.ndarray, a: np.ndarray, step: float, parts: int | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
    """The record with every interval split into equal parts no longer than ``step`` (exact: the
    input is linear on each interval), or into ``parts`` parts each."""
    h = np.diff(t)
    if parts is not None:
        counts = np.full(len(h), max(1, int(parts)), dtype=np.int64)
    else:
        counts = np.maximum(1, np.ceil(h / step * (1 - 1e-12))).astype(np.int64)
    if (counts == 1).all():
        return t, a
    start = np.repeat(np.arange(len(h)), counts)
    offset = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    frac = offset / np.repeat(counts, counts)
    tt = np.append(t[start] + frac * h[start], t[-1])
    aa = np.append(a[start] + frac * (a[start + 1] - a[start]), a[-1])
    return tt, aa


def smallwood(a: np.ndarray, h: float, sigma: float, omega_d: float
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Absolute acceleration and relative displacement at the samples (uniform step h), and η at
    every sample (complex, the state the peaks are certified from).  The filters assume the input
    ramps from 0 one step before the first row; the oscillator is at rest at the first row
    instead, so the record is split into a step a₀ there (its response in closed form, τφ₁(λτ))
    and a − a₀, which starts at 0."""
    from scipy.signal import lfilter

    E = math.exp(-sigma * h)
    K = omega_d * h
    C, S = E * math.cos(K), E * math.sin(K)
    Sp = S / K
    den = [1.0, -2 * C, E * E]
    rest = a - a[0]
    acc = lfilter([1 - Sp, 2 * (Sp - C), E * E - Sp], den, rest)
    lam = complex(-sigma, omega_d)
    e, phi1, phi2 = (complex(v[0]) for v in phi_functions(np.array([lam * h]), 2))
    p, q = h * (phi1 - phi2), h * phi2
    eb = e.conjugate()
    num = [q.imag / omega_d, (p - q * eb).imag / omega_d, -(p * eb).imag / omega_d]
    z = -lfilter(num, den, rest)  # the input is u = −a
    eta = -lfilter([q, p], [1.0, -e], rest.astype(complex))
    if a[0] != 0:
        tau = h * np.arange(len(a))
        eta_step = -a[0] * tau * phi_functions(lam * tau, 1)[1]
        acc_step, z_step = outputs(_oscillator(0.0, 0.0, sigma, omega_d), eta_step)
        acc, z, eta = acc + acc_step, z + z_step, eta + eta_step
    return acc, z, eta


def residual_peaks(eta: np.ndarray, sigma: np.ndarray | float, omega_d: np.ndarray | float, weight: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
    """(max, −min) of Re(weight·η·e^{λt}) over t ≥ 0, in closed form."""
    c = weight * eta
    R, theta = np.abs(c), np.angle(c)
    psi = np.arctan2(sigma, omega_d)
    start = c.real
    t_max = np.mod(-psi - theta, 2 * np.pi) / omega_d
    t_min = np.mod(np.pi - psi - theta, 2 * np.pi) / omega_d
    top = np.maximum(start, R * np.cos(psi) * np.exp(-sigma * t_max))
    bottom = np.minimum(start, -R * np.cos(psi) * np.exp(-sigma * t_min))
    return top, -bottom


def oscillator_response(t: np.ndarray, a: np.ndarray, f_hz: float, damping: float = 0.05
                        ) -> tuple[np.ndarray, np.ndarray]:
    """The exact response of one oscillator at the record's rows, by the method :func:`srs` uses.

    Parameters
    ----------
    t, a : ndarray, shape (N,)
        Times (s, increasing) and base acceleration (m/s²), linear between rows.
    f_hz : float
        Natural frequency, Hz.
    damping : float
        Damping ratio, 0 ≤ ζ < 1.

    Returns
    -------
    absolute_acceleration, relative_displacement : ndarray, shape (N,)
    """
    t, a = np.asarray(t, dtype=float), np.asarray(a, dtype=float)
    check_record(t, a)
    check_damping(damping)
    osc = oscillator(f_hz, damping)
    step = uniform_step(t)
    if step is not None:
        return smallwood(a, step, osc.sigma, osc.omega_d)[:2]
    return outputs(osc, march(osc, BASE, t, a)[0])
