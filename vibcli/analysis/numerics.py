"""Numerical failures of the solvers (no convergence, a singular system) as one VibError, and the
symmetric eigen-solve shared by the undamped and the damped analyses."""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from ..errors import VibError

__all__ = ["solver_errors", "symmetric_eigen", "REMEMBER_FROM"]

#: Matrices of this many rows or more have their eigen-solve remembered (the last one only).
REMEMBER_FROM = 100
_LAST: list = []  # [(shape, digest of the bytes), eigenvalues, eigenvectors]


def symmetric_eigen(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``numpy.linalg.eigh(a)``: eigenvalues ascending (n,), orthonormal eigenvectors (n, n), new arrays.

    The last solve of a matrix of REMEMBER_FROM rows or more is remembered by a digest of its bytes
    (BLAKE2b, 128 bits: 10 ms for 1000 × 1000) and not done again for the same matrix: ``vib modes``
    on a damped system solves K̂ for its undamped modes and again for its damped ones, ``vib response``
    with modal damping three times (the modes, the damping matrix, the loads' modal form).
    """
    a = np.ascontiguousarray(a, dtype=float)
    if a.shape[0] < REMEMBER_FROM:
        return np.linalg.eigh(a)
    import hashlib  # (3.6 ms: not at start-up)

    key = (a.shape, hashlib.blake2b(a.data, digest_size=16).digest())
    if not (_LAST and _LAST[0] == key):
        w, v = np.linalg.eigh(a)
        _LAST[:] = [key, w, v]
    return _LAST[1].copy(), _LAST[2].copy()


class solver_errors:  # noqa: N801 - used as a context manager: ``with solver_errors():``
    """Within the block, numpy's floating-point warnings are off (results are checked where they
    are written) and a ValueError/ArithmeticError/LinAlgError from a solver becomes one VibError."""

    def __enter__(self) -> None:
        self._state = np.seterr(all="ignore")

    def __exit__(self, kind: Any, error: Any, tb: Any) -> Literal[False]:
        np.seterr(**self._state)
        if kind is not None and not issubclass(kind, VibError) and \
                issubclass(kind, (ValueError, ArithmeticError, np.linalg.LinAlgError)):
            raise VibError("the damped or forced problem cannot be solved in double precision "
                           f"({str(error).splitlines()[0] if str(error) else kind.__name__}); "
                           "rescale the masses, stiffnesses or damping") from error
        return False
