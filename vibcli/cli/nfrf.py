"""``vib nfrf``: the nonlinear frequency response by harmonic balance, with its jumps and backbone."""

from __future__ import annotations

import math

import click

from ..analysis.harmonic_balance import HARMONICS, MAX_POINTS, nonlinear_frf
from ..errors import ModelError
from ..output.artifacts import Table, deliver, draw, write
from ..output.nfrf import nfrf_header, nfrf_report, nfrf_rows
from .app import CONTEXT, VibCommand
from .options import (
    digits_option,
    dof_name,
    finite,
    format_option,
    load_system,
    outputs,
    plot_option,
    source,
    system_argument,
)
from .threads import one_blas_thread


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Nonlinear frequency response: harmonic balance, jumps.")
@system_argument
@click.option("--input", "input_dof", default=None, metavar="DOF",
              help="Where the harmonic force F cos ωt acts (name or 1-based index). Default: the first DOF.")
@click.option("--amplitude", type=click.FloatRange(min=0, min_open=True), required=True, callback=finite,
              metavar="N", help="The force's amplitude F (N; N·m on a rotation), e.g. --amplitude 10.")
@click.option("--f-min", type=click.FloatRange(min=0, min_open=True), required=True, callback=finite,
              help="Lowest frequency (Hz): the curve starts there.")
@click.option("--f-max", type=click.FloatRange(min=0, min_open=True), required=True, callback=finite,
              help="Highest frequency (Hz): the curve ends there.")
@click.option("--harmonics", type=click.IntRange(1, 50), default=HARMONICS, show_default=True,
              help="Harmonics of the periodic response kept by the balance.")
@click.option("--points", type=click.IntRange(2, MAX_POINTS), default=400, show_default=True,
              help="Nominal number of points of the curve (the arclength step is its length over it; "
                   "the step control takes smaller steps where it must).")
@format_option
@click.option("-o", "output", type=str, default=None, metavar="FILE",
              help="Write the curve to FILE (stdout then gets the jumps): CSV, or JSON when FILE ends in "
                   ".json (atomically: never a partial file).")
@digits_option
@plot_option
def command(system, input_dof, amplitude, f_min, f_max, harmonics, points, fmt, output, digits, plot) -> None:
    """Nonlinear frequency response to F cos ωt by harmonic balance, with its jumps and backbone.

    The periodic response of a model with nonlinear springs (cubic: k3) to a harmonic force on
    --input, traced by arclength continuation from --f-min to --f-max through its folds, with
    --harmonics harmonics (the nonlinear forces by alternating frequency–time: sampled at 4H + 1 or
    more instants of a period, then an FFT). Each point's stability is by the Floquet multipliers of
    its monodromy (the variational equation over one period). The curve
    (to -o FILE, or stdout with --format csv): f_hz, omega_rad_s, then per DOF <dof>_amplitude (the
    first harmonic's, m) and <dof>_max (the peak of the periodic response, m), then stable (1 or 0),
    in the curve's order (not monotone in f through a fold). Stdout gets the jumps: the folds where
    a slow sweep up or down in frequency leaves its branch, refined, and whether it falls or rises;
    JSON carries the curve, the jumps and the backbone (the undamped free response's
    amplitude–frequency of the mode nearest the largest response). The file's own loads are not
    used. --plot draws the amplitudes, unstable branches dashed, the backbone dotted.

    \b
    Example:
      vib nfrf examples/duffing_jump.yaml --input m --amplitude 2 --f-min 1 --f-max 4
      vib nfrf examples/duffing_jump.yaml --input m --amplitude 2 --f-min 1 --f-max 4 -o curve.csv
      vib nfrf examples/duffing_jump.yaml --input m --amplitude 2 --f-min 1 --f-max 4 --plot jump.png
    """
    if f_min >= f_max:
        raise click.BadParameter(f"must be below --f-max ({f_max:g} Hz), got {f_min:g} Hz",
                                 param_hint="'--f-min'")
    model = load_system(system)
    if model.is_linear:
        raise ModelError("the model has no nonlinear element: its frequency response is vib frf's")
    dofs = model.dofs
    i_in = dofs.index(dof_name(input_dof, dofs, "--input")) if input_dof is not None else 0
    import scipy.linalg  # noqa: F401  (its own OpenBLAS, loaded now, gets one thread too: expm, eigh)

    one_blas_thread()  # thousands of small solves: a second BLAS thread only spins beside them
    result = nonlinear_frf(model, i_in, amplitude, 2 * math.pi * f_min, 2 * math.pi * f_max,
                           harmonics=harmonics, points=points)
    summary = nfrf_report(result, dofs, source=source(system), digits=digits)
    data = Table(nfrf_header(dofs), [nfrf_rows(result)])
    deliver(outputs(), fmt, output, summary=summary, data=data)
    if plot:
        title = f"{model.name}: {amplitude:g} N on {dofs[i_in]}, {harmonics} harmonics"
        write(outputs(), "figure", plot, draw("nfrf", result, dofs, title=title))
