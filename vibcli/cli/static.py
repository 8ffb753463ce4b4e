"""``vib static``: the static deflection K x = F under the system's loads."""

from __future__ import annotations

import click

import vibcli

from ..output.artifacts import draw, write
from ..output.formats import emit
from ..output.reports import static_report
from .app import CONTEXT, VibCommand
from .options import (
    digits_option,
    finite,
    format_option,
    load_system,
    output_units,
    outputs,
    plot_option,
    source,
    system_argument,
    units_option,
)


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Static deflection under the loads (K x = F).")
@system_argument
@click.option("--at", "at", type=float, default=None, metavar="T", callback=finite,
              help="Use the loads' values at time T (s). Default: the values they settle to (a step's "
                   "value, a displacement table's last row, 0 after a pulse, an impulse or a force table).")
@format_option
@digits_option
@units_option
@plot_option
def command(system: str | None, at: float | None, fmt: str, digits: int, units: str | None,
            plot: str | None) -> None:
    """Static deflection under the loads: K x = F (refused with rigid-body modes).

    On a structure also each element's end forces in its local axes, what its nodes exert on it
    (N, V, M at end 1 and end 2; in space N, Vy, Vz, T, My, Mz), the fixed-end forces of a load
    along a member included; local x runs from end 1 to end 2, y 90° counter-clockwise; the
    bending moment is −M1 at end 1 and M2 at end 2. Then the support reactions (the support's
    force on the structure at each held coordinate). JSON: members, reactions.

    \b
    Example:
      vib static examples/sdld102.yaml                  # 1 N on x1: x = (0.75, 0.5, 0.25) m
      vib static system.yaml --at 2.5 --format json     # the loads' values at t = 2.5 s
      vib static examples/us_press.yaml --units US      # lbf and in
      vib static examples/portal_frame_static.yaml             # end forces and reactions
      vib static examples/portal_frame_static.yaml --plot bmd.png   # the bending-moment diagram
    """
    model = load_system(system, spinning=True)
    result = vibcli.static(model, at=at)
    if plot:
        write(outputs(), "figure", plot, draw("static", result, model.name))
    emit(static_report(result, source=source(system), digits=digits, units=output_units(model, units)), fmt,
         outputs())
