"""Numerical failures of the solvers (no convergence, a singular system) as one VibError."""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from ..errors import VibError

__all__ = ["solver_errors"]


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
