"""Exact free vibration by modal superposition: no ODE integrator, no step-size error.

For M ẍ + K x = 0 with mass-normalized shapes Φ (ΦᵀMΦ = I), the modal
coordinates q = ΦᵀM x obey q̈ⱼ + ωⱼ² qⱼ = 0, so

    xᵢ(t) = Σⱼ Aᵢⱼ sin(ωⱼ t + φⱼ)            (elastic modes)
          + Σᵣ Φᵢᵣ (qᵣ(0) + q̇ᵣ(0) t)        (rigid-body modes, ω = 0)

with Aᵢⱼ = Φᵢⱼ Cⱼ, |Cⱼ| = √(qⱼ(0)² + (q̇ⱼ(0)/ωⱼ)²) and the phase φⱼ taken in
(−π/2, π/2] (the sign of Cⱼ carries the rest), as one writes them by hand.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import VibError
from .modal import ModalResult

__all__ = ["fold_phase", "ModalSolution", "TimeResponse", "free_vibration"]


def fold_phase(amplitude: np.ndarray, phase: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A·sin(θ + φ) with φ in [−π, π] rewritten with φ in (−π/2, π/2], the sign going to A.

    The convention of every printed closed form (as one writes them by hand).
    """
    flip = (phase > np.pi / 2) | (phase <= -np.pi / 2)
    return np.where(flip, -amplitude, amplitude), np.where(flip, phase - np.pi * np.sign(phase), phase)


@dataclass(frozen=True, eq=False)
class TimeResponse:
    """Samples of the response.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Time in s.
    displacement, velocity, acceleration : ndarray, shape (N, n)
        In m, m/s, m/s² (rad, rad/s, rad/s² for torsional systems), DOFs in
        file order; velocity and acceleration are None when not computed.
    """

    t: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray | None
    acceleration: np.ndarray | None


@dataclass(frozen=True, eq=False)
class ModalSolution:
    """The closed-form free response of one system from one initial state.

    Attributes
    ----------
    dofs : tuple of str, length n
    omega_n : ndarray, shape (m,)
        Natural frequencies in rad/s (0 for rigid-body modes), ascending.
    shapes : ndarray, shape (n, m)
        Mass-normalized mode shapes (ΦᵀMΦ = I).
    modal_displacement, modal_velocity : ndarray, shape (m,)
        qⱼ(0) = φⱼᵀM x(0) and q̇ⱼ(0) = φⱼᵀM ẋ(0).
    initial_displacement, initial_velocity : ndarray, shape (n,)
        x(0) in m (rad) and ẋ(0) in m/s (rad/s).
    """

    dofs: tuple[str, ...]
    omega_n: np.ndarray
    shapes: np.ndarray
    modal_displacement: np.ndarray
    modal_velocity: np.ndarray
    initial_displacement: np.ndarray
    initial_velocity: np.ndarray

    @property
    def rigid(self) -> np.ndarray:
        """Boolean mask of the rigid-body modes, shape (m,)."""
        return self.omega_n == 0.0

    @property
    def _sin_coefficient(self) -> np.ndarray:
        w = np.where(self.rigid, 1.0, self.omega_n)
        return np.where(self.rigid, 0.0, self.modal_velocity / w)

    def _polar(self) -> tuple[np.ndarray, np.ndarray]:
        """(Cⱼ, φⱼ) with qⱼ(t) = Cⱼ sin(ωⱼt + φⱼ), φⱼ ∈ (−π/2, π/2] (Cⱼ may be negative)."""
        b = self._sin_coefficient
        a = self.modal_displacement
        c = np.hypot(a, b)
        a = np.where(np.abs(a) <= 1e-12 * c, 0.0, a)  # rounding noise: no spurious phase
        b = np.where(np.abs(b) <= 1e-12 * c, 0.0, b)
        phase = np.where(self.rigid | (c == 0), 0.0, np.arctan2(a, b))
        c, phase = fold_phase(c, phase)
        return np.where(self.rigid, 0.0, c), phase

    @property
    def amplitudes(self) -> np.ndarray:
        """Aᵢⱼ = Φᵢⱼ Cⱼ, shape (n, m), m or rad; 0 in rigid-body columns."""
        return self.shapes * self._polar()[0]

    @property
    def phases(self) -> np.ndarray:
        """φⱼ in rad, in (−π/2, π/2], shape (m,); 0 for rigid-body and unexcited modes."""
        return self._polar()[1]

    @property
    def offset(self) -> np.ndarray:
        """Rigid-body displacement Φᵢᵣ qᵣ(0), shape (n, m), m; 0 in elastic columns."""
        return np.where(self.rigid, self.shapes * self.modal_displacement, 0.0)

    @property
    def drift(self) -> np.ndarray:
        """Rigid-body velocity Φᵢᵣ q̇ᵣ(0), shape (n, m), m/s; 0 in elastic columns."""
        return np.where(self.rigid, self.shapes * self.modal_velocity, 0.0)

    def evaluate(self, t: np.ndarray, derivatives: int = 2) -> TimeResponse:
        """Displacement (and velocity, acceleration) at times ``t`` (s), shape (N,).

        Evaluated as x(t) = x(0) + Φ[(cos ωt − 1) q(0) + (sin ωt / ω) q̇(0)] (with
        cos ωt − 1 = −2 sin²(ωt/2), and q̇(0)·t for rigid-body modes), so that
        x(0) and ẋ(0) are reproduced exactly at t = 0.  ``derivatives`` = 0, 1
        or 2 says whether velocity and acceleration are computed (else None).  An initial state
        beyond 1e150 is scaled by a power of two (exactly) first, so that the partial sums, up to
        a few times the result, do not overflow where the result does not (x(0) = 1e308).
        """
        t = np.asarray(t, dtype=float)
        w = self.omega_n
        q0, qd0 = self.modal_displacement, self.modal_velocity
        x0, v0 = self.initial_displacement, self.initial_velocity
        rigid = self.rigid
        phi_t = self.shapes.T  # (m, n)
        b = np.where(rigid, qd0, qd0 / np.where(rigid, 1.0, w))  # sin ωt/ω → t for ω = 0
        big = max(float(np.abs(v).max(initial=0.0)) for v in (x0, v0, q0, qd0, b))
        scale = math.ldexp(1.0, math.frexp(big)[1] - 1) if big > 1e150 and math.isfinite(big) else 1.0
        if scale != 1.0:
            x0, v0, q0, qd0, b = (v / scale for v in (x0, v0, q0, qd0, b))
        s, cm1 = _sin_and_cos_minus_one(t, w)
        s_x = s
        if rigid.any():
            s_x = s.copy()
            s_x[:, rigid] = t[:, None]
        x = (x0 + cm1 @ (q0[:, None] * phi_t) + s_x @ (b[:, None] * phi_t)) * scale
        v = a = None
        if derivatives >= 1:
            v = (v0 + s @ (-(w * q0)[:, None] * phi_t) + cm1 @ (qd0[:, None] * phi_t)) * scale
        if derivatives >= 2:
            w2 = w * w
            cm1 += 1.0  # now cos ωt
            a = -(cm1 @ ((w2 * q0)[:, None] * phi_t) + s @ ((w2 * b)[:, None] * phi_t)) * scale
        return TimeResponse(t, x, v, a)


def _half_angle(x: np.ndarray) -> np.ndarray:
    """cos x − 1 = −2 sin²(x/2): no cancellation for small x."""
    h = np.sin(0.5 * x)
    return -2.0 * h * h


def _sin_and_cos_minus_one(t: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """sin(ωt) and cos(ωt) − 1, shape (N, m), for times t (N,) and frequencies w (m,).

    On a uniform grid t_k = t₀ + k·dt (k = jP + i) the angle-addition formulas
    combine √N coarse angles ω(t₀ + jP·dt) with √N fine ones ω·i·dt, so only
    O(√N·m) sines are evaluated instead of N·m; each value is still a sum of a
    few correctly rounded terms (error a few ulp, not accumulated along t).
    """
    n = len(t)
    dt = (t[-1] - t[0]) / (n - 1) if n > 1 else 0.0
    uniform = n >= 256 and dt > 0 and np.allclose(t, t[0] + dt * np.arange(n), rtol=0,
                                                  atol=1e-12 * max(abs(t[-1]), abs(dt)))
    if not uniform:
        wt = np.multiply.outer(t, w)
        return np.sin(wt), _half_angle(wt)
    p = int(np.ceil(np.sqrt(n)))
    coarse = np.multiply.outer(t[0] + dt * p * np.arange((n + p - 1) // p), w)[:, None, :]
    fine = np.multiply.outer(dt * np.arange(p), w)[None, :, :]
    sa, a1 = np.sin(coarse), _half_angle(coarse)
    sb, b1 = np.sin(fine), _half_angle(fine)
    m = len(w)
    # sin(a + b) = sin a cos b + cos a sin b;  cos(a + b) − 1 = A + B + AB − sin a sin b
    s = (sa * (1.0 + b1) + (1.0 + a1) * sb).reshape(-1, m)[:n]
    cm1 = (a1 + b1 + a1 * b1 - sa * sb).reshape(-1, m)[:n]
    return s, cm1


def free_vibration(modal: ModalResult, x0: np.ndarray, v0: np.ndarray) -> ModalSolution:
    """The exact free response from initial displacement ``x0`` and velocity ``v0``.

    Parameters
    ----------
    modal : ModalResult
        Any normalization; the shapes are mass-normalized here.
    x0, v0 : ndarray, shape (n,)
        In m and m/s (rad, rad/s).
    """
    system = modal.system
    if modal.mode_shapes.shape[1] < system.n:
        raise VibError("the free response needs every mode; this modal result holds only "
                       f"{modal.mode_shapes.shape[1]} of {system.n}")
    phi = modal.mode_shapes / np.sqrt(modal.modal_mass)
    x0 = np.array(x0, dtype=float)
    v0 = np.array(v0, dtype=float)
    return ModalSolution(system.dofs, modal.omega_n.copy(), phi, phi.T @ system.mass_times(x0),
                         phi.T @ system.mass_times(v0), x0, v0)
