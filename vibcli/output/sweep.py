"""The reports of ``vib sweep`` and ``vib tune``: JSON objects, CSV rows and the table."""

from __future__ import annotations

from typing import Any

import numpy as np

from .reports import NumericRows, Report, column_unit
from .table import render_sweep, render_tune

__all__ = ["sweep_header", "sweep_report", "tune_report"]


def _named(name: str, unit: str) -> str:
    """A CSV column named with its unit: ``springs.k2.k_N_per_m`` ("" unit: the name alone)."""
    return f"{name}_{column_unit(unit)}" if unit else name


def _titled(name: str, unit: str) -> str:
    return f"{name} ({unit})" if unit else name


def sweep_header(result: Any, units: Any = None, magnitude: str = "") -> list[str]:
    """The CSV columns: each varied path, then ω (and ζ, or the FRF peak) per point; each varied
    path and the peak named with its unit (``units``, one per path, and ``magnitude``: "" for
    none)."""
    n = result.omega_n.shape[1]
    units = units or [""] * len(result.parameters)
    header = [*(_named(p, u) for p, u in zip(result.parameters, units)),
              *(f"omega_{j + 1}_rad_s" for j in range(n))]
    if result.zeta is not None:
        header += [f"zeta_{j + 1}" for j in range(n)]
    if result.peak_magnitude is not None:
        header += [_named("peak_magnitude", magnitude), "peak_f_hz"]
    return header


def _block(result: Any) -> np.ndarray:
    columns = [result.values, result.omega_n]
    if result.zeta is not None:
        columns.append(result.zeta)
    if result.peak_magnitude is not None:
        columns += [result.peak_magnitude[:, None], result.peak_f_hz[:, None]]
    return np.column_stack(columns)


def _list(a: np.ndarray | None) -> Any:
    if a is None:
        return None
    return [[None if v != v else v for v in row] for row in a.tolist()] if a.ndim == 2 else a.tolist()


def sweep_report(result: Any, *, name: str = "", source: str = "", digits: int = 4, units: Any = None,
                 magnitude: str = "") -> Report:
    """The report of ``vib sweep`` (values in SI; ``units``: each varied path's unit, ``magnitude``
    the FRF peak's, for the headers).

    ``result`` is a :class:`~vibcli.analysis.sweep.SweepResult`.  JSON keys: ``name``, ``source``,
    ``parameters``, ``shape``, ``what``, ``order``, ``method``, ``dofs``, ``values`` (P × d),
    ``omega_rad_s`` (P × n), ``zeta`` (P × n or null; null for a rigid mode), ``peak_magnitude``
    and ``peak_f_hz`` (P or null), ``units`` (``values`` per path, ``omega``, ``peak_magnitude``,
    ``peak_f``), ``notes``.  CSV: :func:`sweep_header`, one row per point.
    """
    units = list(units) if units is not None else [""] * len(result.parameters)
    data = {"name": name, "source": source, "parameters": list(result.parameters),
            "shape": list(result.shape),
            "what": result.what, "order": result.order, "method": result.method, "dofs": list(result.dofs),
            "values": result.values.tolist(), "omega_rad_s": result.omega_n.tolist(),
            "zeta": _list(result.zeta), "peak_magnitude": _list(result.peak_magnitude),
            "peak_f_hz": _list(result.peak_f_hz),
            "units": {"values": units, "omega": "rad/s", "peak_magnitude": magnitude or None, "peak_f": "Hz"},
            "notes": list(result.notes)}
    header = sweep_header(result, units, magnitude)
    rows = NumericRows([], _block(result))
    titles = [*(_titled(p, u) for p, u in zip(result.parameters, units)), *header[len(units):]]
    if result.peak_magnitude is not None:
        titles[-2] = _titled("peak_magnitude", magnitude)

    def render(console: Any) -> None:
        render_sweep(console, result, name, titles, _block(result), digits)

    return Report(data, header, rows, render)


def tune_report(result: Any, *, name: str = "", source: str = "", digits: int = 4, unit: str = "",
                objective_unit: str = "") -> Report:
    """The report of ``vib tune`` (values in SI; ``unit`` the value's, ``objective_unit`` the
    objective's, for the headers and the table).

    ``result`` is a :class:`~vibcli.analysis.tune.TuneResult`.  JSON keys: ``name``, ``source``,
    ``parameter``, ``value``, ``objective``, ``goal`` (``"minimize peak at DOF"`` or
    ``"omega_2 = 20"``), ``omega_rad_s`` (the frequencies at the value), ``peak_f_hz`` (or null),
    ``evaluations``, ``units`` (``value``, ``objective``), ``notes``.  CSV:
    ``parameter,value,objective``, the last two named with their units
    (``parameter,value_N_per_m,objective_m_per_N``).
    """
    data = {"name": name, "source": source, "parameter": result.parameter, "value": result.value,
            "objective": result.objective, "goal": result.goal, "omega_rad_s": result.omega_n.tolist(),
            "peak_f_hz": result.peak_f_hz, "evaluations": result.evaluations,
            "units": {"value": unit or None, "objective": objective_unit or None},
            "notes": list(result.notes)}
    header = ["parameter", _named("value", unit), _named("objective", objective_unit)]
    rows = [[result.parameter, result.value, result.objective]]

    def render(console: Any) -> None:
        render_tune(console, result, name, digits, unit=unit, objective_unit=objective_unit)

    return Report(data, header, rows, render)
