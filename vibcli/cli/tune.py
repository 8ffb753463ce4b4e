"""``vib tune``: the value of one input that minimises an FRF peak or gives a natural frequency."""

from __future__ import annotations

import re

import click

import vibcli

from ..output.formats import emit
from ..output.sweep import tune_report
from .app import CONTEXT, INPUT_FILE, VibCommand
from .options import digits_option, dof_name, format_option, outputs, source
from .sweep import receptance_unit, value_units, vary_items, warn_si

_TARGET = re.compile(r"omega_(\d+)=(.+)")


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Tune one value: minimise an FRF peak or reach a frequency.")
@click.argument("system", metavar="SYSTEM.yaml", type=INPUT_FILE)
@click.option("--vary", "vary", required=True, metavar="PATH=A..B",
              help="The value to tune, by its key path in the file, and the range to search.")
@click.option("--minimize", "minimize", default=None, metavar="peak:DOF",
              help="Minimise the largest |H| over frequency of DOF's receptance.")
@click.option("--input", "input_dof", default=None, metavar="DOF",
              help="With --minimize: where the unit force acts (default the DOF of the peak).")
@click.option("--target", "target", default=None, metavar="omega_J=W",
              help="Instead: the value where the J-th natural frequency is W rad/s.")
@format_option
@digits_option
def command(system, vary, minimize, input_dof, target, fmt, digits) -> None:
    """Tune one value: minimise an FRF peak (bounded minimiser) or hit a natural frequency (Brent).

    \b
    Example:
      vib tune examples/den_hartog.yaml --vary springs.k2.k=150..250 --minimize peak:main
      vib tune examples/two_dof.yaml --vary springs.k2.k=0.1..10 --target omega_2=2 --format json
    """
    [(path, bounds)] = vary_items((vary,), None)
    if (minimize is None) == (target is None):
        raise click.UsageError("give one goal: --minimize peak:DOF or --target omega_J=W")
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
