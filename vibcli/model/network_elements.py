"""Network elements: point masses and discs (one DOF each) and the springs, shafts and dashpots
between them (links of a network), with the defaults of the element protocol every element extends.

Every element has a ``name`` and a ``contribute(assembly)`` method (the one protocol, see
:class:`~vibcli.model.protocols.Element`); :func:`vibcli.model.forms.assemble` calls it on every
element and turns what the :class:`~vibcli.model.assembly.Assembler` collected into the system's
operators.  The elements placed in space (rigid bodies, springs and dampers at points) are in
:mod:`vibcli.model.elements`, which also re-exports these: a network (the default system) needs
only this module.

Values are SI: kg and kg·m² (masses, discs), N/m and N·m/rad (springs, shafts), N·s/m and
N·m·s/rad (dampers).  A value may be a :class:`fractions.Fraction`: exact inputs give an exact
characteristic polynomial.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any, ClassVar, NamedTuple, cast

if TYPE_CHECKING:
    from _typeshed import DataclassInstance

    from .protocols import Assembly

__all__ = ["Number", "Parameter", "BaseElement", "Mass", "Disc", "Spring", "Shaft", "Damper"]

Number = float | Fraction

class Parameter(NamedTuple):
    """A parameter of an element that ``vib derive`` writes as a symbol: the dataclass ``field``
    holding it, the symbol's ``prefix`` (used when the element's name clashes with another
    symbol) and the ``reference`` value it is a multiple of (``"mass"``, ``"stiffness"`` or "")."""

    field: str
    prefix: str
    reference: str = ""


class BaseElement:
    """The defaults of the element protocol (:mod:`vibcli.model.protocols`).

    An element is a frozen dataclass with a ``name`` and these class attributes: ``section`` (the
    input section it comes from), ``what`` (what it is, in messages), ``drawing`` (how it is drawn:
    a key of the output's drawing registry), ``linear`` (False: an internal force that linear
    analyses refuse), ``declares_dof`` (it makes DOFs, so it contributes before the others),
    ``parameters`` (what ``vib derive`` writes as symbols).  It implements ``contribute``.
    """

    section: ClassVar[str] = ""
    what: ClassVar[str] = "element"
    drawing: ClassVar[str] = ""
    linear: ClassVar[bool] = True
    declares_dof: ClassVar[bool] = False
    parameters: ClassVar[tuple[Parameter, ...]] = ()

    if TYPE_CHECKING:  # every element's dataclass field
        @property
        def name(self) -> str: ...

    def contribute(self, assembly: Assembly) -> None:  # pragma: no cover - every element has its own
        raise NotImplementedError

    def describe(self) -> list[dict[str, Any]]:
        """One record per term: ``name``, ``kind`` (``what``), ``section``, ``bodies`` (what it joins,
        or the body it is), and the numbers (``values``: parameter name → SI value), JSON-ready;
        elements at points add ``points``, ``direction`` and ``rotation``."""
        values = {p.field: float(getattr(self, p.field)) for p in self.parameters}
        bodies = list(getattr(self, "bodies", ()))
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": bodies,
                 "values": values}]

    def symbolic(self, symbol: Callable[[Any, Parameter], Any]) -> Any:
        """A copy with ``symbol(self, parameter)`` in place of each of its ``parameters`` (itself
        when it has none: its numbers enter the derivation as they are)."""
        if not self.parameters:
            return self
        element = cast("DataclassInstance", self)  # every element is a dataclass
        return dataclasses.replace(element, **{p.field: symbol(self, p) for p in self.parameters})


@dataclass(frozen=True, eq=False)
class Mass(BaseElement):
    """A point mass (kg) moving along its own coordinate: one DOF named ``name``."""

    name: str
    value: Number
    section = "masses"
    what = "mass"
    drawing = "mass"
    declares_dof = True
    parameters = (Parameter("value", "m", "mass"),)

    def describe(self) -> list[dict[str, Any]]:
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": [self.name],
                 "values": {"m": float(self.value)}}]

    def contribute(self, assembly: Assembly) -> None:
        assembly.add_dof(self, self.value)


@dataclass(frozen=True, eq=False)
class Disc(Mass):
    """A disc of polar moment of inertia ``value`` (kg·m²) turning about the shaft axis."""

    section = "inertias"
    what = "inertia"
    drawing = "disc"
    parameters = (Parameter("value", "J", "mass"),)

    def describe(self) -> list[dict[str, Any]]:
        return [{"name": self.name, "kind": self.what, "section": self.section, "bodies": [self.name],
                 "values": {"J": float(self.value)}}]


@dataclass(frozen=True, eq=False)
class Spring(BaseElement):
    """A linear spring (N/m) between two bodies: DOF names or ``"ground"``."""

    name: str
    bodies: tuple[str, str]
    k: Number
    section = "springs"
    what = "spring"
    drawing = "spring"
    parameters = (Parameter("k", "k", "stiffness"),)

    def contribute(self, assembly: Assembly) -> None:
        assembly.add_link("stiffness", self, self.bodies, self.k)


@dataclass(frozen=True, eq=False)
class Shaft(Spring):
    """A torsional shaft segment (N·m/rad) between two discs (or a disc and ``"ground"``)."""

    section = "shafts"
    what = "shaft"
    drawing = "shaft"


@dataclass(frozen=True, eq=False)
class Damper(BaseElement):
    """A viscous dashpot (N·s/m, or N·m·s/rad) between two bodies (or a body and ground)."""

    name: str
    bodies: tuple[str, str]
    c: Number
    section = "dampers"
    what = "damper"
    drawing = "damper"
    parameters = (Parameter("c", "c"),)

    def contribute(self, assembly: Assembly) -> None:
        assembly.add_link("damping", self, self.bodies, self.c)
