"""The report of ``vib nfrf``: the harmonic-balance curve (its table), the jumps and the backbone."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..analysis.harmonic_balance import NonlinearFRF
from .notation import format_number
from .reports import Report

__all__ = ["nfrf_header", "nfrf_rows", "nfrf_report"]


def nfrf_header(dofs: Sequence[str]) -> list[str]:
    """The curve's columns: f_hz, omega_rad_s, each DOF's ``<dof>_amplitude`` (first harmonic, m), each
    DOF's ``<dof>_max`` (peak of the periodic response, m), ``stable`` (1 or 0)."""
    return ["f_hz", "omega_rad_s", *(f"{d}_amplitude" for d in dofs), *(f"{d}_max" for d in dofs), "stable"]


def nfrf_rows(result: NonlinearFRF) -> np.ndarray:
    """The curve as one block (P, 3 + 2n), in :func:`nfrf_header`'s order, in the continuation's order."""
    return np.column_stack([result.omega / (2 * math.pi), result.omega, result.amplitude, result.peak,
                            result.stable.astype(float)])


def _fold(fold: Any, dofs: Sequence[str]) -> dict[str, Any]:
    return {"f_hz": fold.omega / (2 * math.pi), "omega_rad_s": fold.omega, "sweep": fold.sweep,
            "jump": fold.jump, "amplitude": dict(zip(dofs, map(float, fold.amplitude))),
            "max": dict(zip(dofs, map(float, fold.peak)))}


def nfrf_report(result: NonlinearFRF, dofs: Sequence[str], *, source: str, digits: int = 4) -> Report:
    """The report of ``vib nfrf``.

    JSON keys: ``source``, ``input``, ``amplitude_n`` (the force F of F cos ωt), ``harmonics``,
    ``samples`` (the AFT's per period), ``curve`` (``columns`` and ``rows`` as the CSV), ``jumps`` (each
    fold: ``f_hz``, ``omega_rad_s``, ``sweep`` — ``up`` when a sweep up in frequency ends there —,
    ``jump`` — ``down``, ``up`` or null —, and the per-DOF ``amplitude`` and ``max`` there), ``backbone``
    (``mode`` 1-based, ``f_hz``, ``omega_rad_s``, per-DOF ``amplitude`` and ``max`` lists; null when none),
    ``notes``.  CSV: the curve.
    """
    header = nfrf_header(dofs)
    block = nfrf_rows(result)
    jumps = [_fold(f, dofs) for f in result.folds]
    bb = result.backbone
    backbone = None if bb is None else {
        "mode": bb.mode + 1, "f_hz": (bb.omega / (2 * math.pi)).tolist(), "omega_rad_s": bb.omega.tolist(),
        "amplitude": {d: bb.amplitude[:, i].tolist() for i, d in enumerate(dofs)},
        "max": {d: bb.peak[:, i].tolist() for i, d in enumerate(dofs)}}
    unstable = int(np.count_nonzero(~result.stable))
    harmonics = f"{result.harmonics} harmonic{'s' if result.harmonics != 1 else ''}"
    notes = [f"harmonic balance with {harmonics} ({result.samples} samples per period for the nonlinear "
             "forces), pseudo-arclength continuation in ω; stability by the Floquet multipliers of the "
             "monodromy",
             "amplitude: the first harmonic's √(a₁² + b₁²); max: the peak of |x(t)| over a period"]
    data: dict[str, Any] = {
        "source": source, "input": dofs[result.input], "amplitude_n": result.force,
        "harmonics": result.harmonics, "samples": result.samples,
        "curve": {"columns": header, "rows": block.tolist()}, "jumps": jumps, "backbone": backbone,
        "notes": notes}

    def render(console: Any) -> None:
        from rich import box
        from rich.table import Table

        console.print(f"{source}: nonlinear frequency response to {format_number(result.force, digits)} N "
                      f"on {dofs[result.input]}: {len(result.omega)} points "
                      f"({unstable} unstable), {harmonics}", highlight=False)
        if jumps:
            table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
            for title in ("sweep", "jump", "f (Hz)", "ω (rad/s)", *(f"{d} amplitude (m)" for d in dofs)):
                table.add_column(title, justify="right")
            for j in jumps:
                table.add_row(j["sweep"], j["jump"] or "—", format_number(j["f_hz"], digits),
                              format_number(j["omega_rad_s"], digits),
                              *(format_number(j["amplitude"][d], digits) for d in dofs))
            console.print(table)
        else:
            console.print("No jumps: the curve has no fold in the range.", highlight=False)
        if bb is not None and len(bb.omega):
            lo, hi = (format_number(w / (2 * math.pi), digits) for w in (bb.omega[0], bb.omega[-1]))
            top = format_number(float(np.max(bb.amplitude[-1])), digits)
            console.print(f"Backbone of mode {bb.mode + 1}: from {lo} Hz to {hi} Hz at a first-harmonic "
                          f"amplitude of {top} m", highlight=False)
        for note in notes:
            console.print(f"Note: {note}", highlight=False)

    return Report(data, header, [list(row) for row in block], render)
