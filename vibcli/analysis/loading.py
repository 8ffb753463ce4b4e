"""The exact response to time-domain loads, from rest: closed forms and exact marches, no integrator.

Each load term is a spatial vector b (n,) times a primitive g(t) (:mod:`vibcli.model.primitives`); in
the first-order modal form (:mod:`vibcli.analysis.first_order`) each coordinate obeys
η̇ = λη + β g(t), β = G b, so η = β ψ with ψ the response of η̇ = λη + g from rest:

* :class:`~vibcli.model.primitives.PiecewiseLinear` (steps, ramps, impulses, rectangular and
  triangular pulses, tables): the ramp-invariant transition of each piece, exact —
  ψₖ₊₁ = e^{λh}ψₖ + fₖ·hφ₁(λh) + sₖ·h²φ₂(λh) (+ the impulse at the breakpoint) — marched once over
  the breakpoints (O(rows) per coordinate, by scaled partial sums for all coordinates at once when
  the rows are equally spaced), and between them ψ(t) = e^{λτ}ψₖ + fₖτφ₁(λτ) + sₖτ²φ₂(λτ) at any output time
  (O(samples)).  This is the modal Duhamel integral of each linear segment (pyyeti's SolveUnc,
  Nigam–Jennings); with non-proportional damping the same on the complex modes of the state
  matrix.
* :class:`~vibcli.model.primitives.WindowedSine` (half-sine pulses): ψ(s) = Σ± e^{±iωs}·sφ₁((λ ∓ iω)s)
  inside the window, free decay after it.
* :class:`~vibcli.model.primitives.PeriodicWave` (square, triangle, sawtooth): the transition over one
  period γ; after n periods ψ(nT) = γ(1 − e^{nλT})/(1 − e^{λT}) — the periodic steady state
  γ/(1 − e^{λT}) less its decaying transient — then the pieces of the period.
* Jordan chains (free rigid-body modes, critical damping): ξ is ∂/∂μ of ζ's response — for a step
  τ²(φ₁ − φ₂)(μτ), for a ramp τ³(φ₂ − 2φ₃)(μτ), as φₖ' = φₖ − kφₖ₊₁ (polynomials in t for μ = 0).

A new primitive is one more ``_response_*`` function here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model.primitives import PeriodicWave, PiecewiseLinear, WindowedSine
from .first_order import FirstOrder, phi_functions

__all__ = ["LoadResponse", "load_response"]

#: Complex values held at once by one march (rows × coordinates): bounds the memory (16 MiB, under
#: glibc's largest mmap threshold: the arrays of one block are reused from the heap by the next).
_BUDGET = 2**20
_CHECKPOINT = 1024  # rows between stored states of a march


def _powers(z: np.ndarray, first: int, count: int) -> np.ndarray:
    """e^{m z} for m = first … first + count − 1 and z (q,): shape (count, q), from √count·q
    exponentials (coarse × fine products: each value a product of two correctly rounded ones)."""
    step = max(1, int(math.isqrt(max(count - 1, 0))) + 1)
    coarse = np.exp(np.multiply.outer(first + step * np.arange(-(-count // step)), z))
    fine = np.exp(np.multiply.outer(np.arange(step), z))
    return (coarse[:, None, :] * fine[None, :, :]).reshape(-1, len(z))[:count]


#: Largest decay per block of the scaled sums of :func:`_geometric` (e^600 stays in double range).
_SPAN = 600.0
#: Rows per block of those sums: the powers e^{±jz} are computed once for all blocks, and a block
#: (512 rows × 200 complex coordinates, 1.6 MB) stays in the processor's cache through its three passes.
_ROWS = 512
#: Coordinates that decay by more than this per step (|e^z| < 2e-4) are summed directly.
_FAST = 8.5


class _Drive:
    """The drive of a table's march, u_k = Σⱼ pieces[k, j]·coef[j] (pieces real (R, k), coef complex
    (k, q)), formed block by block into a given array by real products and sums: no BLAS call per block
    (a threaded BLAS spends more waking its threads than on a 512 × 2 × 200 product)."""

    def __init__(self, pieces: np.ndarray, coef: np.ndarray) -> None:
        self.pieces, self.coef = pieces, coef
        self._cols: object = None

    def __call__(self, a: int, b: int, cols, out: np.ndarray) -> np.ndarray:
        if self._cols is not cols:  # coef's columns as (re, im) pairs, once per march
            self._cols = cols
            self._pairs = np.ascontiguousarray(self.coef[:, cols]).view(np.float64)
            self._scratch = np.empty((out.shape[0], self._pairs.shape[1]))
        pairs, rows = self._pairs, self.pieces[a:b]
        real = out.view(np.float64)
        np.multiply(rows[:, :1], pairs[0], out=real)
        scratch = self._scratch[:b - a]
        for j in range(1, pairs.shape[0]):
            np.multiply(rows[:, j:j + 1], pairs[j], out=scratch)
            real += scratch
        return out


def _geometric(z: np.ndarray, u, y0: np.ndarray, rows: int | None = None,
               out: np.ndarray | None = None) -> np.ndarray:
    """y_{k+1} = e^{z} y_k + u_k for k = 0 … R − 1 from y_0 = ``y0``: y_1 … y_R, shape (R, q).

    ``u`` is the drive, shape (R, q), or a function ``u(a, b, cols, block)`` writing its rows a … b − 1
    and columns ``cols`` (a slice or an index array) into ``block`` (complex, (b − a, len(cols)))
    and returning it, so that it is formed block by block, in cache; then ``rows`` is R.  ``out``, if
    given, is the (R, q) complex array written and returned.

    Each coordinate (z (q,), Re z ≤ 0) by scaled partial sums, y_{a+j} = e^{jz}(y_a + Σ_{i<j}
    e^{−(i+1)z}u_{a+i}), in blocks short enough that e^{−jz} stays in range — a reordering of the
    exact recurrence with the same rounding (relative error ~eps); coordinates decaying faster than
    e^{−8.5} per step by the few terms that matter (the rest is below 1e-18).  The blocks reuse one
    array (no memory mapped afresh per block).
    """
    formed = callable(u)
    R, q = (rows, len(z)) if formed else u.shape
    assert R is not None  # a drive formed block by block comes with its row count
    out = np.empty((R, q), dtype=complex) if out is None else out
    decay = np.maximum(-z.real, 0.0)
    fast = decay > _FAST
    slow = np.flatnonzero(~fast)
    if slow.size:
        every = slow.size == q
        cols = slice(None) if every else slow
        zs = z[cols]
        length = int(min(R, _ROWS, max(1, _SPAN // max(float(decay[cols].max()), 1e-300))))
        down = _powers(-zs, 1, length)  # e^{−(i+1)z}, i = 0 … length − 1
        up = _powers(zs, 1, length)  # e^{(j+1)z}
        buffer = np.empty((length, len(zs)), dtype=complex)
        y = y0[cols]
        for a in range(0, R, length):
            b = min(a + length, R)
            block = buffer[:b - a]
            if formed:
                u(a, b, cols, block)
                block *= down[:b - a]  # u_{a+i} e^{−(i+1)z}
            else:
                np.multiply(u[a:b, cols], down[:b - a], out=block)
            block[0] += y
            target = out[a:b] if every else block
            np.cumsum(block, axis=0, out=target)
            target *= up[:b - a]
            if not every:
                out[a:b, cols] = target
            y = target[-1].copy()  # (the buffer is the next block's)
    for j in np.flatnonzero(fast):  # y_{k+1} = Σ_m e^{mz} u_{k−m} (+ e^{(k+1)z} y_0 early on)
        e = np.exp(z[j])
        terms = int(math.ceil(41.5 / decay[j]))
        src = u(0, R, [j], np.empty((R, 1), dtype=complex))[:, 0] if formed else u[:, j]
        col = src.copy()
        power = 1.0 + 0j
        for m in range(1, terms + 1):
            power *= e
            col[m:] += power * src[:-m] if m < R else 0
        col[:terms] += np.exp(z[j] * np.arange(1, min(terms, R) + 1)) * y0[j]
        out[:, j] = col
    return out


def _unique_phis(tau: np.ndarray, lam: np.ndarray, kmax: int, ramp: bool = False) -> list[np.ndarray]:
    """φ₀…φ_kmax(λτ)·τᵏ for τ (S,) and λ (q,): shape (S, q) each, computed once per distinct τ.

    With ``ramp``, φₖ·τᵏ⁻¹ for k ≥ 2 instead: the terms a ramp multiplies by its rise over τ
    (s·τᵏφₖ = (s·τ)·τᵏ⁻¹φₖ), which neither underflow (τ² of 1e-300 s) nor meet an infinite slope."""
    inverse: np.ndarray | None
    values, inverse = np.unique(tau, return_inverse=True)
    if 2 * len(values) > len(tau):
        values, inverse = tau, None
    out = phi_functions(np.multiply.outer(values, lam), kmax)
    column = values[:, None]
    for k in range(1, kmax + 1):
        out[k] *= column ** (k - 1 if ramp and k >= 2 else k)
    return out if inverse is None else [o[inverse] for o in out]


@dataclass(frozen=True, eq=False)
class _Chain:
    """λ of simple coordinates and μ of Jordan chains, stacked: (λ..., μ...) and the count p."""

    lam: np.ndarray
    p: int


class _Table:
    """The march of one PiecewiseLinear for every coordinate, with checkpoints every 1024 rows."""

    def __init__(self, g: PiecewiseLinear, chain: _Chain) -> None:
        self.g = g
        self.chain = chain
        t = g.times
        self.h = np.diff(t)
        # rows on an equally spaced grid to rounding (|t_k − t_0 − k·h| ≤ 1e-13·max|t|): one transition
        self.uniform = len(self.h) > 0 and bool(np.all(np.abs(t - (t[0] + (t[-1] - t[0]) / (len(t) - 1)
                                                                    * np.arange(len(t))))
                                                       <= 1e-13 * max(abs(t[0]), abs(t[-1]))))
        if self.uniform:
            self.h = np.full(len(self.h), (t[-1] - t[0]) / (len(t) - 1))
        q = len(chain.lam)
        #: states just after breakpoints 0, 1024, 2048, …, marched on first need (each row once when
        #: the output times come in order, as the grid's blocks do)
        self.checkpoints = [(np.full(q, g.impulses[0], dtype=complex), np.zeros(q - chain.p, dtype=complex))]

    def _phis(self, tau: np.ndarray) -> list:
        """e^{λτ}, τφ₁, τφ₂ and (for Jordan chains only, else None) τ²φ₃ of every coordinate: a
        step's value multiplies τφ₁, a ramp's rise over τ the others (see :func:`_unique_phis`)."""
        jordan = len(self.chain.lam) > self.chain.p
        out = _unique_phis(tau, self.chain.lam, 3 if jordan else 2, ramp=True)
        return out if jordan else [*out, None]

    def _pieces(self, rows: slice) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Transition E (R, q), forced increments of ψ and ξ (R, q) over rows[k] → rows[k]+1
        (for equally spaced rows E is (1, q) and the increments are built by the march).  Every
        piece marched ends: its rise r = s·h (finite where the slope is not) multiplies
        τφ₂ and τ²φ₃, so s·τ²φ₂ = r·τφ₂ without forming s."""
        p = self.chain.p
        h = self.h[rows]
        f, r = self.g.values[rows][:, None], self.g.rises[rows][:, None]
        e, p1, q2, q3 = self._phis(h[:1] if self.uniform else h)
        if self.uniform:
            return e, p1, q2, q3
        u = f * p1 + r * q2
        w = np.zeros_like(u)
        if q3 is not None:  # ξ of the Jordan chains: τ²(φ₁ − φ₂) and τ³(φ₂ − 2φ₃) (∂/∂μ of ζ's)
            hh = h[:, None]
            w[:, p:] = f * (hh * p1[:, p:] - hh * q2[:, p:]) + r * (hh * q2[:, p:] - 2 * q3[:, p:])
        return e, u, w, h

    def _uniform(self, psi: np.ndarray, xi: np.ndarray, rows: slice,
                 out: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The march over equally spaced rows: one geometric recurrence per coordinate, solved for
        all coordinates at once (:func:`_geometric`), ψ into ``out``."""
        e, p1, q2, q3 = (None if v is None else v[0] for v in self._pieces(rows))
        p = self.chain.p
        f, r = self.g.values[rows][:, None], self.g.rises[rows][:, None]
        imp = self.g.impulses[rows.start + 1: rows.stop + 1][:, None]
        h = self.h[0]
        z = self.chain.lam * h
        # the drive f·hφ₁ + r·hφ₂ (+ the impulse), formed per block of rows; no impulse column when none
        with_impulses = bool(imp.any())
        pieces = np.column_stack([f, r, imp] if with_impulses else [f, r])
        coef = np.vstack([p1, q2, np.ones_like(p1)] if with_impulses else [p1, q2])
        out = _geometric(z, _Drive(pieces, coef), psi, len(f), out)
        if len(z) == p:
            return out, np.zeros((len(f), 0), dtype=complex)
        prev = np.concatenate([psi[None, p:], out[:-1, p:]])  # ζ just after the previous breakpoint
        drive = e[p:] * h * prev + f * (h * p1[p:] - h * q2[p:]) + r * (h * q2[p:] - 2 * q3[p:])
        return out, _geometric(z[p:], drive, xi)

    def _step(self, psi: np.ndarray, xi: np.ndarray, rows: slice,
              out: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """States just after each breakpoint rows.start+1 … rows.stop (impulses included); ψ's are
        written into ``out`` (shape (rows, q), complex) when it is given."""
        if out is None:
            out = np.empty((rows.stop - rows.start, len(psi)), dtype=complex)
        if self.uniform and rows.stop > rows.start:
            return self._uniform(psi, xi, rows, out)
        e, u, w, h = self._pieces(rows)
        p = self.chain.p
        imp = self.g.impulses[rows.start + 1: rows.stop + 1][:, None]
        n_rows, q = u.shape
        out_psi = out
        out_xi = np.zeros((n_rows, q - p), dtype=complex)
        for k in range(n_rows):
            new = e[k] * psi + u[k]
            if q > p:
                xi = e[k, p:] * (xi + h[k] * psi[p:]) + w[k, p:]
                out_xi[k] = xi
            psi = new + imp[k]
            out_psi[k] = psi
        return out_psi, out_xi

    def _record(self, base: int, ps: np.ndarray, xs: np.ndarray) -> None:
        """Keep the checkpoints a march from breakpoint ``base`` passed (ps[i]: after base + 1 + i)."""
        while True:
            i = len(self.checkpoints) * _CHECKPOINT - base - 1
            if not 0 <= i < len(ps):
                return
            self.checkpoints.append((ps[i].copy(), xs[i].copy()))

    def states(self, k0: int, k1: int) -> tuple[np.ndarray, np.ndarray]:
        """ψ and ξ just after breakpoints k0 … k1 (inclusive), shape (k1 − k0 + 1, q) each."""
        c = k0 // _CHECKPOINT
        block = max(_CHECKPOINT, _BUDGET // max(len(self.chain.lam), 1))
        while len(self.checkpoints) <= c:  # march (in bounded blocks) to the checkpoint needed
            base = (len(self.checkpoints) - 1) * _CHECKPOINT
            stop = min(c * _CHECKPOINT, base + block)
            self._record(base, *self._step(*self.checkpoints[-1], slice(base, stop)))
        psi, xi = self.checkpoints[c]
        base = c * _CHECKPOINT
        ps = np.empty((k1 - base + 1, len(psi)), dtype=complex)  # the checkpoint's state, then the march's
        ps[0] = psi
        xs = np.zeros((0, len(xi)), dtype=complex)
        if k1 > base:
            _, xs = self._step(psi, xi, slice(base, k1), ps[1:])
            self._record(base, ps[1:], xs)
        xs = np.concatenate([xi[None, :], xs])
        return ps[k0 - base:], xs[k0 - base:]

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """ψ(t) (S, q) and ξ(t) (S, r) for sorted times t: new arrays (the caller may change them)."""
        lam, p = self.chain.lam, self.chain.p
        q = len(lam)
        k = np.searchsorted(self.g.times, t, side="right") - 1
        step = max(1, _BUDGET // max(q, 1))
        i = int(np.searchsorted(k, 0))
        if i == 0 and len(t) and k[-1] < k[0] + step:  # one piece of march (the grid's blocks): as it is
            return self._chunk(t, k)
        psi = np.zeros((len(t), q), dtype=complex)
        xi = np.zeros((len(t), q - p), dtype=complex)
        while i < len(t):
            j = int(np.searchsorted(k, k[i] + step))
            psi[i:j], xi[i:j] = self._chunk(t[i:j], k[i:j])
            i = j
        return psi, xi

    def _chunk(self, t: np.ndarray, k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """ψ and ξ at sorted times t after breakpoints k (k[0] ≥ 0, k[-1] − k[0] < the march's block)."""
        p, q = self.chain.p, len(self.chain.lam)
        k0 = int(k[0])
        states, xstates = self.states(k0, int(k[-1]))
        kk = k - k0
        tau = t - self.g.times[k]
        if kk[-1] == len(kk) - 1:  # a sample after every breakpoint: the march's states themselves
            psi, xi = states, xstates.copy()
        else:
            psi, xi = states[kk], xstates[kk]
        inside = np.flatnonzero(tau != 0)  # at a breakpoint the state is the march's
        if inside.size:
            tau, kk, rows = tau[inside], kk[inside], k[inside]
            e, p1, q2, q3 = self._phis(tau)
            c, w = self.g.ramp(rows, tau)  # the rise over τ, c·w = s·τ, without forming s
            f, r = self.g.values[rows][:, None], (c * w)[:, None]
            psi0 = states[kk]
            if q > p:
                tt = tau[:, None]
                ramp = f * (tt * p1[:, p:] - tt * q2[:, p:]) + r * (tt * q2[:, p:] - 2 * q3[:, p:])
                xi[inside] = e[:, p:] * (xstates[kk] + tt * psi0[:, p:]) + ramp
            e *= psi0  # e·ψ₀ + f·τφ₁ + r·τφ₂, in place
            p1 *= f
            q2 *= r
            e += p1
            e += q2
            psi[inside] = e
        return psi, xi


def _response_sine(g: WindowedSine, chain: _Chain, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """ψ(t), ξ(t) of a windowed sine from rest (see the module docstring)."""
    lam, p = chain.lam, chain.p
    width = g.end - g.start

    def inside(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        psi = np.zeros((len(s), len(lam)), dtype=complex)
        xi = np.zeros((len(s), len(lam) - p), dtype=complex)
        for sign in (1, -1):
            c = g.amplitude / 2j * sign * np.exp(sign * 1j * g.phase)
            rot = np.exp(sign * 1j * g.omega * s)[:, None]
            _, p1, p2 = _unique_phis(s, lam - sign * 1j * g.omega, 2)
            psi += c * rot * p1
            xi += c * rot * (s[:, None] * p1[:, p:] - p2[:, p:])  # s²(φ₁ − φ₂): ∂/∂μ of ψ
        return psi, xi

    s = np.maximum(t - g.start, 0.0)
    before = t < g.start
    if math.isfinite(width):
        after = s >= width
        psi, xi = inside(np.minimum(s, width))
        if after.any():
            d = s[after] - width
            e = np.exp(np.multiply.outer(d, lam))
            xi[after] = e[:, p:] * (xi[after] + d[:, None] * psi[after][:, p:])
            psi[after] = e * psi[after]
    else:
        psi, xi = inside(s)
    psi[before] = 0
    xi[before] = 0
    return psi, xi


def _response_periodic(g: PeriodicWave, chain: _Chain, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """ψ(t), ξ(t) of a periodic wave started at t = 0 from rest."""
    lam, p = chain.lam, chain.p
    T = g.period
    period = _Table(g.pieces, chain)
    gamma, gxi = _periodic_end(period, T)
    n = np.floor(t / T)
    tau = t - n * T
    wrap = tau >= T
    n, tau = np.where(wrap, n + 1, n), np.where(wrap, tau - T, tau)
    tau = np.maximum(tau, 0.0)
    z = lam * T
    nz = np.multiply.outer(n, z)
    with np.errstate(divide="ignore", invalid="ignore"):
        count = np.where(z == 0, n[:, None], np.expm1(nz) / np.expm1(z))
    psi_n = gamma * count  # ψ(nT⁻), (S, q)
    xi_n = np.zeros((len(t), len(lam) - p), dtype=complex)
    if len(lam) > p:
        mu = lam[p:]
        e = np.exp(mu * T)
        nn = n[:, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            sp_xi = gxi / (1 - e) + e * T * gamma[p:] / (1 - e) ** 2
            sp_z = gamma[p:] / (1 - e)
            en = np.exp(nz[:, p:])
            steady = sp_xi - en * (sp_xi + nn * T * sp_z)  # (I − Φⁿ)(I − Φ)⁻¹γ, ξ part
        zero = mu == 0
        xi_n = np.where(zero, nn * gxi + T * gamma[p:] * nn * (nn - 1) / 2, steady)
    order = np.argsort(tau, kind="stable")
    rest_psi, rest_xi = period.evaluate(tau[order])
    undo = np.empty_like(order)
    undo[order] = np.arange(len(order))
    rest_psi, rest_xi = rest_psi[undo], rest_xi[undo]
    e = _unique_phis(tau, lam, 0)[0]
    psi = e * psi_n + rest_psi
    xi = e[:, p:] * (xi_n + tau[:, None] * psi_n[:, p:]) + rest_xi
    before = t < 0
    psi[before] = 0
    xi[before] = 0
    return psi, xi


def _periodic_end(period: _Table, T: float) -> tuple[np.ndarray, np.ndarray]:
    """γ: ψ and ξ after one whole period from rest (at T⁻, the next period's impulse excluded)."""
    g = period.g
    k = len(g.times) - 1
    states, xstates = period.states(k, k)
    tau = np.array([T - g.times[k]])
    lam, p = period.chain.lam, period.chain.p
    e, p1, p2, p3 = _unique_phis(tau, lam, 3)
    f, s = g.values[k], g.slopes[k]
    psi = e[0] * states[0] + f * p1[0] + s * p2[0]
    h = tau[0]
    xi = (e[0, p:] * (xstates[0] + h * states[0, p:]) + f * (h * p1[0, p:] - p2[0, p:])
          + s * (h * p2[0, p:] - 2 * p3[0, p:]))
    return psi, xi


@dataclass(frozen=True, eq=False)
class LoadResponse:
    """The exact response to the time-domain loads of a system, from rest at t = 0⁻.

    Attributes
    ----------
    basis : FirstOrder
    terms : tuple of (vector (n,), primitive)
        The loads' right-hand side, f(t) = Σ b·g(t) (N).
    """

    basis: FirstOrder
    terms: tuple
    _tables: tuple

    def force(self, t: np.ndarray) -> np.ndarray:
        """f(t) (N), shape (S, n), impulses not counted."""
        out = np.zeros((len(t), self.basis.n))
        for vec, g in self.terms:
            out += np.multiply.outer(g.value(t), vec)
        return out

    def evaluate(self, t: object, derivatives: int = 2) -> tuple[np.ndarray, np.ndarray | None,
                                                                 np.ndarray | None]:
        """x (m), ẋ (m/s), ẍ (m/s²) at times ``t`` (S,), each (S, n); ẋ only if ``derivatives`` ≥ 1
        and ẍ (from the equation of motion) only if it is 2, else None."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        b = self.basis
        x = np.empty((len(t), b.n))
        v = np.empty((len(t), b.n)) if derivatives >= 1 else None
        block = max(1, _BUDGET // max(len(b.lam) + len(b.mu), 1))  # bounded memory: the coordinates
        for s in range(0, len(t), block):  # of at most _BUDGET values at once
            self._fill(t[s:s + block], x[s:s + block], None if v is None else v[s:s + block])
        if derivatives < 2:
            return x, v, None
        return x, v, self.force(t) @ b.minv.T - v @ b.minv_c.T - x @ b.minv_k.T

    def _fill(self, t: np.ndarray, x: np.ndarray, v: np.ndarray | None) -> None:
        """x (and v unless None) at times t, written into the given rows (S, n)."""
        b = self.basis
        ordered = len(t) < 2 or bool(np.all(t[1:] >= t[:-1]))  # the grid's blocks are: no sorting
        order = None if ordered else np.argsort(t, kind="stable")
        eta, xi, zeta = self._coordinates(t if order is None else t[order])
        _real_product(eta, b.out_x, x)
        if v is not None:
            _real_product(eta, b.out_v, v)
        if len(b.mu):
            x += _real_product(xi, b.jout)
            if v is not None:
                v += _real_product(xi * b.mu + zeta, b.jout)
        if order is not None:
            undo = np.empty_like(order)
            undo[order] = np.arange(len(order))
            x[:] = x[undo]
            if v is not None:
                v[:] = v[undo]

    def _coordinates(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """η (S, p), ξ and ζ (S, r) at sorted times t: the loads' terms summed."""
        b = self.basis
        p, r = len(b.lam), len(b.mu)
        eta = xi = zeta = None
        chain = _Chain(np.concatenate([b.lam, b.mu]), p)
        for (vec, g), table in zip(self.terms, self._tables):
            beta = np.concatenate([b.gain @ vec, b.jgain @ vec])
            if table is not None:
                psi, x = table.evaluate(t)
            elif isinstance(g, WindowedSine):
                psi, x = _response_sine(g, chain, t)
            else:
                psi, x = _response_periodic(g, chain, t)
            psi *= beta  # new arrays: scaled in place
            x *= beta[p:]
            if eta is None:
                eta, zeta, xi = psi[:, :p], psi[:, p:], x
            else:
                eta += psi[:, :p]
                zeta += psi[:, p:]
                xi += x
        if eta is None:
            return (np.zeros((len(t), p), dtype=complex), np.zeros((len(t), r), dtype=complex),
                    np.zeros((len(t), r), dtype=complex))
        assert xi is not None and zeta is not None  # set with eta
        return eta, xi, zeta


def _real_product(c: np.ndarray, out: np.ndarray, dest: np.ndarray | None = None) -> np.ndarray:
    """Re(c @ outᵀ) for c (S, q) complex and out (n, q) complex, by one real matrix product (into
    ``dest`` (S, n), contiguous rows, when given): of Im c alone when ``out`` is imaginary (under-damped
    and undamped modes), of Re c when it is real, else of c's (re, im) pairs as they lie in memory,
    (S, 2q), with the rows (Re out, −Im out) interleaved."""
    has_re, has_im = bool(out.real.any()), bool(out.imag.any())
    if c.shape[1] == 0 or not (has_re or has_im):
        result = np.zeros((c.shape[0], out.shape[0])) if dest is None else dest
        result[...] = 0.0
        return result
    if not has_re:
        return np.matmul(np.ascontiguousarray(c.imag), -out.imag.T, out=dest)
    if not has_im:
        return np.matmul(np.ascontiguousarray(c.real), out.real.T, out=dest)
    pairs = np.empty((2 * out.shape[1], out.shape[0]))
    pairs[0::2], pairs[1::2] = out.real.T, -out.imag.T
    return np.matmul(np.ascontiguousarray(c).view(np.float64), pairs, out=dest)


def load_response(basis: FirstOrder, terms: list) -> LoadResponse:
    """The exact response from rest to ``terms``: (vector (n,), primitive) pairs (see the module
    docstring); the marches over breakpoints are done here, once.

    Parameters
    ----------
    basis : FirstOrder
        The system's first-order modal form.
    terms : list of (ndarray (n,), primitive)
        The right-hand side f(t) = Σ b·g(t) in N.
    """
    chain = _Chain(np.concatenate([basis.lam, basis.mu]), len(basis.lam))
    tables = tuple(_Table(g, chain) if isinstance(g, PiecewiseLinear) else None for _, g in terms)
    return LoadResponse(basis, tuple(terms), tables)
