"""``vib spectrum``: the FFT amplitude spectrum of the exact response, and its peaks."""

from __future__ import annotations

import click
import numpy as np

import vibcli

from ..output.artifacts import Table, deliver, draw, write
from ..output.reports import peaks_report
from .app import CONTEXT
from .options import (
    InitialConditionCommand,
    digits_option,
    finite,
    format_option,
    initial_condition_options,
    initial_values,
    load_system,
    output_option,
    outputs,
    plot_option,
    progress_bar,
    source,
    system_argument,
    time_grid_options,
)


@click.command(cls=InitialConditionCommand, context_settings=CONTEXT,
               short_help="FFT amplitude spectrum of the response, and its peaks.")
@system_argument
@initial_condition_options
@time_grid_options
@click.option("--window", type=click.Choice(["hann", "rect"]), default="hann", show_default=True,
              help="hann (default) keeps leakage low so close or weak modes stay visible; "
                   "rect is exact only for whole numbers of periods.")
@click.option("--pad", type=click.IntRange(1, 64), default=1, show_default=True,
              help="Zero padding: the FFT length is PAD times the number of samples.")
@click.option("--min-height", type=click.FloatRange(0, 1), default=0.05, show_default=True, callback=finite,
              help="Report peaks above this fraction of the DOF's largest amplitude.")
@format_option
@output_option("the spectrum table (stdout then gets the peaks)")
@digits_option
@plot_option
@click.option("-q", "--quiet", is_flag=True, help="No progress bar, even on a terminal.")
def command(system, displacements, velocities, t_end, dt, samples, window, pad, min_height, fmt, output,
            digits, plot, quiet) -> None:
    """One-sided FFT amplitude spectrum of the response, and its peaks.

    The spectrum is scaled so a sinusoid of amplitude A shows a peak of height A. Each peak is
    refined between bins and matched to the nearest natural (or forcing) frequency.
    -o FILE gets the spectrum (f_hz, omega_rad_s, one amplitude column per DOF; CSV, or JSON
    for FILE.json);
    stdout gets the peaks (table or json), or with --format csv and no -o the spectrum CSV.
    A warning on stderr says when a frequency lies above Nyquist (aliasing).

    \b
    Example:
      vib spectrum --x1 0 -o spectrum.csv      # peaks at 0.618 and 1.618 rad/s
      vib spectrum system.yaml --window hann --t-end 500
      vib spectrum --x1 0 --pad 8 --plot spectrum.png
    """
    model = load_system(system)
    x = initial_values(displacements, "x", model.dofs)
    v = initial_values(velocities, "v", model.dofs)
    advance, stop = progress_bar(vibcli.solve(model, x, v).grid(t_end, dt, samples).samples, quiet)
    try:
        result = vibcli.spectrum(model, t_end, dt, samples, x0=x, v0=v, window=window, pad=pad,
                                 min_height=min_height, progress=advance)
    finally:
        stop()
    for warning in (*result.solution.modal.warnings, *result.warnings):
        outputs().warn(warning)
    spec = result.spectrum
    table = Table(["f_hz", "omega_rad_s", *model.dofs],
                  [np.column_stack([spec.f_hz, spec.omega_rad_s, spec.amplitude])])
    deliver(outputs(), fmt, output, summary=peaks_report(result, source=source(system), digits=digits),
            data=table)
    if plot:
        write(outputs(), "figure", plot, draw("spectrum", spec, model.dofs, result.peaks,
                                              result.solution.modal.omega_n, model.units.coordinate,
                                              title=f"{model.name}: amplitude spectrum ({window} window)"))
