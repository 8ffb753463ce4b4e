"""Damped modes of a non-proportionally damped system: the state-space eigenproblem.

The undamped modes reduce the state matrix (rigid-body modes split off exactly); LAPACK's ``dgeev``
(``numpy.linalg.eig``) gives the roots, refined by one two-sided Rayleigh-quotient step on the original
matrices; real roots are paired into over-damped modes by the similarity of their shapes.  See
:mod:`vibcli.analysis.damped` for the conventions.
"""

from __future__ import annotations

import math

import numpy as np

from .core import EPS, TINY, Core, StateSpaceBasis, sym, undamped_modes

__all__ = ["state_space_records"]


def _greedy(sim: np.ndarray) -> list[tuple[int, int]]:
    """Greedy matching of rows to columns by decreasing similarity."""
    sim = sim.astype(float).copy()
    pairs = []
    for _ in range(min(sim.shape)):
        i, j = np.unravel_index(int(np.argmax(sim)), sim.shape)
        pairs.append((int(i), int(j)))
        sim[i, :] = -np.inf
        sim[:, j] = -np.inf
    return pairs


def _cosines(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    na = np.linalg.norm(a, axis=0)
    nb = np.linalg.norm(b, axis=0)
    return np.abs(a.conj().T @ b) / np.outer(np.where(na > 0, na, 1), np.where(nb > 0, nb, 1))


def state_space_records(core: Core) -> tuple[list[dict], StateSpaceBasis]:
    n = core.n
    w2, U, r, _ = undamped_modes(core)
    Ch = core.Chat
    # ‖Ĉ‖₂, the scale of the free rigid-body test and of S for roots at 0: only when there are any
    c_norm = max(float(np.abs(np.linalg.eigvalsh(Ch)).max()), TINY) if r or (w2[r:] <= 0).any() else 1.0
    if r:
        g, W = np.linalg.eigh(sym(U[:, :r].T @ Ch @ U[:, :r]))
        free = g <= 1e3 * n * EPS * c_norm
        Ur = U[:, :r] @ W
        Pf, D = Ur[:, free], Ur[:, ~free]
    else:
        Pf = D = np.zeros((n, 0))
    nz = D.shape[1]
    Q = np.hstack([D, U[:, r:]])
    kq = np.concatenate([np.zeros(nz), w2[r:]])
    m = Q.shape[1]
    Cr = sym(Q.T @ Ch @ Q)
    S = np.where(kq > 0, np.sqrt(kq), c_norm)
    A = np.zeros((2 * m, 2 * m))
    A[:m, m:] = np.diag(S)
    A[m:, :m] = np.diag(-kq / S)
    A[m:, m:] = -Cr
    # numpy's eig is LAPACK's dgeev, as scipy.linalg.eig's is (the same roots and vectors, as fast),
    # without importing SciPy (0.2 s of start-up); it returns real arrays when every root is real
    if not np.isfinite(A).all():
        raise ValueError("the state matrix is not finite")
    lam, V = np.linalg.eig(A)
    lam, V = lam.astype(complex), V.astype(complex)
    T = core.unscaled(Q)
    Tf = core.unscaled(Pf)
    ud = V[:m] / S[:, None]  # reduced displacement parts of the eigenvectors
    lam = _refine_roots(core, lam, T, ud, nz, float(np.abs(A).sum(axis=1).max()))

    records: list[dict] = []
    for col in range(Pf.shape[1]):
        records.append(dict(omega_n=0.0, roots=(0j, 0j), shape_a=Tf[:, col], shape_b=Tf[:, col],
                            term=("free", col)))
    order = [int(k) for k in np.argsort(np.abs(lam), kind="stable")]
    zeros, rest = order[:nz], order[nz:]
    up = [k for k in rest if lam[k].imag > 0]
    down = [k for k in rest if lam[k].imag < 0]
    real = [k for k in rest if lam[k].imag == 0]
    partner = _conjugates(lam, up, down)
    down = [d for d in down if d not in set(partner.values())]  # unmatched (not for a real matrix)
    shapes = _shapes(T, ud, [*up, *real, *down])  # T @ ud for the columns the records need, at once
    for k in up:
        records.append(dict(omega_n=float(abs(lam[k])), roots=(lam[k], lam[k].conjugate()),
                            shape_a=shapes[k], shape_b=shapes[k].conj(), term=("pair", k, partner[k])))
    real += down  # (cannot happen for a real matrix; kept so that nothing is lost)
    # Damped rigid-body modes: direction i of D has the root 0; its partner is the real root
    # whose shape is closest to it.
    zero_of = {i: zeros[jz] for i, jz in _greedy(_cosines(np.eye(m)[:, :nz], ud[:, zeros]))} if nz else {}
    partners = _greedy(_cosines(np.eye(m)[:, :nz], ud[:, real])) if nz and real else []
    used = set()
    for i, jr in partners:
        k = real[jr]
        used.add(k)
        records.append(dict(omega_n=0.0, roots=(0j, complex(lam[k].real, 0.0)), shape_a=T[:, i],
                            shape_b=shapes[k], term=("pair", zero_of[i], k)))
    for i in sorted(set(range(nz)) - {i for i, _ in partners}):
        records.append(dict(omega_n=0.0, roots=(0j, 0j), shape_a=T[:, i], shape_b=T[:, i],
                            term=("pair", zero_of[i], zero_of[i])))
    real = [k for k in real if k not in used]
    sim = _cosines(ud[:, real], ud[:, real])
    np.fill_diagonal(sim, -np.inf)
    while len(real) >= 2:
        i, j = map(int, np.unravel_index(int(np.argmax(sim)), sim.shape))
        a, b = real[i], real[j]
        if abs(lam[a]) > abs(lam[b]):
            a, b = b, a
        la, lb = complex(lam[a].real, 0.0), complex(lam[b].real, 0.0)
        records.append(dict(omega_n=math.sqrt(max(la.real * lb.real, 0.0)), roots=(la, lb),
                            shape_a=shapes[a], shape_b=shapes[b], term=("pair", a, b)))
        keep = [x for x in range(len(real)) if x not in (i, j)]
        real = [real[x] for x in keep]
        sim = sim[np.ix_(keep, keep)]
    for k in real:  # an unpaired real root (not for a real matrix); reported on its own
        lk = complex(lam[k].real, 0.0)
        records.append(dict(omega_n=abs(lk.real), roots=(lk, lk), shape_a=shapes[k],
                            shape_b=shapes[k], term=("pair", k, k)))
    basis = StateSpaceBasis(T, Tf, S, lam, V, ())
    return records, basis


def _shapes(T: np.ndarray, ud: np.ndarray, columns: list[int]) -> dict[int, np.ndarray]:
    """T @ ud[:, k] for each k in ``columns``, from two real matrix products (T is real)."""
    if not columns:
        return {}
    block = ud[:, columns]
    product = T @ block.real + 1j * (T @ block.imag)
    return {k: product[:, i] for i, k in enumerate(columns)}


def _conjugates(lam: np.ndarray, up: list[int], down: list[int]) -> dict[int, int]:
    """The root of ``down`` that is the conjugate of each root of ``up`` (LAPACK returns exact
    conjugates for a real matrix; the nearest one otherwise)."""
    by_value: dict[complex, list[int]] = {}
    for d in down:
        by_value.setdefault(complex(lam[d]), []).append(d)
    out = {}
    for k in up:
        same = by_value.get(complex(lam[k]).conjugate())
        if same:
            out[k] = same.pop()
        else:
            rest = [d for ds in by_value.values() for d in ds]
            out[k] = min(rest, key=lambda d: abs(lam[d] - lam[k].conjugate())) if rest else k
            if rest:
                by_value[complex(lam[out[k]])].remove(out[k])
    return out


#: Roots whose relative accuracy from eig (eps·‖A‖/|λ|) is worse than this are refined.
_REFINE_BELOW = 1e-13


def _refine_roots(core: Core, lam: np.ndarray, T: np.ndarray, ud: np.ndarray, nz: int,
                  norm_a: float) -> np.ndarray:
    """One two-sided Rayleigh-quotient step on the original matrices, for the slow roots.

    For the symmetric quadratic eigenproblem the left eigenvector is φ itself, so λ solves
    λ²(φᵀMφ) + λ(φᵀCφ) + φᵀKφ = 0 to second order in the error of φ: this restores the relative
    accuracy of slow roots of a stiff (graded) system, which eig of the mass-scaled state matrix
    gets only to ~eps·‖A‖ absolutely.  Only roots with eps·‖A‖/|λ| > 1e-13 are refined (the others
    are as accurate already); a refined root is kept only if it moved by less than 1e-6·|λ| and
    stays real for a real λ; conjugate pairs stay exact conjugates; the nz roots of smallest
    modulus (the damped rigid-body roots 0) are not touched.
    """
    lam = lam.copy()
    skip = set(int(k) for k in np.argsort(np.abs(lam), kind="stable")[:nz])
    which = [k for k in range(lam.shape[0]) if k not in skip and lam[k].imag >= 0
             and EPS * norm_a > _REFINE_BELOW * abs(lam[k])]
    shapes = _shapes(T, ud, which)
    for k in which:
        phi = shapes[k]
        mq, cq, kq = (phi @ (X @ phi.real) + 1j * (phi @ (X @ phi.imag)) for X in (core.M, core.C, core.K))
        if mq == 0:
            continue
        root = np.sqrt(complex(cq ** 2 - 4 * mq * kq))
        if (np.conj(cq) * root).real < 0:
            root = -root
        q = -(cq + root) / 2
        if q == 0:
            continue
        new = min((q / mq, kq / q), key=lambda z: abs(z - lam[k]))
        if lam[k].imag == 0:
            if abs(new.imag) > 0:
                continue
            new = complex(new.real, 0.0)
        if abs(new - lam[k]) <= 1e-6 * abs(lam[k]):
            if lam[k].imag > 0:
                partner = np.flatnonzero(lam == np.conj(lam[k]))
                lam[partner] = np.conj(new)
            lam[k] = new
    return lam
