"""``vib fit``: modal parameters from a measured (or computed) FRF: peak picking, circle fits, or the
LSCF curve fit with its stability chart."""

from __future__ import annotations

import click
import numpy as np

import vibcli

from ..analysis.circle_fit import circle_fit
from ..analysis.lscf import DEFAULT_ORDER, MAX_ORDER, lscf_fit
from ..analysis.mac import ModePairs, pair_modes
from ..analysis.modal_fit import KINDS, curve_fit_band, peak_pick, reconstruct, without_window
from ..errors import VibError
from ..io.frf_files import is_uff_path, read_frf, read_uff_frf
from ..output.artifacts import KINDS as ARTIFACT_KINDS
from ..output.artifacts import draw, write
from ..output.figures import require_matplotlib
from ..output.fit import fit_report
from ..output.formats import emit
from .app import CONTEXT, INPUT_FILE, VibCommand
from .options import (
    digits_option,
    dof_name,
    format_option,
    library_logs_off,
    load_system,
    outputs,
    plot_option,
    source,
)


class _FitCommand(VibCommand):
    output_params = {"plot": "--plot", "stability": "--stability"}


def _frequencies(ctx: click.Context, param: click.Parameter, value: str | None) -> list[float] | None:
    if value is None:
        return None
    try:
        numbers = [float(part) for part in value.split(",")]
    except ValueError:
        raise click.BadParameter(f"'{value}' is not a list of frequencies in Hz, e.g. --near 314,864"
                                 ) from None
    if not numbers or not all(x > 0 and x < float("inf") for x in numbers):
        raise click.BadParameter(f"'{value}': each frequency must be a positive number of Hz")
    return numbers


def _figure_path(ctx: click.Context, param: click.Parameter, value: str | None) -> str | None:
    """--stability FILE: a figure's extension, and matplotlib there, before anything is computed."""
    if value is None:
        return None
    try:
        ARTIFACT_KINDS["figure"].extension(value)
    except VibError as e:
        raise click.BadParameter(str(e), ctx=ctx, param=param) from None
    try:
        library_logs_off()
        require_matplotlib()
    except VibError as e:
        raise click.ClickException(str(e)) from None
    return value


@click.command(cls=_FitCommand, context_settings=CONTEXT,
               short_help="Modal parameters from an FRF: peak, circle or LSCF.")
@click.argument("frf_file", metavar="FRF.csv|.uff", type=INPUT_FILE)
@click.option("--method", type=click.Choice(["peak", "circle", "lscf"]), default="peak", show_default=True,
              help="peak: peak picking with each mode's half-power points (one mode per peak); circle: a "
                   "circle fit of each peak's mobility (Ewins); lscf: the least-squares complex-frequency "
                   "poles of every order up to --order, the stable ones chosen, their modal constants by "
                   "LSFD, e.g. --method lscf --order 40.")
@click.option("--type", "kind", type=click.Choice(KINDS), default="receptance", show_default=True,
              help="What the FRF is (its half-power points give ωₙ and ζ exactly for one mode of this "
                   "type; LSFD fits the modes of this type), e.g. --type accelerance for an "
                   "accelerometer over a force.")
@click.option("--f-min", type=click.FloatRange(min=0), default=None, help="The band's low end (Hz).")
@click.option("--f-max", type=click.FloatRange(min=0), default=None, help="The band's high end (Hz).")
@click.option("--order", type=click.IntRange(min=2, max=MAX_ORDER), default=None, metavar="N",
              help=f"LSCF: the highest model order (pole pairs; the denominator's degree is 2N), every "
                   f"order from 1 up computed for the stability chart. Default: {DEFAULT_ORDER}. "
                   "E.g. --order 60.")
@click.option("--modes", "count", type=click.IntRange(min=1), default=None, metavar="K",
              help="peak: the K highest peaks only; lscf: the K poles stable through the most orders, "
                   "e.g. --modes 3.")
@click.option("--near", callback=_frequencies, default=None, metavar="F1,F2,…",
              help="lscf: the stable pole nearest to each frequency (Hz), e.g. --near 314,864.")
@click.option("--window-tau", "window_tau", type=click.FloatRange(min=0, min_open=True), default=None,
              metavar="S", help="The exponential window's time constant τ (s) the FRF was measured with (vib "
              "frf --measured --window exponential states it): its damping is taken off each fitted mode "
              "exactly (each pole's decay rate less 1/τ), e.g. --window-tau 2.224.")
@click.option("--stability", default=None, metavar="FILE", callback=_figure_path,
              help="lscf: draw the stability chart (each order's poles against f, marked stable in f, ζ "
                   "and shape; Σ|H| behind) to FILE (.png, .svg or .pdf), e.g. --stability chart.png.")
@click.option("--model", "model_file", type=INPUT_FILE, default=None, metavar="SYSTEM.yaml",
              help="Compare the fitted modes with this model's (vib modes): the MAC matrix at --points, "
                   "the modes it pairs and their frequency differences, e.g. --model rig.yaml --points "
                   "a=m1,b=m2.")
@click.option("--points", default=None, metavar="NAME=DOF,…",
              help="With --model: which model DOF each FRF channel measures, e.g. --points "
                   "table=table,top=top.")
@plot_option
@format_option
@digits_option
def command(frf_file, method, kind, f_min, f_max, order, count, near, window_tau, stability, model_file,
            points, plot, fmt, digits) -> None:
    """Natural frequencies, damping ratios and mode shapes from an FRF file.

    The file is a CSV as vib frf -o writes it (f_hz, NAME_mag, NAME_phase_deg) or vib frf --measured -o
    (f_hz, re_NAME, im_NAME, coherence_NAME), or a UFF file (.uff, .unv) of type-58 FRFs (function type
    4, complex; needs pip install "vibcli[uff]"), one channel per FRF, named by its ID line 1. peak:
    each peak of Σ|H|² in the band is a mode, its half-power points give ωₙ and ζ (exact for one mode of
    the --type), each channel's imaginary part at the peak its shape component; closely spaced or
    heavily damped modes need a curve fit. circle: the points near each peak's resonance fitted by a
    circle in the mobility's Nyquist plane, ωₙ where the angle sweeps fastest, ζ from the angle spacing,
    the modal constant from the diameter. lscf: a common-denominator polynomial in the z-domain fitted
    to every channel at each order 1 … N, the poles stable in frequency (1 %), damping (5 %) and shape
    (MAC ≥ 0.98) through the last 5 orders chosen (or --modes K, --near F1,F2), their modal constants
    fitted by LSFD with upper and lower residuals; each mode's shape its constants, the largest 1.

    \b
    Example:
      vib frf examples/two_dof.yaml --input m1 --points 4000 -o frf.csv
      vib fit frf.csv
      vib fit frf.csv --method lscf --order 20 --format json
      vib fit frf.csv --method lscf --stability chart.png --plot fitted.png
      vib fit frf.csv --method circle --plot fitted.png
      vib fit test.uff --type accelerance --method lscf --order 30
      vib fit measured.csv --type accelerance --f-min 1 --f-max 10 --method lscf --near 2.2,4.5
    """
    name = source(frf_file)
    if method != "lscf":
        for option, value in (("--order", order), ("--near", near), ("--stability", stability)):
            if value is not None:
                raise click.UsageError(f"{option} is LSCF's: give --method lscf")
    if count is not None and near is not None:
        raise click.UsageError("give either --modes K or --near F1,F2, not both")
    if (model_file is None) != (points is None):
        raise click.UsageError("--model SYSTEM.yaml and --points NAME=DOF,… go together: the MAC compares "
                               "the channels with the model's DOFs")
    measured = read_uff_frf(frf_file) if is_uff_path(frf_file) else read_frf(frf_file)
    if method == "lscf":
        order = order or DEFAULT_ORDER
        result = lscf_fit(measured.f_hz, measured.frf, order, f_min, f_max, count, near, kind)
        fit = result.modes
        if not len(fit.f_hz):
            outputs().warn(f"no pole is stable through the last orders up to {order}: raise "
                           "--order, or pick poles with --modes K or --near F1,F2")
        if stability:
            write(outputs(), "figure", stability,
                  draw("stability", result.chart, result.f_hz, result.frf, fit.f_hz.tolist(),
                       title=f"{name}: stability chart, LSCF orders 1 to {order}"))
    else:
        if plot and method == "peak":
            raise click.UsageError("--plot draws the FRF a curve fit rebuilds: give --method lscf or circle")
        fit = (circle_fit if method == "circle" else peak_pick)(measured.f_hz, measured.frf, f_min, f_max,
                                                                 count, kind)
        if not len(fit.f_hz):
            outputs().warn("no peak in the band has both its half-power points: widen --f-min/--f-max")
    windowed, fit = fit, _unwindowed(fit, window_tau)  # (windowed: what rebuilds the measured FRF)
    pairs, compared = (None, ()) if model_file is None else _against_model(fit, measured.channels, model_file,
                                                                            points)
    source(frf_file)  # errors from here on are the FRF file's again
    report = fit_report(fit, measured.channels, source=name, kind=kind, digits=digits,
                        order=order if method == "lscf" else None, pairs=pairs, model_channels=compared)
    emit(report, fmt or "table", outputs())
    if plot:
        f, H = curve_fit_band(measured.f_hz, measured.frf, f_min, f_max)
        write(outputs(), "figure", plot,
              draw("fitted_frf", f, H, reconstruct(windowed, f, kind), measured.channels,
                   title=f"{name}: measured and fitted ({fit.method}, {kind})"))


def _unwindowed(fit, window_tau: float | None):
    """The fitted modes with the exponential window's damping taken off (``window_tau``), said on stderr."""
    if window_tau is None or not len(fit.f_hz):
        return fit
    outputs().warn(f"the exponential window's damping is taken off each mode: its decay rate less 1/τ = "
                   f"{1 / window_tau:.6g} 1/s (τ = {window_tau:g} s)")
    return without_window(fit, window_tau)


def _points(text: str, channels: tuple[str, ...], dofs: tuple[str, ...]) -> dict[str, int]:
    """--points NAME=DOF,…: each FRF channel named and the index of the model DOF it measures."""
    chosen: dict[str, int] = {}
    for part in text.split(","):
        name, equals, dof = (p.strip() for p in part.partition("="))
        if not equals or not name or not dof:
            raise click.BadParameter(f"'{part}' is not NAME=DOF (a channel of the FRF file and a DOF of the "
                                     "model), e.g. --points a=m1,b=m2", param_hint="'--points'")
        if name not in channels:
            raise click.BadParameter(f"the FRF file has no channel '{name}' (its channels: "
                                     f"{', '.join(channels)})", param_hint="'--points'")
        if name in chosen:
            raise click.BadParameter(f"channel '{name}' is given twice", param_hint="'--points'")
        chosen[name] = dofs.index(dof_name(dof, dofs, "--points"))
    if len(chosen) < 2:
        raise click.BadParameter("the MAC compares shapes at 2 points at least (at one, every MAC is 1)",
                                 param_hint="'--points'")
    return chosen


def _against_model(fit, channels: tuple[str, ...], model_file: str, points: str
                   ) -> tuple[ModePairs, tuple[str, ...]]:
    """The MAC of the fitted modes against the model's elastic modes at --points, and the pairs."""
    system = load_system(model_file)
    at = _points(points, channels, system.dofs)
    result = vibcli.modes(system)
    elastic = np.flatnonzero(result.omega_n > 0)
    test = fit.mode_shapes[[channels.index(n) for n in at], :]
    rows = np.array(list(at.values()), dtype=int)
    model = result.mode_shapes[np.ix_(rows, elastic)]
    return pair_modes(test, fit.f_hz, model, result.f_hz[elastic]), tuple(at)
