"""The ``vib`` command line: parses options, calls the core, emits reports.

Domain errors (:class:`~vibcli._errors.VibError`) become one line on stderr
and exit 1, in ``_VibGroup.invoke``; option errors exit 2.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any

import click

from . import __version__
from ._emit import FORMATS, emit
from ._errors import VibError

__all__ = ["main"]

_CONTEXT = {"help_option_names": ["-h", "--help"], "max_content_width": 100}


class _VibGroup(click.Group):
    """A group whose errors are one line each and never a traceback."""

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except VibError as e:
            raise click.ClickException(str(e)) from e

    def main(self, args: Any = None, prog_name: str | None = None, complete_var: str | None = None,
             standalone_mode: bool = True, **extra: Any) -> Any:
        try:
            rv = super().main(args, prog_name or "vib", complete_var, standalone_mode=False, **extra)
        except click.exceptions.NoArgsIsHelpError as e:
            click.echo(e.ctx.get_help() if e.ctx else "", err=False)
            sys.exit(0)
        except click.UsageError as e:
            where = e.ctx.command_path if e.ctx else "vib"
            click.echo(f"Error: {e.format_message()} (see '{where} --help')", err=True)
            sys.exit(e.exit_code)
        except click.ClickException as e:
            click.echo(f"Error: {e.format_message()}", err=True)
            sys.exit(e.exit_code)
        except (click.Abort, KeyboardInterrupt):
            click.echo("Interrupted.", err=True)
            sys.exit(130)
        except BrokenPipeError:
            _quiet_broken_pipe()
        if not standalone_mode:
            return rv
        sys.exit(rv if isinstance(rv, int) else 0)


def _quiet_broken_pipe() -> None:
    """The reader went away (``vib ... | head``): exit without a trace."""
    import os

    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    sys.exit(141)


# -- shared options ------------------------------------------------------------------------

def system_argument(f: Callable) -> Callable:
    """The optional SYSTEM file argument ("-" reads stdin; none: the built-in default)."""
    return click.argument("system", required=False, metavar="[SYSTEM.yaml]")(f)


def format_option(f: Callable) -> Callable:
    """``--format table|csv|json``."""
    return click.option("--format", "fmt", type=click.Choice(FORMATS), default="table",
                        show_default=True,
                        help="table: for people; csv/json: stable, machine-readable.")(f)


def digits_option(f: Callable) -> Callable:
    """``--digits N`` significant figures in tables."""
    return click.option("--digits", type=click.IntRange(1, 17), default=4, show_default=True,
                        help="Significant figures in the table (csv/json carry full precision).")(f)


# -- commands ------------------------------------------------------------------------------

@click.group(cls=_VibGroup, context_settings=_CONTEXT)
@click.version_option(__version__, "-V", "--version", prog_name="vib")
def main() -> None:
    """vib: natural frequencies, mode shapes and responses of spring–mass systems.

    A YAML file describes masses, springs and ground; without a file, vib uses
    the built-in two-mass chain ground–k–m–k–m of the lecture notes.

    \b
    Example:
      vib modes                              # the built-in two-mass chain
      vib modes examples/three_mass_fixed_fixed.yaml --format json
    """


@main.command(context_settings=_CONTEXT)
@system_argument
@format_option
@click.option("--normalize", type=click.Choice(["last", "max", "mass"]), default="last",
              show_default=True,
              help="Mode shape scaling: last DOF = 1 (amplitude ratios), largest component = 1, "
                   "or unit modal mass.")
@click.option("--matrices", is_flag=True, help="Also print the mass and stiffness matrices.")
@digits_option
def modes(system: str | None, fmt: str, normalize: str, matrices: bool, digits: int) -> None:
    """Natural frequencies (rad/s, Hz), ω/ω₀, mode shapes and the characteristic equation.

    \b
    Example:
      vib modes                                   # built-in ground–k–m–k–m chain
      vib modes examples/two_dof.yaml --format csv
      vib modes examples/bounce_pitch.yaml --matrices
      vib modes system.yaml --format json | jq '.modes[0].omega_rad_s'
    """
    from ._loader import load_system
    from ._modal import modal_analysis
    from ._report import modes_report

    model = load_system(system)
    result = modal_analysis(model, normalization=normalize)
    source = "built-in default" if system is None else ("<stdin>" if system == "-" else system)
    emit(modes_report(result, matrices=matrices, source=source, digits=digits), fmt)
