"""``vib rsa``: response-spectrum analysis of a model under a design spectrum."""

from __future__ import annotations

import click

from ..analysis.rsa import rsa
from ..errors import InputError, ParameterError
from ..io.curves import read_curve
from ..output.artifacts import draw, write
from ..output.formats import emit
from ..output.structural import rsa_report
from ..text import one_line
from .app import CONTEXT, INPUT_FILE, VibCommand
from .options import (
    digits_option,
    format_option,
    load_system,
    output_units,
    outputs,
    plot_option,
    source,
    system_argument,
    units_option,
)

#: The spectrum columns read: a design spectrum's acceleration or vib srs's pseudo_acceleration, either
#: without a unit (m/s², or g with --g) or naming it; each unit's size in SI.
SA_UNITS = {"": 1.0, "_m_per_s2": 1.0, "_in_per_s2": 0.0254, "_g": 9.80665, "_rad_per_s2": 1.0}
SA_COLUMNS = tuple(f"{name}{unit}" for name in ("acceleration", "pseudo_acceleration") for unit in SA_UNITS)


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Response-spectrum analysis: peak modal responses, combined.")
@system_argument
@click.option("--spectrum", required=True, metavar="FILE", type=INPUT_FILE,
              help="Design spectrum: columns period_s (or f_hz) and acceleration (pseudo-acceleration, "
                   "m/s²; --g for g), linear in period between rows; or the CSV of vib srs (its "
                   "pseudo_acceleration_m_per_s2, or any acceleration column naming its unit: "
                   "_in_per_s2, _g).")
@click.option("--direction", type=click.Choice(["x", "y", "z", "rx", "ry", "rz"]), default=None,
              help="The ground motion of a model of bodies (networks: none).")
@click.option("--combine", "combination", type=click.Choice(["srss", "cqc", "abs"]), default="srss",
              show_default=True, help="Modal combination (CQC: Der Kiureghian's ρ with each mode's ζ).")
@click.option("--g", "in_g", is_flag=True, help="The spectrum's acceleration is in g (9.80665 m/s²).")
@format_option
@digits_option
@plot_option
@units_option
def command(system: str | None, spectrum: str, direction: str | None, combination: str, in_g: bool, fmt: str,
            digits: int, plot: str | None, units: str | None) -> None:
    """Peak modal responses to a response spectrum (Sa, Γ·Sa/ω², DOF displacements, spring forces,
    base shear), combined by SRSS, CQC or ABS.

    \b
    Example:
      vib rsa examples/shear_frame.yaml --spectrum examples/design_spectrum.csv
      vib rsa examples/shear_frame.yaml --spectrum examples/design_spectrum.csv --combine cqc --format json
      vib rsa examples/engine_mounts.yaml --spectrum spectrum.csv --direction z --g --plot rsa.png
      vib srs record.csv --damping 0.02 -o srs.csv && vib rsa frame.yaml --spectrum srs.csv   # Chopra ch. 13
    """
    model = load_system(system)
    shown = output_units(model, units)
    column, x, sa, named = read_curve(spectrum, ("period_s", "f_hz"), SA_COLUMNS)
    unit = named[named.index("acceleration") + len("acceleration"):]
    if in_g and unit:
        raise click.BadParameter(f"the spectrum's column {named} names its unit; --g is for a column "
                                 "without one", param_hint="'--g'")
    if column == "f_hz":
        if (x <= 0).any():
            raise InputError(f"{one_line(spectrum)}: f_hz must be positive (a period is 1/f)")
        x, sa = 1.0 / x[::-1], sa[::-1]
    sa = sa * (9.80665 if in_g else SA_UNITS[unit])
    try:
        result = rsa(model, x, sa, direction=direction, combination=combination)
    except ParameterError as e:  # the spectrum's rows are the file's problem: exit 1 naming it
        if e.parameter == "spectrum":
            raise InputError(f"{one_line(spectrum)}: {e.render(lambda n: n)}") from None
        raise
    if plot and shown.system != "SI":
        outputs().warn(f"the plot is in SI (m/s², m); the tables in {shown.system} units")
    if plot:
        title = f"{model.name}: {one_line(spectrum)}, {combination.upper()}"
        write(outputs(), "figure", plot, draw("rsa", result, x, sa, title=title))
    report = rsa_report(result, source=source(system), spectrum=one_line(spectrum), digits=digits,
                        units=shown)
    emit(report, fmt, outputs())
