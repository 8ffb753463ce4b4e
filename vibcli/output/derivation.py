"""The report of ``vib derive``: the derivation as text (the notes' notation), LaTeX or JSON.

Expressions are printed here from the sympy objects of :mod:`vibcli.analysis.derive`: as text
(``m1·ẍ1 + (k1 + k2)·x1 − k2·x2 = 0``), as LaTeX, and in JSON as sympy's own string form (which
``sympy.sympify`` reads back) beside the numbers.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import sympy as sp
from sympy.printing.str import StrPrinter

from ..analysis.derive import OMEGA, Derivation
from ..text import dotted
from .notation import format_number, format_polynomial
from .reports import Report
from .table import render_title

__all__ = ["derivation_report", "text", "latex"]

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


class _TextPrinter(StrPrinter):
    """sympy's str with the notes' typography: ·, superscript powers, √, − and positive terms first."""

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        if exp == sp.Rational(1, 2):
            inner = self._print(base)
            return f"√{inner}" if base.is_Atom else f"√({inner})"
        if exp.is_Integer and 2 <= int(exp) <= 99:
            inner = self._print(base)
            inner = inner if base.is_Atom else f"({inner})"
            return inner + str(int(exp)).translate(_SUPERSCRIPT)
        return super()._print_Pow(expr, rational)

    def _print_Mul(self, expr):
        return super()._print_Mul(expr).replace("*", "·")

    def _print_Add(self, expr, order=None):
        terms = list(expr.as_ordered_terms())
        first = next((i for i, t in enumerate(terms) if not t.could_extract_minus_sign()), 0)
        terms = [terms[first], *terms[:first], *terms[first + 1:]]
        out = ""
        for i, term in enumerate(terms):
            negative = term.could_extract_minus_sign()
            body = self.parenthesize(-term if negative else term, 11)  # 11: sympy's Add precedence
            out += ("−" if negative else "") + body if i == 0 else (" − " if negative else " + ") + body
        return out

    def _print_Symbol(self, expr):
        return expr.name

    def _print_Function(self, expr):
        return f"{expr.func.__name__}({', '.join(self._print(a) for a in expr.args)})"

    def _print_Derivative(self, expr):
        inner, (_, count) = expr.expr, expr.variable_count[0]
        name = inner.func.__name__ if isinstance(inner, sp.core.function.AppliedUndef) else self._print(inner)
        return dotted(name, int(count)) + "(t)" if int(count) in (1, 2) else super()._print_Derivative(expr)


_PRINTER = _TextPrinter()


def text(expr: Any) -> str:
    """An expression in the notes' notation: ``k2/(k1 + k2 − m1·ω²)``."""
    out = _PRINTER.doprint(sp.sympify(expr))
    return out.replace("-", "−") if out.startswith("-") else out


def latex(expr: Any, names: dict | None = None) -> str:
    """An expression as LaTeX (element names as they are, subscripted digits)."""
    return sp.latex(sp.sympify(expr), symbol_names=names or {})


class _Style:
    """How a linear row is written: text (the notes' ·, −) or LaTeX."""

    def __init__(self, render, minus: str, times: str, left: str, right: str, power) -> None:
        self.render, self.minus, self.times, self.left, self.right, self.power = \
            render, minus, times, left, right, power


def _row(terms: list[tuple[sp.Expr, str]], style: _Style) -> str:
    """Σ coefficient·variable with signs: ``(k1 + k2)·x1 − k2·x2``."""
    out = ""
    for coefficient, variable in terms:
        coefficient = sp.sympify(coefficient)
        if coefficient == 0:
            continue
        negative = coefficient.could_extract_minus_sign()
        magnitude = -coefficient if negative else coefficient
        body = style.render(magnitude)
        if isinstance(magnitude, sp.Add) and variable:
            body = f"{style.left}{body}{style.right}"
        if variable:
            body = variable if body == "1" else f"{body}{style.times}{variable}"
        sign = style.minus if negative else "+"
        out += (style.minus if negative else "") + body if not out else f" {sign} {body}"
    return out or "0"


def _text_power(variable: str, power: int) -> str:
    return "" if power == 0 else variable + (str(power).translate(_SUPERSCRIPT) if power > 1 else "")


_TEXT = _Style(lambda e: text(e), "−", "·", "(", ")", _text_power)


def _linear_row(terms: list[tuple[sp.Expr, str]]) -> str:
    return _row(terms, _TEXT)


def polynomial_text(coefficients: Sequence[Any], variable: str, step: int = 1, style: _Style = _TEXT) -> str:
    """Σ cᵢ·variable^(step·(n−i)) in descending powers: ``m1·m2·ω⁴ − (k1·m2 + …)·ω² + k1·k2``."""
    degree = len(coefficients) - 1
    return _row([(c, style.power(variable, step * (degree - i))) for i, c in enumerate(coefficients)], style)


def equations(d: Derivation) -> list[str]:
    """One equation of motion per DOF: M·ẍ + C·ẋ + K·x = f(t)."""
    n = d.system.n
    rows = []
    for i in range(n):
        terms = [(d.mass_matrix[i, j], dotted(d.coordinates[j], 2)) for j in range(n)]
        if d.damping_matrix is not None:
            terms += [(d.damping_matrix[i, j], dotted(d.coordinates[j], 1)) for j in range(n)]
        terms += [(d.stiffness_matrix[i, j], d.coordinates[j]) for j in range(n)]
        rows.append(f"{_linear_row(terms)} = {text(d.forcing[i]) if d.forcing[i] != 0 else '0'}")
    return rows


def _minus(value: str) -> str:
    """The typographic minus of the derivation in a number or a polynomial from the other reports."""
    value = value.replace(" - ", " − ")
    return "−" + value[1:] if value.startswith("-") else value


def determinant_text(d: Derivation) -> str:
    """det(K − ω²M) as the notes write it for two DOFs, (a)(d) − b²; expanded beyond."""
    A = d.stiffness_matrix - OMEGA ** 2 * d.mass_matrix
    if d.system.n == 1:
        return text(A[0, 0])
    if d.system.n == 2:
        off = A[0, 1]
        square = text(-off if off.could_extract_minus_sign() else off)
        square = f"({square})" if isinstance(off, sp.Add) else square
        cross = f"{square}²" if A[0, 1] == A[1, 0] else f"({text(A[0, 1])})·({text(A[1, 0])})"
        return f"({text(A[0, 0])})·({text(A[1, 1])}) − {cross}"
    assert d.polynomial is not None  # written with the determinant
    return polynomial_text(d.polynomial, "ω", 2)


def _matrix_lines(title: str, matrix: sp.Matrix) -> list[str]:
    cells = [[text(v) for v in matrix.row(i)] for i in range(matrix.rows)]
    widths = [max(len(row[j]) for row in cells) for j in range(matrix.cols)]
    return [title, *(f"  [ {'  '.join(c.rjust(w) for c, w in zip(row, widths))} ]" for row in cells)]


def _multiples(d: Derivation) -> str:
    """``m1 = m, m2 = m, k1 = k, k2 = k``: each symbol as a multiple of the reference."""
    m = d.system.units.mass_symbol
    parts = []
    for symbol in d.symbols.values():
        if symbol not in d.stiffness_matrix.free_symbols | d.mass_matrix.free_symbols:
            continue  # a damper
        r = _ratio(d, symbol)
        if r is None:
            return ""
        value = "" if r == 1 else (f"{r}" if r.denominator == 1 else f"({r})")
        parts.append(f"{symbol.name} = {value}{'k' if symbol in d.stiffness_matrix.free_symbols else m}")
    return ", ".join(parts)


def _ratio(d: Derivation, symbol: sp.Symbol):
    from fractions import Fraction

    value = d.values[symbol]
    reference = d.system.reference.stiffness if symbol in d.stiffness_matrix.free_symbols else \
        d.system.reference.mass
    try:
        return Fraction(repr(float(value))) / Fraction(repr(float(reference)))
    except (ValueError, ZeroDivisionError):
        return None


def lines(d: Derivation, digits: int = 4) -> list[str]:
    """The derivation as the notes write it, line by line."""
    s = d.system
    u = s.units
    w0 = s.omega0
    fmt = lambda v: format_number(float(v), digits)  # noqa: E731
    out: list[str] = []
    out.append(f"Coordinates ({u.coordinate}, from the static equilibrium): "
               + ", ".join(f"{c} of {dof}" if c != dof else c for c, dof in zip(d.coordinates, s.dofs)))
    if d.symbols:
        out.append("Symbols: " + ", ".join(f"{sym.name} = {format_number(d.values[sym], 6)} {_unit(d, sym)}"
                                           for sym in d.symbols.values()))
    out += ["", "Equations of motion:", *(f"  {e}" for e in equations(d))]
    out += [f"  {name}: {what}" if name else f"  {what}" for name, what in d.load_definitions]
    out.append("")
    out += _matrix_lines(f"Mass matrix M ({u.mass}):", d.mass_matrix)
    if d.damping_matrix is not None:
        out += _matrix_lines("Damping matrix C:", d.damping_matrix)
    out += _matrix_lines(f"Stiffness matrix K ({u.stiffness}):", d.stiffness_matrix)
    out.append("")
    out.append(f"Characteristic equation ({d.coordinates[0][0]}ᵢ = Aᵢ·sin ωt): det(K − ω²M) = 0")
    if d.determinant is not None:
        out.append(f"  {determinant_text(d)} = 0")
        if s.n > 1 and d.polynomial is not None:  # written with the determinant
            out.append(f"  {polynomial_text(d.polynomial, 'ω', 2)} = 0")
    if d.damped_polynomial is not None:
        damped = polynomial_text(d.damped_polynomial, "s")
        out.append(f"With damping, x = A·e^(st): det(s²M + sC + K) = {damped}"
                   " = 0")
    if d.normalized is not None:
        multiples = _multiples(d)
        out.append(f"With {multiples}, λ = (ω/ω₀)², ω₀ = √(k/{u.mass_symbol}) = {fmt(w0)} rad/s:" if multiples
                   else f"In λ = (ω/ω₀)², ω₀ = √(k/{u.mass_symbol}) = {fmt(w0)} rad/s:")
        out.append(f"  {_minus(format_polynomial(d.normalized))}")
    out.append("Roots:")
    for j, w in enumerate(d.omega_n):
        closed = f"{_shortest(d.exact_roots[j])} = " if d.exact_roots is not None else ""
        out.append(f"  ω{_sub(j + 1)} = {closed}{fmt(w / w0)}·ω₀ = {fmt(w)} rad/s")
    if s.n > 1:
        last = s.n
        out.append(f"Amplitude ratios (mode shapes, A{last} = 1):")
        for i, formula in enumerate(d.ratio_formulas or ()):
            out.append(f"  A{i + 1}/A{last} = {text(formula)}")
        for j, w in enumerate(d.omega_n):
            values = ", ".join(f"A{i + 1}/A{last} = {_ratio_value(d.ratio_values[i, j], digits)}"
                               for i in range(s.n - 1))
            out.append(f"  mode {j + 1} (ω = {fmt(w)} rad/s): {values}")
    if d.notes:
        out.append("")
        out += [f"Note: {note}" for note in d.notes]
    return out


def _unit(d: Derivation, symbol: sp.Symbol) -> str:
    u = d.system.units
    if symbol in d.mass_matrix.free_symbols:
        return u.mass
    if symbol in d.stiffness_matrix.free_symbols:
        return u.stiffness
    return "N·m·s/rad" if u.kind == "torsional" else "N·s/m"


def _shortest(root: sp.Expr) -> str:
    """A closed-form root in its shortest text: (√5 − 1)/2 rather than √5/2 − 1/2."""
    return min((text(sp.together(root)), text(root)), key=len)  # on a tie, over one denominator


def _ratio_value(v: float, digits: int) -> str:
    return "—" if math.isnan(v) else _minus(format_number(float(v), digits))


def _sub(i: int) -> str:
    return str(i).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


OMEGA_TEX, RATIO_TEX = r"\omega", r"(\omega/\omega_0)"


def _latex_power(variable: str, power: int) -> str:
    return "" if power == 0 else variable + (f"^{{{power}}}" if power > 1 else "")


def latex_document(d: Derivation, digits: int = 4) -> str:
    """The derivation as a LaTeX fragment (amsmath): equations, matrices, determinant, roots."""
    s = d.system
    names = {sym: _latex_name(sym.name) for sym in d.symbols.values()}
    names[OMEGA] = r"\omega"
    coords = [_latex_name(c) for c in d.coordinates]

    def lx(e: Any) -> str:
        return latex(e, names)

    style = _Style(lx, "-", r" \, ", r"\left(", r"\right)", _latex_power)
    n = s.n
    rows = []
    for i in range(n):
        terms = [(d.mass_matrix[i, j], _accent(coords[j], "ddot")) for j in range(n)]
        if d.damping_matrix is not None:
            terms += [(d.damping_matrix[i, j], _accent(coords[j], "dot")) for j in range(n)]
        terms += [(d.stiffness_matrix[i, j], coords[j]) for j in range(n)]
        rhs = lx(d.forcing[i]) if d.forcing[i] != 0 else "0"
        rows.append(f"{_row(terms, style)} &= {rhs}")
    out = [r"\begin{align}", *(r + r" \\" for r in rows[:-1]), rows[-1], r"\end{align}"]
    matrices = rf"M = {lx(d.mass_matrix)}, \qquad K = {lx(d.stiffness_matrix)}"
    if d.damping_matrix is not None:
        matrices += rf", \qquad C = {lx(d.damping_matrix)}"
    out += [r"\begin{equation}", matrices, r"\end{equation}"]
    if d.polynomial is not None:
        poly = polynomial_text(d.polynomial, OMEGA_TEX, 2, style)
        out += [r"\begin{equation}", rf"\det(K - \omega^2 M) = {poly} = 0", r"\end{equation}"]
    if d.normalized is not None:
        coefficients = [sp.Rational(c.numerator, c.denominator) for c in d.normalized]
        poly = polynomial_text(coefficients, RATIO_TEX, 2, style)
        out += [r"\begin{equation}", f"{poly} = 0", r"\end{equation}"]
    roots = []
    for j, w in enumerate(d.omega_n):
        closed = ""
        if d.exact_roots is not None:
            closed = min((lx(sp.together(d.exact_roots[j])), lx(d.exact_roots[j])), key=len) + " = "
        roots.append(rf"\omega_{{{j + 1}}} = {closed}{format_number(float(w / s.omega0), digits)}\,\omega_0"
                     rf" = {format_number(float(w), digits)}\ \mathrm{{rad/s}}")
    out += [r"\begin{gather}", " \\\\\n".join(roots), r"\end{gather}"]
    if d.ratio_formulas:
        formulas = [rf"\frac{{A_{{{i + 1}}}}}{{A_{{{n}}}}} = {lx(f)}" for i, f in enumerate(d.ratio_formulas)]
        out += [r"\begin{gather}", " \\\\\n".join(formulas), r"\end{gather}"]
    return "\n".join(out) + "\n"


def _accent(name: str, accent: str) -> str:
    """``x_{1}`` → ``\\ddot{x}_{1}``: the accent on the letter, not on the subscript."""
    head, _, sub = name.partition("_{")
    return rf"\{accent}{{{head}}}" + (f"_{{{sub}" if sub else "")


def _latex_name(name: str) -> str:
    """A name as LaTeX: ``k1`` → ``k_{1}``, ``θ1`` → ``\\theta_{1}``, ``floor1`` → ``\\mathrm{floor}_{1}``."""
    import re

    match = re.fullmatch(r"([A-Za-zθ]+?)_?(\d*)", name)
    if not match:
        return r"\mathrm{" + re.sub(r"([\\{}_^#$%&~])", r"\\\1", name) + "}"
    head, digits = match.groups()
    head = r"\theta" if head in ("θ", "theta") else (head if len(head) == 1 else rf"\mathrm{{{head}}}")
    return head + (f"_{{{digits}}}" if digits else "")


def derivation_report(d: Derivation, *, source: str = "", digits: int = 4) -> Report:
    """The report of ``vib derive``.

    JSON keys: ``name``, ``source``, ``dofs``, ``coordinates``, ``symbols`` (name → value, SI),
    ``equations`` (text), ``mass_matrix``, ``stiffness_matrix``, ``damping_matrix`` (sympy
    strings, or null), ``loads`` ({symbol: what}), ``determinant`` (det(K − ω²M), a sympy string;
    null beyond 4 DOFs), ``characteristic_polynomial`` (coefficients of ω², descending),
    ``normalized_polynomial`` (of λ = (ω/ω₀)², exact "p/q" strings; null unless every value is a
    multiple of m and k), ``omega0_rad_s``, ``omega_rad_s``, ``omega_ratio`` (ω/ω₀),
    ``exact_roots`` (ω/ω₀ in closed form, sympy strings, or null), ``amplitude_ratio_formulas``
    (Aᵢ/Aₙ, sympy strings), ``amplitude_ratios`` (``[i][j]`` = Aᵢ/Aₙ in mode j), ``notes``.
    ``--format latex``: :func:`latex_document`.
    """
    s = d.system

    def strings(matrix: sp.Matrix | None) -> list | None:
        return None if matrix is None else [[str(v) for v in matrix.row(i)] for i in range(matrix.rows)]

    ratios = [[None if math.isnan(v) else float(v) for v in row] for row in np.asarray(d.ratio_values)]
    data: dict[str, Any] = {
        "name": s.name, "source": source, "dofs": list(s.dofs), "coordinates": list(d.coordinates),
        "symbols": {sym.name: float(d.values[sym]) for sym in d.symbols.values()},
        "equations": equations(d),
        "mass_matrix": strings(d.mass_matrix), "stiffness_matrix": strings(d.stiffness_matrix),
        "damping_matrix": strings(d.damping_matrix),
        "loads": {name: what for name, what in d.load_definitions if name},
        "determinant": None if d.determinant is None else str(d.determinant),
        "characteristic_polynomial": None if d.polynomial is None else [str(c) for c in d.polynomial],
        "damped_polynomial": None if d.damped_polynomial is None else [str(c) for c in d.damped_polynomial],
        "normalized_polynomial": None if d.normalized is None else [str(c) for c in d.normalized],
        "omega0_rad_s": s.omega0,
        "omega_rad_s": [float(w) for w in d.omega_n],
        "omega_ratio": [float(w / s.omega0) for w in d.omega_n],
        "exact_roots": None if d.exact_roots is None else [str(r) for r in d.exact_roots],
        "amplitude_ratio_formulas": None if d.ratio_formulas is None else [str(f) for f in d.ratio_formulas],
        "amplitude_ratios": ratios[:-1],
        "notes": list(d.notes),
    }

    def render(console: Any) -> None:
        render_title(console, s.name, " — derivation")
        for line in lines(d, digits):
            console.print(line, highlight=False, soft_wrap=True)

    return Report(data, [], [], render, extra={"latex": lambda: latex_document(d, digits)})
