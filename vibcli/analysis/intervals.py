"""The closed form of a loaded response, interval by interval between the loads' breakpoints.

On each interval [a, b) the loads are a linear function α + β·τ (τ = t − a) plus sinusoids, so every
first-order coordinate (:mod:`vibcli.analysis.first_order`) is a particular solution (a polynomial
and sinusoids) plus K·e^{λτ} fitted to the exact state at a.  Gathered per DOF:

    xᵢ(t) = c₀ + c₁τ + c₂τ² + c₃τ³ + Σ (A + Bτ)·e^{−στ}·sin(ωτ + φ)

(ω = 0 for the non-oscillating terms, which are then written without the sine).  Only for loads of
a few breakpoints (steps, impulses, ramps, pulses, short tables): a long table or a periodic wave
has no such form worth printing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model.loads import harmonic_terms
from ..model.primitives import PeriodicWave, PiecewiseLinear, WindowedSine
from .damped import damping_matrix
from .loading import LoadResponse

__all__ = ["Interval", "Term", "intervals", "NoClosedForm", "MAX_INTERVALS"]

#: Most intervals printed; loads with more breakpoints get no printed closed form.
MAX_INTERVALS = 12


class NoClosedForm(Exception):
    """Why a loaded response has no printed closed form (``reason``: one clause, lower case)."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


@dataclass(frozen=True)
class Term:
    """(A + B·τ)·e^{−σ τ}·sin(ω τ + φ) (ω = 0: (A + Bτ)·e^{−στ}); ``amplitude`` A, ``rate`` B."""

    amplitude: float
    rate: float
    sigma: float
    omega: float
    phase: float


@dataclass(frozen=True, eq=False)
class Interval:
    """The response on start ≤ t < end (``end`` inf for the last): per DOF a polynomial in
    τ = t − start (``polynomial`` shape (n, 4): c₀…c₃) and ``terms`` (one list per DOF)."""

    start: float
    end: float
    polynomial: np.ndarray
    terms: list[list[Term]]

    def displacement(self, t: object) -> np.ndarray:
        """The printed form's value at times ``t`` (s, inside the interval), shape (N, n): for checks."""
        tau = np.atleast_1d(np.asarray(t, dtype=float)) - self.start
        out = np.polynomial.polynomial.polyval(tau, self.polynomial.T).T
        for i, terms in enumerate(self.terms):
            for term in terms:
                wave = np.sin(term.omega * tau + term.phase) if term.omega > 0 else 1.0
                out[:, i] += (term.amplitude + term.rate * tau) * np.exp(-term.sigma * tau) * wave
        return out


def breakpoints(terms: list, names: list[str] | None = None) -> list[float]:
    """The loads' breakpoints (s, > 0, sorted).

    Raises
    ------
    NoClosedForm
        A periodic wave among the loads, or more than ``MAX_INTERVALS - 1`` breakpoints.
    """
    out: set[float] = set()
    for i, (_, g) in enumerate(terms):
        if isinstance(g, PeriodicWave):
            raise NoClosedForm(f"{_name(names, i)} is a periodic wave, whose closed form is a Fourier series "
                               "of every harmonic")
        if isinstance(g, PiecewiseLinear):
            out.update(float(t) for t in g.times)
        elif isinstance(g, WindowedSine):
            out.update(t for t in (g.start, g.end) if math.isfinite(t))
    points = sorted(t for t in out if t > 0)
    if len(points) >= MAX_INTERVALS:
        raise NoClosedForm(f"the loads have {len(points):,} breakpoints (a long table); it is printed for "
                           f"at most {MAX_INTERVALS - 1}")
    return points


def _name(names: list[str] | None, i: int) -> str:
    return names[i] if names and i < len(names) else "a load"


def term_names(system, C: np.ndarray | None = None) -> list[str]:
    """The key of the load of each of ``time_terms(system, C)``, in its order (``forces.f1``, ``base``;
    ``C``: the damping matrix, for support motion)."""
    out: list[str] = []
    for load in system.loads:
        key = load.section if load.name == load.section else f"{load.section}.{load.name}"
        out += [key] * len(load.time_terms(system, C))
    return out


class _Collector:
    """Per-DOF polynomial coefficients and grouped exponential/sinusoidal terms."""

    def __init__(self, n: int) -> None:
        self.poly = np.zeros((n, 4))
        self.groups: dict[tuple[float, float, int], np.ndarray] = {}  # (σ, |ω|, power) → (n, 2) C, S

    def exp(self, coefficient: np.ndarray, lam: complex, power: int = 0) -> None:
        """Re(coefficient (n,) · τ^power · e^{λτ})."""
        sigma, w = -lam.real + 0.0, lam.imag
        if w == 0 and sigma == 0:
            self.poly[:, power] += coefficient.real
            return
        key = (round(sigma, 12), round(abs(w), 12), power)
        acc = self.groups.setdefault(key, np.zeros((len(coefficient), 2)))
        acc[:, 0] += coefficient.real
        acc[:, 1] += -coefficient.imag if w >= 0 else coefficient.imag

    def finish(self) -> tuple[np.ndarray, list[list[Term]]] | None:
        """(polynomial (n, 4), terms per DOF), parts below 1e3·eps of the largest dropped; None when
        an (A + Bτ) term mixes phases (not printed)."""
        scale = max([float(np.abs(self.poly).max(initial=0))]
                    + [float(np.abs(acc).max(initial=0)) for acc in self.groups.values()] + [1e-300])
        tol = 1e3 * np.finfo(float).eps * scale
        poly = np.where(np.abs(self.poly) <= tol, 0.0, self.poly) + 0.0
        n = self.poly.shape[0]
        out: list[list[Term]] = [[] for _ in range(n)]
        merged: dict[tuple[float, float], dict[int, np.ndarray]] = {}
        for (sigma, w, power), acc in self.groups.items():
            merged.setdefault((sigma, w), {})[power] = acc
        for (sigma, w), by_power in sorted(merged.items(), key=lambda kv: (kv[0][1], kv[0][0])):
            for i in range(n):
                a, b = by_power.get(0, np.zeros((n, 2)))[i], by_power.get(1, np.zeros((n, 2)))[i]
                if w == 0:
                    amp, rate, phase = a[0], b[0], math.pi / 2
                else:  # C cos + S sin = A sin(ωτ + φ): A cos φ = S, A sin φ = C
                    amp, phase = math.hypot(a[0], a[1]), math.atan2(a[0], a[1])
                    rate = math.hypot(b[0], b[1])
                    if rate > tol and abs(amp) > tol and abs(math.atan2(b[0], b[1]) - phase) > 1e-9:
                        return None
                    if amp <= tol and rate > tol:
                        phase = math.atan2(b[0], b[1])
                    if phase > math.pi / 2 or phase <= -math.pi / 2:
                        phase -= math.copysign(math.pi, phase)
                        amp, rate = -amp, -rate
                if abs(amp) > tol or abs(rate) > tol:
                    out[i].append(Term(amp if abs(amp) > tol else 0.0, rate if abs(rate) > tol else 0.0,
                                       sigma, w, phase))
        return poly, out


def _interval_loads(terms: list, a: float, names: list[str] | None = None
                    ) -> tuple[np.ndarray, np.ndarray, list[tuple[np.ndarray, float, str]]]:
    """(α (n,), β (n,), [(phasor P (n,), ω, the load's key)]): f = α + βτ + Σ Im(P e^{iωτ}) just
    after a."""
    n = len(terms[0][0]) if terms else 0
    alpha, beta = np.zeros(n), np.zeros(n)
    sines = []
    for i, (vec, g) in enumerate(terms):
        if isinstance(g, PiecewiseLinear):
            k = int(np.searchsorted(g.times, a, side="right")) - 1
            if k >= 0:
                c, w = g.ramp(np.array([k]), np.array([a - g.times[k]]))
                alpha += vec * (g.values[k] + c[0] * w[0])
                if not math.isfinite(g.slopes[k]):
                    span = g.times[k + 1] - g.times[k]
                    raise NoClosedForm(f"{_name(names, i)} rises by {g.rises[k]:.3g} in {span:.3g} s (from "
                                       f"t = {g.times[k]:.6g} s): its slope, which the printed form holds, "
                                       "is beyond double range")
                beta += vec * g.slopes[k]
        elif g.start <= a < g.end:
            sines.append((vec * g.amplitude * np.exp(1j * (g.phase + g.omega * (a - g.start))), g.omega,
                          _name(names, i)))
    return alpha, beta, sines


def _resonance(name: str, w: float) -> NoClosedForm:
    return NoClosedForm(f"{name} drives the undamped system at its natural frequency {w:.6g} rad/s "
                        f"({w / (2 * math.pi):.6g} Hz): a resonance, whose response grows as t·sin(ωt)")


def _simple(col: _Collector, b, eta0: np.ndarray, alpha, beta, sines) -> None:
    for c, lam in enumerate(b.lam):
        g = b.gain[c]
        ga, gb = g @ alpha, g @ beta
        if lam != 0:
            p0, p1, p2 = -ga / lam - gb / lam**2, -gb / lam, 0.0
        else:
            p0, p1, p2 = 0.0, ga, gb / 2
        k = eta0[c] - p0
        for P, w, name in sines:
            for nu, d in ((w, g @ P / 2j), (-w, -(g @ P.conj()) / 2j)):
                if abs(1j * nu - lam) <= 1e-12 * max(abs(lam), abs(nu)):
                    raise _resonance(name, w)
                D = d / (1j * nu - lam)
                k -= D
                col.exp(b.out_x[:, c] * D, 1j * nu)
        col.exp(b.out_x[:, c] * k, lam)
        for power, pc in enumerate((p0, p1, p2)):
            col.poly[:, power] += (b.out_x[:, c] * pc).real


def _jordan(col: _Collector, b, xi0, zeta0, alpha, beta, sines) -> None:
    for j, mu in enumerate(b.mu):
        h = b.jgain[j]
        ha, hb = h @ alpha, h @ beta
        if mu != 0:
            z0, z1 = -ha / mu - hb / mu**2, -hb / mu  # ζ_p = z0 + z1 τ; ξ_p = −z0/μ − z1/μ² − (z1/μ)τ
            poly_xi = [-z0 / mu - z1 / mu**2, -z1 / mu, 0.0, 0.0]
            zp0 = z0
        else:
            poly_xi, zp0 = [0.0, 0.0, ha / 2, hb / 6], 0.0
        k1, k2 = zeta0[j] - zp0, xi0[j] - poly_xi[0]
        for P, w, name in sines:
            for nu, d in ((w, h @ P / 2j), (-w, -(h @ P.conj()) / 2j)):
                if abs(1j * nu - mu) <= 1e-12 * max(abs(mu), abs(nu)):
                    raise _resonance(name, w)
                zd, xd = d / (1j * nu - mu), d / (1j * nu - mu) ** 2
                k1, k2 = k1 - zd, k2 - xd
                col.exp(b.jout[:, j] * xd, 1j * nu)
        col.exp(b.jout[:, j] * k2, mu)
        col.exp(b.jout[:, j] * k1, mu, power=1)
        for power, pc in enumerate(poly_xi):
            col.poly[:, power] += (b.jout[:, j] * pc).real


def intervals(solution) -> list[Interval]:
    """The closed form of ``solution`` (a :class:`~vibcli.analysis.simulate.Solution` with time-
    domain loads) on each interval between breakpoints.

    Parameters
    ----------
    solution : Solution
        Its ``loading`` holds the first-order form and the load terms.

    Raises
    ------
    NoClosedForm
        Saying why there is none to print: defective damped modes, a periodic wave, too many
        breakpoints, a resonance (a sine at a natural frequency of the undamped system), a load
        rising faster than double range, or (A + Bt) terms of two phases at a double root.
    """
    loading = solution.loading
    if not isinstance(loading, LoadResponse):  # loading_dense: no sum of modal terms to print
        raise NoClosedForm("the damped modes are defective (non-proportional damping at critical): the "
                           "response is not a sum of modal terms")
    terms = list(loading.terms)
    system = solution.system
    C = damping_matrix(system) if system.is_damped else None
    names = term_names(system, C)
    harmonic = harmonic_terms(system, C)
    harmonic_names = [next((f"{load.section}.{load.name}" if load.name != load.section else load.section
                            for load in system.loads if w in load.frequencies), "a harmonic load")
                      for _, w in harmonic]
    points = breakpoints(terms, names)
    b = loading.basis
    starts = [0.0, *points]
    ends = [*points, math.inf]
    state = solution.evaluate(np.array(starts), derivatives=1)
    out = []
    for k, (a, end) in enumerate(zip(starts, ends)):
        alpha, beta, sines = _interval_loads(terms, a, names)
        sines += [(F * np.exp(1j * w * a), w, name) for (F, w), name in zip(harmonic, harmonic_names)]
        eta0, xi0, zeta0 = b.coordinates(state.displacement[k], state.velocity[k])
        col = _Collector(b.n)
        _simple(col, b, eta0, alpha, beta, sines)
        _jordan(col, b, xi0, zeta0, alpha, beta, sines)
        done = col.finish()
        if done is None:
            raise NoClosedForm("a double root (a critically damped mode) gives (A + Bt)·e^(−σt)·sin(ωt + φ) "
                               "terms of two phases, which the printed form does not hold")
        numbers = [*done[0].ravel(), *(v for terms in done[1] for t in terms for v in (t.amplitude, t.rate))]
        if not all(math.isfinite(v) for v in numbers):
            raise NoClosedForm(f"its coefficients on t ≥ {a:g} s are beyond double range (the system's "
                               "values span too many orders of magnitude)")
        out.append(Interval(a, end, *done))
    return out
