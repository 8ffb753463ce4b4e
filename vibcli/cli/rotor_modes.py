"""``vib modes`` on a spinning rotor: its whirl modes at ``rotor.speed`` (loaded by name by
:mod:`vibcli.cli.modes` for a rotor only, so that a network's start-up pays for none of it)."""

from __future__ import annotations

import dataclasses

import click

from ..analysis.rotor import whirl_modes
from ..output.formats import emit
from ..output.rotor import whirl_report
from .options import outputs, source

__all__ = ["whirl"]


def whirl(model, system: str | None, fmt: str, count: int | None, participation: str | None,
          matrices: bool, plot: str | None, digits: int, freq_unit: str | None) -> None:
    """The whirl modes of a rotor at its speed (``rotor.speed``)."""
    for given, option in ((participation is not None, "--participation"), (plot, "--plot")):
        if given:
            hint = "; vib campbell --plot draws the whirl frequencies over speed" if option == "--plot" \
                else ""
            raise click.BadParameter(f"is not available for a spinning rotor's whirl modes{hint}",
                                     param_hint=f"'{option}'")
    modes = whirl_modes(model)
    if count is not None:
        k = min(count, len(modes.omega_n))
        modes = dataclasses.replace(modes, **{f: getattr(modes, f)[:k] for f in (
            "eigenvalues", "omega_n", "omega_d", "damping_ratio", "log_dec", "whirl", "reference_dof",
            "whirl_node", "residual", "unstable")}, mode_shapes=modes.mode_shapes[:, :k])
    emit(whirl_report(model, modes, source=source(system), digits=digits, freq_unit=freq_unit,
                      matrices=matrices), fmt, outputs())
