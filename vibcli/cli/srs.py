"""``vib srs``: the shock response spectrum of a base acceleration record (or of a DOF of a model
driven by it)."""

from __future__ import annotations

import click

from ..analysis import srs as srs_module
from ..errors import InputError
from ..io.curves import read_record
from ..model.signals import Table
from ..output.artifacts import deliver, draw, write
from ..output.structural import srs_report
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
    units_option,
)

G = 9.80665  # m/s² per g (standard gravity)


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Shock response spectrum of an acceleration record.")
@click.argument("record", metavar="RECORD.csv", type=INPUT_FILE)
@click.option("--damping", type=float, default=None, callback=finite,
              help="Damping ratio ζ of the oscillators, 0 ≤ ζ < 1. Default 0.05 (Q = 10).")
@click.option("--q", "q", type=float, default=None, callback=finite,
              help="Quality factor Q = 1/(2ζ) instead of --damping (Q > 0.5).")
@click.option("--f-min", type=float, default=None, callback=finite,
              help="Lowest oscillator frequency (Hz), at least 1e-150. Default: 1/record length.")
@click.option("--f-max", type=float, default=None, callback=finite,
              help="Highest oscillator frequency (Hz). Default: a tenth of the sampling rate.")
@click.option("--points", type=int, default=None,
              help="Number of frequencies, at most 1e6 (default 100 log, 200 linear).")
@click.option("--log/--linear", "log", default=True, show_default=True, help="Frequency spacing.")
@click.option("--all", "every", is_flag=True,
              help="Also the positive and negative primary and residual spectra (CSV columns).")
@click.option("--g", "in_g", is_flag=True,
              help="The record is in g (9.80665 m/s²): the spectrum comes in SI.")
@click.option("--system", "model", type=INPUT_FILE, default=None, metavar="FILE",
              help="The SRS of the absolute acceleration of a DOF of this model driven by the record "
                   "as base acceleration (with --dof).")
@click.option("--dof", type=str, default=None, help="The model's DOF (name or 1-based index) for --system.")
@format_option
@output_option("the spectrum")
@digits_option
@plot_option
@units_option
def command(record: str, damping: float | None, q: float | None, f_min: float | None, f_max: float | None,
            points: int | None, log: bool, every: bool, in_g: bool, model: str | None, dof: str | None,
            fmt: str, output: str | None, digits: int, plot: str | None, units: str | None) -> None:
    """Shock response spectrum (maximax absolute acceleration, relative displacement, pseudo-velocity,
    pseudo-acceleration) of a base acceleration record: columns t (s) and the acceleration (m/s², or
    g with --g), any spacing, linear between rows and zero after the last (as in vib response; a
    warning says when the last value is not zero).  The CSV (-o) is a design spectrum vib rsa reads
    as it is.

    \b
    Example:
      vib srs examples/half_sine.csv --q 10 --f-min 1 --f-max 1000 --plot srs.png
      vib srs record.csv --damping 0.02 -o srs.csv --all
      vib srs examples/el_centro_1940_ns.csv --g --system examples/shear_frame.yaml --dof floor3
      vib srs examples/el_centro_1940_ns.csv --g --f-min 0.5 --f-max 30 -o srs.csv --units US
    """
    if damping is not None and q is not None:
        raise click.UsageError("give --damping or --q, not both")
    if q is not None:
        if not q > 0.5:
            raise click.BadParameter(f"must exceed 0.5 (ζ < 1), got {q:g}", param_hint="'--q'")
        damping = 1 / (2 * q)
    damping = 0.05 if damping is None else damping
    if (model is None) != (dof is None):
        raise click.UsageError("--system and --dof go together")
    t, a = read_record(record)
    ending = Table(t, a, source=one_line(record)).end_warning("g" if in_g else "m/s²")
    if ending:  # the ground stops accelerating after the record, as in vib response
        outputs().warn(ending)
    if in_g:
        a = a * G
    f = srs_module.srs_frequencies(t, f_min, f_max, points, log)
    where = ""
    length, scale, system_name = ("in", 0.0254, "US") if units == "US" else ("m", 1.0, "SI")
    try:
        if model is not None:
            system = load_system(model)
            assert dof is not None  # --system and --dof go together (refused above)
            name = dof_name(dof, system.dofs, "--dof")
            shown = output_units(system, units)
            length, scale = shown.coordinate, float(shown.scale.get("coordinate", 1.0))
            system_name = shown.system
            result = srs_module.floor_srs(system, name, t, a, f, damping)
            where = f"{name} of {one_line(model)}"
        else:
            result = srs_module.srs(t, a, f, damping)
    except srs_module.RecordRangeError as e:  # about the record: named as its other errors are
        raise InputError(f"{one_line(record)}: {e}") from None
    report = srs_report(result, source=one_line(record), every=every, digits=digits, where=where,
                        length=length, scale=scale, system=system_name)
    if plot and scale != 1.0:
        outputs().warn("the plot is in SI (m/s², m/s); the spectrum in " + ", ".join(
            (f"{length}/s²", f"{length}/s")))
    if plot:
        write(outputs(), "figure", plot, draw("srs", result, title=f"SRS of {one_line(record)}"
                                              + (f" at {where}" if where else "") + f", ζ = {damping:g}"))
    deliver(outputs(), fmt, output, data=report)  # -o: the spectrum to the file, nothing on stdout
