"""How the outputs write numbers and symbols: significant figures, exact coefficients, the
characteristic polynomial, ω₀ and its reference, the coordinates of the equations, and the
rounding below which a printed amplitude is 0.  Every format (table, CSV, JSON, HTML) writes them
so; this module imports nothing of the output layer.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction

import numpy as np

from ..model.system import System, Units

__all__ = ["format_number", "format_coefficient", "format_polynomial", "omega0_text", "coordinate_symbols",
           "ROUNDING"]

#: Relative size below which an amplitude of a closed form is printed as 0 (rounding, not a term).
ROUNDING = 1e3 * float(np.finfo(float).eps)
_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def format_number(x: float, digits: int = 4) -> str:
    """``digits`` significant figures, trailing zeros dropped; ``∞`` for inf."""
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def format_coefficient(c: Fraction | float, digits: int = 6) -> str:
    """An exact Fraction as ``p`` or ``p/q``; a float to ``digits`` figures."""
    if isinstance(c, Fraction):
        return str(c.numerator) if c.denominator == 1 else f"{c.numerator}/{c.denominator}"
    return format_number(float(c), digits)


def format_polynomial(coefficients: Sequence[Fraction | float], variable: str = "(ω/ω₀)",
                      digits: int = 6) -> str:
    """``[1, -3, 1]`` → ``(ω/ω₀)⁴ - 3(ω/ω₀)² + 1 = 0`` (coefficients of λ = (ω/ω₀)²)."""
    n = len(coefficients) - 1
    terms: list[str] = []
    for i, c in enumerate(coefficients):
        power = 2 * (n - i)
        if c == 0:
            continue
        negative = c < 0
        mag = -c if negative else c
        text = format_coefficient(mag, digits)
        if power:
            var = variable + (str(power).translate(_SUPERSCRIPT) if power > 1 else "")
            if text == "1":
                text = var
            elif "/" in text or "e" in text:
                text = f"({text}){var}"
            else:
                text = f"{text}{var}"
        sign = "-" if negative else "+"
        terms.append(("-" if negative else "") + text if not terms else f" {sign} {text}")
    return ("".join(terms) or "0") + " = 0"


def _unit(unit: str) -> str:
    return "" if unit == "SI" else f" {unit}"


def omega0_text(system: System, digits: int = 4, units: Units | None = None) -> str:
    """``ω₀ = √(k/m) = 1 rad/s, from the reference m = 1 kg, k = 1 N/m`` (m and k in ``units``,
    default the system's)."""
    u = units or system.units
    sym = u.mass_symbol
    values = (f"{sym} = {format_number(u.value('mass', system.reference.mass), 6)}{_unit(u.mass)}, "
              f"k = {format_number(u.value('stiffness', system.reference.stiffness), 6)}{_unit(u.stiffness)}")
    head = f"ω₀ = √(k/{sym}) = {format_number(system.omega0, digits)} rad/s"
    if system.reference.source in ("reference", "default reference"):
        return f"{head}, from the {system.reference.source} {values}"
    return f"{head}, from {values} ({system.reference.source})"


def coordinate_symbols(system: System) -> tuple[str, ...]:
    """How the equations name the DOFs: the coordinates alone (``y``, ``rz``) for one body, as the
    notes write them, else the DOF names (``car.y``)."""
    geometry = system.geometry
    if geometry is not None and len(geometry.bodies) == 1:
        return tuple(d.rpartition(".")[2] for d in system.dofs)
    return system.dofs
