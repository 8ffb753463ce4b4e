"""The frequency equation of a member and its ends, as the textbook writes it (text).

Classical ends give the classical equations (Rao, *Mechanical Vibrations*, ch. 8; Blevins,
*Formulas for Natural Frequency and Mode Shape*, table 8-1); a bar, string or shaft with end
bodies and springs, and a cantilever with a tip body and springs, give the closed forms those
texts derive; every other configuration is stated as the vanishing determinant of its
end-condition matrix, which is what :func:`vibcli.analysis.continuous.continuous_modes` solves
in every case.
"""

from __future__ import annotations

from ..model.continuous import (
    AxialBar,
    End,
    Member,
    TautString,
    TimoshenkoBeam,
    TorsionShaft,
)

__all__ = ["frequency_equation"]

# unordered pairs of plain beam ends → the classical equation (βL: β⁴ = ρAω²/EI)
_BEAM = {
    frozenset(["pinned"]): "sin βL = 0",
    frozenset(["clamped"]): "cos βL · cosh βL − 1 = 0",
    frozenset(["free"]): "cos βL · cosh βL − 1 = 0",
    frozenset(["clamped", "free"]): "cos βL · cosh βL + 1 = 0",
    frozenset(["clamped", "pinned"]): "tan βL = tanh βL",
    frozenset(["pinned", "free"]): "tan βL = tanh βL",
    frozenset(["clamped", "sliding"]): "tan βL + tanh βL = 0",
    frozenset(["sliding", "free"]): "tan βL + tanh βL = 0",
    frozenset(["pinned", "sliding"]): "cos βL = 0",
    frozenset(["sliding"]): "sin βL = 0",
}

_DET = ("det of the 4×4 end-condition matrix = 0 (w = C₁ cos βx + C₂ sin βx + C₃ cosh βx + C₄ sinh βx, "
        "two conditions at each end)")
_TIMOSHENKO_DET = ("det of the 4×4 end-condition matrix of w and ψ = 0 (Timoshenko: Han, Benaroya & Wei "
                   "1999; β⁴ = ρAω²/EI)")
_TIMOSHENKO_SS = ("r²s²Ω² − (1 + (nπ)²(r² + s²))·Ω + (nπ)⁴ = 0 for n = 1, 2, … (two roots each: the "
                  "first and second spectra), and Ω = 1/(r²s²) (ω = ω_c, w ≡ 0); Ω = (βL)⁴ = ρAω²L⁴/EI, "
                  "r² = I/AL², s² = EI/κGAL²")


def _symbols(member: Member) -> tuple[str, str, str, str]:
    """(stiffness S, mass per length m, the end body, the end spring) as the member's text writes them."""
    if isinstance(member, TautString):
        return "T", "ρA", "M", "k"
    if isinstance(member, AxialBar):
        return "EA", "ρA", "M", "k"
    if isinstance(member, TorsionShaft):
        return ("GJ" if member.K_t is None else "GKₜ"), "ρJ", "J_d", "kₜ"
    raise TypeError(member)


def _second_order(member: Member, left: End, right: End) -> str:
    s, m, body, spring = _symbols(member)
    kinds = {left.kind, right.kind}
    if kinds == {"fixed"}:
        return "sin βL = 0"
    loaded = [e for e in (left, right) if e.kind == "free" and e.attachments]
    if "fixed" in kinds:
        free = left if left.kind == "free" else right
        if not free.attachments:
            return "cos βL = 0"
        has_body = bool(free.mass or free.rotary_inertia)
        has_spring = bool(free.spring or free.torsional_spring)
        if has_body and not has_spring:
            return f"βL · tan βL = {m}L/{body}"
        if has_spring and not has_body:
            return f"βL · cos βL + ({spring}L/{s}) · sin βL = 0"
        return f"βL · cos βL + ({spring}L/{s} − ({body}/{m}L)·(βL)²) · sin βL = 0"
    if not loaded:
        return "sin βL = 0"
    return (f"(a₀a₁ − (βL)²) · sin βL + βL · (a₀ + a₁) · cos βL = 0, with a = {spring}L/{s} − "
            f"({body}/{m}L)·(βL)² at each end (0 where it carries nothing)")


def _cantilever(free: End) -> str:
    """Clamped at one end, a free end with a body and springs at the other (derived from the 2×2
    end-condition matrix of w = C₁(cosh βx − cos βx) + C₂(sinh βx − sin βx))."""
    base = "1 + cos βL · cosh βL"
    mass_only = "(M/ρAL)·βL·(cos βL · sinh βL − sin βL · cosh βL)"
    if not (free.spring or free.torsional_spring):
        if not free.rotary_inertia:
            return f"{base} + {mass_only} = 0"
        return (f"{base} + {mass_only} − (J/ρAL³)·(βL)³·(sin βL · cosh βL + cos βL · sinh βL)"
                f" + (M/ρAL)(J/ρAL³)·(βL)⁴·(1 − cos βL · cosh βL) = 0")
    return (f"{base} − (a/(βL)³)·(cos βL · sinh βL − sin βL · cosh βL) + (b/βL)·(sin βL · cosh βL + "
            f"cos βL · sinh βL) − (ab/(βL)⁴)·(cos βL · cosh βL − 1) = 0, a = kL³/EI − (M/ρAL)(βL)⁴, "
            f"b = kₜL/EI − (J/ρAL³)(βL)⁴")


def frequency_equation(member: Member, left: End, right: End) -> str:
    """The frequency equation of ``member`` between ``left`` and ``right``, as text.

    Parameters
    ----------
    member : Member
        A :class:`~vibcli.model.continuous.TautString`, ``AxialBar``, ``TorsionShaft``,
        ``EulerBernoulliBeam`` or ``TimoshenkoBeam``.
    left, right : End
        The ends at x = 0 and x = L (already checked for the member).

    Returns
    -------
    str
        E.g. ``"cos βL · cosh βL + 1 = 0"`` for a clamped–free Euler–Bernoulli beam; β is the
        wave number of the member (β = ω√(m/S) for a string, bar or shaft, β⁴ = ρAω²/EI for a
        beam).
    """
    if not member.is_beam:
        return _second_order(member, left, right)
    if isinstance(member, TimoshenkoBeam):
        if left.kind == right.kind == "pinned" and not (left.attachments or right.attachments):
            return _TIMOSHENKO_SS
        return _TIMOSHENKO_DET
    if not (left.attachments or right.attachments):
        return _BEAM[frozenset([left.kind, right.kind])]
    kinds = (left.kind, right.kind)
    if sorted(kinds) == ["clamped", "free"]:
        return _cantilever(left if left.kind == "free" else right)
    return _DET
