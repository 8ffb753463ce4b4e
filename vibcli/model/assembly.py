"""The assembler: what elements contribute, collected and validated, and what every builder shares.

:class:`Assembler` implements the :class:`~vibcli.model.protocols.Assembly` protocol: each
element's ``contribute`` adds DOFs (point masses, bodies, nodes), links of a network, rank-one
terms value·g gᵀ (springs at points), dense blocks (finite elements, in global coordinates),
gyroscopic blocks per unit spin speed, and nonlinear internal forces.  The builders of
:mod:`vibcli.model.build`, :mod:`vibcli.model.dense` and :mod:`vibcli.model.structure` turn what
it collected into a :class:`~vibcli.model.system.System`; :func:`resolve_reference` and
:func:`initial_state` are the checks of the reference and the initial conditions every builder
makes, with the input's keys in their errors.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from ..errors import ModelError
from .joints import Kinematics, pose_rows
from .joints import kinematics as joint_kinematics
from .system import GROUND, Initial, Reference

if TYPE_CHECKING:
    from .protocols import Element, Link, NonlinearForce

__all__ = ["Assembler", "Block", "RankOne", "check_value", "non_negative", "valid_names", "resolve_reference",
           "initial_state", "MATRICES"]

Number = float | Fraction
#: The matrices an element contributes to.
MATRICES = ("mass", "stiffness", "damping")


def check_value(value: Number, key: str, what: str, *, allow_zero: bool = False) -> None:
    """Refuse a non-finite or non-positive (negative, with ``allow_zero``) value at ``key``."""
    v = float(value)
    if not math.isfinite(v):
        raise ModelError(f"{what} must be finite, got {v}", key)
    if v < 0 or (v == 0 and not allow_zero):
        raise ModelError(f"{what} must be positive, got {_num(value)}", key)


def non_negative(value: Number, key: str, what: str) -> None:
    """Refuse a non-finite or negative value at ``key``."""
    v = float(value)
    if not math.isfinite(v):
        raise ModelError(f"{what} must be finite, got {v}", key)
    if v < 0:
        raise ModelError(f"{what} must be non-negative, got {v:g}", key)


def _num(value: Number) -> str:
    return str(value) if isinstance(value, Fraction) else repr(float(value))


def valid_names(names: Sequence[str]) -> str:
    """A list of valid names for a message, elided in the middle when long."""
    names = list(names)
    return ", ".join(names if len(names) <= 12 else [*names[:5], "...", *names[-2:]])


class RankOne(NamedTuple):
    """``value``·g gᵀ on ``matrix`` at the DOFs ``indices`` (a spring or damper at points);
    ``ground``: the row (6,) of the ground end over the ground's rigid motion; ``line``: the term."""

    matrix: str
    element: Any
    indices: tuple[int, ...]
    g: tuple[Number, ...]
    value: Number
    ground: tuple[Number, ...] | None
    line: Any


class Block(NamedTuple):
    """A dense block (k, k) on ``matrix`` at ``indices`` (-1: a coordinate the support holds);
    ``ground`` (k, 6) or None: each coordinate's motion per rigid motion of the ground."""

    matrix: str
    element: Any
    indices: tuple[int, ...]
    values: np.ndarray
    ground: np.ndarray | None


class Assembler:
    """Collects element contributions (the :class:`~vibcli.model.protocols.Assembly` protocol).

    Attributes (read by the builders): ``dofs`` and ``dof_elements`` (the element each DOF is
    of), ``masses`` (the diagonal of a network's M), ``links`` ({matrix: [(element, bodies,
    value)]}), ``bodies`` ({name: (element, {coordinate: index, -1 when held})}), ``mass_blocks``
    ([(first DOF, block)]: bodies' own mass), ``terms`` ([RankOne]), ``blocks`` ([Block]),
    ``gyroscopic`` ([Block]), ``nonlinear`` ([NonlinearForce]), ``warnings``.
    """

    def __init__(self) -> None:
        self.dofs: list[str] = []
        self.dof_elements: list = []
        self.masses: list[Number] = []
        self.links: dict[str, list] = {"stiffness": [], "damping": []}
        self.bodies: dict[str, tuple[Any, dict[str, int]]] = {}
        self.mass_blocks: list[tuple[int, Sequence[Sequence[Number]]]] = []
        self.terms: list[RankOne] = []
        self.blocks: list[Block] = []
        self.gyroscopic: list[Block] = []
        self.nonlinear: list[NonlinearForce] = []
        self.warnings: list[str] = []
        self._kinematics: dict[str, Kinematics] | None = None

    # -- the protocol -----------------------------------------------------------------------

    def add_dof(self, element: Element, value: Number) -> None:
        self.dofs.append(element.name)
        self.dof_elements.append(element)
        self.masses.append(value)

    def add_link(self, matrix: str, element: Element, bodies: tuple[str, str], value: Number) -> None:
        self.links[matrix].append((element, bodies, value))

    def add_body(self, element: Element, coordinates: Sequence[str], block: Sequence[Sequence[Number]],
                 held: Sequence[str] = ()) -> None:
        key = f"{element.section}.{element.name}"
        if element.name == GROUND:
            raise ModelError(f"'{GROUND}' is reserved for the fixed support; rename this body", key)
        if element.name in self.bodies:
            raise ModelError(f"body '{element.name}' is given twice", key)
        start = len(self.dofs)
        index = {c: start + i for i, c in enumerate(coordinates)}
        index.update({c: -1 for c in held})
        self.bodies[element.name] = (element, index)
        self.mass_blocks.append((start, block))
        for c in coordinates:
            self.dofs.append(f"{element.name}.{c}")
            self.dof_elements.append(element)

    def coordinates(self, body: str, key: str) -> tuple[Any, dict[str, int]]:
        if body == GROUND:
            return None, {}
        if body not in self.bodies:
            raise ModelError(f"unknown body '{body}' (valid: {valid_names([GROUND, *self.bodies])})", key)
        return self.bodies[body]

    @property
    def pivoted(self) -> list:
        """The bodies on pivots (pin joints), in file order."""
        return [b for b, _ in self.bodies.values() if getattr(b, "pivot", None) is not None]

    def kinematics(self) -> dict[str, Kinematics]:
        """Every body's kinematics through the pins (:func:`vibcli.model.joints.kinematics`), once
        every body is added."""
        if self._kinematics is None:
            self._kinematics = joint_kinematics(self.bodies)
        return self._kinematics

    def motion(self, body: str, key: str) -> tuple[Any, Mapping[str, Mapping[int, Number]]]:
        """The body named ``body`` and the motion of its reference point: coordinate (x, y, rz) →
        {DOF index: ∂coordinate/∂q} (a body on a pivot moves with the bodies above it)."""
        element, _ = self.coordinates(body, key)
        return element, pose_rows(self.kinematics()[body])

    def add_rank_one(self, matrix: str, element: Link, indices: Sequence[int], g: Sequence[Number],
                     value: Number, ground: Sequence[Number] | None = None, line: Any = None) -> None:
        if not any(g):
            what = "K" if matrix == "stiffness" else "C"
            term = f" ({line.label})" if line is not None and line.label else ""
            moved = ", ".join(self.dofs[i] for i in indices) or "none"
            bodies = " and ".join(b for b in element.bodies if b != GROUND)
            self.warnings.append(f"{element.section}.{element.name}: acts on no DOF{term}: its line moves "
                                 f"none of the coordinates of {bodies} ({moved}); it adds nothing to {what}")
        self.terms.append(RankOne(matrix, element, tuple(indices), tuple(g), value,
                                  None if ground is None else tuple(ground), line))

    def add_block(self, matrix: str, element: Element, indices: Sequence[int], block: np.ndarray,
                  ground: np.ndarray | None = None) -> None:
        if matrix not in MATRICES:  # pragma: no cover - a programming error
            raise ValueError(f"unknown matrix {matrix!r}")
        values = np.asarray(block, dtype=float)
        k = len(indices)
        if values.shape != (k, k):
            raise ModelError(f"a block of shape {values.shape} at {k} coordinates", f"{element.section}."
                             f"{element.name}")
        if not np.isfinite(values).all():
            raise ModelError(f"its {matrix} matrix is not finite (values too large: rescale the units)",
                             f"{element.section}.{element.name}")
        g = None if ground is None else np.asarray(ground, dtype=float).reshape(k, 6)
        self.blocks.append(Block(matrix, element, tuple(int(i) for i in indices), values, g))

    def add_gyroscopic(self, element: Element, indices: Sequence[int], block: np.ndarray) -> None:
        values = np.asarray(block, dtype=float)
        if values.shape != (len(indices),) * 2 or np.abs(values + values.T).max(initial=0.0) > \
                1e-12 * np.abs(values).max(initial=0.0):
            raise ModelError("a gyroscopic block must be square and skew-symmetric",
                             f"{element.section}.{element.name}")
        self.gyroscopic.append(Block("gyroscopic", element, tuple(int(i) for i in indices), values, None))

    def add_nonlinear(self, force: NonlinearForce) -> None:
        self.nonlinear.append(force)

    # -- what the builders read -----------------------------------------------------------------

    @property
    def is_network(self) -> bool:
        """Only point masses (discs) and links: M diagonal, K and C as Links."""
        return not (self.bodies or self.terms or self.blocks or self.gyroscopic)

    @property
    def is_structure(self) -> bool:
        """Anything a finite element, a gyroscopic block or a nonlinear force between a network's
        bodies brings: assembled in floating point (:mod:`vibcli.model.structure`), not in exact
        arithmetic (a network's nonlinear springs keep it a network: their linear parts are links)."""
        return bool(self.blocks or self.gyroscopic or (self.nonlinear and not self.is_network))

    def mass_array(self) -> np.ndarray:
        """The diagonal of a network's M (kg), validated (the first bad one named)."""
        values = np.array([float(m) for m in self.masses])
        for i in np.flatnonzero(~(np.isfinite(values) & (values > 0)))[:1]:
            e = self.dof_elements[i]
            check_value(self.masses[i], f"{e.section}.{e.name}", e.what)  # raises, naming the first
        return values

    def link_arrays(self, matrix: str) -> tuple[np.ndarray, np.ndarray]:
        """(nodes (s, 2) with n for ground, values (s,)) of ``matrix``'s links, validated."""
        entries = self.links[matrix]
        n = len(self.dofs)
        values = np.array([float(v) for _, _, v in entries])
        for i in np.flatnonzero(~(np.isfinite(values) & (values > 0)))[:1]:
            e = entries[i][0]
            field = "k" if matrix == "stiffness" else "c"
            what = "stiffness" if matrix == "stiffness" else "damping coefficient"
            check_value(entries[i][2], f"{e.section}.{e.name}.{field}", what)
        index = {d: i for i, d in enumerate(self.dofs)}
        index[GROUND] = n
        try:
            pairs = [(index[a], index[b]) for _, (a, b), _ in entries]
        except KeyError:
            for e, bodies, _ in entries:
                for body in bodies:
                    if body not in index:
                        valid = valid_names([GROUND, *self.dofs])
                        raise ModelError(f"unknown body '{body}' (valid: {valid})",
                                         f"{e.section}.{e.name}.between") from None
            raise  # pragma: no cover
        nodes = np.asarray(pairs, dtype=np.intp).reshape(-1, 2)
        for i in np.flatnonzero(nodes[:, 0] == nodes[:, 1])[:1]:
            e, bodies, _ = entries[i]
            raise ModelError(f"a {e.what} cannot join '{bodies[0]}' to itself",
                             f"{e.section}.{e.name}.between")
        return nodes, values


def resolve_reference(reference: Reference | None, default_mass: Number, default_stiffness: Number,
                      default_source: str) -> tuple[Number, Number, Reference]:
    """The reference of a system: ``reference`` as the input gave it (its values checked at
    ``reference.m``, ``reference.k``), a missing value taken from the defaults (the source then says
    so).  Returns (m, k) as given (exact Fractions stay exact, for the exact ratios M/m, K/k) and the
    system's Reference (floats)."""
    given = reference if reference is not None else Reference(None, None, default_source)
    mass, stiffness, source = given.mass, given.stiffness, given.source
    if mass is None or stiffness is None:
        source = default_source
        mass = default_mass if mass is None else mass
        stiffness = default_stiffness if stiffness is None else stiffness
    check_value(mass, "reference.m", "reference mass")
    check_value(stiffness, "reference.k", "reference stiffness")
    return mass, stiffness, Reference(float(mass), float(stiffness), source, given.assumed)


def _named(values: Mapping[str, float], dofs: Sequence[str], key: str) -> dict[str, float]:
    out: dict[str, float] = {}
    known = set(dofs) if values else ()
    for name, v in values.items():
        if name not in known:
            raise ModelError(f"unknown DOF '{name}' (valid: {valid_names(dofs)})", f"{key}.{name}")
        if not math.isfinite(float(v)):
            raise ModelError(f"must be finite, got {float(v)}", f"{key}.{name}")
        out[name] = float(v)
    return out


def initial_state(initial: Initial | None, dofs: Sequence[str]) -> Initial:
    """``initial`` checked against the system's DOFs (an unknown DOF or a non-finite value is a
    ModelError at ``initial.displacement.NAME``)."""
    if initial is None:
        return Initial()
    d = _named(initial.displacement, dofs, "initial.displacement")
    v = _named(initial.velocity, dofs, "initial.velocity")
    return Initial(d, v, initial.given or bool(d or v))
