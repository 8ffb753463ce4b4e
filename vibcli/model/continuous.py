"""Continuous members: one uniform string, bar, shaft or beam, and what holds its two ends.

A member is a frozen dataclass of SI values (validated on construction); an :class:`End` is a
classical support, optionally with a point mass, a rotary inertia, a translational spring and a
torsional spring attached to it.  :func:`vibcli.analysis.continuous.continuous_modes` solves them.

Members (x from 0 at the *left* end to L at the *right* end):

* :class:`TautString` — transverse motion w(x, t): T w″ = ρA ẅ.
* :class:`AxialBar` — axial motion u(x, t): EA u″ = ρA ü.
* :class:`TorsionShaft` — twist θ(x, t): G Kₜ θ″ = ρJ θ̈ (Kₜ = J for a circular section).
* :class:`EulerBernoulliBeam` — bending w(x, t): EI w⁗ + ρA ẅ = 0.
* :class:`TimoshenkoBeam` — bending with shear deformation and rotary inertia: w(x, t) and the
  rotation ψ(x, t) of the section, κGA(w″ − ψ′) = ρA ẅ, EIψ″ + κGA(w′ − ψ) = ρI ψ̈.

Ends: ``"fixed"`` or ``"free"`` for strings, bars and shafts; ``"free"``, ``"pinned"`` (simply
supported), ``"clamped"`` or ``"sliding"`` (guided: zero slope, zero shear) for beams.  What an
end carries acts on the coordinates it leaves free:

==============  =====================================  ==========================================
end             may carry                              meaning
==============  =====================================  ==========================================
fixed/clamped   nothing                                every coordinate held
free            mass, spring (string, bar);            a body at the end, springs to the ground
                rotary_inertia, torsional_spring
                (shaft); all four (beams)
pinned          rotary_inertia, torsional_spring       w = 0; a disc and a rotational restraint
sliding         mass, spring                           slope 0; a mass and a spring to the ground
==============  =====================================  ==========================================

For a shaft the coordinate is the twist, so its end body is a disc (``rotary_inertia``, kg·m²)
and its end spring a torsional one (``torsional_spring``, N·m/rad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import TYPE_CHECKING

from ..errors import ModelError

__all__ = ["Member", "TautString", "AxialBar", "TorsionShaft", "EulerBernoulliBeam", "TimoshenkoBeam",
           "End", "BEAM_ENDS", "SECOND_ORDER_ENDS", "ATTACHMENTS", "end_kinds", "allowed_attachments",
           "check_end"]

#: End kinds of a beam (Euler–Bernoulli or Timoshenko).
BEAM_ENDS = ("free", "pinned", "clamped", "sliding")
#: End kinds of a string, a bar and a shaft.
SECOND_ORDER_ENDS = ("fixed", "free")
ATTACHMENTS = ("mass", "rotary_inertia", "spring", "torsional_spring")


def _positive(obj, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ModelError(f"must be a number, got {value!r}", name)
        if not (math.isfinite(value) and value > 0):
            raise ModelError(f"must be positive and finite, got {value!r}", name)
        object.__setattr__(obj, name, float(value))


class Member:
    """Base of the continuous members (the common protocol of :func:`continuous_modes`)."""

    #: Label of the member in text ("string", "bar", ...).
    what = "member"
    #: Whether the member bends (a beam: two coordinates w, ψ per section) or not.
    is_beam = False

    if TYPE_CHECKING:  # every member's dataclass field
        @property
        def L(self) -> float:  # noqa: N802 - the length's name in the field
            """The length (m)."""

    @property
    def stiffness(self) -> float:
        """The member's stiffness S in S y″ = m ÿ (N, N, N·m², or EI in N·m² for a beam)."""
        raise NotImplementedError

    @property
    def mass_per_length(self) -> float:
        """m in S y″ = m ÿ: kg/m (a shaft: ρJ in kg·m)."""
        raise NotImplementedError


@dataclass(frozen=True)
class TautString(Member):
    """A taut string in transverse vibration.

    Parameters
    ----------
    T : float
        Tension, N.
    rho_A : float
        Mass per unit length ρA, kg/m.
    L : float
        Length, m.
    """

    T: float
    rho_A: float
    L: float
    what = "string"

    def __post_init__(self) -> None:
        _positive(self, "T", "rho_A", "L")

    @property
    def stiffness(self) -> float:
        return self.T

    @property
    def mass_per_length(self) -> float:
        return self.rho_A


@dataclass(frozen=True)
class AxialBar(Member):
    """A bar in axial (longitudinal) vibration.

    Parameters
    ----------
    E : float
        Young's modulus, Pa.
    rho : float
        Density, kg/m³.
    A : float
        Cross-section area, m².
    L : float
        Length, m.
    """

    E: float
    rho: float
    A: float
    L: float
    what = "bar"

    def __post_init__(self) -> None:
        _positive(self, "E", "rho", "A", "L")

    @property
    def stiffness(self) -> float:
        return self.E * self.A

    @property
    def mass_per_length(self) -> float:
        return self.rho * self.A


@dataclass(frozen=True)
class TorsionShaft(Member):
    """A shaft in torsional vibration.

    Parameters
    ----------
    G : float
        Shear modulus, Pa.
    rho : float
        Density, kg/m³.
    J : float
        Polar moment of area of the section, m⁴ (its inertia per length is ρJ).
    L : float
        Length, m.
    K_t : float, optional
        Torsion constant, m⁴ (stiffness G·Kₜ); defaults to J, exact for a circular section.
    """

    G: float
    rho: float
    J: float
    L: float
    K_t: float | None = None
    what = "shaft"

    def __post_init__(self) -> None:
        _positive(self, "G", "rho", "J", "L")
        if self.K_t is not None:
            _positive(self, "K_t")

    @property
    def stiffness(self) -> float:
        return self.G * (self.J if self.K_t is None else self.K_t)

    @property
    def mass_per_length(self) -> float:
        return self.rho * self.J


@dataclass(frozen=True)
class EulerBernoulliBeam(Member):
    """An Euler–Bernoulli beam in transverse (bending) vibration.

    Parameters
    ----------
    E : float
        Young's modulus, Pa.
    I : float
        Second moment of area about the bending axis, m⁴.
    rho : float
        Density, kg/m³.
    A : float
        Cross-section area, m².
    L : float
        Length, m.
    """

    E: float
    I: float  # noqa: E741 — the textbook's symbol
    rho: float
    A: float
    L: float
    what = "Euler–Bernoulli beam"
    is_beam = True

    def __post_init__(self) -> None:
        _positive(self, "E", "I", "rho", "A", "L")

    @property
    def stiffness(self) -> float:
        return self.E * self.I

    @property
    def mass_per_length(self) -> float:
        return self.rho * self.A


@dataclass(frozen=True)
class TimoshenkoBeam(Member):
    """A Timoshenko beam: bending with shear deformation and rotary inertia.

    Parameters
    ----------
    E : float
        Young's modulus, Pa.
    G : float
        Shear modulus, Pa.
    I : float
        Second moment of area about the bending axis, m⁴.
    A : float
        Cross-section area, m².
    rho : float
        Density, kg/m³.
    kappa : float
        Shear coefficient κ (5/6 for a rectangle, 0.9 for a solid circle, ...), in (0, 1].
    L : float
        Length, m.
    """

    E: float
    G: float
    I: float  # noqa: E741 — the textbook's symbol
    A: float
    rho: float
    kappa: float
    L: float
    what = "Timoshenko beam"
    is_beam = True

    def __post_init__(self) -> None:
        _positive(self, "E", "G", "I", "A", "rho", "kappa", "L")
        if self.kappa > 1:
            raise ModelError(f"a shear coefficient is at most 1, got {self.kappa!r}", "kappa")

    @property
    def stiffness(self) -> float:
        return self.E * self.I

    @property
    def mass_per_length(self) -> float:
        return self.rho * self.A

    @property
    def omega_c(self) -> float:
        """ω_c = √(κGA/(ρI)), rad/s: the second spectrum lies above it."""
        return math.sqrt(self.kappa * self.G * self.A / (self.rho * self.I))


@dataclass(frozen=True)
class End:
    """One end of a member: a classical support and what is attached to it.

    Parameters
    ----------
    kind : str
        ``"fixed"`` or ``"free"`` (string, bar, shaft); ``"free"``, ``"pinned"``, ``"clamped"`` or
        ``"sliding"`` (beams).
    mass : float
        A point mass at the end, kg (moves with the end's displacement).
    rotary_inertia : float
        A rotary inertia at the end, kg·m² (turns with the end's slope; for a shaft, a disc).
    spring : float
        A translational spring from the end to the ground, N/m.
    torsional_spring : float
        A rotational spring from the end to the ground, N·m/rad.
    """

    kind: str
    mass: float = 0.0
    rotary_inertia: float = 0.0
    spring: float = 0.0
    torsional_spring: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.kind, str):
            raise ModelError(f"must be a string, got {self.kind!r}", "kind")
        for name in ATTACHMENTS:
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ModelError(f"must be a number, got {value!r}", name)
            if not (math.isfinite(value) and value >= 0):
                raise ModelError(f"must be finite and ≥ 0, got {value!r}", name)
            object.__setattr__(self, name, float(value))

    @property
    def attachments(self) -> dict[str, float]:
        """The non-zero attachments, name → value."""
        return {f.name: getattr(self, f.name) for f in fields(self)
                if f.name != "kind" and getattr(self, f.name)}


def end_kinds(member: Member) -> tuple[str, ...]:
    """The end kinds a member accepts."""
    return BEAM_ENDS if member.is_beam else SECOND_ORDER_ENDS


def allowed_attachments(member: Member, kind: str) -> tuple[str, ...]:
    """What an end of ``kind`` may carry on ``member`` (see the module's table)."""
    if not member.is_beam:
        if kind == "fixed":
            return ()
        torsion = isinstance(member, TorsionShaft)
        return ("rotary_inertia", "torsional_spring") if torsion else ("mass", "spring")
    return {"free": ATTACHMENTS, "pinned": ("rotary_inertia", "torsional_spring"),
            "sliding": ("mass", "spring"), "clamped": ()}[kind]


def check_end(member: Member, end: End | str, side: str) -> End:
    """``end`` (an :class:`End` or a kind) validated for ``member``; errors name ``side.key``."""
    if isinstance(end, str):
        end = End(end)
    if not isinstance(end, End):
        raise ModelError(f"must be an End or an end kind, got {end!r}", side)
    kinds = end_kinds(member)
    if end.kind not in kinds:
        raise ModelError(f"unknown end {end.kind!r} for a {member.what} (valid: {', '.join(kinds)})",
                         f"{side}.kind")
    allowed = allowed_attachments(member, end.kind)
    for name in end.attachments:
        if name not in allowed:
            can = f"it may carry {', '.join(allowed)}" if allowed else "it carries nothing"
            raise ModelError(f"a {end.kind} end of a {member.what} cannot carry a {name.replace('_', ' ')} "
                             f"({can})", f"{side}.{name}")
    return end
