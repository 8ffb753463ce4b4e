"""Mode shapes of one uniform member: element-wise exact states, no overflow at any βL.

A mode is stored as the scaled state z̃ₑ at the left node of each of the n equal elements the
root needed (from the null vector of the banded dynamic stiffness K(λ), or, on one element,
of the end-condition matrix of the transfer matrix); in between, z(ξ) = D exp(Ã(ξ − e/n)) z̃ₑ with
‖Ã/n‖ ≤ 2 — so cosh βx and sinh βx never appear, and nothing cancels at βL = 50 or 500.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import cast

import numpy as np

from ..model.continuous import End, Member, TimoshenkoBeam, TorsionShaft
from .continuous_numerics import (
    TERMS,
    Banded,
    Problem,
    banded_stiffness,
    elements,
    rigid_basis,
    scaling,
    transfer_condition,
)

__all__ = ["ModeData", "mode_data", "rigid_data", "evaluate", "integrals", "modal_mass", "orthonormal",
           "peak"]


@dataclass(frozen=True, eq=False)
class ModeData:
    """One mode's dimensionless state on n equal elements: z(ξ) = D exp(Ã(ξ − e/n)) z̃ₑ on element e.

    Attributes
    ----------
    lam : float
        βL (0 for a rigid-body mode).
    starts : ndarray, shape (n, ns)
        z̃ₑ: the scaled state at the left node of every element.
    a : ndarray, shape (ns, ns)
        Ã, the scaled system matrix.
    scale : ndarray, shape (ns,)
        diag D: the dimensionless state is z = D z̃.
    """

    lam: float
    starts: np.ndarray
    a: np.ndarray
    scale: np.ndarray

    @property
    def elements(self) -> int:
        return self.starts.shape[0]

    def combined(self, others: list[ModeData], weights: np.ndarray) -> ModeData:
        """Σ weights[k]·mode_k over [self, *others] (all on the same elements, at the same λ)."""
        starts = cast(np.ndarray, sum(w * m.starts for w, m in zip(weights, [self, *others])))
        return ModeData(self.lam, starts, self.a, self.scale)


def _null_vectors(b: Banded, mult: int) -> np.ndarray:
    """An orthonormal basis (columns) of the numerical null space of the singular banded K, by
    inverse iteration (banded LU with partial pivoting) from a fixed start."""
    from scipy.linalg import solve_banded

    hb, n = b.hb, b.band.shape[1]
    v = np.random.default_rng(12345).standard_normal((n, mult))
    band = b.band
    for _ in range(3):
        try:
            v = solve_banded((hb, hb), band, v)
        except np.linalg.LinAlgError:
            band = band.copy()
            band[hb] += 1e-15 * np.abs(band).max()
            v = solve_banded((hb, hb), band, v)
        v, _ = np.linalg.qr(v)
    return v


def mode_data(problem: Problem, lam: float, mult: int) -> list[ModeData]:
    """The ``mult`` mode shapes at a root λ (not yet normalised or mass-orthogonalised)."""
    nu = problem.nu
    ne = elements(problem, lam)
    if ne == 1:
        a, d = scaling(problem, lam)
        g, bl = transfer_condition(problem, lam)
        _, _, vt = np.linalg.svd(g)
        return [ModeData(lam, (bl @ vt[-1 - j])[None, :], a, d) for j in range(mult)]
    b = banded_stiffness(problem, lam, ne)
    vecs = _null_vectors(b, mult)
    out = []
    for j in range(mult):
        u = np.where(b.index >= 0, vecs[b.index, j], 0.0).reshape(ne + 1, nu)
        pairs = np.concatenate([u[:-1], u[1:]], axis=1)      # (ũ_L, ũ_R) of every element
        forces = -(pairs @ b.ke.T)[:, :nu]                    # f̃_L = −p̃_L
        out.append(ModeData(lam, np.concatenate([u[:-1], forces], axis=1), b.a, b.d))
    return out


def rigid_data(problem: Problem) -> list[ModeData]:
    """The rigid-body motions of :func:`rigid_basis` as (exact, linear) mode data."""
    a, d = scaling(problem, 0.0)
    basis = rigid_basis(problem)
    out = []
    for j in range(basis.shape[1]):
        z = np.zeros(2 * problem.nu)
        z[:problem.nu] = basis[:, j]
        out.append(ModeData(0.0, z[None, :], a, d))
    return out


def evaluate(mode: ModeData, xi: np.ndarray) -> np.ndarray:
    """The dimensionless state z(ξ), shape xi.shape + (ns,), for ξ in [0, 1]: Horner's rule on
    exp(Ãt) z̃ₑ = z̃ₑ + (t/1)Ã(z̃ₑ + (t/2)Ã(z̃ₑ + ...)) with ‖Ãt‖ ≤ 2."""
    xi = np.asarray(xi, dtype=float)
    ne = mode.elements
    e = np.clip(np.floor(xi * ne).astype(int), 0, ne - 1)
    t = (xi - e / ne)[..., None]
    z0 = mode.starts[e]
    acc = z0
    at = mode.a.T
    for j in range(TERMS - 1, 0, -1):
        acc = z0 + (t / j) * (acc @ at)
    return acc * mode.scale


_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)


def integrals(mode_a: ModeData, mode_b: ModeData, nu: int) -> np.ndarray:
    """∫₀¹ uᵢ(ξ) vᵢ(ξ) dξ for each displacement coordinate i (shape (nu,)), by 24-point
    Gauss–Legendre on every element of the finer of the two subdivisions."""
    ne = max(mode_a.elements, mode_b.elements)
    left = np.arange(ne)[:, None] / ne
    xi = (left + (_GL_X[None, :] + 1) / (2 * ne)).ravel()
    w = np.tile(_GL_W / (2 * ne), ne)
    za, zb = evaluate(mode_a, xi)[:, :nu], evaluate(mode_b, xi)[:, :nu]
    return (w[:, None] * za * zb).sum(axis=0)


def modal_mass(member: Member, left: End, right: End, a: ModeData, b: ModeData) -> float:
    """The kinetic-energy inner product of two modes in SI per unit of the dimensionless state."""
    length, m = member.L, member.mass_per_length
    nu = 2 if member.is_beam else 1
    ints = integrals(a, b, nu)
    total = m * length**3 * ints[0]
    if isinstance(member, TimoshenkoBeam):
        total += member.rho * member.I * length * ints[1]
    ends = evaluate(a, np.array([0.0, 1.0])), evaluate(b, np.array([0.0, 1.0]))
    torsion = isinstance(member, TorsionShaft)
    for k, end in enumerate((left, right)):
        body = end.rotary_inertia if torsion else end.mass
        total += body * length**2 * ends[0][k, 0] * ends[1][k, 0]
        if member.is_beam:
            total += end.rotary_inertia * ends[0][k, 1] * ends[1][k, 1]
    return float(total)


def orthonormal(member: Member, left: End, right: End, group: list[ModeData]) -> list[ModeData]:
    """Modes of one frequency made mass-orthonormal (Gram–Schmidt in the given order)."""
    out: list[ModeData] = []
    for mode in group:
        v = mode
        for u in out:
            v = v.combined([u], np.array([1.0, -modal_mass(member, left, right, v, u)]))
        n = modal_mass(member, left, right, v, v)
        out.append(v.combined([], np.array([1.0 / math.sqrt(n)])))
    return out


def _slopes(mode: ModeData, z: np.ndarray, s2: float, power: int) -> tuple[np.ndarray, np.ndarray]:
    """dŵ/dξ and d²ŵ/dξ² from the state: θ + s²Q̂ and M̂ − s²λ⁴ŵ (beams), N̂ and −λ²ŷ (others)."""
    lam = mode.lam
    if z.shape[-1] == 4:
        return z[..., 1] + s2 * z[..., 2], z[..., 3] - s2 * lam**power * z[..., 0]
    return z[..., 1], -(lam**power) * z[..., 0]


def peak(mode: ModeData, s2: float, beam: bool) -> float:
    """The signed displacement of largest magnitude (the leftmost of equal ones, to 1e-9).

    Every sample (32 per element) at least as large as its neighbours is within 1/32 of an
    element of a local extreme or at an end; each is refined by Newton's method on the slope
    (its derivative is in the state too), all at once.
    """
    n = mode.elements * 32 + 1
    h = 1.0 / (n - 1)
    xi = np.linspace(0.0, 1.0, n)
    mag = np.abs(evaluate(mode, xi)[:, 0])
    left = np.concatenate(([True], mag[1:] >= mag[:-1]))
    right = np.concatenate((mag[:-1] >= mag[1:], [True]))
    k = np.flatnonzero(left & right & (mag >= 0.99 * mag.max()))
    t = xi[k]
    inner = (k > 0) & (k < n - 1)
    power = 4 if beam else 2
    for _ in range(8):
        slope, curve = _slopes(mode, evaluate(mode, t), s2, power)
        step = np.divide(slope, curve, out=np.zeros_like(slope), where=(curve != 0) & inner)
        t = np.clip(t - np.clip(step, -h, h), xi[np.maximum(k - 1, 0)], xi[np.minimum(k + 1, n - 1)])
    w = evaluate(mode, t)[:, 0]
    w = np.where(np.abs(w) >= mag[k], w, evaluate(mode, xi[k])[:, 0])   # never worse than the sample
    first = np.flatnonzero(np.abs(w) >= (1 - 1e-9) * np.abs(w).max())[0]
    return float(w[first])
