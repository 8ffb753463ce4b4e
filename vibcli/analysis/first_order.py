"""The first-order modal form of M ẍ + C ẋ + K x = f(t), on which every time-domain load is solved.

Every system whose state matrix is diagonalizable except for double roots of single modes is,
exactly, a set of scalar first-order equations (``p`` coordinates η) and of 2×2 Jordan chains
(``r`` pairs ξ, ζ):

    η̇ = λ η + G f(t),      ζ̇ = μ ζ + H f(t),   ξ̇ = μ ξ + ζ,
    x = Re(X η) + Re(J ξ),  ẋ = Re(Y η) + Re(μ J ξ + J ζ).

* Proportional (and zero) damping: mode j is q̈ + 2σq̇ + ω²q = φⱼᵀf with mass-normalized φⱼ.
  Under-damped (undamped included): one complex coordinate η = q̇ − λ̄q (λ = −σ + iω_d), q =
  Im η/ω_d.  Over-damped and damped rigid-body modes: two real roots, q = (ηa − ηb)/(λa − λb).
  A double root (|λa − λb| ≤ 1e-5|λ|: critical damping, or a free rigid-body mode with μ = 0) is
  a Jordan chain, q = ξ.
* Non-proportional damping: the eigenvectors V of the (reduced, scaled) state matrix
  (:mod:`vibcli.analysis.state_space`), one coordinate per conjugate pair of roots (the one with
  Im λ > 0, X and Y doubled: for real loads and states the other is its conjugate); free rigid-body
  directions are Jordan chains with μ = 0.

The response to each load primitive is then a few φ-functions per coordinate
(:func:`phi_functions`, φₖ(z) = Σⱼ zʲ/(j+k)!: e^{λτ} = φ₀, ∫ of a step τφ₁(λτ), of a ramp τ²φ₂(λτ)),
exact for any λ, 0 included (:mod:`vibcli.analysis.loading`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import VibError
from .core import COND_LIMIT, Core, ProportionalBasis, StateSpaceBasis
from .damped import sdof_roots

__all__ = ["FirstOrder", "first_order", "phi_functions", "DOUBLE_ROOT_TOL", "Defective"]

#: Two roots of one mode closer than this (relative) are one double root (a Jordan chain): the
#: error of either form there is below 1e-10 of the response's peak.
DOUBLE_ROOT_TOL = 1e-5
_SERIES_TERMS = 20


def _series(z: np.ndarray, k: int) -> np.ndarray:
    """φₖ(z) = Σⱼ zʲ/(j+k)! for |z| < 1, with as many terms as the largest |z| needs (≤ 20)."""
    r = float(np.abs(z).max(initial=0.0))
    terms = 1
    while terms < _SERIES_TERMS and r**terms / math.factorial(terms + k) > 1e-17 / math.factorial(k):
        terms += 1
    total = np.full(z.shape, 1 / math.factorial(k + terms - 1), dtype=complex)
    for j in range(terms - 2, -1, -1):  # Horner
        total *= z
        total += 1 / math.factorial(k + j)
    return total


class Defective(VibError):
    """The damped modes are defective (no well-conditioned eigenvectors): no first-order modal form;
    :mod:`vibcli.analysis.loading_dense` solves such systems."""


def phi_functions(z: np.ndarray, kmax: int) -> list[np.ndarray]:
    """[φ₀(z), …, φ_kmax(z)] for complex z of any shape (Re z ≤ 0 expected).

    φ₀ = e^z, φₖ₊₁ = (φₖ − 1/k!)/z for |z| ≥ 1; below, φ_kmax by its Taylor series and the others
    by φₖ = z·φₖ₊₁ + 1/k! (no cancellation either way).
    """
    z = np.asarray(z, dtype=complex)
    small = np.abs(z) < 1.0
    if small.all():  # the common case (τ shorter than the modes' time scales): no exponential at all
        out = [_series(z, kmax)]
        for k in range(kmax - 1, -1, -1):
            out.insert(0, z * out[0] + 1 / math.factorial(k))
        return out
    out = [np.exp(z)]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # the small ones are redone
        out.append(np.expm1(z) / z)
        for k in range(2, kmax + 1):
            out.append((out[-1] - 1 / math.factorial(k - 1)) / z)
    if small.any():
        low = phi_functions(z[small], kmax)
        for k in range(kmax + 1):
            out[k][small] = low[k]
    return out[: kmax + 1]


@dataclass(frozen=True, eq=False)
class FirstOrder:
    """The first-order modal form (see the module docstring); SI units, n DOFs.

    Attributes
    ----------
    lam : ndarray of complex, shape (p,)
        λ of the simple coordinates (1/s).
    gain : ndarray of complex, shape (p, n)
        G: η̇ = λη + G f, f in N.
    out_x, out_v : ndarray of complex, shape (n, p)
        X, Y: the displacement (m) and velocity (m/s) of each coordinate (real parts taken).
    inv_x, inv_v : ndarray of complex, shape (p, n)
        η = inv_x x + inv_v ẋ (the coordinates of a state).
    mu : ndarray of complex, shape (r,)
        The double roots (1/s) of the Jordan chains.
    jgain : ndarray, shape (r, n)
        H: ζ̇ = μζ + H f.
    jout : ndarray, shape (n, r)
        J: x = Re(J ξ), ẋ = Re(J (μξ + ζ)).
    jinv_x, jinv_zx, jinv_v : ndarray, shape (r, n)
        ξ = jinv_x x, ζ = jinv_zx x + jinv_v ẋ.
    minv_c, minv_k : ndarray, shape (n, n)
        M⁻¹C and M⁻¹K (ẍ from the equation of motion); ``minv`` M⁻¹.
    """

    lam: np.ndarray
    gain: np.ndarray
    out_x: np.ndarray
    out_v: np.ndarray
    inv_x: np.ndarray
    inv_v: np.ndarray
    mu: np.ndarray
    jgain: np.ndarray
    jout: np.ndarray
    jinv_x: np.ndarray
    jinv_zx: np.ndarray
    jinv_v: np.ndarray
    minv: np.ndarray
    minv_c: np.ndarray
    minv_k: np.ndarray

    @property
    def n(self) -> int:
        return self.minv.shape[0]

    def coordinates(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(η (p,), ξ (r,), ζ (r,)) of the state x (m), ẋ (m/s), each shape (n,)."""
        return (self.inv_x @ x + self.inv_v @ v, self.jinv_x @ x, self.jinv_zx @ x + self.jinv_v @ v)


def _proportional(core: Core, basis: ProportionalBasis) -> dict:
    phi, M = basis.phi, core.M
    lam_a, lam_b = sdof_roots(basis.omega, basis.sigma)
    pm = phi.T @ M  # q = φᵀM x
    simple: list[tuple] = []  # (λ, gain row, out_x col, out_v col, inv_x row, inv_v row)
    jordan: list[tuple] = []  # (μ, gain row, out col, ξ row, ζ-from-x row, ζ-from-v row)
    for j in range(phi.shape[1]):
        la, lb, col, row = complex(lam_a[j]), complex(lam_b[j]), phi[:, j], pm[j]
        if abs(la - lb) <= DOUBLE_ROOT_TOL * max(abs(la), abs(lb)):
            mu = (la + lb) / 2
            jordan.append((mu, phi[:, j], col, row, -mu * row, row))
        elif la.imag > 0:
            wd = la.imag
            simple.append((la, phi[:, j], -1j / wd * col, -1j * la / wd * col, -lb * row, row))
        else:
            d = la - lb
            simple.append((la, phi[:, j], col / d, la * col / d, -lb * row, row))
            simple.append((lb, phi[:, j], -col / d, -lb * col / d, -la * row, row))
    return _pack(core, simple, jordan)


def _state_space(core: Core, basis: StateSpaceBasis) -> dict:
    m = basis.S.shape[0]
    T, Tf, S, V = basis.T, basis.Tf, basis.S, basis.V
    cond = float(np.linalg.cond(V)) if V.size else 1.0
    if not cond <= COND_LIMIT:
        raise Defective(f"the damped modes are defective (cond V = {cond:.2g}: non-proportional damping at "
                        "critical): there is no first-order modal form")
    Vinv = np.linalg.inv(V) if V.size else V
    TM, TfM = T.T @ core.M, Tf.T @ core.M
    # The state matrix is real: a complex root's conjugate is a root, with the conjugate eigenvector
    # (LAPACK returns both exactly so, and the refined roots stay conjugates), so for a real load and
    # a real state the conjugate's coordinate is the conjugate of the root's and Re(Xη) counts both
    # once X is doubled: one coordinate per pair, half the work of every response.
    lam = basis.lam
    roots = set(lam.tolist())
    paired = np.array([lam[k].imag != 0 and complex(lam[k]).conjugate() in roots for k in range(2 * m)],
                      dtype=bool)
    keep = np.flatnonzero((lam.imag >= 0) | ~paired)
    twice = np.where(paired[keep], 2.0, 1.0)
    Vk, Vi = V[:, keep], Vinv[keep]  # the kept coordinates' columns, rows: a few matrix products
    jordan = [(0j, Tf[:, c], Tf[:, c], TfM[c], np.zeros(core.n), TfM[c]) for c in range(Tf.shape[1])]
    out = _pack(core, [], jordan)
    out.update(lam=lam[keep].astype(complex), gain=Vi[:, m:] @ T.T, out_x=(T @ (Vk[:m] / S[:, None])) * twice,
               out_v=(T @ Vk[m:]) * twice, inv_x=(Vi[:, :m] * S) @ TM, inv_v=Vi[:, m:] @ TM)
    return out


def _pack(core: Core, simple: list[tuple], jordan: list[tuple]) -> dict:
    n = core.n

    def rows(items: list[tuple], i: int, width: int) -> np.ndarray:
        return np.array([it[i] for it in items], dtype=complex).reshape(len(items), width)

    return dict(lam=rows(simple, 0, 1)[:, 0] if simple else np.zeros(0, complex), gain=rows(simple, 1, n),
                out_x=rows(simple, 2, n).T, out_v=rows(simple, 3, n).T, inv_x=rows(simple, 4, n),
                inv_v=rows(simple, 5, n),
                mu=rows(jordan, 0, 1)[:, 0] if jordan else np.zeros(0, complex), jgain=rows(jordan, 1, n),
                jout=rows(jordan, 2, n).T, jinv_x=rows(jordan, 3, n), jinv_zx=rows(jordan, 4, n),
                jinv_v=rows(jordan, 5, n))


def first_order(core: Core, basis: ProportionalBasis | StateSpaceBasis) -> FirstOrder:
    """The first-order modal form of a system from its damped-mode basis
    (:func:`vibcli.analysis.damped.analyze`).

    Parameters
    ----------
    core : Core
        The validated M, C, K (SI).
    basis : ProportionalBasis or StateSpaceBasis
        The modes: real shapes (proportional damping) or the state-space eigenvectors.

    Raises
    ------
    Defective
        Non-proportional damping whose eigenvectors are defective (cond V > COND_LIMIT).
    """
    parts = _proportional(core, basis) if isinstance(basis, ProportionalBasis) else _state_space(core, basis)
    minv = core.Linv.T @ core.Linv
    return FirstOrder(**parts, minv=minv, minv_c=minv @ core.C, minv_k=minv @ core.K)
