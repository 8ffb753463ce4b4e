"""Modes measured in a test (fitted from its FRFs): what a model is compared with and updated to."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["MeasuredModes"]


@dataclass(frozen=True, eq=False)
class MeasuredModes:
    """Modes measured (fitted from a test): what the model is updated to.

    Attributes
    ----------
    f_hz : ndarray, shape (m,)
        Natural frequencies (Hz), ascending.
    shapes : ndarray, shape (c, m), or None
        Each mode's shape at the ``points`` (any scaling; real).
    points : tuple of str
        The model DOF each shape row is measured at (``m1``, ``B.y``); empty without shapes.
    """

    f_hz: np.ndarray
    shapes: np.ndarray | None = None
    points: tuple[str, ...] = ()
