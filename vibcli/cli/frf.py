"""``vib frf``: the steady-state frequency response (receptance or transmissibility)."""

from __future__ import annotations

import dataclasses

import click
import numpy as np

import vibcli

from ..model.checks import dense_size
from ..output.artifacts import Table, deliver, draw, write
from ..output.reports import column_unit, frf_report
from .app import CONTEXT, VibCommand
from .options import (
    digits_option,
    dof_name,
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
               short_help="Steady-state frequency response: receptance or transmissibility.")
@system_argument
@click.option("--input", "input_dof", default=None, metavar="DOF",
              help="Where the unit harmonic force acts (name or 1-based index). Default: the first DOF.")
@click.option("--response", "response_dof", default=None, metavar="DOF",
              help="Report only this DOF's response (default: every DOF).")
@click.option("--base", is_flag=True, help="Transmissibility X/Y under harmonic support motion instead.")
@click.option("--along", type=click.Choice(["x", "y", "z"]), default=None,
              help="With --base on a model of rigid bodies: the axis the ground translates along "
                   "(default: the model's only translation axis), e.g. --base --along z.")
@click.option("--f-min", type=float, default=None, help="Lowest frequency (Hz). Default: ω₁/(4π).")
@click.option("--f-max", type=float, default=None, help="Highest frequency (Hz). Default: 2·ωₙ/(2π).")
@click.option("--points", type=int, default=2000, show_default=True,
              help="Number of frequencies, both ends included exactly.")
@click.option("--log", "log_spacing", is_flag=True, help="Space the frequencies logarithmically.")
@format_option
@output_option("the FRF table (stdout then gets the peaks)")
@digits_option
@units_option
@plot_option
def command(system, input_dof, response_dof, base, along, f_min, f_max, points, log_spacing, fmt, output,
            digits, units, plot) -> None:
    """Steady-state frequency response: receptance (m/N) magnitude and phase of every DOF.

    The table (to -o FILE, or stdout with --format csv): f_hz, omega_rad_s, then for each DOF
    its magnitude and its phase in degrees; -o FILE.json writes it as JSON. Stdout gets the
    resonances (exact and |H| = ∞ when undamped), the antiresonances (zeros of H) and other minima.

    \b
    Example:
      vib frf examples/tuned_absorber.yaml --input main --f-min 0.5 --f-max 6 --points 4000
      vib frf examples/quarter_car.yaml --base --log --f-min 0.1 --f-max 30 -o frf.csv
      vib frf examples/tuned_absorber.yaml --input main --response main --plot frf.png
      vib frf examples/engine_mounts.yaml --base --along z --log --f-min 1 --f-max 40
      vib frf examples/us_press.yaml --units US          # |H| in in/lbf
    """
    model = load_system(system)
    dense_size(model, "the frequency response")  # before the modes that set the default grid
    dofs = model.dofs
    if base and input_dof is not None:
        raise click.UsageError("--base excites the support; --input goes with a force")
    if along is not None and not (base and model.geometry is not None):
        raise click.UsageError("--along is the axis of --base on a model of rigid bodies (bodies)")
    if base and model.geometry is not None:
        translations = sorted({c for b in model.geometry.bodies for c in b.dofs if c in "xyz"})
        if along is None and len(translations) != 1:
            raise click.UsageError("--base on a model of rigid bodies moves the ground along one axis: give "
                                   f"--along x, y or z (it translates along {', '.join(translations)})")
        base = along or translations[0]
    i_in = dofs.index(dof_name(input_dof, dofs, "--input")) if input_dof is not None else 0
    shown = [dofs.index(dof_name(response_dof, dofs, "--response"))] if response_dof else list(range(model.n))
    f = vibcli.frequency_grid(model, f_min, f_max, points, log_spacing, dofs=len(shown))
    H = vibcli.frf(model, input=None if base else i_in, f_hz=f, base=base)
    u = output_units(model, units)
    unit = f"{u.coordinate}/({u.force})" if "·" in u.force else f"{u.coordinate}/{u.force}"
    if base:
        rotates = model.geometry is not None and any(d.rpartition(".")[2].startswith("r") for d in dofs)
        unit = "1, rad/m" if rotates else "1"
    features = vibcli.frf_features(model, H, f, input=None if base else i_in, base=base, dofs=shown)
    tag = ""
    if u.system != "SI" and not base:  # a receptance in the output's units: H·(force unit)/(length unit)
        factor = u.scale.get("force", 1.0) / u.scale.get("coordinate", 1.0)
        H = H * factor
        features = [dataclasses.replace(e, magnitude=e.magnitude * factor) for e in features]
        tag = f"_{column_unit(unit)}"
    header, columns = ["f_hz", "omega_rad_s"], [f, 2 * np.pi * f]
    for i in shown:
        header += [f"{dofs[i]}_mag{tag}", f"{dofs[i]}_phase_deg"]
        columns += [np.abs(H[:, i]), np.degrees(np.angle(H[:, i]))]
    summary = frf_report(model, f, features, input_dof=None if base else dofs[i_in], base=base,
                         source=source(system), digits=digits, unit=unit)
    deliver(outputs(), fmt, output, summary=summary, data=Table(header, [np.column_stack(columns)]))
    if plot:
        what = "transmissibility" if base else f"receptance, force on {dofs[i_in]}"
        if isinstance(base, str):
            what += f", ground along {base}"
        write(outputs(), "figure", plot, draw("frf", f, H[:, shown], [dofs[i] for i in shown], unit,
                                              title=f"{model.name}: {what}"))
