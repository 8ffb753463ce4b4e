"""The time response of a nonlinear model, integrated: M ẍ + C ẋ + K x = f(t) + Σ f_nl(x, ẋ).

A model with a nonlinear element (a Duffing spring: :mod:`vibcli.model.nonlinear_elements`; a gap or
a piecewise-linear law: :mod:`vibcli.model.contacts`; Coulomb friction or quadratic damping:
:mod:`vibcli.model.friction`) has no exact solution: its response is integrated by scipy's
``solve_ivp`` (DOP853, an explicit Runge–Kutta pair of order 8 with step-size control) on the
first-order form, to the relative tolerance ``rtol`` (default 1e-8) and absolute ``atol`` (m, m/s;
default 1e-12), sampled at the times asked for.  K and C are the linear parts (the links of the
nonlinear springs and dampers included), the loads those of the file at each time (``force_at``);
support motion is not taken (refused in one line).

A piecewise element (a gap, a law, quadratic damping) is integrated one piece at a time: the piece's
law is kept (extended beyond its ends) while an event function of ``solve_ivp`` watches for the
switch (δ through a breakpoint, v_rel through 0), and the integration restarts there with the next
piece, so that no step crosses a kink.  Coulomb friction is integrated with true stick: while sliding
its force is −F·sign(v_rel), constant for the phase, until v_rel = 0 (an event); there the force that
would keep the ends together is solved for (the constraint v̇_rel = 0 of every stuck damper at once:
(GᵀM⁻¹G)λ = −GᵀM⁻¹f) and, if |λ| ≤ F, they stick (their relative velocity set to 0) until |λ|
reaches F (an event), when they slide again in the direction of the net force.

The energy balance is integrated with the motion: the work W(t) = ∫ f(t)·ẋ dt of the loads and the
energy D(t) dissipated by the dampers (ẋᵀCẋ, friction and quadratic); E(t), the kinetic energy plus
the springs' potential energy (linear and nonlinear parts), should equal E(0) + W − D, and its largest
difference over the window, relative to the largest of those energies, is the balance's drift (a
measure of the integration's error).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import ModelError, ParameterError, VibError
from ..model.friction import FrictionForce
from ..model.nonlinear_elements import CubicForce
from ..model.system import System
from .damped import damping_matrix
from .simulate import InitialValues, initial_state

__all__ = ["NonlinearResponse", "nonlinear_response", "RTOL", "ATOL", "MAX_SWITCHES"]

#: The default tolerances of the integration (relative; absolute, m and m/s).
RTOL = 1e-8
ATOL = 1e-12
#: The most switches (contacts, stick–slip, sign changes) one integration takes before it gives up.
MAX_SWITCHES = 200_000


@dataclass(frozen=True, eq=False)
class NonlinearResponse:
    """The integrated response of a nonlinear model.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times (s), ascending from 0.
    displacement, velocity, acceleration : ndarray, shape (N, n)
        SI units, DOFs in ``system.dofs`` order.
    energy : ndarray, shape (N,)
        Kinetic plus potential energy of the springs (J), linear and nonlinear parts.
    energy_drift : float or None
        max |E(t) − E(0)| / E(0) over the window when nothing drives or damps the model (a measure of
        the integration's error), else None.
    work_in, dissipated : ndarray, shape (N,)
        The work done by the loads (J) and the energy the dampers dissipated (J) from 0 to each time.
    balance_drift : float
        max |E(t) − E(0) − W(t) + D(t)| over the window, relative to the largest of E(0), E(t), |W(t)|
        and D(t) (0 when all are 0).
    initial_energy : float
        E(0) (J), at t = 0 (``t`` may start later).
    switches : int
        The events the integration stopped at (contacts, stick–slip, sign changes of v_rel).
    rtol, atol : float
        The tolerances it was integrated to.
    evaluations : int
        Right-hand-side evaluations of the integrator.
    """

    t: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    energy: np.ndarray
    energy_drift: float | None
    rtol: float
    atol: float
    evaluations: int
    work_in: np.ndarray
    dissipated: np.ndarray
    balance_drift: float
    initial_energy: float
    switches: int


def _checked(system: System, t: object, rtol: float, atol: float) -> np.ndarray:
    """The times as an array, every argument checked (one line each)."""
    times = np.asarray(t, dtype=float)
    if times.ndim != 1 or not len(times) or not np.isfinite(times).all() or times[0] < 0 \
            or np.any(np.diff(times) < 0):
        raise ParameterError("t", "must be finite times ≥ 0 in ascending order")
    for name, value in (("rtol", rtol), ("atol", atol)):
        if not (np.isfinite(value) and value > 0):
            raise ParameterError(name, f"must be positive, got {value}")
    if any(getattr(load, "support", False) for load in system.loads):
        raise ModelError("support motion of a nonlinear model is not integrated here: give the loads as "
                         "forces", "base")
    return times


class _Equations:
    """The first-order equations z = [x, ẋ, W, D, Λ] (2n + 3) of a model in given modes: ``modes[i]`` the
    piece (or friction state: +1, −1 sliding, 0 stuck) of ``pieces[i]``.  W is the loads' work, D the
    energy dissipated, Λ = ∫Σλ dt the stuck dampers' impulse: a state only so that the step control
    follows λ(t), on which the stick → slip event depends while x and ẋ stand still."""

    def __init__(self, system: System) -> None:
        n = self.n = system.n
        self.system = system
        self.M = system.mass_matrix
        self.K = system.stiffness_matrix
        self.C = damping_matrix(system) if system.is_damped else None
        self.minv = np.linalg.inv(self.M)
        self.loads = system.loads
        forces = system.nonlinear
        cubic = [nl for nl in forces if isinstance(nl, CubicForce)]
        self.others = [nl for nl in forces if not isinstance(nl, CubicForce) and not hasattr(nl, "mode_at")]
        self.pieces = [nl for nl in forces if hasattr(nl, "mode_at")]
        # the Duffing springs at once: their ends (n for ground), ∂δ/∂x of each, k₃
        self.ends = np.full((len(cubic), 2), n, dtype=np.intp)
        self.signs = np.zeros((len(cubic), 2))
        for i, nl in enumerate(cubic):
            self.ends[i, :len(nl.indices)] = nl.indices
            self.signs[i, :len(nl.signs)] = nl.signs
        self.k3 = np.array([nl.k3 for nl in cubic])
        self.cubic = cubic
        # δ = D x: a dense (p, n) D while small, else the ends' indices
        self.D = None
        if len(cubic) * n <= 1_000_000:
            D = np.zeros((len(cubic), n + 1))
            np.put_along_axis(D, self.ends, self.signs, axis=1)
            self.D = D[:, :n].copy()
            self.DT = self.D.T.copy()

    def external(self, time: float) -> np.ndarray:
        f = np.zeros(self.n)
        for load in self.loads:
            f = f + load.force_at(self.system, time)
        return f

    def smooth(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The smooth nonlinear forces (Duffing springs, any other without pieces) on the DOFs."""
        n = self.n
        if self.D is not None:
            delta = self.D @ x
            f = self.DT @ (-self.k3 * delta**3)
        elif len(self.k3):
            xp = np.append(x, 0.0)
            delta = xp[self.ends[:, 0]] * self.signs[:, 0] + xp[self.ends[:, 1]] * self.signs[:, 1]
            f = np.bincount(self.ends.ravel(), weights=(-self.signs * (self.k3 * delta**3)[:, None]).ravel(),
                            minlength=n + 1)[:n]
        else:
            f = np.zeros(n)
        for nl in self.others:
            idx = list(nl.indices)
            f[idx] += nl.force(x[idx], v[idx])[0]
        return f

    def accelerations(self, times: np.ndarray, z: np.ndarray, modes: list[int]) -> np.ndarray:
        """ẍ (m, n) at the samples z (m, 2n + 3) of one phase in ``modes``, all at once."""
        n = self.n
        u, du = z[:, :n], z[:, n:2 * n]
        f = -u @ self.K.T
        if self.C is not None:
            f -= du @ self.C.T
        if self.loads:
            f += np.array([self.external(float(ti)) for ti in times]).reshape(-1, n)
        if len(self.k3):
            up = np.concatenate([u, np.zeros((len(u), 1))], axis=1)
            delta = np.einsum("mij,ij->mi", up[:, self.ends], self.signs)
            w = -self.signs[None, :, :] * (self.k3 * delta**3)[:, :, None]
            fp = np.zeros((len(u), n + 1))
            for (i, j), end in np.ndenumerate(self.ends):
                fp[:, end] += w[:, i, j]
            f += fp[:, :n]
        for nl in self.others:
            idx = list(nl.indices)
            f[:, idx] += nl.force(u[:, idx].T, du[:, idx].T)[0].T
        for nl, m in zip(self.pieces, modes):
            idx = list(nl.indices)
            f[:, idx] += nl.force_in(m, u[:, idx].T, du[:, idx].T).T
        _, G, S_inv = self.stuck(modes)
        if G is not None and S_inv is not None:
            lam = -(f @ self.minv.T @ G) @ S_inv.T
            f += lam @ G.T
        return f @ self.minv.T

    def stuck(self, modes: list[int]) -> tuple[list[int], np.ndarray | None, np.ndarray | None]:
        """The stuck friction dampers (their positions in ``pieces``), G (n, s) and (GᵀM⁻¹G)⁻¹."""
        which = [i for i, (nl, m) in enumerate(zip(self.pieces, modes))
                 if isinstance(nl, FrictionForce) and m == 0]
        if not which:
            return which, None, None
        G = np.zeros((self.n, len(which)))
        for j, i in enumerate(which):
            G[list(self.pieces[i].indices), j] = self.pieces[i].signs
        S = G.T @ self.minv @ G
        if np.linalg.cond(S) > 1e12:
            raise VibError("the stuck friction dampers hold the same motion twice (a closed loop of "
                           "friction): "
                           "their forces are not determined")
        return which, G, np.linalg.inv(S)

    def system_of(self, modes: list[int]):
        """(forces(t, z) → (f (n,), the stuck dampers' λ (s,)), rhs(t, z) → ż) in ``modes``."""
        n, K, C, minv = self.n, self.K, self.C, self.minv
        which, G, S_inv = self.stuck(modes)
        active = [(nl, list(nl.indices), m) for nl, m in zip(self.pieces, modes)]
        dissipative = [(nl, idx, m) for nl, idx, m in active if nl.dissipative]

        unloaded = np.zeros(n)
        loads = self.loads

        def forces(time: float, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            u, du = z[:n], z[n:2 * n]
            fe = self.external(time) if loads else unloaded
            f = self.smooth(u, du) - K @ u
            if loads:
                f += fe
            if C is not None:
                f = f - C @ du
            for nl, idx, m in active:
                f[idx] += nl.force_in(m, u[idx], du[idx])
            lam = np.zeros(0)
            if G is not None and S_inv is not None:
                lam = -S_inv @ (G.T @ (minv @ f))
                f = f + G @ lam
            return f, fe, lam

        def rhs(time: float, z: np.ndarray) -> np.ndarray:
            u, du = z[:n], z[n:2 * n]
            f, fe, lam = forces(time, z)
            loss = 0.0 if C is None else float(du @ C @ du)
            for nl, idx, m in dissipative:
                loss -= float(nl.force_in(m, u[idx], du[idx]) @ du[idx])
            out = np.empty(2 * n + 3)
            out[:n] = du
            out[n:2 * n] = minv @ f
            out[2 * n:] = (float(fe @ du) if loads else 0.0, loss, float(lam.sum()))
            return out

        return forces, rhs, which, G, S_inv

    def events(self, modes: list[int], forces, which: list[int]) -> list:
        """solve_ivp's terminal events of ``modes``: each with ``.leads_to`` (piece, new mode; None: a
        stuck friction damper torn loose, its direction the net force's)."""
        n = self.n
        out = []

        def event(g, direction: int, piece: int, mode: int | None):
            g.terminal, g.direction, g.leads_to = True, direction, (piece, mode)
            out.append(g)

        for i, (nl, m) in enumerate(zip(self.pieces, modes)):
            idx = list(nl.indices)
            if isinstance(nl, FrictionForce):
                if m:
                    signs = np.asarray(nl.signs)
                    event(lambda t, z, idx=idx, s=signs: float(s @ z[n:2 * n][idx]), -m, i, 0)
                else:
                    j, limit = which.index(i), nl.limit
                    event(lambda t, z, j=j, limit=limit: abs(float(forces(t, z)[2][j])) - limit, 1, i, None)
                continue
            for g, direction, new in nl.switches(m):
                event(lambda t, z, g=g, idx=idx: g(z[:n][idx], z[n:2 * n][idx]), direction, i, new)
        return out

    def settle(self, modes: list[int], time: float, z: np.ndarray) -> tuple[list[int], np.ndarray]:
        """The friction dampers' states made consistent at (time, z): the stuck ones' relative velocity
        set to 0 and, while the force one of them needs exceeds its limit, the one most over released
        to slide the way the net force pushes."""
        n = self.n
        modes = list(modes)
        for _ in range(len(self.pieces) + 1):
            forces, _, which, G, S_inv = self.system_of(modes)
            if G is None:
                return modes, z
            z = z.copy()
            du = z[n:2 * n]
            z[n:2 * n] = du - self.minv @ G @ (S_inv @ (G.T @ du))  # M-orthogonal projection: v_rel = 0
            lam = forces(time, z)[2]
            over = [abs(float(lam[j])) - self.pieces[i].limit for j, i in enumerate(which)]
            j = int(np.argmax(over))
            if over[j] <= 0:
                return modes, z
            modes[which[j]] = -int(np.sign(lam[j]))
        raise VibError(  # pragma: no cover
            f"the friction dampers' stick–slip states do not settle at t = {time:.6g} s")


def _energy(eq: _Equations, u: np.ndarray, du: np.ndarray) -> np.ndarray:
    """E(t) (N,), J: kinetic plus the springs' potential energy (linear and nonlinear parts)."""
    energy = 0.5 * ((du @ eq.M) * du).sum(axis=1) + 0.5 * ((u @ eq.K) * u).sum(axis=1)  # (BLAS, not einsum)
    for nl in eq.system.nonlinear:
        if hasattr(nl, "energy"):
            energy = energy + nl.energy(u[:, list(nl.indices)].T)
    return energy


def nonlinear_response(system: System, t: object, x0: InitialValues = None, v0: InitialValues = None, *,
                       rtol: float = RTOL, atol: float = ATOL) -> NonlinearResponse:
    """The response of a nonlinear ``system`` at times ``t``, integrated from x(0), ẋ(0).

    Parameters
    ----------
    system : System
        With nonlinear elements (``system.nonlinear``); a linear one works too (its exact response,
        :func:`vibcli.response`, is better).
    t : array_like, shape (N,)
        Times (s), ascending from 0 or later.
    x0, v0 : array_like of shape (n,), or {DOF name: value}, optional
        As :func:`vibcli.analysis.simulate.initial_state`.
    rtol, atol : float
        The integrator's relative and absolute tolerances (atol in m and m/s).

    Returns
    -------
    NonlinearResponse

    Examples
    --------
    >>> import vibcli
    >>> s = vibcli.loads("masses: {m: 1}\\nsprings: {k: {between: [ground, m], k: 1, cubic: 1e-6}}\\n")
    >>> r = nonlinear_response(s, [0.0, 3.141592653589793], x0=[1.0], v0=[0.0])
    >>> round(float(r.displacement[-1, 0]), 4)   # half a period of ω ≈ 1: x ≈ −1
    -1.0
    """
    times = _checked(system, t, rtol, atol)
    n = system.n
    x, v = initial_state(system, x0, v0)
    eq = _Equations(system)
    z = np.concatenate([x, v, [0.0, 0.0, 0.0]])
    modes = [nl.mode_at(x[list(nl.indices)], v[list(nl.indices)]) for nl in eq.pieces]
    modes, z = eq.settle(modes, 0.0, z)
    start = z[:2 * n].copy()
    out = np.empty((len(times), 2 * n + 3))
    acc = np.empty((len(times), n))
    filled, now, evaluations, switches, idle = 0, 0.0, 0, 0, 0
    end = float(times[-1])
    while True:
        forces, rhs, which, _, _ = eq.system_of(modes)
        first = filled
        events = eq.events(modes, forces, which)
        if end > now:
            sol = _solve(rhs, now, end, z, times[filled:], events, rtol, atol)
            evaluations += int(sol.nfev)
            out[filled:filled + len(sol.t)] = sol.y.T
            filled += len(sol.t)
        else:  # samples at the time reached (t = 0, or the last event's)
            sol = None
            ahead = times[filled:] <= now
            out[filled:filled + int(ahead.sum())] = z
            filled += int(ahead.sum())
        acc[first:filled] = eq.accelerations(times[first:filled], out[first:filled], modes)
        if sol is None or sol.status != 1:
            break
        hit = min((float(e[0]), k) for k, e in enumerate(sol.t_events) if len(e))
        k = hit[1]
        piece, mode = events[k].leads_to
        idle = idle + 1 if hit[0] <= now else 0
        switches += hit[0] > now  # (a mode corrected where the phase began is no switch)
        now, z = hit[0], np.asarray(sol.y_events[k][0], dtype=float)
        if switches > MAX_SWITCHES or idle > 50:
            many = f"{MAX_SWITCHES:,} switches" if idle <= 50 else "50 switches at one time"
            raise VibError(f"the integration stopped at t = {now:.6g} s: more than {many} (contacts or "
                           "stick–slip that chatter)")
        if mode is None:  # a stuck friction damper that the net force tears loose
            lam = forces(now, z)[2][which.index(piece)]
            mode = -int(np.sign(lam))
        modes[piece] = mode
        modes, z = eq.settle(modes, now, z)
    if not np.isfinite(out).all():
        raise VibError("the response grows beyond double range: the model is unstable (a softening spring "
                       "past its turning point?)")
    u, du, work, lost = out[:, :n], out[:, n:2 * n], out[:, 2 * n], out[:, 2 * n + 1]
    energy = _energy(eq, u, du)
    drift = None
    dissipative = any(p.dissipative for p in eq.pieces)
    if not system.loads and not system.is_damped and not dissipative and energy[0] > 0:
        drift = float(np.max(np.abs(energy - energy[0])) / energy[0])
    e0 = float(_energy(eq, start[None, :n], start[None, n:])[0])
    scale = max(e0, float(np.max(energy)), float(np.max(np.abs(work))), float(np.max(lost)))
    balance = float(np.max(np.abs(energy - e0 - work + lost)) / scale) if scale > 0 else 0.0
    return NonlinearResponse(times, u, du, acc, energy, drift, float(rtol), float(atol), evaluations,
                             work, lost, balance, e0, switches)


def _solve(rhs, start: float, end: float, z: np.ndarray, t_eval: np.ndarray, events: list, rtol: float,
           atol: float):
    """One phase of solve_ivp's DOP853 from ``start`` to ``end`` (or its first event); a failure is
    one VibError."""
    from scipy.integrate import solve_ivp

    with np.errstate(all="ignore"), warnings.catch_warnings():  # a failure is checked just below
        warnings.simplefilter("ignore", RuntimeWarning)
        sol = solve_ivp(rhs, (start, end), z, method="DOP853", t_eval=t_eval[t_eval >= start],
                        events=events or None, rtol=rtol, atol=atol, dense_output=False)
    if not sol.success:
        reached = f" at t = {float(sol.t[-1]):.6g} s" if len(sol.t) else ""
        raise VibError(f"the integration stopped{reached}: {sol.message} (a force beyond double range, "
                       "or a model that diverges: a softening spring past its turning point?)")
    return sol
