"""Harmonic forcing, base motion and frequency response of damped systems.

Steady state X = (K − Ω²M + iΩC)⁻¹F for each forcing frequency, plus the damped
free response fitted to the initial state (``_damped``); the receptance
H(ω) = (K − ω²M + iωC)⁻¹ on a frequency grid, transmissibility under base
motion, and the peaks and anti-resonances of |H|.  Same conventions as
``_damped``: plain matrices in SI units, VibError for bad input.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any, cast

import numpy as np

from ..errors import VibError
from ..model import checks
from .damped import SINGULAR_TOL, Core, analyze, make_core
from .transient import DampedResponse, DampedSolution, free_solution

__all__ = [
    "ForcedSolution",
    "harmonic_response",
    "base_forces",
    "receptance",
    "transmissibility",
    "load_response",
]



def _resonance_error(w: float) -> VibError:
    if w == 0:
        return VibError("K is singular (a rigid-body mode): there is no static response at ω = 0")
    return VibError(f"undamped resonance at {w:.6g} rad/s: K − ω²M + iωC is singular there (an "
                    "undamped natural frequency), so the steady-state amplitude is unbounded; "
                    "add damping or change the frequency")


def _solve_grid(core: Core, roots: np.ndarray, omega: np.ndarray,
                rhs: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """X(ω) = (K − ω²M + iωC)⁻¹ rhs(ω) for each ω: shape (N, n) complex.

    K − ω²M + iωC is singular exactly when iω is a root; ω counts as a resonance when
    |iω − λ| ≤ SINGULAR_TOL·max(max|λ|, ω) for one of the 2n ``roots``.
    """
    n = core.n
    Kh, Ch, Linv = core.Khat, core.Chat, core.Linv
    roots = roots.ravel()
    spectral = float(np.abs(roots).max())
    eye = np.eye(n)
    out = np.empty((omega.shape[0], n), dtype=complex)
    block = max(1, 2**18 // (n * n))
    for s in range(0, omega.shape[0], block):
        ws = omega[s:s + block]
        gap = np.abs(roots[None, :] - 1j * ws[:, None]).min(axis=1)
        bad = gap <= SINGULAR_TOL * np.maximum(spectral, ws)
        if bad.any():
            raise _resonance_error(float(ws[int(np.argmax(bad))]))
        w = ws[:, None, None]
        D = Kh - w**2 * eye + 1j * w * Ch  # mass-scaled dynamic stiffness (B, n, n)
        b = rhs(ws) @ Linv.T  # (B, n): L⁻¹ f
        try:
            y = np.linalg.solve(D, b[..., None])[..., 0]
        except np.linalg.LinAlgError:
            for i, Di in enumerate(D):  # find the offending frequency
                try:
                    np.linalg.solve(Di, b[i])
                except np.linalg.LinAlgError:
                    raise _resonance_error(float(ws[i])) from None
            raise  # pragma: no cover
        out[s:s + block] = y @ Linv  # L⁻ᵀ y
    return out


def receptance(M: object, C: object, K: object, omega: object, input_dof: int,
               rigid: int | None = None) -> np.ndarray:
    """Column ``input_dof`` of the receptance H(ω) = (K − ω²M + iωC)⁻¹.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        SI matrices.
    omega : array_like, shape (N,)
        Frequencies in rad/s, ≥ 0 (ω = 0 gives the static compliance K⁻¹).
    input_dof : int
        0-based DOF where the unit harmonic force acts.
    rigid : int, optional
        The number of rigid-body modes when known (a spring network's free sub-networks);
        by default the exact nullity of K as given.

    Returns
    -------
    H : ndarray of complex, shape (N, n)
        Hᵢ,input(ω) in m/N: x = Re(H F e^{iωt}) for the force Re(F e^{iωt}) (equivalently
        Im/Im for sines).

    Raises
    ------
    VibError
        A frequency is negative, or is an undamped natural frequency (singular).

    Notes
    -----
    Solved per frequency (batched LU of the mass-scaled K̂ − ω²I + iωĈ), so the relative error
    is about cond(K − ω²M + iωC)·eps: fine except within ~1e-8 (relative) of an undamped
    resonance, or at ω ≲ 1e-6·ωₘₐₓ for a system with a free rigid-body mode.
    """
    core = make_core(M, C, K, rigid)
    w = checks.frequencies(omega)
    if isinstance(input_dof, bool) or not isinstance(input_dof, (int, np.integer)):
        raise VibError(f"input_dof must be an integer, got {input_dof!r}")
    if not 0 <= input_dof < core.n:
        raise VibError(f"input_dof {input_dof} is out of range (valid: 0..{core.n - 1})")
    unit = np.zeros((1, core.n), dtype=complex)
    unit[0, input_dof] = 1.0
    return _solve_grid(core, analyze(core)[0].roots, w, lambda ws: np.repeat(unit, ws.shape[0], axis=0))


def _ground(k_ground: object, c_ground: object, n: int) -> tuple[np.ndarray, np.ndarray]:
    kg = checks.vector(k_ground, n, "k_ground")
    cg = checks.vector(c_ground, n, "c_ground")
    if (kg < 0).any() or (cg < 0).any():
        raise VibError("k_ground and c_ground must be ≥ 0")
    return kg, cg


def transmissibility(M: object, C: object, K: object, k_ground: object, c_ground: object,
                     omega: object, rigid: int | None = None) -> np.ndarray:
    """Displacement transmissibility X/Y under harmonic base motion y = Y sin(ωt).

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        The full matrices, including the springs and dampers to the (moving) ground.
    k_ground, c_ground : array_like, shape (n,)
        Total spring (N/m) and damper (N·s/m) constants from each DOF to the ground.
    omega : array_like, shape (N,)
        Frequencies in rad/s, ≥ 0.
    rigid : int, optional
        The number of rigid-body modes when known (a spring network's free sub-networks);
        by default the exact nullity of K as given.

    Returns
    -------
    ndarray of complex, shape (N, n)
        Xᵢ/Y = [H(ω)(k_g + iωc_g)]ᵢ: |·| is the amplitude ratio, arg the phase lead (rad).
    """
    core = make_core(M, C, K, rigid)
    kg, cg = _ground(k_ground, c_ground, core.n)
    w = checks.frequencies(omega)
    return _solve_grid(core, analyze(core)[0].roots, w, lambda ws: kg + 1j * ws[:, None] * cg)


def load_response(M: object, C: object, K: object, f0: object, f1: object, omega: object,
                  rigid: int | None = None) -> np.ndarray:
    """The steady-state response to the load (f0 + iω·f1)·e^{iωt} at each frequency:
    X(ω) = H(ω)(f0 + iω f1), H = (K − ω²M + iωC)⁻¹.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        SI matrices.
    f0, f1 : array_like, shape (n,)
        The load's parts in phase with the displacement and with the velocity of the input (for
        support motion the ground couplings, any sign: a ground rotation or a spring at an angle).
    omega : array_like, shape (N,)
        Frequencies in rad/s, ≥ 0.
    rigid : int, optional
        The number of rigid-body modes when known; by default the exact nullity of K as given.

    Returns
    -------
    ndarray of complex, shape (N, n)
    """
    core = make_core(M, C, K, rigid)
    a = checks.vector(f0, core.n, "f0")
    b = checks.vector(f1, core.n, "f1")
    w = checks.frequencies(omega)
    return _solve_grid(core, analyze(core)[0].roots, w, lambda ws: a + 1j * ws[:, None] * b)


def base_forces(k_ground: object, c_ground: object, amplitude: complex, Omega: float) -> np.ndarray:
    """Force phasors equivalent to the ground motion y = Y sin(Ωt).

    Parameters
    ----------
    k_ground, c_ground : array_like, shape (n,)
        Total spring (N/m) and damper (N·s/m) constants from each DOF to the ground.
    amplitude : float or complex
        Y in m (a complex Y = |Y|e^{iψ} means |Y| sin(Ωt + ψ)).
    Omega : float
        Ω in rad/s, > 0.

    Returns
    -------
    ndarray of complex, shape (n,)
        F = (k_g + iΩc_g)·Y in N, for :func:`harmonic_response`.
    """
    kg = np.atleast_1d(np.asarray(k_ground, dtype=float))
    kg, cg = _ground(kg, c_ground, kg.shape[0])
    W = _forcing_frequency(Omega)
    Y = complex(amplitude)
    if not (math.isfinite(Y.real) and math.isfinite(Y.imag)):
        raise VibError("the base amplitude must be finite")
    return (kg + 1j * W * cg) * Y


def _forcing_frequency(Omega: object) -> float:
    try:
        W = float(Omega)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise VibError(f"the forcing frequency Ω must be a number in rad/s, got {Omega!r}") from None
    if not (math.isfinite(W) and W > 0):
        raise VibError(f"the forcing frequency Ω must be a positive number (rad/s), got {W:g}")
    return W


@dataclass(frozen=True, eq=False)
class ForcedSolution:
    """The exact response to harmonic forces Σₖ Im(Fₖ e^{iΩₖt}) from x(0), ẋ(0).

    x(t) = Σₖ Im(Xₖ e^{iΩₖt}) + x_h(t): the steady states plus the damped free response x_h
    fitted so that the total starts at x(0), ẋ(0).

    Attributes
    ----------
    force : ndarray of complex, shape (k, n)
        Force phasors Fₖ (N): the force is |F| sin(Ωt + arg F).
    Omega : ndarray, shape (k,)
        Forcing frequencies Ωₖ in rad/s.
    steady_state : ndarray of complex, shape (k, n)
        Xₖ = (K − Ωₖ²M + iΩₖC)⁻¹Fₖ in m: the steady state is |X| sin(Ωt + arg X).
    transient : DampedSolution
        The free part x_h, from x(0) − x_p(0) and ẋ(0) − ẋ_p(0).
    initial_displacement, initial_velocity : ndarray, shape (n,)
    """

    force: np.ndarray
    Omega: np.ndarray
    steady_state: np.ndarray
    transient: DampedSolution
    initial_displacement: np.ndarray
    initial_velocity: np.ndarray

    @property
    def steady_amplitude(self) -> np.ndarray:
        """|Xₖᵢ| in m, shape (k, n)."""
        return np.abs(self.steady_state)

    @property
    def steady_phase(self) -> np.ndarray:
        """arg Xₖᵢ in rad, (−π, π], shape (k, n): the steady state is |X| sin(Ωt + phase)."""
        return np.angle(self.steady_state)

    def particular(self, t: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The steady-state part (x_p, ẋ_p, ẍ_p) at times ``t`` (s), each (N, n)."""
        t = checks.times(t)
        x = np.zeros((t.shape[0], self.steady_state.shape[1]))
        v = np.zeros_like(x)
        a = np.zeros_like(x)
        for X, W in zip(self.steady_state, self.Omega):
            e = np.exp(1j * W * t)[:, None] * X
            x += e.imag
            v += W * e.real
            a -= W**2 * e.imag
        return x, v, a

    def evaluate(self, t: object) -> DampedResponse:
        """Total displacement, velocity, acceleration at times ``t`` (s), each (N, n)."""
        t = checks.times(t)
        xp, vp, ap = self.particular(t)
        h = self.transient.evaluate(t)
        return DampedResponse(t, xp + h.displacement, vp + h.velocity, ap + h.acceleration)


def harmonic_response(M: object, C: object, K: object, force: object, Omega: float | None = None,
                      x0: object = None, v0: object = None, rigid: int | None = None) -> ForcedSolution:
    """The exact response to harmonic forcing F sin(Ωt + phase), transient included.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        SI matrices.
    force : array_like of complex, shape (n,), or sequence of (force, Omega) pairs
        Force phasors F e^{i·phase} in N at the frequency ``Omega``; with ``Omega=None`` a
        sequence of (phasor (n,), Ω) pairs, superposed.
    Omega : float, optional
        Forcing frequency in rad/s, > 0.
    x0, v0 : array_like, shape (n,), optional
        Initial displacement (m) and velocity (m/s); default zero.
    rigid : int, optional
        The number of rigid-body modes when known (a spring network's free sub-networks);
        by default the exact nullity of K as given.

    Returns
    -------
    ForcedSolution

    Raises
    ------
    VibError
        A frequency that is not positive, or an undamped natural frequency (singular: the
        amplitude grows without bound).
    """
    core = make_core(M, C, K, rigid)
    n = core.n
    if Omega is None:
        try:
            pairs = [(f, w) for f, w in cast("Iterable[Any]", force)]  # a non-iterable: TypeError
        except (TypeError, ValueError):
            raise VibError("without Omega, force must be a sequence of (force phasor, Omega) pairs") from None
        if not pairs:
            raise VibError("no forcing given")
    else:
        pairs = [(force, Omega)]
    F = np.array([checks.vector(f, n, "force", complex_ok=True) for f, _ in pairs])
    W = np.array([_forcing_frequency(w) for _, w in pairs])
    x0 = np.zeros(n) if x0 is None else checks.vector(x0, n, "x0")
    v0 = np.zeros(n) if v0 is None else checks.vector(v0, n, "v0")
    modes, basis = analyze(core)
    X = np.empty_like(F)
    for i, (f, w) in enumerate(zip(F, W)):
        def constant(_ws: np.ndarray, f: np.ndarray = f) -> np.ndarray:
            return f[None, :]

        X[i] = _solve_grid(core, modes.roots, np.array([w]), constant)[0]
    xp0 = X.imag.sum(axis=0)
    vp0 = (W[:, None] * X.real).sum(axis=0)
    transient = free_solution(core, modes, basis, x0 - xp0, v0 - vp0, "auto")
    return ForcedSolution(F, W, X, transient, x0, v0)


# ---------------------------------------------------------------------------------------------
# FRF peaks and anti-resonances
