"""The report of ``vib tune --match``: values fitted to measured modes, the frequencies before and
after, the MAC of each pair and each frequency's sensitivity to each value."""

from __future__ import annotations

from typing import Any

from ..analysis.updating import UpdateResult
from .notation import format_number
from .reports import Report

__all__ = ["update_report"]


def update_report(result: UpdateResult, *, name: str = "", source: str = "", units: list[str] | None = None,
                  digits: int = 4) -> Report:
    """The report of a model updated to measured modes.

    JSON keys: ``name``, ``source``, ``parameters`` (each ``path``, ``value``, ``initial``,
    ``low``, ``high``, ``unit``), ``modes`` (each ``mode``: the measured mode, 1-based;
    ``model_mode``, 1-based; ``f_measured_hz``, ``f_initial_hz``, ``f_model_hz``, ``error``: the
    relative frequency error at the solution; ``mac`` or null), ``residual`` (the RMS of the
    relative errors), ``sensitivity`` (rows per mode, columns per parameter: ∂ln f/∂ln p),
    ``evaluations``, ``notes``.  CSV: one row per parameter, ``parameter,value,initial,low,high``.
    """
    units = units or [""] * len(result.parameters)
    parameters: list[dict[str, Any]] = [
        {"path": p, "value": float(v), "initial": float(i), "low": float(b[0]), "high": float(b[1]),
         "unit": u or None}
        for p, v, i, b, u in zip(result.parameters, result.values, result.initial, result.bounds, units)]
    modes: list[dict[str, Any]] = [
        {"mode": j + 1, "model_mode": int(result.pairs[j]) + 1, "f_measured_hz": float(result.f_measured[j]),
         "f_initial_hz": float(result.f_initial[j]), "f_model_hz": float(result.f_model[j]),
         "error": float(result.f_model[j] / result.f_measured[j] - 1.0),
         "mac": None if result.mac is None else float(result.mac[j])}
        for j in range(len(result.f_measured))]
    data: dict[str, Any] = {"name": name, "source": source, "parameters": parameters, "modes": modes,
                            "residual": result.residual, "sensitivity": result.sensitivity.tolist(),
                            "evaluations": result.evaluations, "notes": list(result.notes)}
    header = ["parameter", "value", "initial", "low", "high"]
    rows = [[p["path"], p["value"], p["initial"], p["low"], p["high"]] for p in parameters]

    def render(console: Any) -> None:
        from rich import box
        from rich.table import Table

        console.print(f"{name}: {len(parameters)} value{'s' if len(parameters) != 1 else ''} fitted to "
                      f"{len(modes)} measured mode{'s' if len(modes) != 1 else ''} (least squares)",
                      highlight=False)
        table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
        for title in ("value", "fitted", "initial", "range"):
            table.add_column(title, justify="left" if title == "value" else "right")
        for p in parameters:
            unit = f" {p['unit']}" if p["unit"] else ""
            table.add_row(p["path"], format_number(p["value"], digits) + unit,
                          format_number(p["initial"], digits),
                          f"{format_number(p['low'], digits)}..{format_number(p['high'], digits)}")
        console.print(table)
        table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
        titles = ["mode", "model", "measured (Hz)", "initial (Hz)", "fitted (Hz)", "error"]
        titles += ["MAC"] if result.mac is not None else []
        titles += [f"∂ln f/∂ln {p['path'].rpartition('.')[0] or p['path']}" for p in parameters]
        for title in titles:
            table.add_column(title, justify="right")
        for j, m in enumerate(modes):
            cells = [str(m["mode"]), str(m["model_mode"]), format_number(m["f_measured_hz"], digits),
                     format_number(m["f_initial_hz"], digits), format_number(m["f_model_hz"], digits),
                     f"{m['error']:+.2e}"]
            cells += [format_number(m["mac"], digits)] if m["mac"] is not None else []
            cells += [format_number(float(v), 3) for v in result.sensitivity[j]]
            table.add_row(*cells)
        console.print(table)
        console.print(f"RMS relative frequency error {result.residual:.2e}", highlight=False)
        for note in result.notes:
            console.print(f"Note: {note}", highlight=False)

    return Report(data, header, rows, render)
