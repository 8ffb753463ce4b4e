"""Materials and cross-sections of beams, bars and shafts: what a member's element matrices need.

A :class:`Material` is E, ρ and ν or G as a file gives them; a :class:`SectionProperties` the area,
the second moments about the section's local axes, the torsion constant and the shear coefficient;
:func:`section_properties` computes them for a rectangle, a circle or a tube (Roark's torsion
constant of a rectangle) and :func:`cowper` the shear coefficient of those shapes (Cowper, 1966).
SI units throughout.
"""

from __future__ import annotations

import math
from typing import NamedTuple

__all__ = ["Material", "SectionProperties", "section_properties", "cowper"]


class Material(NamedTuple):
    """E (Pa), ρ (kg/m³), ν or None, G (Pa) or None: a material as the file gives it."""

    name: str
    E: float
    rho: float
    nu: float | None
    G: float | None



class SectionProperties(NamedTuple):
    """A cross-section: ``A`` (m²), ``Iy``, ``Iz`` (m⁴, about the local y and z axes), ``J`` (m⁴,
    torsion constant), ``polar`` (m⁴, Iy + Iz: the torsional inertia per length is ρ·polar), its
    ``shape`` (rectangle, circle, tube or "" when given by its properties) and ``m`` (a tube's inner
    to outer diameter), ``kappa`` (the shear coefficient given, or None: Cowper's from the shape).
    A property the file leaves out is None."""

    name: str
    shape: str
    A: float | None
    Iy: float | None
    Iz: float | None
    J: float | None
    polar: float | None
    m: float = 0.0
    kappa: float | None = None


def section_properties(shape: str, b: float = 0.0, h: float = 0.0, d: float = 0.0, t: float = 0.0
                       ) -> tuple[float, float, float, float, float]:
    """(A, Iy, Iz, J, m) of a rectangle (b along local z, h along local y), a circle (d) or a tube
    (d, t); m is a tube's ratio of inner to outer diameter (0 otherwise).  SI units."""
    if shape == "rectangle":
        a, c = max(b, h), min(b, h)
        r = c / a  # (c/a)⁴ rather than c⁴/a⁴: no overflow of either power
        J = a * c ** 3 * (1 / 3 - 0.21 * r * (1 - r ** 4 / 12))
        return b * h, h * b ** 3 / 12, b * h ** 3 / 12, J, 0.0
    inner = d - 2 * t if shape == "tube" else 0.0
    area = math.pi * (d ** 2 - inner ** 2) / 4
    second = math.pi * (d ** 4 - inner ** 4) / 64
    return area, second, second, 2 * second, inner / d


def cowper(shape: str, nu: float, m: float = 0.0) -> float:
    """Cowper's shear coefficient of a rectangle, a circle or a tube (inner/outer diameter m)."""
    if shape == "rectangle":
        return 10 * (1 + nu) / (12 + 11 * nu)
    q = (1 + m * m) ** 2
    return 6 * (1 + nu) * q / ((7 + 6 * nu) * q + (20 + 12 * nu) * m * m)
