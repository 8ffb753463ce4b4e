"""``vib random``: RMS responses of a damped model to a random force or base acceleration (its PSD)."""

from __future__ import annotations

import click

from ..analysis.random_vibration import G, random_response
from ..errors import InputError, ParameterError
from ..io.curves import read_curve
from ..output.artifacts import Table, deliver, draw, write
from ..output.structural import random_report, response_psd_table
from ..text import one_line
from .app import CONTEXT, INPUT_FILE, VibCommand
from .options import (
    digits_option,
    dof_name,
    finite,
    format_option,
    load_system,
    output_option,
    output_units,
    outputs,
    plot_option,
    source,
    system_argument,
    units_option,
)


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Random vibration: RMS responses and peak factors under a PSD.")
@system_argument
@click.option("--psd", required=True, metavar="FILE", type=INPUT_FILE,
              help="One-sided input PSD: columns f_hz and psd (N²/Hz, or (m/s²)²/Hz with --base).")
@click.option("--input", "input_dof", default=None, metavar="DOF",
              help="The DOF a random force acts on (name or 1-based index).")
@click.option("--base", is_flag=True,
              help="The PSD is a base acceleration (every grounded mass moves with it).")
@click.option("--g", "in_g", is_flag=True, help="The PSD is in g²/Hz (with --base); results stay SI.")
@click.option("--loglog", is_flag=True,
              help="Interpolate the PSD linearly in log f–log G (default: linearly).")
@click.option("--duration", type=float, default=1.0, show_default=True, callback=finite,
              help="Exposure T (s) for Davenport's expected peak factor.")
@format_option
@output_option("the response PSDs (f_hz, input_psd, displacement_/velocity_/acceleration_<dof>, each "
               "with its unit)")
@digits_option
@plot_option
@units_option
def command(system: str | None, psd: str, input_dof: str | None, base: bool, in_g: bool, loglog: bool,
            duration: float, fmt: str, output: str | None, digits: int, plot: str | None,
            units: str | None) -> None:
    """RMS displacement, velocity and acceleration, spectral moments, up-crossing rates and peak factors
    of every DOF under a stationary random force or base acceleration given by its one-sided PSD.

    \b
    Example:
      vib random examples/isolated_box.yaml --psd examples/random_base.csv --base --g
      vib random examples/shear_frame.yaml --psd force.csv --input floor3 --format json
      vib random system.yaml --psd input.csv --base --loglog -o response_psd.csv --plot psd.png
      vib random examples/us_press.yaml --psd force.csv --input press --units US
    """
    if (input_dof is None) == (not base):
        raise click.UsageError("give --input DOF (a random force) or --base (a base acceleration)")
    if in_g and not base:
        raise click.UsageError("--g reads a base acceleration PSD in g²/Hz: it goes with --base")
    model = load_system(system)
    shown = output_units(model, units)
    bodies = model.geometry is not None
    _, f, g, _ = read_curve(psd, ("f_hz",), "psd")
    if in_g:
        g = g * G**2
    name = None if input_dof is None else dof_name(input_dof, model.dofs, "--input")  # --base: no input
    try:
        result = random_response(model, f, g, input=name, base=base, loglog=loglog, duration=duration)
    except ParameterError as e:  # a PSD's row problem is about the file: exit 1 naming it
        if e.parameter in ("psd", "loglog"):
            raise InputError(f"{one_line(psd)}: {e.render(lambda n: n)}") from None
        raise
    if plot and shown.system != "SI":
        outputs().warn(f"the plot is in SI ((m/s²)²/Hz); the tables in {shown.system} units")
    if plot:
        title = f"{model.name}: response to {one_line(psd)}"
        write(outputs(), "figure", plot, draw("psd", result, title=title))
    report = random_report(result, source=source(system), psd_source=one_line(psd), digits=digits,
                           units=shown, bodies=bodies)
    table = None
    if output:  # the response PSDs: a file only (--format csv prints the summary's CSV)
        header, block = response_psd_table(result, shown, bodies)
        table = Table(header, [block])
    deliver(outputs(), fmt, output, summary=report, data=table)
