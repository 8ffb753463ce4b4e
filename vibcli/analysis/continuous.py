"""Exact natural frequencies and mode shapes of one uniform continuous member.

A taut string, an axial bar, a torsion shaft, an Euler–Bernoulli or a Timoshenko beam
(:mod:`vibcli.model.continuous`), each between two :class:`~vibcli.model.continuous.End` s —
classical supports with point masses, rotary inertias and springs attached (Rao, *Mechanical
Vibrations*, ch. 8; Han, Benaroya & Wei, J. Sound Vib. 225(5), 1999).  The answer is exact in
the sense of the continuum theory: the roots of its transcendental frequency equation, to a few ε
relative (tested to 1e-12 against mpmath; never an FE discretisation), every one of them found —
by a Wittrick–Williams count — and none twice; see :mod:`vibcli.analysis.continuous_numerics`.

Example
-------
>>> from vibcli.analysis.continuous import continuous_modes
>>> from vibcli.model.continuous import End, EulerBernoulliBeam
>>> beam = EulerBernoulliBeam(E=210e9, I=8.33e-10, rho=7850.0, A=1e-4, L=0.5)
>>> m = continuous_modes(beam, "clamped", "free", count=3)
>>> m.equation
'cos βL · cosh βL + 1 = 0'
>>> [round(float(v), 9) for v in m.beta_l]
[1.875104069, 4.694091133, 7.854757438]
>>> round(float(m.f_hz[0]), 3)   # (1.8751²/2π)·√(EI/ρA)/L² = 3.5160·59.70/2π Hz
33.414
>>> round(float(m.shape(0, 0.5)), 12)   # unit tip deflection
1.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import ModelError, ParameterError
from ..model.continuous import (
    AxialBar,
    End,
    EulerBernoulliBeam,
    Member,
    TautString,
    TimoshenkoBeam,
    TorsionShaft,
    check_end,
)
from .continuous_equations import frequency_equation
from .continuous_numerics import EndModel, Problem, find_roots, rigid_basis
from .continuous_shapes import ModeData, evaluate, modal_mass, mode_data, orthonormal, peak, rigid_data

__all__ = ["NORMALIZATIONS", "COUNT_MAX", "RATIO_MAX", "SPRING_MIN", "CLUSTER_RTOL", "ContinuousModes",
           "continuous_modes", "SimplySupportedTimoshenko", "timoshenko_simply_supported", "timoshenko_roots",
           "frequency_equation"]

NORMALIZATIONS = ("max", "mass")
#: Most modes one call computes.
COUNT_MAX = 100
#: Roots closer than this (relative) share one mass-orthonormal basis of their joint mode space:
#: apart they are indistinguishable to the working precision of a shape.
CLUSTER_RTOL = 1e-9
#: Largest dimensionless attachment (M/ρAL, J/ρAL³, kL³/EI, kₜL/EI; M/mL, kL/S) accepted.
RATIO_MAX = 1e12
#: Smallest non-zero dimensionless spring (kL³/EI, kₜL/EI; kL/S): a softer one makes a near-rigid
#: mode at (βL)ᵖ ≈ k̂ whose stiffness the dynamic stiffness matrix (entries of order 1) cannot
#: resolve to the count's needs; at 1e-8 it still keeps eight digits to spare.
SPRING_MIN = 1e-8

_MEMBERS = (TautString, AxialBar, TorsionShaft, EulerBernoulliBeam, TimoshenkoBeam)


# -- the dimensionless problem ----------------------------------------------------------------

def _ratios(member: Member, end: End, side: str) -> EndModel:
    """An end in the member's units: held coordinates, K̂ and μ̂ per coordinate."""
    length, s, m = member.L, member.stiffness, member.mass_per_length
    held: tuple[bool, ...]
    stiff: tuple[float, ...]
    inert: tuple[float, ...]
    names: tuple[tuple[str, str], ...]
    if member.is_beam:
        held = {"free": (False, False), "pinned": (True, False), "clamped": (True, True),
                "sliding": (False, True)}[end.kind]
        stiff = (end.spring * length**3 / s, end.torsional_spring * length / s)
        inert = (end.mass / (m * length), end.rotary_inertia / (m * length**3))
        names = (("spring", "mass"), ("torsional_spring", "rotary_inertia"))
        labels = {"spring": "kL³/EI", "mass": "M/ρAL", "torsional_spring": "kₜL/EI",
                  "rotary_inertia": "J/ρAL³"}
    else:
        held = (end.kind == "fixed",)
        torsion = isinstance(member, TorsionShaft)
        spring = end.torsional_spring if torsion else end.spring
        body = end.rotary_inertia if torsion else end.mass
        stiff, inert = (spring * length / s,), (body / (m * length),)
        names = ((("torsional_spring", "rotary_inertia") if torsion else ("spring", "mass")),)
        labels = dict(zip(names[0], ("kL/S", "M/mL")))
    for (k_name, m_name), k, mu in zip(names, stiff, inert):
        for name, value in ((k_name, k), (m_name, mu)):
            if not value <= RATIO_MAX:   # (nan too)
                raise ModelError(f"{labels[name]} = {value:.3g}, beyond the {RATIO_MAX:g} this solver "
                                 f"covers: hold the end instead", f"{side}.{name}")
        if 0 < k < SPRING_MIN:
            raise ModelError(f"{labels[k_name]} = {k:.3g}, below the {SPRING_MIN:g} this solver covers "
                             f"(its near-rigid mode is beyond the count's resolution): leave it out for a "
                             f"rigid-body mode", f"{side}.{k_name}")
    return EndModel(held, stiff, inert)


def _problem(member: Member, left: End, right: End) -> Problem:
    try:
        scales = [_omega_scale(member), *_state_units(member)]
    except (ZeroDivisionError, OverflowError):
        scales = [math.inf]
    if not all(math.isfinite(v) and v > 0 for v in scales):
        raise ModelError("the values put the frequencies or the state outside the floating-point range "
                         "(check the units)", "member")
    r2 = s2 = 0.0
    if isinstance(member, TimoshenkoBeam):
        r2 = member.I / (member.A * member.L**2)
        s2 = member.E * member.I / (member.kappa * member.G * member.A * member.L**2)
    return Problem(member.is_beam, r2, s2, _ratios(member, left, "left"), _ratios(member, right, "right"))


def _omega_scale(member: Member) -> float:
    """ω per λ^(p/2): √(EI/ρA)/L² for beams (ω = (βL)²·that), √(S/m)/L otherwise."""
    return math.sqrt(member.stiffness / member.mass_per_length) / member.L ** (2 if member.is_beam else 1)


def _state_units(member: Member) -> np.ndarray:
    """SI per dimensionless state component: (L, 1, EI/L², EI/L) for beams, (L, S) otherwise."""
    length, s = member.L, member.stiffness
    if member.is_beam:
        return np.array([length, 1.0, s / length**2, s / length])
    return np.array([length, s])


# -- the result -------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class ContinuousModes:
    """Natural frequencies and mode shapes of one uniform member, modes in ascending frequency.

    ``N`` is the number of modes (the ``count`` asked for), rigid-body modes included.

    Attributes
    ----------
    member : Member
        The member (SI values).
    left, right : End
        Its ends at x = 0 and x = L.
    equation : str
        The frequency equation as the textbook writes it (:func:`frequency_equation`).
    beta_l : ndarray, shape (N,)
        βL of each mode: β = ω√(m/S) (string T, ρA; bar EA, ρA; shaft GKₜ, ρJ), β⁴ = ρAω²/EI for
        both beams (so a Timoshenko βL compares directly with the Euler–Bernoulli one); 0 for a
        rigid-body mode.
    omega_n : ndarray, shape (N,)
        Natural frequencies, rad/s (rigid-body modes exactly 0.0).
    rigid_body_modes : int
        How many leading modes are rigid-body modes (ω = 0): 2 for a free–free beam
        (translation, rotation about the centre of mass), 1 for a free–free bar, string or shaft
        or a beam that can only translate or only rotate, else 0.
    normalization : str
        ``"max"``: the largest |displacement| along the member is 1 (taken positive; the leftmost
        of equal extremes); ``"mass"``: ∫m φ² dx + ∫ρI ψ² dx + Σ(M φ² + J φ′²) at the ends = 1,
        with the same sign.
    omega_c : float or None
        A Timoshenko beam's ω_c = √(κGA/ρI), rad/s: the second spectrum lies above it.
    multiplicity : ndarray of int, shape (N,)
        How many modes share each frequency: 1 but for rigid-body modes and a repeated root
        (roots within CLUSTER_RTOL relative, whose shapes are then a mass-orthonormal basis of
        their joint mode space).
    notes : tuple of str
        Remarks on the result (what the rigid-body modes are; a Timoshenko beam's ω_c).
    modes : tuple of ModeData
        The shapes' element-wise states (:mod:`vibcli.analysis.continuous_shapes`), mass-orthonormal
        before ``factors``; read them through :meth:`shape` and :meth:`state`.
    factors : ndarray, shape (N,)
        The normalisation factor of each mode (SI per unit of the dimensionless state).
    """

    member: Member
    left: End
    right: End
    equation: str
    beta_l: np.ndarray
    omega_n: np.ndarray
    rigid_body_modes: int
    normalization: str
    omega_c: float | None
    multiplicity: np.ndarray
    notes: tuple[str, ...]
    modes: tuple[ModeData, ...] = field(repr=False)
    factors: np.ndarray = field(repr=False)

    @property
    def f_hz(self) -> np.ndarray:
        """Natural frequencies in Hz, shape (N,)."""
        return self.omega_n / (2 * np.pi)

    @property
    def count(self) -> int:
        """N, the number of modes."""
        return len(self.omega_n)

    @property
    def state_names(self) -> tuple[str, ...]:
        """The columns of :meth:`state`: (w, θ, Q, M) for beams, (y, N) otherwise."""
        if self.member.is_beam:
            return ("w", "rotation", "shear", "moment")
        return {TautString: ("w", "T·w′"), AxialBar: ("u", "N"),
                TorsionShaft: ("θ", "torque")}[type(self.member)]

    def _check(self, i: int, x) -> tuple[int, np.ndarray]:
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i < self.count:
            raise ParameterError("i", f"mode index must be 0..{self.count - 1}, got {i!r}")
        x = np.asarray(x, dtype=float)
        length = self.member.L
        if not np.all(np.isfinite(x)) or np.any(x < 0) or np.any(x > length):
            raise ParameterError("x", f"positions must be within [0, L] = [0, {length:g}] m")
        return int(i), x

    def state(self, i: int, x) -> np.ndarray:
        """The state of mode ``i`` at positions ``x``, in SI, normalised like :meth:`shape`.

        Parameters
        ----------
        i : int
            Mode index, 0..N−1 (rigid-body modes first).
        x : float or array_like
            Positions along the member, m, in [0, L].

        Returns
        -------
        ndarray, shape x.shape + (2,) or x.shape + (4,)
            Beams: (w, θ, Q, M) — deflection (m), rotation of the section (rad: ψ for Timoshenko,
            w′ for Euler–Bernoulli), shear force Q (N: κGA(w′ − ψ), or −EI w‴) and bending
            moment M = EIθ′ (N·m).  Others: (y, N) — displacement (m; a shaft's twist, rad) and
            internal force S·y′ (N; torque, N·m).  For ``"max"`` normalisation the displacement is
            dimensionless and the others scale with it.
        """
        i, x = self._check(i, x)
        z = evaluate(self.modes[i], x / self.member.L)
        return z * (_state_units(self.member) * self.factors[i])

    def shape(self, i: int, x) -> np.ndarray:
        """Mode shape ``i`` (the displacement: w, u or θ) at positions ``x`` (m), shape x.shape.

        Parameters
        ----------
        i : int
            Mode index, 0..N−1.
        x : float or array_like
            Positions along the member, m, in [0, L].
        """
        return self.state(i, x)[..., 0]

    @property
    def modal_mass(self) -> np.ndarray:
        """∫m φ² dx + ∫ρI ψ² dx + end bodies' Mφ² + Jφ′², shape (N,): kg (kg·m² for a shaft) per
        (unit of φ)² — 1 for ``"mass"`` normalisation."""
        return np.array([modal_mass(self.member, self.left, self.right, m, m) for m in self.modes]
                        ) * self.factors**2


def _notes(member: Member, basis: np.ndarray, count: int, omega: np.ndarray, omega_c: float | None
           ) -> tuple[str, ...]:
    """Remarks: the rigid-body modes (what they are) and a Timoshenko beam's ω_c."""
    notes = []
    rigid = min(basis.shape[1], count)
    if rigid:
        if basis.shape[1] == 2:
            what = "translation and rotation about the centre of mass"
        elif not member.is_beam or basis[1, 0] == 0:
            what = "translation"
        else:   # ŵ = a + bξ: a rotation about ξ = −a/b
            what = f"rotation about x = {-basis[0, 0] / basis[1, 0] * member.L:g} m"
        notes.append(f"{basis.shape[1]} rigid-body mode{'s' if basis.shape[1] > 1 else ''} (ω = 0): {what}")
    if omega_c is not None:
        above = int((omega > omega_c).sum())
        notes.append(f"ω_c = √(κGA/ρI) = {omega_c:.6g} rad/s: the second spectrum lies above it; "
                     f"{above} of these modes lie above it")
    return tuple(notes)


def continuous_modes(member: Member, left: End | str, right: End | str, count: int = 5,
                     normalization: str = "max") -> ContinuousModes:
    """The lowest ``count`` natural frequencies and mode shapes of a uniform member.

    Parameters
    ----------
    member : Member
        A :class:`~vibcli.model.continuous.TautString`, ``AxialBar``, ``TorsionShaft``,
        ``EulerBernoulliBeam`` or ``TimoshenkoBeam`` (SI values).
    left, right : End or str
        The ends at x = 0 and x = L: an :class:`~vibcli.model.continuous.End` or just its kind
        (``"clamped"``, ``"free"``, ``"pinned"``, ``"sliding"``; ``"fixed"``, ``"free"``).
    count : int
        How many modes, rigid-body modes included, 1..COUNT_MAX (default 5).
    normalization : str
        ``"max"`` (default: largest |displacement| 1, positive) or ``"mass"`` (unit modal mass).

    Returns
    -------
    ContinuousModes

    Raises
    ------
    ModelError
        A bad end for the member (its key: ``left.kind``, ``right.mass``, ...), an attachment
        more than RATIO_MAX times the member's own, or a spring below SPRING_MIN of it.
    ParameterError
        ``count`` or ``normalization`` out of range.
    """
    if not isinstance(member, _MEMBERS):
        raise ModelError(f"must be a string, bar, shaft or beam, got {type(member).__name__}", "member")
    left, right = check_end(member, left, "left"), check_end(member, right, "right")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or not 1 <= count <= COUNT_MAX:
        raise ParameterError("count", f"must be an integer from 1 to {COUNT_MAX}, got {count!r}")
    if normalization not in NORMALIZATIONS:
        raise ParameterError("normalization", f"must be one of {', '.join(NORMALIZATIONS)}, got "
                                              f"{normalization!r}")
    problem = _problem(member, left, right)
    rigid = rigid_data(problem)[:count]
    roots = find_roots(problem, count - len(rigid)) if count > len(rigid) else []
    clusters: list[list[float]] = []       # roots within CLUSTER_RTOL: one joint mode space
    for root, mult in roots:
        if clusters and root - clusters[-1][-1] <= CLUSTER_RTOL * root:
            clusters[-1] += [root] * mult
        else:
            clusters.append([root] * mult)
    groups = [orthonormal(member, left, right, rigid)] if rigid else []
    for lams in clusters:
        data = orthonormal(member, left, right, mode_data(problem, float(np.mean(lams)), len(lams)))
        groups.append([replace(d, lam=v) for d, v in zip(data, lams)])
    modes = [m for g in groups for m in g]
    lam = np.array([m.lam for m in modes])
    multiplicity = np.concatenate([np.full(len(g), len(g)) for g in groups]).astype(int)
    omega = _omega_scale(member) * lam ** (2 if member.is_beam else 1)
    factors = []
    for m in modes:
        top = peak(m, problem.s2, member.is_beam) * member.L
        factors.append(1.0 / top if normalization == "max" else math.copysign(1.0, top))
    omega_c = member.omega_c if isinstance(member, TimoshenkoBeam) else None
    notes = _notes(member, rigid_basis(problem), count, omega, omega_c)
    return ContinuousModes(member, left, right, frequency_equation(member, left, right), lam, omega,
                           len(rigid), normalization, omega_c, multiplicity, notes, tuple(modes),
                           np.array(factors))


# -- the simply supported Timoshenko beam in closed form --------------------------------------

@dataclass(frozen=True)
class SimplySupportedTimoshenko:
    """The lowest natural frequencies of a pinned–pinned Timoshenko beam, in closed form.

    For every wave number n the mode w = sin(nπx/L), ψ = cos(nπx/L) has two frequencies, the
    roots in Ω = (βL)⁴ = ρAω²L⁴/EI of r²s²Ω² − (1 + (nπ)²(r² + s²))Ω + (nπ)⁴ = 0 (r² = I/AL²,
    s² = EI/κGAL²): the first spectrum (below ω_c) and the second (above); n = 0 adds the mode
    w ≡ 0, ψ = const at exactly ω_c = √(κGA/ρI).

    Attributes
    ----------
    beam : TimoshenkoBeam
    omega_n : ndarray, shape (N,)
        Natural frequencies, rad/s, ascending.
    beta_l : ndarray, shape (N,)
        (ρAω²L⁴/EI)^(1/4).
    wave_number : ndarray of int, shape (N,)
        n of each mode (0 for the ω_c mode).
    spectrum : ndarray of int, shape (N,)
        1 (the lower root of its n) or 2 (the upper root, and the ω_c mode).
    omega_c : float
        √(κGA/ρI), rad/s.
    equation : str
        The quadratic, as text.
    """

    beam: TimoshenkoBeam
    omega_n: np.ndarray
    beta_l: np.ndarray
    wave_number: np.ndarray
    spectrum: np.ndarray
    omega_c: float
    equation: str

    @property
    def f_hz(self) -> np.ndarray:
        """Natural frequencies in Hz, shape (N,)."""
        return self.omega_n / (2 * np.pi)


def timoshenko_roots(r2: float, s2: float, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ω₁(n) ≤ Ω₂(n), the two roots of r²s²Ω² − (1 + (nπ)²(r² + s²))Ω + (nπ)⁴ = 0 (no
    cancellation: Ω₁ = 2(nπ)⁴/(b + √(b² − 4r²s²(nπ)⁴)), b = 1 + (nπ)²(r² + s²))."""
    k2 = (np.asarray(n, dtype=float) * np.pi) ** 2
    b = 1 + k2 * (r2 + s2)
    root = np.sqrt(1 + 2 * k2 * (r2 + s2) + k2 * k2 * (r2 - s2) ** 2)  # = √(b² − 4r²s²k⁴), exactly
    return 2 * k2 * k2 / (b + root), (b + root) / (2 * r2 * s2)


def timoshenko_simply_supported(beam: TimoshenkoBeam, count: int = 5) -> SimplySupportedTimoshenko:
    """The lowest ``count`` frequencies of a pinned–pinned Timoshenko beam (both spectra), exactly.

    Parameters
    ----------
    beam : TimoshenkoBeam
    count : int
        How many, 1..COUNT_MAX (default 5).

    Returns
    -------
    SimplySupportedTimoshenko

    Examples
    --------
    >>> from vibcli.model.continuous import TimoshenkoBeam
    >>> b = TimoshenkoBeam(E=200e9, G=76.9e9, I=0.1**4 / 12, A=0.01, rho=7800.0, kappa=5 / 6, L=1.0)
    >>> s = timoshenko_simply_supported(b, count=3)
    >>> [int(n) for n in s.wave_number], [int(k) for k in s.spectrum]
    ([1, 2, 3], [1, 1, 1])
    """
    if not isinstance(beam, TimoshenkoBeam):
        raise ModelError(f"must be a Timoshenko beam, got {type(beam).__name__}", "member")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or not 1 <= count <= COUNT_MAX:
        raise ParameterError("count", f"must be an integer from 1 to {COUNT_MAX}, got {count!r}")
    p = _problem(beam, End("pinned"), End("pinned"))
    n = np.arange(1, count + 1)
    low, high = timoshenko_roots(p.r2, p.s2, n)
    big = np.concatenate((low, high, [1 / (p.r2 * p.s2)]))
    order = np.argsort(big, kind="stable")[:count]
    waves = np.concatenate((n, n, [0]))[order]
    spectrum = np.concatenate((np.ones(count, int), np.full(count + 1, 2)))[order]
    omega = _omega_scale(beam) * np.sqrt(big[order])
    return SimplySupportedTimoshenko(beam, omega, big[order] ** 0.25, waves, spectrum, beam.omega_c,
                                     frequency_equation(beam, End("pinned"), End("pinned")))
