"""Building systems: from elements (:func:`assemble`), as a chain, the default.

:func:`assemble` calls each element's ``contribute`` on an :class:`Assembler`, which collects the
DOFs, their masses and the links of K and C as arrays, validates them (naming the offending
entry's key path) and builds the :class:`~vibcli.model.system.System`: M diagonal, K and C as
:class:`~vibcli.model.matrices.Links`, the rigid-body shapes from the topology (exact), and the
exact ratios M/m, K/k when every value is a Fraction and n ≤ 12.  Rigid bodies contribute mass
blocks and springs at points rank-one terms value·g gᵀ: such a system is dense and is built by
:func:`vibcli.model.dense.body_system`.  :func:`with_loads_and_damping` adds what C is and the
loads, validated against the system.  The matrix form is :func:`vibcli.model.dense.matrix_system`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from fractions import Fraction

import numpy as np

from ..errors import ModelError
from . import checks
from .elements import Disc, Mass, Number, Spring
from .matrices import SPARSE_LINKS, Diagonal, Links
from .system import (
    EXACT_MAX_DOF,
    GROUND,
    TORSIONAL,
    TRANSLATIONAL,
    ExactMatrix,
    Initial,
    Reference,
    System,
    Units,
)

__all__ = ["Assembler", "assemble", "network_system", "chain_system", "CHAIN_ENDS", "default_system",
           "with_loads_and_damping"]


def _check_value(value: Number, key: str, what: str, *, allow_zero: bool = False) -> None:
    v = float(value)
    if not math.isfinite(v):
        raise ModelError(f"{what} must be finite, got {v}", key)
    if v < 0 or (v == 0 and not allow_zero):
        raise ModelError(f"{what} must be positive, got {_num(value)}", key)


def _non_negative(value: Number, key: str, what: str) -> None:
    v = float(value)
    if not math.isfinite(v):
        raise ModelError(f"{what} must be finite, got {v}", key)
    if v < 0:
        raise ModelError(f"{what} must be non-negative, got {v:g}", key)


def _num(value: Number) -> str:
    return str(value) if isinstance(value, Fraction) else repr(float(value))


def _valid(names: Sequence[str]) -> str:
    """A list of valid names for a message, elided in the middle when long."""
    names = list(names)
    return ", ".join(names if len(names) <= 12 else [*names[:5], "...", *names[-2:]])


class Assembler:
    """Collects element contributions (the :class:`~vibcli.model.elements.Assembly` protocol)."""

    def __init__(self) -> None:
        self.dofs: list[str] = []
        self.dof_elements: list = []
        self.masses: list[Number] = []
        self.links: dict[str, list] = {"stiffness": [], "damping": []}
        self.bodies: dict[str, tuple[object, dict[str, int]]] = {}  # name → (body, coordinate → DOF index)
        self.blocks: list[tuple[int, Sequence[Sequence[Number]]]] = []  # (first DOF, mass block)
        self.terms: list[tuple] = []  # (matrix, element, indices, g, value, ground row, line)
        self.warnings: list[str] = []

    def add_dof(self, element, value: Number) -> None:
        self.dofs.append(element.name)
        self.dof_elements.append(element)
        self.masses.append(value)

    def add_link(self, matrix: str, element, bodies: tuple[str, str], value: Number) -> None:
        self.links[matrix].append((element, bodies, value))

    def add_body(self, element, coordinates: tuple[str, ...], block: Sequence[Sequence[Number]]) -> None:
        key = f"{element.section}.{element.name}"
        if element.name == GROUND:
            raise ModelError(f"'{GROUND}' is reserved for the fixed support; rename this body", key)
        if element.name in self.bodies:
            raise ModelError(f"body '{element.name}' is given twice", key)
        start = len(self.dofs)
        self.bodies[element.name] = (element, {c: start + i for i, c in enumerate(coordinates)})
        self.blocks.append((start, block))
        for c in coordinates:
            self.dofs.append(f"{element.name}.{c}")
            self.dof_elements.append(element)

    def coordinates(self, body: str, key: str) -> tuple[object | None, dict[str, int]]:
        if body == GROUND:
            return None, {}
        if body not in self.bodies:
            raise ModelError(f"unknown body '{body}' (valid: {_valid([GROUND, *self.bodies])})", key)
        return self.bodies[body]

    def add_rank_one(self, matrix: str, element, indices: Sequence[int], g: Sequence[Number], value: Number,
                     ground: Sequence[Number] | None = None, line=None) -> None:
        if not any(g):
            what = "K" if matrix == "stiffness" else "C"
            term = f" ({line.label})" if line is not None and line.label else ""
            moved = ", ".join(self.dofs[i] for i in indices) or "none"
            bodies = " and ".join(b for b in element.bodies if b != GROUND)
            self.warnings.append(f"{element.section}.{element.name}: acts on no DOF{term}: its line moves "
                                 f"none of the coordinates of {bodies} ({moved}); it adds nothing to {what}")
        self.terms.append((matrix, element, tuple(indices), tuple(g), value, ground, line))

    # -- validation and arrays ------------------------------------------------------------

    def mass_array(self) -> np.ndarray:
        values = np.array([float(m) for m in self.masses])
        for i in np.flatnonzero(~(np.isfinite(values) & (values > 0)))[:1]:
            e = self.dof_elements[i]
            _check_value(self.masses[i], f"{e.section}.{e.name}", e.what)  # raises, naming the first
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
            _check_value(entries[i][2], f"{e.section}.{e.name}.{field}", what)
        index = {d: i for i, d in enumerate(self.dofs)}
        index[GROUND] = n
        try:
            pairs = [(index[a], index[b]) for _, (a, b), _ in entries]
        except KeyError:
            for e, bodies, _ in entries:
                for body in bodies:
                    if body not in index:
                        raise ModelError(f"unknown body '{body}' (valid: {_valid([GROUND, *self.dofs])})",
                                         f"{e.section}.{e.name}.between") from None
            raise  # pragma: no cover
        nodes = np.asarray(pairs, dtype=np.intp).reshape(-1, 2)
        for i in np.flatnonzero(nodes[:, 0] == nodes[:, 1])[:1]:
            e, bodies, _ = entries[i]
            raise ModelError(f"a {e.what} cannot join '{bodies[0]}' to itself",
                             f"{e.section}.{e.name}.between")
        return nodes, values


def _components(n: int, nodes: np.ndarray) -> np.ndarray:
    """Connected-component roots of n nodes plus ground (index n): the smallest node of each
    (union–find below SPARSE_LINKS links, some 10 ms for 20 000; scipy's csgraph above)."""
    if len(nodes) < SPARSE_LINKS:
        parent = list(range(n + 1))

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for a, b in nodes.tolist():
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
        return np.array([find(i) for i in range(n + 1)])
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    graph = sp.csr_matrix((np.ones(len(nodes)), (nodes[:, 0], nodes[:, 1])), shape=(n + 1, n + 1))
    _, labels = connected_components(graph, directed=False)
    first = np.full(labels.max() + 1, n + 1)
    np.minimum.at(first, labels, np.arange(n + 1))
    return first[labels]


def _rigid_shapes(n: int, nodes: np.ndarray) -> np.ndarray:
    """One rigid translation (rotation) per spring network not touching ground, shape (n, r)."""
    roots = _components(n, nodes)
    free = np.array(sorted(set(roots[:n][roots[:n] != roots[n]].tolist())), dtype=roots.dtype)  # (np.unique
    return (roots[:n, None] == free[None, :]).astype(float)  # imports numpy.ma: 7 ms of start-up)


def _exact_links(masses: Sequence[Number], values: Sequence[Number], nodes: np.ndarray,
                 m_ref: Number, k_ref: Number) -> tuple[ExactMatrix | None, ExactMatrix | None]:
    """M/m and K/k in Fractions for a small network whose every value is exact, else (None, None)."""
    n = len(masses)
    if n > EXACT_MAX_DOF or not all(isinstance(v, Fraction) for v in (*masses, *values, m_ref, k_ref)):
        return None, None
    m_ref, k_ref = Fraction(m_ref), Fraction(k_ref)
    zero = Fraction(0)
    exact_m = tuple(tuple(masses[r] / m_ref if r == c else zero for c in range(n)) for r in range(n))
    kk = [[zero] * (n + 1) for _ in range(n + 1)]
    for k, (a, b) in zip(values, nodes.tolist()):
        ks = k / k_ref
        kk[a][a] += ks
        kk[b][b] += ks
        kk[a][b] -= ks
        kk[b][a] -= ks
    return exact_m, tuple(tuple(row[:n]) for row in kk[:n])


def _initial(values: Mapping[str, float] | None, dofs: Sequence[str], key: str) -> dict[str, float]:
    out: dict[str, float] = {}
    known = set(dofs) if values else ()
    for name, v in (values or {}).items():
        if name not in known:
            raise ModelError(f"unknown DOF '{name}' (valid: {_valid(dofs)})", f"{key}.{name}")
        if not math.isfinite(float(v)):
            raise ModelError(f"must be finite, got {float(v)}", f"{key}.{name}")
        out[name] = float(v)
    return out


def _initial_state(displacement, velocity, dofs, given: bool | None) -> Initial:
    d = _initial(displacement, dofs, "initial.displacement")
    v = _initial(velocity, dofs, "initial.velocity")
    return Initial(d, v, bool(d or v) if given is None else given)


def _reference(m: Number, k: Number, source: str, assumed: bool = False) -> Reference:
    _check_value(m, "reference.m", "reference mass")
    _check_value(k, "reference.k", "reference stiffness")
    return Reference(float(m), float(k), source, assumed)


def assemble(name: str, elements: Sequence, *, units: Units = TRANSLATIONAL,
             reference_mass: Number | None = None, reference_stiffness: Number | None = None,
             reference_source: str = "reference", reference_assumed: bool = False,
             initial_displacement: Mapping[str, float] | None = None,
             initial_velocity: Mapping[str, float] | None = None, initial_given: bool | None = None,
             description: str = "") -> System:
    """A system from its elements (masses or discs, springs or shafts, dampers).

    Parameters
    ----------
    name : str
        The system's name (shown in every output).
    elements : sequence of elements
        Each contributes through ``contribute(assembly)``; the DOFs are the masses (discs) in
        order.  Several springs (dampers) on one pair add up.
    units : Units
        ``TRANSLATIONAL`` or ``TORSIONAL``.
    reference_mass, reference_stiffness : number, optional
        The symbols m (J) and k.  When omitted, the first mass and the first spring are used
        and the reference says so.
    reference_source : str
        How the given reference values were chosen (shown in the output).
    reference_assumed : bool
        Whether the input used the symbols m and k without giving their values (1 kg, 1 N/m
        were assumed: the command line warns).
    initial_displacement, initial_velocity : mapping of str to float, optional
        Per-DOF initial conditions (m and m/s, or rad and rad/s).
    initial_given : bool, optional
        Whether the input had an ``initial`` block (then the DOFs it does not name start at 0);
        default: whether any initial condition is named.
    description : str
        Free text about the system.

    Raises
    ------
    ModelError
        No masses, a non-positive or non-finite value, a link naming an unknown body or the
        same body twice, a mass attached to no spring.
    """
    assembly = Assembler()
    for element in elements:
        if getattr(element, "declares_dof", False):
            element.contribute(assembly)
    section = "inertias" if units is TORSIONAL else "masses"
    if not assembly.dofs:
        raise ModelError("the system has no masses", section)
    if GROUND in assembly.dofs:
        raise ModelError(f"'{GROUND}' is reserved for the fixed support", f"{section}.{GROUND}")
    if assembly.bodies and assembly.masses:
        raise ModelError("point masses of 'masses' and 'bodies' cannot be combined: a point mass is a body "
                         "without inertia (bodies: {name: {mass: m, position: [x, y]}})", section)
    for element in elements:
        if not getattr(element, "declares_dof", False):
            element.contribute(assembly)
    if assembly.bodies:
        from .dense import body_system

        return body_system(name, assembly, elements, reference_mass=reference_mass,
                           reference_stiffness=reference_stiffness, reference_source=reference_source,
                           reference_assumed=reference_assumed, initial_displacement=initial_displacement,
                           initial_velocity=initial_velocity, initial_given=initial_given,
                           description=description)
    dofs = tuple(assembly.dofs)
    n = len(dofs)
    mass = assembly.mass_array()
    nodes, k = assembly.link_arrays("stiffness")
    attached = np.zeros(n + 1, dtype=bool)
    attached[nodes.ravel()] = True
    if not attached[:n].all():
        lonely = dofs[int(np.argmin(attached[:n]))]
        raise ModelError(f"'{lonely}' is attached to no spring", f"{section}.{lonely}")
    springs = [e for e, _, _ in assembly.links["stiffness"]]
    if reference_mass is None or reference_stiffness is None:
        what, link = ("inertia", "shaft") if units is TORSIONAL else ("mass", "spring")
        reference_source = f"first {what} {dofs[0]} and first {link} {springs[0].name}"
        reference_mass = assembly.masses[0] if reference_mass is None else reference_mass
        reference_stiffness = assembly.links["stiffness"][0][2] if reference_stiffness is None \
            else reference_stiffness
    reference = _reference(reference_mass, reference_stiffness, reference_source, reference_assumed)
    exact_m, exact_k = _exact_links(assembly.masses, [v for _, _, v in assembly.links["stiffness"]], nodes,
                                    reference_mass, reference_stiffness)
    damping = None
    if assembly.links["damping"]:
        from .damping import DamperSet

        d_nodes, c = assembly.link_arrays("damping")
        damping = DamperSet(Links(n, d_nodes, c))
    return System(name=name, units=units, dofs=dofs, mass=Diagonal(mass), stiffness=Links(n, nodes, k),
                  reference=reference, rigid_body_shapes=_rigid_shapes(n, nodes), damping=damping,
                  initial=_initial_state(initial_displacement, initial_velocity, dofs, initial_given),
                  exact_mass_ratio=exact_m, exact_stiffness_ratio=exact_k, elements=tuple(elements),
                  description=description)


def network_system(name: str, masses: Mapping[str, Number], springs: Sequence[Spring], *,
                   units: Units = TRANSLATIONAL, **options) -> System:
    """A network of point masses (or discs) and springs (shafts).

    Parameters
    ----------
    name : str
        The system's name.
    masses : mapping of str to number
        DOF name → mass in kg (``Disc`` inertia in kg·m² when ``units`` is ``TORSIONAL``), in order.
    springs : sequence of Spring (or Shaft, Damper)
        Each joins two bodies (DOF names or ``"ground"``).
    units : Units
        ``TRANSLATIONAL`` or ``TORSIONAL``.
    options :
        The keyword arguments of :func:`assemble` (reference, initial conditions, description).
    """
    kind = Disc if units is TORSIONAL else Mass
    return assemble(name, [*(kind(d, v) for d, v in masses.items()), *springs], units=units, **options)


CHAIN_ENDS = ("fixed-free", "fixed-fixed", "free-free")


def chain_system(name: str, n: int, mass: Number, stiffness: Number, *, ends: str = "fixed-free",
                 prefix: str = "m", units: Units = TRANSLATIONAL, reference_mass: Number | None = None,
                 reference_stiffness: Number | None = None, reference_source: str = "reference",
                 reference_assumed: bool = False,
                 initial_displacement: Mapping[str, float] | None = None,
                 initial_velocity: Mapping[str, float] | None = None, initial_given: bool | None = None,
                 description: str = "") -> System:
    """A chain of ``n`` equal masses and equal springs, assembled without a loop per element.

    Parameters
    ----------
    name : str
        The system's name.
    n : int
        Number of masses (≥ 1); they are named ``prefix1`` … ``prefixN``.
    mass, stiffness : number
        Each mass (kg or kg·m²) and each spring (N/m or N·m/rad).
    ends : {"fixed-free", "fixed-fixed", "free-free"}
        ground–k–m–…–m, ground–k–m–…–m–k–ground, or m–k–…–m (one rigid-body mode).
    prefix : str
        The DOF names' prefix.
    units : Units
        ``TRANSLATIONAL`` or ``TORSIONAL``.
    reference_mass, reference_stiffness : number, optional
        The symbols m and k; default the chain's mass and spring.
    reference_source : str
        How the given reference values were chosen (shown in the output).
    reference_assumed : bool
        Whether the input used the symbols m and k without giving their values (1 kg, 1 N/m
        were assumed: the command line warns).
    initial_displacement, initial_velocity : mapping of str to float, optional
        Per-DOF initial conditions (m and m/s, or rad and rad/s).
    initial_given : bool, optional
        Whether the input had an ``initial`` block (then the DOFs it does not name start at 0);
        default: whether any initial condition is named.
    description : str
        Free text about the system.
    """
    if ends not in CHAIN_ENDS:
        raise ModelError(f"unknown ends '{ends}' (valid: {', '.join(CHAIN_ENDS)})", "chain.ends")
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ModelError(f"must be a whole number ≥ 1, got {n}", "chain.n")
    if ends == "free-free" and n < 2:
        raise ModelError("a free–free chain needs at least 2 masses", "chain.n")
    _check_value(mass, "chain.m", "mass" if units is not TORSIONAL else "inertia")
    _check_value(stiffness, "chain.k", "stiffness")
    dofs = tuple(f"{prefix}{i}" for i in range(1, n + 1))
    i = np.arange(n - 1)
    pairs = [np.column_stack([i, i + 1])]
    if ends != "free-free":
        pairs.insert(0, np.array([[n, 0]]))
    if ends == "fixed-fixed":
        pairs.append(np.array([[n - 1, n]]))
    nodes = np.vstack(pairs).astype(np.intp)
    if reference_mass is None or reference_stiffness is None:
        reference_mass, reference_stiffness = mass, stiffness
        reference_source = "chain mass and spring"
    reference = _reference(reference_mass, reference_stiffness, reference_source, reference_assumed)
    exact_m, exact_k = _exact_links([mass] * n, [stiffness] * len(nodes), nodes, reference_mass,
                                    reference_stiffness)
    return System(name=name, units=units, dofs=dofs, mass=Diagonal(np.full(n, float(mass))),
                  stiffness=Links(n, nodes, np.full(len(nodes), float(stiffness))), reference=reference,
                  rigid_body_shapes=np.ones((n, 1)) if ends == "free-free" else np.zeros((n, 0)),
                  initial=_initial_state(initial_displacement, initial_velocity, dofs, initial_given),
                  exact_mass_ratio=exact_m, exact_stiffness_ratio=exact_k, description=description)


def default_system() -> System:
    """The built-in default: the two-mass chain ground–k–m–k–m with m = 1 kg, k = 1 N/m.

    Its initial conditions are unset (the response's default: every DOF at 1, at rest).
    """
    one = Fraction(1)
    return network_system("Two-mass chain ground–k–m–k–m (built-in default)", {"m1": one, "m2": one},
                          [Spring("k1", (GROUND, "m1"), one), Spring("k2", ("m1", "m2"), one)],
                          reference_mass=one, reference_stiffness=one, reference_source="reference")


def with_loads_and_damping(system: System, *, damping=None, loads: Sequence = ()) -> System:
    """``system`` with what C is (one of the :mod:`vibcli.model.damping` kinds) and its loads,
    validated against it.

    Raises
    ------
    ModelError
        Two ways of giving C, negative or non-finite values, damping ratios of the wrong length, a
        non-symmetric or indefinite damping matrix, a load on an unknown body, base motion without
        ground connections.
    """
    n = system.n
    if damping is not None and system.damping is not None:
        raise ModelError(f"give one of 'dampers', 'damping' or 'damping_matrix', not "
                         f"{system.damping.section} and {damping.section}: each says what the damping "
                         "matrix is", damping.section)
    from .damping import DampingMatrix, ModalDamping, RayleighDamping

    if isinstance(damping, ModalDamping):
        if damping.ratio is not None:
            _non_negative(damping.ratio, "damping.ratio", "damping ratio")
        if damping.ratios is not None:
            if len(damping.ratios) != n:
                raise ModelError(f"needs one ratio per mode ({n}), got {len(damping.ratios)}",
                                 "damping.ratios")
            for i, z in enumerate(damping.ratios):
                _non_negative(z, f"damping.ratios.{i}", "damping ratio")
    elif isinstance(damping, RayleighDamping):
        _non_negative(damping.alpha, "damping.alpha", "alpha")
        _non_negative(damping.beta, "damping.beta", "beta")
    elif isinstance(damping, DampingMatrix):
        C = checks.symmetric(damping.array, n=n, key="damping_matrix")
        checks.semidefinite(C, what="negative damping", key="damping_matrix")
        damping = DampingMatrix(C)
    changed = dataclasses.replace(system, damping=damping if damping is not None else system.damping,
                                  loads=tuple(loads))
    for load in loads:
        load.validate(changed)
    return changed
