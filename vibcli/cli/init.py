"""``vib init``: a commented template system file."""

from __future__ import annotations

import click

from ..io.templates import template
from .app import CONTEXT, VibCommand
from .options import outputs


class InitCommand(VibCommand):
    output_params = {"file": "FILE"}


@click.command(cls=InitCommand, context_settings=CONTEXT,
               short_help="Write a commented template system file.")
@click.argument("file", required=False, metavar="[FILE]")
@click.option("--kind", type=click.Choice(["chain", "torsional", "matrix"]), default="chain",
              show_default=True,
              help="chain: masses and springs; torsional: discs on a shaft; matrix: mass and stiffness "
                   "matrices.")
@click.option("--dof", type=click.IntRange(1, 1000), default=2, show_default=True,
              help="Number of degrees of freedom (matrix: at most 100).")
@click.option("--force", is_flag=True, help="Overwrite FILE if it exists.")
def command(file: str | None, kind: str, dof: int, force: bool) -> None:
    """Write a commented template system (to FILE, or stdout) that vib modes runs as is.

    \b
    Example:
      vib init system.yaml --dof 3 && vib modes system.yaml
      vib init --kind torsional | vib modes -
    """
    from pathlib import Path

    text = template(kind, dof)
    if file and file != "-" and Path(file).exists() and not force:
        raise click.BadParameter(f"'{file}' exists; use --force to overwrite it", param_hint="'FILE'")
    outputs().file(file).write(text.encode("utf-8"))
