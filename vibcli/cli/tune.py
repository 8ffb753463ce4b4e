"""``vib tune``: the value of one input that minimises an FRF peak or gives a natural frequency, or
several values fitted to measured modes (``--match``, model updating)."""

from __future__ import annotations

import re

import click

import vibcli

from ..analysis.updating import update_model
from ..io.fitted_modes import read_fitted_modes
from ..output.formats import emit
from ..output.sweep import tune_report
from ..output.updating import update_report
from .app import CONTEXT, INPUT_FILE, VibCommand
from .options import digits_option, dof_name, format_option, outputs, refuse_spinning, source
from .sweep import receptance_unit, value_units, vary_items, warn_si

_TARGET = re.compile(r"omega_(\d+)=(.+)")


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Tune values to an FRF peak, a frequency or measured modes.")
@click.argument("system", metavar="SYSTEM.yaml", type=INPUT_FILE)
@click.option("--vary", "vary", required=True, multiple=True, metavar="PATH=A..B",
              help="The value to tune, by its key path in the file, and the range to search "
                   "(repeat it with --match to fit several).")
@click.option("--minimize", "minimize", default=None, metavar="peak:DOF",
              help="Minimise the largest |H| over frequency of DOF's receptance.")
@click.option("--input", "input_dof", default=None, metavar="DOF",
              help="With --minimize: where the unit force acts (default the DOF of the peak).")
@click.option("--target", "target", default=None, metavar="omega_J=W",
              help="Instead: the value where the J-th natural frequency is W rad/s.")
@click.option("--match", "match", default=None, metavar="FITTED.json", type=INPUT_FILE,
              help="Instead: fit the --vary values by least squares to the modes vib fit --format json "
                   "wrote (their frequencies; with --points also their MAC).")
@click.option("--points", "points", default=None, metavar="NAME=DOF,...",
              help="With --match: the model DOF of each measured channel (e.g. main=m1,absorber=m2).")
@click.option("--mac-weight", "mac_weight", default=0.1, show_default=True, type=float,
              help="With --points: the weight of 1 − MAC beside the relative frequency errors.")
@format_option
@digits_option
def command(system, vary, minimize, input_dof, target, match, points, mac_weight, fmt, digits) -> None:
    """Tune one value: minimise an FRF peak (bounded minimiser) or hit a natural frequency (Brent);
    or fit several values to measured modes (--match: trust-region least squares on the relative
    frequency errors and, with --points, 1 − MAC).

    \b
    Example:
      vib tune examples/den_hartog.yaml --vary springs.k2.k=150..250 --minimize peak:main
      vib tune examples/two_dof.yaml --vary springs.k2.k=0.1..10 --target omega_2=2 --format json
      vib tune examples/tuned_absorber.yaml --vary springs.k1.k=2000..8000 \\
          --vary springs.k2.k=100..400 --match fitted.json --points main=main,absorber=absorber
    """
    goals = sum(g is not None for g in (minimize, target, match))
    if goals != 1:
        raise click.UsageError("give one goal: --minimize peak:DOF, --target omega_J=W or --match "
                               "FITTED.json")
    if match is not None:
        _match(system, vary, match, points, mac_weight, fmt, digits)
        return
    if points is not None:
        raise click.UsageError("--points goes with --match")
    if len(vary) != 1:
        raise click.UsageError("--minimize and --target tune one value: give one --vary (several go with "
                               "--match)")
    [(path, bounds)] = vary_items(vary, None)
    if input_dof is not None and minimize is None:
        raise click.UsageError("--input goes with --minimize")
    goal: dict = {}
    if target is not None:
        m = _TARGET.fullmatch(target.strip())
        try:
            goal["target"] = (int(m.group(1)), float(m.group(2))) if m else None
        except ValueError:
            goal["target"] = None
        if goal["target"] is None or goal["target"][1] != goal["target"][1]:
            raise click.BadParameter(f"'{target}' is not omega_J=W (e.g. omega_2=20)",
                                     param_hint="'--target'")
    name = source(system)
    fam = vibcli.family(system)
    model = fam.system({})
    refuse_spinning(model)
    [unit] = value_units(fam, model, [path])
    objective = receptance_unit(model) if minimize is not None else "rad/s"
    stays = f"|H| in {objective}" if minimize is not None else "ω in rad/s"
    warn_si(model, "tune", (f"{path} in {unit}, " if unit else "") + stays)
    if minimize is not None:
        kind, sep, dof = minimize.partition(":")
        if kind != "peak" or not sep or not dof:
            raise click.BadParameter(f"'{minimize}' is not peak:DOF (e.g. peak:m1)",
                                     param_hint="'--minimize'")
        dofs = model.dofs
        goal["peak"] = dof_name(dof, dofs, "--minimize")
        goal["input"] = dof_name(input_dof, dofs, "--input") if input_dof is not None else None
    result = vibcli.tune(fam, path, bounds, **goal)
    title = fam.data.get("name", name) if isinstance(fam.data, dict) else name
    emit(tune_report(result, name=str(title), source=name, digits=digits, unit=unit,
                     objective_unit=objective), fmt, outputs())


def _points(points: str | None) -> dict[str, str] | None:
    if points is None:
        return None
    out: dict[str, str] = {}
    for item in points.split(","):
        name, sep, dof = item.partition("=")
        if not sep or not name.strip() or not dof.strip():
            raise click.BadParameter(f"'{item}' is not NAME=DOF (e.g. main=m1)", param_hint="'--points'")
        if name.strip() in out:
            raise click.BadParameter(f"channel '{name.strip()}' is given twice", param_hint="'--points'")
        out[name.strip()] = dof.strip()
    return out


def _match(system, vary, match, points, mac_weight, fmt, digits) -> None:
    items = vary_items(vary, None)
    channels = _points(points)
    if not mac_weight >= 0 or mac_weight == float("inf"):
        raise click.BadParameter(f"must be 0 or positive and finite, got {mac_weight}",
                                 param_hint="'--mac-weight'")
    measured = read_fitted_modes(match, channels)  # (before the system's name prefixes every error)
    name = source(system)
    fam = vibcli.family(system)
    model = fam.system({})
    refuse_spinning(model)
    if channels is not None:
        for dof in channels.values():
            dof_name(dof, model.dofs, "--points")
    units = value_units(fam, model, [path for path, _ in items])
    warn_si(model, "tune", "values in SI units")
    result = update_model(fam, items, measured, mac_weight=mac_weight)
    title = fam.data.get("name", name) if isinstance(fam.data, dict) else name
    emit(update_report(result, name=str(title), source=name, units=units, digits=digits), fmt, outputs())
