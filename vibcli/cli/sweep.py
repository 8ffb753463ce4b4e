"""``vib sweep``: the natural frequencies over a range of values of one or two inputs."""

from __future__ import annotations

import click

import vibcli

from ..errors import VibError
from ..output.artifacts import deliver, draw, write
from ..output.sweep import sweep_report
from .app import CONTEXT, INPUT_FILE, VibCommand
from .options import (
    digits_option,
    dof_name,
    format_option,
    output_option,
    outputs,
    plot_option,
    protect_system,
    refuse_spinning,
    source,
)


def vary_items(items: tuple[str, ...], values: str | None) -> list[tuple[str, object]]:
    """``--vary PATH=START..STOP`` (or ``--vary PATH --values a,b,c``) as (path, range or list)."""
    if not items:
        raise click.UsageError("give the key to vary: --vary PATH=START..STOP (e.g. springs.k2.k=0.1k..10k)")
    out: list[tuple[str, object]] = []
    for item in items:
        path, sep, given = item.partition("=")
        if not path.strip():
            raise click.BadParameter(f"'{item}' is not PATH=START..STOP", param_hint="'--vary'")
        if values is not None:
            if sep or len(items) > 1:
                raise click.BadParameter("--values gives the values of one --vary PATH (without a range)",
                                         param_hint="'--values'")
            listed = [v.strip() for v in values.split(",")]
            if not all(listed):
                raise click.BadParameter(f"'{values}' is not a comma-separated list of values",
                                         param_hint="'--values'")
            out.append((path.strip(), listed))
            continue
        start, dots, stop = given.partition("..")
        if not sep or given.count("..") != 1 or "..." in given or not start.strip() or not stop.strip():
            raise click.BadParameter(f"'{item}' is not PATH=START..STOP (e.g. springs.k2.k=0.1k..10k), "
                                     "or PATH with --values a,b,c", param_hint="'--vary'")
        out.append((path.strip(), given))
    return out


def value_units(fam, model, paths) -> list[str]:
    """The SI unit of the value at each key path (``N/m`` for a spring's k, ``kg`` for a mass,
    ``N·s/m`` for a damper's c; "" where it has none or is the user's, as in a matrix)."""
    u = model.units
    out = []
    for path in paths:
        key = fam.path(path)
        symbol = fam.symbol(key)
        unit = {"m": u.mass, "J": u.mass, "k": u.stiffness}.get(symbol, "")
        if symbol is None and key[0] == "dampers" and key[-1] == "c":
            unit = u.damping
        out.append("" if unit == "SI" else unit)
    return out


def receptance_unit(model) -> str:
    """|H| of a force's response: ``m/N`` (``rad/N·m`` for a shaft); "" for bodies and matrices."""
    u = model.units
    if model.geometry is not None or "SI" in (u.coordinate, u.force):
        return ""
    return f"{u.coordinate}/{u.force}"


def warn_si(model, command: str, what: str) -> None:
    """The file asks for US output, which ``command`` does not write: say what stays SI."""
    if model.output_units != "SI":
        outputs().warn(f"the file asks for {model.output_units} output units; vib {command} writes SI "
                       f"({what})")


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="Natural frequencies over a range of one or two inputs' values.")
@click.argument("system", metavar="SYSTEM.yaml", type=INPUT_FILE)
@click.option("--vary", "vary", multiple=True, metavar="PATH=START..STOP",
              help="The value to vary, by its key path in the file (as errors name it), and its range; "
                   "ends written as the file writes values (0.1k..10k in a stiffness). Twice: a 2-D grid.")
@click.option("--values", default=None, metavar="A,B,...", help="The values of one --vary PATH, listed.")
@click.option("--points", type=click.IntRange(min=2), default=50, show_default=True,
              help="Values per range, both ends included.")
@click.option("--log", "log_spacing", is_flag=True, help="Space the values logarithmically.")
@click.option("--what", type=click.Choice(["modes", "damping", "frf-peak"]), default="modes",
              show_default=True,
              help="The natural frequencies; also the damping ratios; or the peak |H| of the receptance "
                   "and its frequency.")
@click.option("--input", "input_dof", default=None, metavar="DOF",
              help="With --what frf-peak: where the unit force acts (name or 1-based index; default the "
                   "first).")
@click.option("--response", "response_dof", default=None, metavar="DOF",
              help="With --what frf-peak: the responding DOF (default the --input DOF).")
@click.option("--count", type=click.IntRange(min=1), default=None, metavar="K",
              help="Only the lowest K modes (numbered at the first point), e.g. --count 3 on a "
                   "structure's mesh. Default: every mode.")
@click.option("--order", type=click.Choice(["shape", "rank"]), default="shape", show_default=True,
              help="Track modes by shape (MAC; crossings stay crossings) or sort the frequencies.")
@format_option
@output_option("the table of the sweep")
@digits_option
@plot_option
def command(system, vary, values, points, log_spacing, what, input_dof, response_dof, count, order, fmt,
            output, digits, plot) -> None:
    """Natural frequencies (or damping ratios, or the FRF peak) over a range of an input value.

    CSV: each varied path named with its unit (springs.k2.k_N_per_m), then omega_1_rad_s ...
    omega_n_rad_s (zeta_i with --what damping; peak_magnitude_m_per_N, peak_f_hz with --what
    frf-peak), one row per point, in SI.  Modes are tracked by shape: crossings and veerings are
    reported in notes.

    \b
    Example:
      vib sweep examples/two_dof.yaml --vary springs.k2.k=0.1k..10k --log --points 50
      vib sweep examples/veering.yaml --vary springs.k2.k=0.5..2 --plot veering.png
      vib sweep examples/two_dof.yaml --vary masses.m2=0.5..2 --vary springs.k2.k=1..3 --points 20 -o grid.csv
      vib sweep examples/tuned_absorber.yaml --vary springs.k2.k=150..250 --what frf-peak --input main
      vib sweep examples/cantilever_tip_mass.yaml --vary sections.flat.h=8mm..12mm --count 3 --points 5
    """
    items = vary_items(vary, values)
    if values is not None and log_spacing:
        raise click.UsageError("--log spaces the values of a range; --values lists them")
    if (input_dof is not None or response_dof is not None) and what != "frf-peak":
        raise click.UsageError("--input and --response go with --what frf-peak")
    name = source(system)
    fam = vibcli.family(system)
    try:
        model = fam.system({})  # the file as written: the files it reads are never written
    except VibError:
        if what == "frf-peak":
            raise
        model = None  # invalid only where the sweep varies it (k: 0 swept from 1): checked at a point
    else:
        protect_system(model)
        refuse_spinning(model)
    dofs_of = None
    if what == "frf-peak":
        dofs_of = model.dofs
        input_dof = dof_name(input_dof, dofs_of, "--input") if input_dof is not None else None
        response_dof = dof_name(response_dof, dofs_of, "--response") if response_dof is not None else None
    result = vibcli.sweep(fam, items, points=points, log=log_spacing, what=what, order=order, input=input_dof,
                          response=response_dof, count=count)
    if model is None:
        model = fam.system({fam.path(p): float(v) for p, v in zip(result.parameters, result.values[0])})
        protect_system(model)
        refuse_spinning(model)
    named = value_units(fam, model, [path for path, _ in items])
    magnitude = receptance_unit(model) if what == "frf-peak" else ""
    shown = ", ".join(f"{path} in {unit}" for (path, _), unit in zip(items, named) if unit)
    warn_si(model, "sweep", (shown + ", " if shown else "") + "ω in rad/s"
            + (f", |H| in {magnitude}" if magnitude else ""))
    title = fam.data.get("name", name) if isinstance(fam.data, dict) else name
    report = sweep_report(result, name=str(title), source=name, digits=digits, units=named,
                          magnitude=magnitude)
    if plot:
        units = model.units
        symbol = fam.symbol(fam.path(items[0][0]))
        unit = {"k": units.stiffness, "m": units.mass, "J": units.mass}.get(symbol, "")
        write(outputs(), "figure", plot, draw("sweep", result, title=f"{title}: natural frequencies",
                                              log=log_spacing, unit="" if unit == "SI" else unit))
    deliver(outputs(), fmt, output, data=report)
