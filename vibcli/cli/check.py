"""``vib check``: validate a system file and show what vib computes with."""

from __future__ import annotations

import click

from ..output.check_report import check_report
from ..output.formats import emit
from .app import CONTEXT, VibCommand
from .options import format_option, load_system, output_units, outputs, source, system_argument, units_option


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Validate a system file and show what vib computes with.")
@system_argument
@format_option
@units_option
def command(system: str | None, fmt: str, units: str | None) -> None:
    """Validate a system file and show what vib will compute with: DOFs, ω₀, M and K.

    For rigid bodies also each spring's and damper's contribution (its g vector: K += k·g·gᵀ)
    and the equations of motion. Exit 0 when the file is valid (warnings, such as a
    rigid-body mode, go to stderr), 1 with a one-line message when it is not.

    \b
    Example:
      vib check examples/free_free_pair.yaml
      vib check examples/bounce_pitch.yaml      # 1000·ÿ + 40000·y − 15000·rz = 0
      vib check system.yaml --format json
      vib check examples/us_press.yaml           # in lbf, in, lbf/in (its units: {system: US})
    """
    model = load_system(system, spinning=True)
    emit(check_report(model, source=source(system), units=output_units(model, units)), fmt, outputs())
