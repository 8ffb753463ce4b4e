"""``vib derive``: the equations of motion, M and K in symbols, the characteristic equation and
the amplitude ratios, as the lecture notes write them."""

from __future__ import annotations

import click

import vibcli

from ..output.derivation import derivation_report
from ..output.formats import emit
from .app import CONTEXT, VibCommand
from .options import digits_option, load_system, outputs, source, system_argument


@click.command(cls=VibCommand, context_settings=CONTEXT,
               short_help="The equations of motion and the frequencies in symbols.")
@system_argument
@click.option("--format", "fmt", type=click.Choice(["table", "latex", "json"]), default="table",
              show_default=True, help="table: the notes' notation; latex: for a report (amsmath); "
                                      "json: expressions as sympy strings, and the numbers.")
@digits_option
def command(system: str | None, fmt: str, digits: int) -> None:
    """The derivation in symbols: equations of motion, M and K, det(K − ω²M) = 0, roots, A₁/A₂.

    The symbols are the element names of the file (masses, springs, dampers); the determinant,
    polynomial and amplitude-ratio formulas are in symbols up to 4 DOFs (numbers beyond, up to
    12); systems given by matrices are derived with their numbers.

    \b
    Example:
      vib derive                                    # the notes' two-mass chain
      vib derive examples/quarter_car.yaml
      vib derive examples/shear_frame.yaml --format latex > derivation.tex
      vib derive --format json | jq -r '.equations[]'
    """
    derivation = vibcli.derive(load_system(system))
    emit(derivation_report(derivation, source=source(system), digits=digits), fmt, outputs())
