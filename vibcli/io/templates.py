"""Commented YAML templates of system files, ready to load and to edit.

:func:`template` writes a starting point for each form the loader reads
(``vibcli._loader``): a translational chain (``masses``/``springs``), discs on
a shaft (``inertias``/``shafts``) and the matrix form (``dofs``/
``mass_matrix``/``stiffness_matrix``).  Every key is explained in a comment.
Each template is the same fixed–free chain of n equal masses (inertias) and
n equal springs (shafts), ground–k–m–k–m–…, so its natural frequencies are
known in closed form:

    ωⱼ = 2√(k/m)·sin((2j − 1)π / (2(2n + 1))),   j = 1 … n.
"""

from __future__ import annotations

from ..errors import ParameterError, VibError

__all__ = ["KINDS", "MAX_DOF", "MAX_MATRIX_DOF", "template"]

#: Template kinds, the first the default.
KINDS = ("chain", "torsional", "matrix")
#: Largest number of DOFs a template is written for.
MAX_DOF = 1000
#: Largest matrix-form template: its matrices have n² entries (100 DOFs: 76 kB, loads in 0.3 s;
#: 1000 DOFs would be 7 MB and take the loader most of a minute).
MAX_MATRIX_DOF = 100

_COMMENT_COLUMN = 30


def _line(code: str, comment: str = "") -> str:
    """``code`` with ``# comment`` aligned at _COMMENT_COLUMN (or two spaces after long code)."""
    if not comment:
        return code
    if not code:
        return " " * _COMMENT_COLUMN + "# " + comment
    return code.ljust(_COMMENT_COLUMN - 2) + "  # " + comment


def _diagram(bodies: list[str], links: list[str], link: str) -> str:
    """``ground --k1-- m1 --k2-- m2`` (shortened in the middle for long chains)."""
    parts = ["ground"]
    n = len(bodies)
    shown = range(n) if n <= 5 else [0, 1, None, n - 1]
    for i in shown:
        if i is None:
            parts.append("…")
            continue
        parts.append(f"{link}{links[i]}{link} {bodies[i]}")
    return " ".join(parts)


def _initial(names: list[str], unit: str, rate: str, what: str) -> list[str]:
    """The ``initial`` block: the last DOF displaced by 1, the others at 0, all at rest."""
    lines = [
        _line("initial:", "optional, for vib response and vib spectrum: the state at t = 0"),
        _line("", "(plain numbers in SI units; symbols such as m or k are not allowed here)"),
        _line("  displacement:", f"{unit}; a {what} left out starts at 0"),
    ]
    for i, name in enumerate(names):
        lines.append(f"    {name}: {1.0 if i == len(names) - 1 else 0.0}")
    lines.append(_line("  velocity:", f"{rate}; a {what} left out starts at rest"))
    lines.extend(f"    {name}: 0.0" for name in names)
    return lines


def _check(kind: str, dof: int) -> None:
    if kind not in KINDS:
        raise VibError(f"unknown template kind '{kind}' (valid: {', '.join(KINDS)})")
    if isinstance(dof, bool) or not isinstance(dof, int):
        raise ParameterError("dof", f"the number of DOFs must be a whole number, got {dof!r}")
    if not 1 <= dof <= MAX_DOF:
        raise ParameterError("dof", f"the number of DOFs must be 1 to {MAX_DOF}, got {dof}")
    if kind == "matrix" and dof > MAX_MATRIX_DOF:
        raise ParameterError("dof", f"a matrix template has at most {MAX_MATRIX_DOF} DOFs (its matrices "
                             f"have n² entries), got {dof}; the chain and torsional templates go up to "
                             f"{MAX_DOF}")


def _chain(n: int) -> list[str]:
    masses = [f"m{i + 1}" for i in range(n)]
    springs = [f"k{i + 1}" for i in range(n)]
    ends = ["ground", *masses]
    out = [
        f"# A chain of {n} equal mass{'es' if n > 1 else ''} on equal springs, "
        "fixed to the ground at one end:",
        "#",
        f"#   {_diagram(masses, springs, '--')}",
        "#",
        "# Natural frequencies: ω_j = 2·√(k/m)·sin((2j − 1)·π / (2·(2n + 1))), j = 1 … n, "
        f"here n = {n}.",
        "",
        _line(f"name: {n}-mass chain", "shown in the output (without it: the file name)"),
        _line("description: fixed at the left end, free at the right",
              "optional free text; vibcli does not use it"),
        _line("masses:", "DOF name: mass, in the order of the output columns."),
        _line("", 'A number is kg; "m", "2m", "0.5 m", "3*m", "m/2" are multiples'),
        _line("", "of the reference mass m (see reference below). Names start with"),
        _line("", 'a letter and use letters, digits, _ and -; "ground" is reserved.'),
        *(f"  {m}: m" for m in masses),
        _line("springs:", "spring name: {between: [body, body], k: stiffness}"),
        _line("", 'between: the two bodies it joins: mass names or "ground" (the'),
        _line("", "fixed support); any two bodies, not only neighbours. Several"),
        _line("", "springs between one pair add up."),
        _line("", 'k: a number is N/m (1e3 and 2.5e-1 are numbers too); "k", "3k",'),
        _line("", '"k/2" are multiples of the reference stiffness k.'),
        *(f"  {s}: {{between: [{a}, {b}], k: k}}" for s, a, b in zip(springs, ends, ends[1:])),
        _line("reference:", "optional: the numeric values of the symbols m and k"),
        _line("", "(default 1 kg and 1 N/m). The output's unit of frequency is"),
        _line("", "ω₀ = √(k/m). A file with no symbol and no reference takes its"),
        _line("", "first mass and first spring as m and k."),
        _line("  m: 1.0", "kg"),
        _line("  k: 100.0", "N/m, so ω₀ = 10 rad/s"),
        *_initial(masses, "m", "m/s", "mass"),
    ]
    return out


def _torsional(n: int) -> list[str]:
    discs = [f"disc{i + 1}" for i in range(n)]
    shafts = [f"shaft{i + 1}" for i in range(n)]
    ends = ["ground", *discs]
    out = [
        f"# {n} equal disc{'s' if n > 1 else ''} on a shaft of equal segments, clamped at one end "
        "(torsional vibration):",
        "#",
        f"#   {_diagram(discs, shafts, '==')}",
        "#",
        "# The coordinates are the discs' angles of twist in rad.",
        "# Natural frequencies: ω_j = 2·√(k/J)·sin((2j − 1)·π / (2·(2n + 1))), j = 1 … n, "
        f"here n = {n}.",
        "",
        _line(f"name: {n}-disc torsional shaft", "shown in the output (without it: the file name)"),
        _line("description: shaft clamped at the left end",
              "optional free text; vibcli does not use it"),
        _line("inertias:", "disc name: mass moment of inertia about the shaft axis, in the"),
        _line("", 'order of the output columns. A number is kg·m²; "J", "2J",'),
        _line("", '"0.5 J", "3*J", "J/2" are multiples of the reference inertia J.'),
        _line("", "Names start with a letter and use letters, digits, _ and -;"),
        _line("", '"ground" is reserved.'),
        *(f"  {d}: J" for d in discs),
        _line("shafts:", "segment name: {between: [body, body], k: torsional stiffness}"),
        _line("", 'between: the two bodies it joins: disc names or "ground" (the'),
        _line("", "clamped end). Several shafts between one pair add up."),
        _line("", "k: a number is N·m/rad (G·Ip/L for a round shaft); \"k\", \"3k\","),
        _line("", '"k/2" are multiples of the reference stiffness k.'),
        *(f"  {s}: {{between: [{a}, {b}], k: k}}" for s, a, b in zip(shafts, ends, ends[1:])),
        _line("reference:", "optional: the numeric values of the symbols J and k"),
        _line("", "(default 1 kg·m² and 1 N·m/rad). The output's unit of"),
        _line("", "frequency is ω₀ = √(k/J). A file with no symbol and no reference"),
        _line("", "takes its first inertia and first shaft as J and k."),
        _line("  J: 0.01", "kg·m²"),
        _line("  k: 1000.0", "N·m/rad, so ω₀ ≈ 316 rad/s"),
        *_initial(discs, "rad", "rad/s", "disc"),
    ]
    return out


def _row(values: list[str]) -> str:
    width = max(len(v) for v in values)
    return "  - [" + ", ".join(v.rjust(width) for v in values) + "]"


def _matrix(n: int) -> list[str]:
    dofs = [f"x{i + 1}" for i in range(n)]
    mass_rows = [["m" if i == j else "0" for j in range(n)] for i in range(n)]

    def k_entry(i: int, j: int) -> str:
        if i == j:
            return "k" if i == n - 1 else "2k"
        return "-k" if abs(i - j) == 1 else "0"

    stiffness_rows = [[k_entry(i, j) for j in range(n)] for i in range(n)]
    chain = " –k– ".join(["ground", *dofs])
    out = [
        "# A system given by its matrices: M·ẍ + K·x = 0 (undamped free vibration).",
        "# Use this form for coupled coordinates (a bar on two springs, bounce and pitch, ...).",
        "#",
        f"# This example is the chain {chain if n <= 5 else 'ground –k– x1 –k– x2 –k– … –k– x' + str(n)}",
        "# of equal masses m and springs k. Natural frequencies:",
        "# ω_j = 2·√(k/m)·sin((2j − 1)·π / (2·(2n + 1))), j = 1 … n, " f"here n = {n}.",
        "",
        _line(f"name: {n}-DOF system (matrix form)", "shown in the output (without it: the file name)"),
        _line("description: a chain written as matrices", "optional free text; vibcli does not use it"),
        _line(f"dofs: [{', '.join(dofs)}]", "coordinate names, in the order of the matrix rows"),
        _line("", "and columns; names start with a letter and use letters,"),
        _line("", "digits, _ and -."),
        _line("mass_matrix:", "M, n × n, symmetric positive definite: a list of rows."),
        _line("", "SI units of the coordinates: kg for a displacement in m,"),
        _line("", "kg·m² for an angle in rad (kg·m for a coupling of the two)."),
        _line("", 'Entries: numbers, or multiples of m such as "m", "2m", "m/2".'),
        *(_row(r) for r in mass_rows),
        _line("stiffness_matrix:", "K, n × n, symmetric positive semi-definite (a zero"),
        _line("", "eigenvalue is a rigid-body mode): N/m, N·m/rad (N for a"),
        _line("", 'coupling). Entries: numbers, or multiples of k ("2k", "-k").'),
        *(_row(r) for r in stiffness_rows),
        _line("reference:", "optional: the numeric values of the symbols m and k"),
        _line("", "(default 1 and 1). The output's unit of frequency is"),
        _line("", "ω₀ = √(k/m). A file with no symbol and no reference takes the"),
        _line("", "first diagonal entry of M and the first positive one of K."),
        _line("  m: 1.0", "kg"),
        _line("  k: 100.0", "N/m, so ω₀ = 10 rad/s"),
        *_initial(dofs, "m", "m/s", "DOF"),
    ]
    return out


def template(kind: str = "chain", dof: int = 2) -> str:
    """A commented YAML system file, loadable as is, to start a new system from.

    Parameters
    ----------
    kind : {"chain", "torsional", "matrix"}
        ``chain``: masses on springs, ground–k–m–k–m–… (``masses``/``springs``);
        ``torsional``: discs on a shaft clamped at one end (``inertias``/``shafts``);
        ``matrix``: the same chain as ``dofs``/``mass_matrix``/``stiffness_matrix``.
    dof : int
        Number of degrees of freedom, 1 … :data:`MAX_DOF` (… :data:`MAX_MATRIX_DOF`
        for ``matrix``).

    Returns
    -------
    str
        YAML text ending with a newline.  Each kind is the fixed–free chain of
        ``dof`` equal masses m (inertias J) and equal springs k with
        m = 1 kg, k = 100 N/m (J = 0.01 kg·m², k = 1000 N·m/rad), all in the
        ``reference`` block, and an ``initial`` block with the last DOF displaced
        by one unit and everything at rest.

    Raises
    ------
    VibError
        Unknown kind, or ``dof`` not a whole number in 1 … MAX_DOF (MAX_MATRIX_DOF).
    """
    _check(kind, dof)
    lines = {"chain": _chain, "torsional": _torsional, "matrix": _matrix}[kind](dof)
    return "\n".join(lines) + "\n"
