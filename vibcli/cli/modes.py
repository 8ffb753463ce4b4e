"""``vib modes``: natural frequencies, mode shapes and the characteristic equation."""

from __future__ import annotations

import importlib

import click

import vibcli

from ..model.system import COORDINATES
from ..output.artifacts import draw, write
from ..output.formats import emit
from ..output.reports import modes_report
from ..output.structural import with_participation
from .app import CONTEXT, VibCommand
from .options import (
    digits_option,
    format_option,
    linearize_option,
    linearized_model,
    load_system,
    output_units,
    outputs,
    plot_option,
    source,
    system_argument,
    units_option,
)


def _check_direction(ctx: click.Context, param: click.Parameter, value: str | None) -> str | None:
    if value in (None, ""):  # (click runs the callback without the option too)
        return value
    if value not in COORDINATES:  # the directions of a ground motion: vibcli.participation's
        raise click.BadParameter(f"'{value}' is not a direction (x, y, z, rx, ry or rz); put the file "
                                 "before --participation", ctx=ctx, param=param)
    return value


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Natural frequencies, mode shapes, the characteristic equation.")
@system_argument
@format_option
@click.option("--normalize", type=click.Choice(["last", "max", "mass"]), default="last", show_default=True,
              help="Mode shape scaling: last DOF = 1 (amplitude ratios), largest component = 1, "
                   "or unit modal mass.")
@click.option("--matrices", is_flag=True, help="Also print the mass and stiffness matrices.")
@click.option("--count", type=click.IntRange(min=1), default=None, metavar="K",
              help="Compute only the K lowest modes (sparse solver for large systems). "
                   "Default: all modes up to 3000 DOF, the lowest 20 above.")
@click.option("--participation", is_flag=False, flag_value="", default=None, metavar="[DIRECTION]",
              callback=_check_direction,
              help="Also the participation factors and effective masses of a unit ground motion "
                   "(bodies: DIRECTION x, y, z, rx, ry or rz about the origin; networks: none); "
                   "--plot then draws the effective masses.")
@digits_option
@units_option
@click.option("--freq-unit", "freq_unit", type=click.Choice(["rad/s", "Hz", "rpm"]), default=None,
              help="One frequency column in the table, in this unit (default: ω in rad/s and f in Hz; "
                   "CSV and JSON always have omega_rad_s and f_hz).")
@plot_option
@linearize_option
def command(system: str | None, fmt: str, normalize: str, matrices: bool, count: int | None,
            participation: str | None, digits: int, units: str | None, freq_unit: str | None,
            plot: str | None, linearize: bool) -> None:
    """Natural frequencies (rad/s, Hz), ω/ω₀, mode shapes and the characteristic equation.

    \b
    Example:
      vib modes                                   # built-in ground–k–m–k–m chain
      vib modes examples/two_dof.yaml --format csv
      vib modes examples/bounce_pitch.yaml --matrices
      vib modes big_chain.yaml --count 10 --format csv
      vib modes --plot modes.png
      vib modes system.yaml --format json | jq '.modes[0].omega_rad_s'
      vib modes examples/us_press.yaml --units US --freq-unit rpm
      vib modes examples/shear_frame.yaml --participation     # effective masses, modes for 90 %
      vib modes examples/shear_frame.yaml --participation --plot mass.png
      vib modes examples/engine_mounts.yaml --participation rz
      vib modes hysteretic.yaml        # damping: {loss_factor: 0.02}: η and ω_r per complex mode
      vib modes examples/duffing.yaml --linearize   # the tangent about the static equilibrium
      vib modes examples/overhung_rotor.yaml   # a rotor: its whirl modes at rotor.speed (forward, backward)
    """
    model = linearized_model(load_system(system, spinning=True), linearize, "the modal analysis")
    if model.gyroscopic is not None and any(getattr(e, "section", "") == "rotor" for e in model.elements):
        # a spinning rotor: its whirl modes (the rotor's modules loaded by name, only for a rotor)
        importlib.import_module(f"{__package__}.rotor_modes").whirl(model, system, fmt, count, participation,
                                                                    matrices, plot, digits, freq_unit)
        return
    if matrices and model.n > 200:
        raise click.BadParameter(f"prints {model.n}×{model.n} matrices; limited to 200 DOF",
                                 param_hint="'--matrices'")
    if count is not None and count > model.n:
        raise click.BadParameter(f"{count} is more than the {model.n} DOFs of this system",
                                 param_hint="'--count'")
    if model.is_damped and count is not None and count < model.n:
        raise click.BadParameter("a damped system's modes are computed all at once; drop --count",
                                 param_hint="'--count'")
    result = vibcli.modes(model, count=count, normalize=normalize)
    hysteretic = vibcli.hysteretic_modes(model) if model.is_damped and model.damping.kind == "hysteretic" \
        else None
    damped = vibcli.damped_modes(model) if model.is_damped and hysteretic is None else None
    part = None
    if participation is not None:
        try:
            part = vibcli.participation(model, participation or None, modes=result)
        except vibcli.ParameterError as e:  # the library's direction is this command's --participation
            raise click.BadParameter(e.render(lambda name: name), param_hint="'--participation'") from None
    if plot:  # with --participation the figure is the effective masses
        figure = draw("modes", result) if part is None else \
            draw("participation", result, part, title=f"{model.name}: participation")
        write(outputs(), "figure", plot, figure)
    shown = output_units(model, units)
    report = modes_report(result, matrices=matrices, source=source(system), digits=digits, damped=damped,
                          units=shown, freq_unit=freq_unit, hysteretic=hysteretic)
    if part is not None:
        report = with_participation(report, part, digits, shown)
    emit(report, fmt, outputs())

