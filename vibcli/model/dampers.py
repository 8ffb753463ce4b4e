"""Dashpots as what C is: :class:`DamperSet`, the damping kind of a system whose C is assembled
from damper elements (:class:`~vibcli.model.network_elements.Damper`, a
:class:`~vibcli.model.elements.PointDamper`, a finite element's dashpot).

The other kinds (a damping matrix, modal and Rayleigh damping: the structure's own damping, given as
a whole) are in :mod:`vibcli.model.damping`, which says how the kinds differ under support motion;
a network needs only this one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .matrices import Links, Operator

__all__ = ["DamperSet", "Modes"]

#: What a damping kind's ``matrix`` may call for the undamped modes: () → (ω (m,), Φ (n, m)).
Modes = Callable[[], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True, eq=False)
class DamperSet:
    """Viscous dashpots, as links like the springs (``links``: :class:`Links`; a model of bodies or a
    structure assembles them into a :class:`Dense` or :class:`Sparse` C)."""

    links: Operator
    kind = "dampers"
    section = "dampers"
    #: Dashpots act through their own links (those to ground couple the DOFs to the support).
    on_deformation = False

    def matrix(self, system, modes: Modes | None = None) -> np.ndarray:
        return self.links.dense()

    def checked(self, n: int) -> DamperSet:
        """Itself: the dampers were checked when they were assembled."""
        return self

    def to_ground(self) -> np.ndarray:
        """Total damping constant from each DOF to ground, shape (n,) (support motion of a network:
        only a network's dampers are links)."""
        assert isinstance(self.links, Links), "dampers to ground are links of a network"
        return self.links.to_ground()
