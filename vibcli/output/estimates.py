"""The report of ``vib estimate``: approximate natural frequencies beside the exact ones, and the
working of each method (records only; the table is drawn by rich when asked for)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from ..analysis.hand import Estimate
from ..model.system import System
from .notation import format_number, omega0_text
from .reports import Report
from .table import MAX_ROWS, render_title

__all__ = ["estimate_report"]

_BOUND = {"lower": "lower bound of ω₁", "upper": "upper bound of ω₁", "": ""}


def _number(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def estimate_report(system: System, estimates: Sequence[Estimate], *, skipped: Sequence[str] = (),
                    steps: bool = False, source: str = "", digits: int = 4) -> Report:
    """Approximate frequencies (rad/s and ω/ω₀) beside the exact ones.

    JSON keys: ``name``, ``source``, ``dofs``, ``omega0_rad_s``, ``estimates`` (one per method:
    ``method``, ``modes``, ``estimate_rad_s``, ``exact_rad_s``, ``ratio`` (estimate/ω₀),
    ``error_percent`` (lists, one entry per frequency), ``bound`` (of ω₁: lower, upper or ""),
    ``working`` (``columns``, ``rows``; with ``steps`` only), ``notes``), ``skipped`` (methods
    that do not apply, with why), ``warnings``.  CSV: one row per method and mode
    (``method,mode,estimate_rad_s,exact_rad_s,ratio,error_percent,bound``), or with ``steps``
    and one method its working.
    """
    w0 = system.omega0
    rows = []
    for e in estimates:
        for j, (est, exact, err) in enumerate(zip(e.estimate_rad_s, e.exact_rad_s, e.error_percent)):
            rows.append({"method": e.method, "mode": e.mode_numbers[j], "estimate_rad_s": float(est),
                         "exact_rad_s": float(exact), "ratio": float(est) / w0,
                         "error_percent": _number(float(err)), "bound": e.bound if j == 0 else ""})
    warnings = [note for e in estimates for note in e.notes if "not converged" in note
                or "missed" in note or "not separated" in note]
    data: dict[str, Any] = {
        "name": system.name, "source": source, "dofs": list(system.dofs), "omega0_rad_s": w0,
        "estimates": [{
            "method": e.method, "modes": list(e.mode_numbers),
            "estimate_rad_s": [float(v) for v in e.estimate_rad_s],
            "exact_rad_s": [float(v) for v in e.exact_rad_s],
            "ratio": [float(v) / w0 for v in e.estimate_rad_s],
            "error_percent": [_number(float(v)) for v in e.error_percent], "bound": e.bound,
            **({"working": {"columns": list(e.columns), "rows": [list(r) for r in e.steps]}}
               if steps else {}),
            "notes": list(e.notes)} for e in estimates],
        "skipped": list(skipped), "warnings": warnings,
    }
    if steps and len(estimates) == 1:
        header, csv_rows = list(estimates[0].columns), [list(r) for r in estimates[0].steps]
    else:
        header = ["method", "mode", "estimate_rad_s", "exact_rad_s", "ratio", "error_percent", "bound"]
        csv_rows = [[r[h] for h in header] for r in rows]

    def render(console: Any) -> None:
        _render(console, system, estimates, rows, skipped, steps, digits)

    return Report(data, header, csv_rows, render, tuple(warnings))


def _render(console: Any, system: System, estimates: Sequence[Estimate], rows: list[dict],
            skipped: Sequence[str], steps: bool, digits: int) -> None:
    from rich import box
    from rich.table import Table

    fmt = lambda v: "—" if v is None else format_number(float(v), digits)  # noqa: E731
    render_title(console, system.name, " — approximate methods")
    console.print(omega0_text(system), highlight=False)
    table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
    for title in ("method", "mode", "ω (rad/s)", "ω/ω₀", "exact ω", "error %", ""):
        table.add_column(title, justify="left" if title in ("method", "") else "right")
    for r in rows:
        error = r["error_percent"]
        error = "≈ 0" if error is not None and abs(error) < 1e-9 else fmt(error)  # round-off only
        table.add_row(r["method"], str(r["mode"]), fmt(r["estimate_rad_s"]), fmt(r["ratio"]),
                      fmt(r["exact_rad_s"]), error, _BOUND[r["bound"]])
    console.print(table)
    for e in () if steps else estimates:  # with --steps the working says it
        if e.assumption:
            console.print(f"{e.method} trial shape: {e.assumption}", highlight=False)
    for what in skipped:
        console.print(f"Not applicable: {what}", highlight=False)
    for e in estimates if steps else ():
        console.print(f"Working of {e.method}:", highlight=False)
        work = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
        for title in e.columns:
            work.add_column(title, justify="right")
        for row in e.steps[:MAX_ROWS]:
            work.add_row(*(v if isinstance(v, str) else (str(v) if isinstance(v, int) else fmt(v))
                           for v in row))
        console.print(work)
        if len(e.steps) > MAX_ROWS:
            console.print(f"... and {len(e.steps) - MAX_ROWS:,} more steps (--format csv or json has them "
                          "all).", highlight=False)
        for note in e.notes:
            console.print(note, highlight=False)
