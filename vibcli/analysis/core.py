"""The validated matrices of a damped system and its undamped modes, shared by the damped analyses.

:class:`Core` holds M, C, K (SI, symmetric, validated by :mod:`vibcli.model.checks`) and
L⁻¹ (M = L Lᵀ) for the mass-scaled K̂ = L⁻¹KL⁻ᵀ, Ĉ = L⁻¹CL⁻ᵀ; :func:`undamped_modes` gives K̂'s
eigenpairs with the rigid-body modes decided exactly (see :mod:`vibcli.analysis.damped`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import VibError
from ..model import checks
from ..model.exact import EXACT_RANK_MAX, exact_nullity, rayleigh_ritz_exact
from .numerics import symmetric_eigen

__all__ = ["EPS", "TINY", "NODE_TOL", "ROUNDING", "CLUSTER_TOL",
           "PROPORTIONAL_TOL", "CRITICAL_TOL", "COND_LIMIT", "SINGULAR_TOL", "UNDERDAMPED",
           "CRITICALLY_DAMPED",
           "OVERDAMPED", "RIGID", "Core", "make_core", "ProportionalBasis", "StateSpaceBasis",
           "undamped_modes", "sym"]

PROPORTIONAL_TOL = 1e-9
#: A mode with |ζ − 1| ≤ this is reported as critically damped.
CRITICAL_TOL = 1e-6
#: Above this condition number of the eigenvector matrix the free response uses expm.
COND_LIMIT = 1e6
#: ω is an undamped resonance (K − ω²M + iωC singular) when |iω − λ| ≤ this·max(max|λ|, ω).
SINGULAR_TOL = 1e-12

UNDERDAMPED = "underdamped"
CRITICALLY_DAMPED = "critically damped"
OVERDAMPED = "overdamped"
RIGID = "rigid"

#: The tolerances of the damped core, shared by the damped, state-space and first-order solvers.
EPS = np.finfo(float).eps
TINY = np.finfo(float).tiny
NODE_TOL = 1e-9  # a component below this fraction of the largest is a node
ROUNDING = 1e-12  # parts below this fraction of the largest are rounding noise
CLUSTER_TOL = 1e-8  # ω² closer than this (relative) form one repeated-frequency cluster


# ---------------------------------------------------------------------------------------------
# Validation (the one implementation: vibcli.model.checks)


def _mass(M: object) -> tuple[np.ndarray, np.ndarray]:
    M = checks.symmetric(M, "mass matrix M")
    return M, checks.positive_definite(M, "mass matrix M")


def _stiffness(K: object, n: int) -> np.ndarray:
    K = checks.symmetric(K, "stiffness matrix K", n, match="like the mass matrix")
    checks.semidefinite(K, "stiffness matrix K", "negative stiffness")
    return K


def _damping(C: object, n: int) -> np.ndarray:
    C = checks.symmetric(C, "damping matrix C", n, match="like the mass matrix")
    checks.semidefinite(C, "damping matrix C", "negative damping")
    return C


def sym(a: np.ndarray) -> np.ndarray:
    return (a + a.T) / 2


@dataclass(frozen=True, eq=False)
class Core:
    """Validated matrices and the mass-scaled K̂ = L⁻¹KL⁻ᵀ, Ĉ = L⁻¹CL⁻ᵀ (each formed once)."""

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    Linv: np.ndarray
    #: The number of rigid-body modes when the caller knows it (a network's topology), else None:
    #: then decided exactly from K as given (:func:`vibcli._exact.exact_nullity`).
    rigid: int | None = None

    @property
    def n(self) -> int:
        return self.M.shape[0]

    @cached_property
    def scale(self) -> np.ndarray | None:
        """L⁻¹'s diagonal (n,) when M is diagonal (L⁻¹ = diag(scale)), else None."""
        d = np.diag(self.M)
        return np.diag(self.Linv).copy() if np.count_nonzero(self.M) == np.count_nonzero(d) else None

    def scaled(self, A: np.ndarray) -> np.ndarray:
        """L⁻¹AL⁻ᵀ, symmetrized; for a diagonal M by scaling rows and columns (the products' very
        numbers: each entry of L⁻¹A L⁻ᵀ is then one product), else by two matrix products."""
        s = self.scale
        return sym((A * s[:, None]) * s[None, :] if s is not None else self.Linv @ A @ self.Linv.T)

    def unscaled(self, Z: np.ndarray) -> np.ndarray:
        """L⁻ᵀZ (the physical coordinates of mass-scaled ones), Z shape (n, m)."""
        s = self.scale
        return Z * s[:, None] if s is not None else self.Linv.T @ Z

    @cached_property
    def Khat(self) -> np.ndarray:
        return self.scaled(self.K)

    @cached_property
    def Chat(self) -> np.ndarray:
        return self.scaled(self.C)


def make_core(M: object, C: object, K: object, rigid: int | None = None) -> Core:
    M, L = _mass(M)
    n = M.shape[0]
    if rigid is not None and not (isinstance(rigid, int) and 0 <= rigid <= n):
        raise VibError(f"rigid must be a number of modes between 0 and {n}, got {rigid!r}")
    d = np.diag(L)
    diagonal = np.count_nonzero(L) == np.count_nonzero(d)  # L⁻¹ of a diagonal L: the reciprocals
    Linv = np.diag(1.0 / d) if diagonal else np.linalg.inv(L)
    return Core(M, _damping(C, n), _stiffness(K, n), Linv, rigid)


@dataclass(frozen=True, eq=False)
class ProportionalBasis:
    phi: np.ndarray  # (n, n) mass-normalized real shapes, sorted mode order
    omega: np.ndarray  # (n,)
    sigma: np.ndarray  # (n,) c_j / 2


@dataclass(frozen=True, eq=False)
class StateSpaceBasis:
    T: np.ndarray  # (n, m) reduced modal coordinates w → x
    Tf: np.ndarray  # (n, r_f) free rigid-body coordinates → x
    S: np.ndarray  # (m,) state scaling p = [S w; ẇ]
    lam: np.ndarray  # (2m,) eigenvalues
    V: np.ndarray  # (2m, 2m) eigenvectors
    terms: tuple[tuple, ...]  # per sorted mode: ("free", col) or ("pair", ka, kb)


#: Largest system whose modes below the rounding level of ‖K̂‖ are refined in exact arithmetic.
_EXACT_REFINE_MAX = 200


def undamped_modes(core: Core) -> tuple[np.ndarray, np.ndarray, int, np.ndarray]:
    """ω² ascending (rigid ones exactly 0), orthonormal eigenvectors of K̂, rigid count, and a
    mask of the modes refined exactly (whose ω² a floating-point Rayleigh quotient would spoil).

    An eigenvalue below the rounding level of the largest cannot be told from 0 numerically: the
    rigid count is the caller's (``core.rigid``) or the exact nullity of K; the other modes so
    small are refined by a Rayleigh–Ritz step with exactly formed projections (n ≤ 200), so a
    real mode is never reported as rigid and keeps its accuracy.
    """
    w2, U = symmetric_eigen(core.Khat)
    scale = max(float(np.abs(w2).max()), TINY)
    small = int(np.count_nonzero(w2 <= 1e3 * core.n * EPS * scale))
    r = core.rigid
    if r is None:
        r = small
        if small:
            if core.n <= EXACT_RANK_MAX:
                r = min(small, exact_nullity(core.K))
    w2 = w2.copy()
    refined = np.zeros(core.n, dtype=bool)
    if small > r and core.n <= _EXACT_REFINE_MAX:
        try:
            with np.errstate(all="raise"):
                lam, phi = rayleigh_ritz_exact(core.K, core.M, core.Linv.T @ U[:, :small])
                z = np.linalg.inv(core.Linv.T) @ phi  # back to z = Lᵀx, orthonormal
        except (OverflowError, ZeroDivisionError, FloatingPointError, np.linalg.LinAlgError):
            pass  # beyond double range: keep eigh's values
        else:
            if np.isfinite(lam).all() and np.isfinite(z).all():
                U = U.copy()
                U[:, :small] = z
                w2[:small] = np.maximum(lam, 0.0)
                refined[r:small] = True
    w2[:r] = 0.0
    w2[r:] = np.maximum(w2[r:], 0.0)
    return w2, U, r, refined
