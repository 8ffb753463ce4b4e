"""The forms a system takes, and :func:`assemble`, which builds the one its elements make.

A network (point masses or discs on springs, shafts and dampers: :func:`vibcli.model.build.network_from`),
rigid bodies on springs and dampers at points (:func:`vibcli.model.dense.body_system`), or nodes and
finite elements (:func:`vibcli.model.structure.structure_system`).  The network builders of
:mod:`vibcli.model.build` (the default system, chains, ``network_system``) do not come here: a plain
network needs neither the body nor the structure builder.
"""

from __future__ import annotations

from collections.abc import Sequence

from .build import collect, network_from
from .dense import body_system
from .structure import structure_system
from .system import TRANSLATIONAL, Initial, Reference, System, Units

__all__ = ["assemble"]


def assemble(name: str, elements: Sequence, *, units: Units = TRANSLATIONAL,
             reference: Reference | None = None, initial: Initial | None = None,
             description: str = "", gravity: Sequence[float] | None = None) -> System:
    """A system from its elements: point masses or discs on springs, shafts and dampers (a
    network), rigid bodies on springs and dampers at points, nodes and finite elements.

    Parameters
    ----------
    name : str
        The system's name (shown in every output).
    elements : sequence of elements
        Each contributes through ``contribute(assembly)`` (:mod:`vibcli.model.protocols`); the
        elements that make DOFs (masses, discs, bodies, nodes) first, in order.  Several springs
        (dampers) on one pair add up.
    units : Units
        ``TRANSLATIONAL`` or ``TORSIONAL`` for a network (bodies and structures set their own).
    reference : Reference, optional
        The symbols m (J) and k; a value left None (or no reference) is the first mass and the
        first spring's, and the reference's ``source`` says so.
    initial : Initial, optional
        Per-DOF initial conditions (m and m/s, or rad and rad/s), by DOF name.
    description : str
        Free text about the system.
    gravity : (gx, gy, gz), optional
        m/s², for rigid bodies: on bodies on pivots (pendulums) it adds its stiffness to K
        (:mod:`vibcli.model.joints`); the system's ``gravity``.

    Raises
    ------
    ModelError
        No masses, a non-positive or non-finite value, a link naming an unknown body or the
        same body twice, a mass attached to no spring, a stiffness-to-mass ratio beyond double
        precision (naming the DOF's key).
    """
    assembly = collect(elements, units)
    if assembly.is_structure:
        return structure_system(name, assembly, elements, reference=reference, initial=initial,
                                description=description)
    if not assembly.is_network:
        return body_system(name, assembly, elements, reference=reference, initial=initial,
                           description=description, gravity=gravity)
    return network_from(name, assembly, elements, units, reference, initial, description)
