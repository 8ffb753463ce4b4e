"""Loads: what drives a system, behind one protocol.

A load has a ``name``, the input ``section`` it came from and ``validate(system)`` (raising
:class:`~vibcli.errors.ModelError` with the key path), and gives the right-hand side f(t) of
M ẍ + C ẋ + K x = f(t) as spatial vectors times time functions:

* ``harmonic_terms(system, C)``: (phasor (n,) complex, Ω rad/s) pairs, the force being
  Im(F·e^{iΩt}) = |F|·sin(Ωt + arg F) for t ≥ 0 (steady state plus fitted transient);
* ``time_terms(system, C)``: (vector (n,), primitive) pairs, each primitive a time function of
  :mod:`vibcli.model.primitives` (shifted steps, ramps and impulses; windowed sines; periodic
  pieces) whose exact response :mod:`vibcli.analysis.loading` computes;
  ``C`` is the damping matrix (n, n) the analysis works with (None: undamped): support
  displacement takes its coupling to ground from it (:func:`ground_connections`);
* ``ground(system)``: for support motion, a :class:`GroundMotion` (how the coordinates solved for
  relate to the absolute and relative ones), else None;
* ``force_at(system, t)`` and ``held_force(system)``: f at one time and as t → ∞ (the static
  deflection; None when a load does not settle), each shape (n,); ``unbounded`` (it grows for
  ever) and ``static_note`` (what a static deflection under it means, or None);
* ``frequencies`` (rad/s) and ``events`` ((last event s, finest time scale s) or None) for the
  default time grid; ``describe()`` a JSON-ready record with a one-line ``text``.

A force is a :class:`Force` — a body and a *signal* of :mod:`vibcli.model.signals` (Step, Impulse,
Ramp, Pulse, Table, Periodic); support motion (:mod:`vibcli.model.support`) is :class:`BaseDisplacement` or
:class:`BaseAcceleration` of a signal; :class:`HarmonicForce` and :class:`BaseMotion` are the
harmonic ones; :class:`PointForce` and :class:`PointSignalForce` act at a point of a rigid body
along a direction.  A new kind of signal is a class in :mod:`vibcli.model.signals`, its parser in
:mod:`vibcli.io.schema` and — if it brings a new primitive — that primitive's exact response in
:mod:`vibcli.analysis.loading`; a new place for a signal to act is a class here.

Units: forces in N (torques in N·m), impulses in N·s, support displacements in m (rad),
accelerations in m/s² (rad/s²), times in s, frequencies in rad/s, phases in rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from ..errors import ModelError
from ..text import g6
from . import checks
from .elements import COORDINATES, body_row
from .signals import (  # noqa: F401 - the signals are part of this module's interface too
    PULSE_SHAPES,
    WAVE_SHAPES,
    Impulse,
    Periodic,
    Pulse,
    Ramp,
    Step,
    Table,
)

if TYPE_CHECKING:
    from .protocols import Signal

    class _OnBody(Protocol):
        @property
        def dof(self) -> str: ...

__all__ = ["LoadBase", "SignalLoad", "HarmonicForce", "RotatingUnbalance", "PointForce", "PointSignalForce",
           "Force", "Step",
           "Impulse", "Ramp", "Pulse", "Table", "Periodic", "harmonic_terms", "time_terms",
           "forcing_frequencies", "load_events", "PULSE_SHAPES", "WAVE_SHAPES"]

# -- loads: where the signals act ------------------------------------------------------------------

class LoadBase:
    """Defaults of the load protocol (see the module docstring)."""

    def vector(self: _OnBody, system) -> np.ndarray:
        """Where the load acts, (n,): 1 on its DOF (a point force: its generalized force row)."""
        return _unit(system, self.dof)

    def harmonic_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, float]]:
        return []

    def time_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, object]]:
        return []

    def ground(self, system) -> Any:
        """Support motion's :class:`~vibcli.model.support.GroundMotion`; None for a force."""
        return None

    #: What a static deflection under this load means, when it needs saying (else None).
    static_note: str | None = None
    #: Whether the load moves the support (the ground) rather than forcing the DOFs.
    support = False

    @property
    def input_dof(self) -> str | None:
        """The one DOF this load forces (a unit force there is its FRF's input), else None."""
        return None

    def formula(self) -> str:
        """The load's time function as the derivation writes it (``vib derive``)."""
        what = self.describe()  # type: ignore[attr-defined]  # every load describes itself
        return str(what.get("text", what)) if isinstance(what, dict) else str(what)

    @property
    def unbounded(self) -> bool:
        """Whether the load grows without bound (no held value, and none will come)."""
        signal = getattr(self, "signal", None)
        return bool(getattr(signal, "unbounded", False))

    @property
    def events(self) -> tuple[float, float | None] | None:
        return None

    def warnings(self, system) -> tuple[str, ...]:
        """What the load deserves a warning for, each ``"key.path: message"``."""
        return ()


class SignalLoad(LoadBase):
    """A load of a time-domain ``signal``: its frequencies and events are the signal's."""

    if TYPE_CHECKING:  # what each kind has (a dataclass field, a class attribute or a property)
        signal: Signal

        @property
        def key(self) -> str: ...

        def unit(self, system) -> str: ...

    @property
    def frequencies(self) -> tuple[float, ...]:
        return self.signal.frequencies

    @property
    def events(self) -> tuple[float, float | None]:
        return self.signal.events()

    def warnings(self, system) -> tuple[str, ...]:
        """A table whose last value is not 0: it drops to 0 after its last row."""
        if not isinstance(self.signal, Table):
            return ()
        text = self.signal.end_warning(self.unit(system))
        return () if text is None else (f"{self.key}.table: {text}",)


def _unit(system, dof: str, value: float = 1.0) -> np.ndarray:
    vec = np.zeros(system.n)
    vec[system.dofs.index(dof)] = value
    return vec


def _check_body(system, dof: str, key: str) -> None:
    if dof not in system.dofs:
        raise ModelError(f"unknown body '{dof}' (valid: {', '.join(system.dofs)})", f"{key}.on")


@dataclass(frozen=True, eq=False)
class HarmonicForce(LoadBase):
    """F·sin(Ωt + phase) on one DOF: ``amplitude`` N (N·m), ``omega`` rad/s, ``phase`` rad."""

    name: str
    dof: str
    amplitude: float
    omega: float
    phase: float = 0.0
    section = "forces"

    @property
    def frequencies(self) -> tuple[float, ...]:
        return (self.omega,)

    @property
    def input_dof(self) -> str | None:
        return self.dof

    def formula(self) -> str:
        shift = f" + {self.phase:g}" if self.phase else ""
        return f"{self.amplitude:g}·sin({self.omega:g}·t{shift})"

    def validate(self, system) -> None:
        key = f"forces.{self.name}"
        _check_body(system, self.dof, key)
        checks.finite_number(self.amplitude, f"{key}.amplitude", "amplitude")
        checks.positive_number(self.omega, f"{key}.frequency_hz", "forcing frequency")

    def harmonic_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, float]]:
        phasor = self.amplitude * np.exp(1j * self.phase)
        return [(self.vector(system).astype(complex) * phasor, self.omega)]

    def force_at(self, system, t: float) -> np.ndarray:
        return self.vector(system) * (self.amplitude * math.sin(self.omega * t + self.phase))

    def held_force(self, system) -> None:
        return None

    def describe(self) -> dict:
        return {"name": self.name, "on": self.dof, "amplitude": self.amplitude, "omega_rad_s": self.omega,
                "phase_rad": self.phase, "kind": "harmonic",
                "text": f"{g6(self.amplitude)}·sin({g6(self.omega)}t + {g6(self.phase)})"}


@dataclass(frozen=True, eq=False)
class RotatingUnbalance(HarmonicForce):
    """A rotating unbalance m·e spinning at Ω on one DOF: m·e·Ω²·sin(Ωt + phase) along it.

    The one-direction projection of Rao's machine on springs: the frame is guided along the DOF (a
    mass's translation, or a body's ``x`` or ``y``), the unbalance's other component taken by the
    guides, so the DOF feels m·e·Ω² sin Ωt.  ``unbalance`` m·e in kg·m; ``amplitude`` is m·e·Ω² (N),
    made by :meth:`spinning`.
    """

    unbalance: float = 0.0

    @classmethod
    def spinning(cls, name: str, dof: str, unbalance: float, omega: float, phase: float = 0.0
                 ) -> RotatingUnbalance:
        """The unbalance ``unbalance`` (m·e, kg·m) at ``omega`` (rad/s): amplitude m·e·Ω²."""
        return cls(name, dof, float(unbalance) * float(omega) ** 2, float(omega), phase, float(unbalance))

    def validate(self, system) -> None:
        key = f"forces.{self.name}"
        _check_body(system, self.dof, key)
        checks.positive_number(self.unbalance, f"{key}.unbalance", "unbalance m·e")
        checks.positive_number(self.omega, f"{key}.speed", "speed")
        if system.units.kind == "torsional" or self.dof.rpartition(".")[2] in ("rx", "ry", "rz"):
            raise ModelError("a rotating unbalance pushes a translation with m·e·Ω² (a force); "
                             f"'{self.dof}' is a rotation", f"{key}.on")
        if not math.isfinite(self.amplitude):
            raise ModelError(f"m·e·Ω² = {self.unbalance:g}·{self.omega:g}² is beyond double range", key)

    def describe(self) -> dict:
        out = super().describe()
        rpm = self.omega * 60 / (2 * math.pi)
        out.update(kind="unbalance", unbalance_kg_m=self.unbalance, speed_rpm=rpm,
                   text=f"{g6(self.amplitude)}·sin({g6(self.omega)}t + {g6(self.phase)}), m·e·Ω² of the "
                        f"unbalance m·e = {g6(self.unbalance)} kg·m at {g6(rpm)} rpm")
        return out


@dataclass(frozen=True, eq=False)
class Force(SignalLoad):
    """A time-domain force ``signal`` (N, N·m) on the body ``dof``."""

    name: str
    dof: str
    signal: Signal
    section = "forces"

    @property
    def input_dof(self) -> str | None:
        return self.dof

    @property
    def key(self) -> str:
        return f"forces.{self.name}"

    def unit(self, system) -> str:
        """The force's unit: N, N·m on a rotation (or a torsional system), none for the matrix form."""
        if system.units.kind == "matrix":
            return ""
        rotation = system.units.kind == "torsional" or self.dof.rpartition(".")[2] in ("rx", "ry", "rz")
        return "N·m" if rotation else "N"

    def validate(self, system) -> None:
        key = f"forces.{self.name}"
        _check_body(system, self.dof, key)
        self.signal.check(key)

    def harmonic_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, float]]:
        e = self.vector(system).astype(complex)
        return [(e * c, w) for c, w in self.signal.harmonics()]

    def time_terms(self, system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, object]]:
        e = self.vector(system)
        return [(e, p) for p in self.signal.pieces()]

    def force_at(self, system, t: float) -> np.ndarray:
        return self.vector(system) * float(self.signal.value([t])[0])

    def held_force(self, system) -> np.ndarray | None:
        held = self.signal.held()
        return None if held is None else self.vector(system) * held

    def describe(self) -> dict:
        return {"name": self.name, "on": self.dof, **self.signal.describe()}


class _AtPoint:
    """A force at a point of a rigid body along a unit ``direction`` (global): its generalized
    force on the body's DOFs is F·(n, (r − p) × n) (a moment for the rotations).  ``dof`` is the
    body's name, ``at`` the point (m, global; None: the body's reference point)."""

    if TYPE_CHECKING:  # the fields of each kind
        dof: str
        at: tuple[float, float, float] | None
        direction: tuple[float, float, float]

    @property
    def input_dof(self) -> str | None:
        return None  # it forces several DOFs of the body at once

    def vector(self, system) -> np.ndarray:
        body = next(b for b in system.geometry.bodies if b.name == self.dof)
        row = body_row(body.position, body.position if self.at is None else self.at, self.direction)
        poses = system.geometry.poses
        if poses is not None:  # bodies on pins: the point moves with the pins above it
            return np.array([float(r) for r in row]) @ poses[body.name]
        vec = np.zeros(system.n)
        for c, r in zip(COORDINATES, row):
            if c in body.dofs:
                vec[system.dofs.index(f"{body.name}.{c}")] = float(r)
        return vec

    def _check_point(self, system, key: str) -> None:
        bodies = {b.name: b for b in system.geometry.bodies} if system.geometry is not None else {}
        if self.dof not in bodies:
            valid = ", ".join(bodies) if bodies else "a force at a point needs 'bodies'"
            raise ModelError(f"unknown body '{self.dof}' ({valid})", f"{key}.on")
        if getattr(bodies[self.dof], "large_angle", False):
            raise ModelError(f"a force at a point of '{self.dof}' turns with it at large angles: give a "
                             f"torque on {self.dof}.rz (on: {self.dof}.rz) or drop large_angle", f"{key}.on")
        if not self.vector(system).any():
            raise ModelError(f"acts on no DOF of '{self.dof}' (it has {', '.join(bodies[self.dof].dofs)})",
                             f"{key}.direction")

    def _where(self) -> dict:
        return {"at": None if self.at is None else list(self.at), "direction": list(self.direction)}


@dataclass(frozen=True, eq=False)
class PointForce(_AtPoint, HarmonicForce):
    """F·sin(Ωt + phase) at a point of a rigid body (see :class:`_AtPoint`)."""

    at: tuple[float, float, float] | None = None
    direction: tuple[float, float, float] = (0.0, 0.0, 1.0)

    def validate(self, system) -> None:
        key = f"forces.{self.name}"
        self._check_point(system, key)
        checks.finite_number(self.amplitude, f"{key}.amplitude", "amplitude")
        checks.positive_number(self.omega, f"{key}.frequency_hz", "forcing frequency")

    def describe(self) -> dict:
        return {**HarmonicForce.describe(self), **self._where()}


@dataclass(frozen=True, eq=False)
class PointSignalForce(_AtPoint, Force):
    """A time-domain force ``signal`` at a point of a rigid body (see :class:`_AtPoint`)."""

    at: tuple[float, float, float] | None = None
    direction: tuple[float, float, float] = (0.0, 0.0, 1.0)

    def validate(self, system) -> None:
        key = f"forces.{self.name}"
        self._check_point(system, key)
        self.signal.check(key)

    def describe(self) -> dict:
        return {**Force.describe(self), **self._where()}


def harmonic_terms(system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, float]]:
    """Every load's (phasor (n,), Ω) pairs, those at one Ω summed, in first-seen order (``C``: the
    damping matrix, for support motion; see :func:`ground_connections`)."""
    groups: dict[float, np.ndarray] = {}
    for load in system.loads:
        for vec, omega in load.harmonic_terms(system, C):
            groups[omega] = groups.get(omega, np.zeros(system.n, dtype=complex)) + vec
    return [(vec, omega) for omega, vec in groups.items()]


def time_terms(system, C: np.ndarray | None = None) -> list[tuple[np.ndarray, object]]:
    """Every load's (vector (n,), primitive) pairs (``C``: the damping matrix, for support motion)."""
    return [term for load in system.loads for term in load.time_terms(system, C)]


def forcing_frequencies(system) -> tuple[float, ...]:
    """The frequencies (rad/s) the loads bring."""
    return tuple(w for load in system.loads for w in load.frequencies)


def load_events(system) -> tuple[float, float | None, str] | None:
    """(the last event of any load, s; the finest time scale to sample, s, or None; what sets that
    scale, for messages: ``"forces.f1 (table load.csv: its rows at t = 0 and 1e-310 s)"``), or None."""
    found = [(e, load) for e, load in ((load.events, load) for load in system.loads) if e is not None]
    if not found:
        return None
    scales = [(s, load) for (_, s), load in found if s is not None]
    if not scales:
        return max(e for (e, _), _ in found), None, ""
    scale, load = min(scales, key=lambda item: item[0])
    key = load.section if load.name == load.section else f"{load.section}.{load.name}"
    signal = getattr(load, "signal", None)
    what = signal.scale_text() if signal is not None and hasattr(signal, "scale_text") else ""
    return max(e for (e, _), _ in found), scale, f"{key} ({what})" if what else key
