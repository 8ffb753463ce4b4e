"""The numeric core of :mod:`vibcli.analysis.continuous`: exact dynamic stiffness, root counting, roots.

One uniform member in dimensionless form (ξ = x/L, eigenvalue λ = βL), as a first-order system
z′ = A(λ) z of its state z = (u, f): displacements u and the internal forces f conjugate to them,

* string, bar, shaft: z = (ŷ, N̂) with ŷ = y/L, N̂ = N/S:  ŷ′ = N̂,  N̂′ = −λ² ŷ;
* beams: z = (ŵ, θ, Q̂, M̂) with ŵ = w/L, Q̂ = QL²/EI, M̂ = ML/EI:
  ŵ′ = θ + s²Q̂,  θ′ = M̂,  Q̂′ = −λ⁴ŵ,  M̂′ = −Q̂ − λ⁴r²θ
  (r² = I/(AL²), s² = EI/(κGAL²); both 0 for Euler–Bernoulli, where Q = −EI w‴, θ = w′).

End attachments enter as an impedance a = K̂ − λᵖμ̂ on a free coordinate (p = 2 or 4; K̂, μ̂ the
spring and the inertia in the member's units): f(0) = a u(0) at the left end, f(1) + a u(1) = 0 at
the right (Hamilton's principle).

**Counting** (Wittrick & Williams 1971): the member is cut into n equal elements, each so short
that λ lies below its first clamped–clamped frequency (a certified lower bound, :func:`elements`);
then the number of natural frequencies below λ is exactly the number of negative eigenvalues of
the assembled exact dynamic stiffness matrix K(λ).  They are counted without assembling K: on 2ᵐ
equal elements, the middle node of two equal halves is condensed m times, each condensation
adding the negative eigenvalues of its 2×2 (1×1) Schur complement once per pair (Haynsworth's
inertia additivity), and the member's own end matrix last — O(m) small matrices.  Bisection on
this count brackets every root singly: none is missed, none repeated.

**Roots**: Brent's method in each bracket on det K(λ) (the element count fixed over the bracket,
so that K has no pole in it) — or, where one element suffices (λ ≲ 2), on the 2×2 (1×1)
end-condition determinant of the transfer matrix, which keeps full relative accuracy for the
near-rigid modes of softly supported members.

**No overflow, no cancellation**: every element's transfer matrix is the Taylor series of
exp(Ã h) with ‖Ãh‖ ≤ 2 in a balanced state scaling (Ã = D⁻¹AD, entries bounded by the largest
wave number k), so e^{βL} never appears; mode shapes are propagated element by element from the
nodal states of the null vector of K, not shot from one end
(:mod:`vibcli.analysis.continuous_shapes`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

__all__ = ["EndModel", "Problem", "Banded", "TAYLOR_RADIUS", "ELEMENTS_MAX", "TERMS", "scaling", "elements",
           "count_below", "rigid_basis", "banded_stiffness", "transfer_condition", "find_roots"]

#: ‖Ãh‖∞ of each element: the Taylor series of exp(Ãh) then needs ≤ 32 terms for 1e-20.
TAYLOR_RADIUS = 2.0
#: Most elements a member is cut into (banded matrices of 2·ELEMENTS_MAX + 2 rows at most).
ELEMENTS_MAX = 20000
#: Most Taylor terms of exp(Ãh) (‖Ãh‖ ≤ 2: 2³²/32! < 1e-20).
TERMS = 32
_RTOL = 4 * np.finfo(float).eps


@dataclass(frozen=True)
class EndModel:
    """One end in the member's dimensionless units, per coordinate (translation[, rotation]).

    Attributes
    ----------
    held : tuple of bool
        Whether the coordinate is held at zero.
    stiffness : tuple of float
        K̂: the spring on it (kL³/EI, kₜL/EI for beams; kL/S for the others).
    inertia : tuple of float
        μ̂: the body on it (M/ρAL, J/ρAL³ for beams; M/mL for the others).
    """

    held: tuple[bool, ...]
    stiffness: tuple[float, ...]
    inertia: tuple[float, ...]


@dataclass(frozen=True)
class Problem:
    """A member with its two ends, dimensionless.

    Attributes
    ----------
    beam : bool
        Two coordinates per section (w, θ) and λ⁴ = ρAω²L⁴/EI, or one (y) and λ² = mω²L²/S.
    r2, s2 : float
        I/(AL²) and EI/(κGAL²) of a Timoshenko beam; 0 otherwise.
    left, right : EndModel
    """

    beam: bool
    r2: float
    s2: float
    left: EndModel
    right: EndModel

    @property
    def nu(self) -> int:
        """Displacement coordinates per node (1 or 2)."""
        return 2 if self.beam else 1

    @property
    def power(self) -> int:
        """p in the impedance K̂ − λᵖμ̂ (and ω ∝ λ^{p/2})."""
        return 4 if self.beam else 2


# -- the balanced first-order system ----------------------------------------------------------

def scaling(problem: Problem, lam: float) -> tuple[np.ndarray, np.ndarray]:
    """Ã = D⁻¹A(λ)D and the diagonal of D, for λ > 0 (λ = 0: A(0) itself and D = 1).

    Beams: with k = max(λ, λ²s, λ²r) (the largest wave number), D = diag(1, d_θ, c, c/d_θ),
    c = λ⁴/k, d_θ = λ²/k: every entry of Ã is at most k in size, and the force scales are c times
    the inverse displacement scales, so the scaled dynamic stiffness (1/c)·D_u K D_u stays
    symmetric and congruent to K.  Others: D = diag(1, λ), Ã = λ[[0, 1], [−1, 0]].
    """
    if not problem.beam:
        if lam == 0:
            return np.array([[0.0, 1.0], [0.0, 0.0]]), np.ones(2)
        return np.array([[0.0, lam], [-lam, 0.0]]), np.array([1.0, lam])
    r2, s2 = problem.r2, problem.s2
    if lam == 0:
        a = np.zeros((4, 4))
        a[0, 1], a[0, 2], a[1, 3], a[3, 2] = 1.0, s2, 1.0, -1.0
        return a, np.ones(4)
    l2 = lam * lam
    k = max(lam, l2 * math.sqrt(s2), l2 * math.sqrt(r2))
    c, dt = l2 * l2 / k, l2 / k
    a = np.zeros((4, 4))
    a[0, 1], a[0, 2], a[1, 3] = dt, s2 * l2 * l2 / k, k
    a[2, 0], a[3, 1], a[3, 2] = -k, -l2 * l2 * r2 / k, -dt
    return a, np.array([1.0, dt, c, c / dt])


def _cc_bound(problem: Problem, h: float) -> float:
    """A certified lower bound of λ⁴ at the first clamped–clamped frequency of an element of
    length h (a fraction of L), from the Rayleigh quotient and Wirtinger's inequality
    ∫f² ≤ (h/π)²∫f′² (w = ψ = 0 at both ends):
    λ⁴ ≥ min(1/(2(h/π)⁴ + r²(h/π)²), (π/h)²/(2s²))  (no shear term for Euler–Bernoulli: s = 0).
    Strings, bars and shafts: λ² ≥ (π/h)², exact (the fixed–fixed element's first root λh = π)."""
    q = h / math.pi
    if not problem.beam:
        return 1.0 / (q * q)
    bend = 1.0 / (2 * q**4 + problem.r2 * q * q)
    shear = math.inf if problem.s2 == 0 else 1.0 / (2 * problem.s2 * q * q)
    return min(bend, shear)


def elements(problem: Problem, lam: float) -> int:
    """How many equal elements at λ: ‖Ã‖∞h ≤ TAYLOR_RADIUS and λᵖ at most half the certified
    clamped–clamped bound of each element (so that the Wittrick–Williams J₀ of every element is 0)."""
    a, _ = scaling(problem, lam)
    n = max(1, math.ceil(np.abs(a).sum(axis=1).max() / TAYLOR_RADIUS))
    while lam**problem.power > 0.5 * _cc_bound(problem, 1.0 / n):
        n += 1 + n // 8
    if n > ELEMENTS_MAX:
        raise ParameterError("count", f"this many modes need more than {ELEMENTS_MAX} exact elements "
                                      f"(βL up to {lam:.6g}); ask for fewer")
    return n


def _taylor(a: np.ndarray, h: float) -> np.ndarray:
    """exp(a·h) − I by its Taylor series (‖ah‖ ≤ 2: no cancellation of the identity)."""
    x = a * h
    r = float(np.abs(x).sum(axis=1).max())
    terms, bound = 1, r       # bound = r^j/j!, the size of the last term taken
    while bound > 1e-18 * min(r, 1.0) and terms < TERMS:
        terms += 1
        bound *= r / terms
    term = x.copy()
    total = x.copy()
    for j in range(2, terms + 1):
        term = term @ x / j
        total += term
    return total


def _element_stiffness(e: np.ndarray, nu: int) -> np.ndarray:
    """The element's dynamic stiffness (2nu × 2nu, symmetric) from its transfer matrix I + e:
    end forces (−f(0), f(h)) from end displacements (u(0), u(h))."""
    i = np.eye(nu)
    tuu, tuf = i + e[:nu, :nu], e[:nu, nu:]
    tfu, tff = e[nu:, :nu], i + e[nu:, nu:]
    xi = np.linalg.inv(tuf)
    k = np.empty((2 * nu, 2 * nu))
    k[:nu, :nu] = xi @ tuu
    k[:nu, nu:] = -xi
    k[nu:, :nu] = tfu - tff @ xi @ tuu
    k[nu:, nu:] = tff @ xi
    return 0.5 * (k + k.T)


def _impedances(problem: Problem, end: EndModel, lam: float, d: np.ndarray) -> list[float]:
    """The scaled impedance a·d_u²/c of each coordinate of an end (held ones: 0, unused)."""
    nu = problem.nu
    c = d[nu] * d[0]
    out = []
    for i in range(nu):
        a = end.stiffness[i] - lam**problem.power * end.inertia[i]
        out.append(0.0 if end.held[i] else a * d[i] ** 2 / c)
    return out


# -- the assembled dynamic stiffness ----------------------------------------------------------

def _element(problem: Problem, lam: float, ne: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Ã, diag D, scaled element stiffness) of one of ``ne`` equal elements at λ."""
    a, d = scaling(problem, lam)
    return a, d, _element_stiffness(_taylor(a, 1.0 / ne), problem.nu)


def _with_ends(problem: Problem, k: np.ndarray, lam: float, d: np.ndarray) -> np.ndarray:
    """A member's (2nu × 2nu) stiffness with the end impedances added and the held rows removed."""
    nu = problem.nu
    k = k.copy()
    for side, end in ((0, problem.left), (nu, problem.right)):
        for i, z in enumerate(_impedances(problem, end, lam, d)):
            k[side + i, side + i] += z
    keep = [i for i in range(nu) if not problem.left.held[i]]
    keep += [nu + i for i in range(nu) if not problem.right.held[i]]
    return k[np.ix_(keep, keep)]


def _doubling(problem: Problem, lam: float) -> int | None:
    """The Wittrick–Williams count at λ on 2ᵐ elements, by m condensations of the middle node
    of two equal halves (inertia additivity: every middle node adds its Schur complement's
    negative eigenvalues once per pair); None if a middle node is singular to rounding."""
    nu = problem.nu
    m = max(0, math.ceil(math.log2(elements(problem, lam))))
    a, d, k = _element(problem, lam, 2**m)
    neg, pairs = 0, 2**m
    for _ in range(m):
        pairs //= 2
        ll, lr, rl, rr = k[:nu, :nu], k[:nu, nu:], k[nu:, :nu], k[nu:, nu:]
        s = rr + ll
        w = np.linalg.eigvalsh(s)
        if np.abs(w).min() <= 1e-12 * np.abs(w).max():
            return None
        neg += pairs * int((w < 0).sum())
        si = np.linalg.inv(s)
        x, y = lr @ si, rl @ si
        k = np.block([[ll - x @ rl, -x @ lr], [-y @ rl, rr - y @ lr]])
        k = 0.5 * (k + k.T)
    kf = _with_ends(problem, k, lam, d)
    if kf.size:
        neg += int((np.linalg.eigvalsh(kf) < 0).sum())
    return neg


def count_below(problem: Problem, lam: float) -> tuple[int, float]:
    """The number of natural frequencies with βL < λ, rigid-body modes included (Wittrick–Williams),
    and the λ it is for: λ itself, or λ moved by 1e-9 relative off a point where a sub-member
    is at its clamped–clamped frequency (where the count would be decided by rounding)."""
    for _ in range(8):
        n = _doubling(problem, lam)
        if n is not None:
            return n, lam
        lam *= 1 + 1e-9
    raise ArithmeticError(f"no Wittrick–Williams count near βL = {lam!r}")


def _free_index(problem: Problem, ne: int) -> np.ndarray:
    """New index of every global DOF (node·nu + i), −1 for a held one."""
    nu = problem.nu
    keep = np.ones((ne + 1) * nu, dtype=bool)
    keep[[i for i in range(nu) if problem.left.held[i]]] = False
    keep[[ne * nu + i for i in range(nu) if problem.right.held[i]]] = False
    return np.where(keep, np.cumsum(keep) - 1, -1)


@dataclass(frozen=True, eq=False)
class Banded:
    """K(λ) on ne elements, in LAPACK band storage ab[hb + i − j, j] = K[i, j] (hb = 2nu − 1)."""

    band: np.ndarray
    index: np.ndarray      # global DOF → row (−1: held)
    ke: np.ndarray         # the element stiffness
    a: np.ndarray
    d: np.ndarray

    @property
    def hb(self) -> int:
        return (self.band.shape[0] - 1) // 2


def banded_stiffness(problem: Problem, lam: float, ne: int) -> Banded:
    """The scaled dynamic stiffness K(λ) of the member on ``ne`` equal elements, the end
    impedances added and the held DOFs removed, in band storage (DOFs node by node)."""
    nu = problem.nu
    a, d, ke = _element(problem, lam, ne)
    hb = 2 * nu - 1
    li, lj = np.meshgrid(np.arange(2 * nu), np.arange(2 * nu), indexing="ij")
    start = (np.arange(ne) * nu)[:, None, None]
    rows, cols = (start + li).ravel(), (start + lj).ravel()
    vals = np.broadcast_to(ke, (ne, 2 * nu, 2 * nu)).ravel()
    extra_r, extra_v = [], []
    for base, end in ((0, problem.left), (ne * nu, problem.right)):
        for i, z in enumerate(_impedances(problem, end, lam, d)):
            extra_r.append(base + i)
            extra_v.append(z)
    rows = np.concatenate((rows, extra_r)).astype(int)
    cols = np.concatenate((cols, extra_r)).astype(int)
    vals = np.concatenate((vals, extra_v))
    index = _free_index(problem, ne)
    r, c = index[rows], index[cols]
    ok = (r >= 0) & (c >= 0)
    n = int(index.max()) + 1
    band = np.zeros((2 * hb + 1, n))
    np.add.at(band, (hb + r[ok] - c[ok], c[ok]), vals[ok])
    return Banded(band, index, ke, a, d)


def _band_det(b: Banded) -> tuple[float, float]:
    """(sign, log|det|) of the banded K by LU with partial pivoting (LAPACK dgbtrf)."""
    from scipy.linalg.lapack import dgbtrf

    hb, n = b.hb, b.band.shape[1]
    if n == 0:
        return 1.0, 0.0
    lu, piv, info = dgbtrf(np.vstack((np.zeros((hb, n)), b.band)), hb, hb)
    u = lu[2 * hb]
    if np.any(u == 0):
        return 0.0, -math.inf
    swaps = int((piv != np.arange(n)).sum())
    sign = -1.0 if (swaps + int((u < 0).sum())) % 2 else 1.0
    return sign, float(np.log(np.abs(u)).sum())


# -- counting and rigid-body modes ------------------------------------------------------------

def rigid_basis(problem: Problem) -> np.ndarray:
    """The rigid-body motions the ends allow, shape (2, n_rigid) (beams: ŵ = a + bξ, θ = b) or
    (1, n_rigid) (others: ŷ = a): zero strain energy and zero spring energy, decided exactly
    (each held coordinate or spring pins a, b, or a + b)."""
    rows = []
    for end, at in ((problem.left, 0), (problem.right, 1)):
        for i in range(problem.nu):
            if end.held[i] or end.stiffness[i] > 0:
                rows.append((1.0, float(at)) if i == 0 else (0.0, 1.0))
    if not problem.beam:
        return np.zeros((1, 0)) if rows else np.ones((1, 1))
    if not rows:
        return np.eye(2)
    if len(set(rows)) > 1:
        return np.zeros((2, 0))
    p, q = rows[0]
    return np.array([[-q], [p]])


def _end_matrices(problem: Problem, lam: float, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """B_L (ns × nu) spanning the left end's states, B_R (nu × ns) the right end's conditions."""
    nu = problem.nu
    bl, br = np.zeros((2 * nu, nu)), np.zeros((nu, 2 * nu))
    zl, zr = _impedances(problem, problem.left, lam, d), _impedances(problem, problem.right, lam, d)
    for i in range(nu):
        if problem.left.held[i]:
            bl[nu + i, i] = 1.0
        else:
            bl[i, i], bl[nu + i, i] = 1.0, zl[i]
        if problem.right.held[i]:
            br[i, i] = 1.0
        else:
            br[i, nu + i], br[i, i] = 1.0, zr[i]
    return bl, br


def transfer_condition(problem: Problem, lam: float) -> tuple[np.ndarray, np.ndarray]:
    """G = B_R (I + E) B_L over the whole member in one step (nu × nu), and B_L."""
    a, d = scaling(problem, lam)
    bl, br = _end_matrices(problem, lam, d)
    e = _taylor(a, 1.0)
    return br @ bl + br @ (e @ bl), bl


def _root_function(problem: Problem, b: float, mid: float):
    """A continuous function of λ ∈ (0, b] vanishing (and changing sign) exactly at the roots:
    det G (one element) or det K(λ) on the elements b needs (no pole of K below b)."""
    ne = elements(problem, b)
    if ne == 1:
        return lambda lam: float(np.linalg.det(transfer_condition(problem, lam)[0]))
    ref = _band_det(banded_stiffness(problem, mid, ne))[1]

    def f(lam: float) -> float:
        sign, logdet = _band_det(banded_stiffness(problem, lam, ne))
        return sign * math.exp(max(min(logdet - ref, 700.0), -700.0)) if sign else 0.0
    return f


def _refine(problem: Problem, a: float, b: float, count_a: int) -> float:
    """The one root in (a, b): Brent on the root function, or bisection on the count."""
    from scipy.optimize import brentq

    f = _root_function(problem, b, 0.5 * (a + b))
    fa, fb = f(a), f(b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    if (fa < 0) != (fb < 0):
        return brentq(f, a, b, xtol=1e-300, rtol=_RTOL, maxiter=400)
    while b - a > 2 * _RTOL * b:  # a root of even order in f, or rounding at an end: the count decides
        n, m = count_below(problem, 0.5 * (a + b))
        if not a < m < b:
            break
        if n > count_a:
            b = m
        else:
            a = m
    return 0.5 * (a + b)


def find_roots(problem: Problem, wanted: int) -> list[tuple[float, int]]:
    """The lowest ``wanted`` elastic roots λ (βL) with their multiplicities, ascending.

    Every root is first isolated by bisection on :func:`count_below` (an interval holding
    exactly one), then refined to 4ε relative by :func:`_refine`; a cluster the count cannot split
    wider than 1e-14 relative is one root of multiplicity > 1.
    """
    n0 = rigid_basis(problem).shape[1]
    target = n0 + wanted

    def count(lam: float) -> tuple[int, float]:
        n, lam = count_below(problem, lam)
        return max(n, n0), lam

    c_hi, hi = count((wanted + 1) * math.pi * 1.0137)  # off the multiples of π of symmetric members
    while c_hi < target:
        c_hi, hi = count(hi * 1.5)
    stack = [(0.0, n0, hi, c_hi)]
    brackets: list[tuple[float, int, float, int]] = []
    while stack:
        a, ca, b, cb = stack.pop()
        if cb == ca or ca >= target:
            continue
        if a > 0 and (cb - ca == 1 or b - a <= 1e-14 * b):
            brackets.append((a, ca, b, cb))
            continue
        cm, m = count(0.5 * (a + b))
        if not a < m < b:                  # moved off a sub-member's pole, out of a tiny interval
            brackets.append((a, ca, b, cb))
            continue
        cm = min(max(cm, ca), cb)          # the count is monotone in λ: hold rounding to that
        stack.append((m, cm, b, cb))
        stack.append((a, ca, m, cm))
    brackets.sort()
    out, total = [], 0
    for a, ca, b, cb in brackets:
        if total >= wanted:
            break
        if cb - ca == 1:
            lam, mult = _refine(problem, a, b, ca), 1
        else:
            lam, mult = 0.5 * (a + b), cb - ca
        take = min(mult, wanted - total)
        out.append((lam, take))
        total += take
    return out
