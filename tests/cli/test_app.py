"""The command group itself: every subcommand registered, loadable, and with an example in its help."""

from __future__ import annotations

import re

import click
import pytest

from vibcli.cli import main
from vibcli.cli.app import COMMANDS


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_every_subcommand_help_has_a_runnable_example(run, name):
    """The house rule: every help text carries an example, a `vib NAME ...` line under 'Example'."""
    result = run(name, "--help")
    assert result.exit_code == 0, result.stderr
    text = result.stdout
    assert "Example" in text, f"vib {name} --help has no example"
    after = text[text.index("Example"):]
    assert re.search(rf"^\s+vib {re.escape(name)}\b", after, re.M), f"no 'vib {name} …' line in its example"


def test_the_group_help_lists_every_subcommand(run):
    text = run("--help").stdout
    for name in COMMANDS:
        assert re.search(rf"^\s+{re.escape(name)}\b", text, re.M), f"vib --help does not list {name}"


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_every_lazily_loaded_subcommand_carries_its_own_name(name):
    """Each module's click command is a function named ``command``: the group gives it its name, so
    that what reads the command objects (the docs' generated CLI reference) sees ``vib modes``, not
    ``vib command``."""
    with click.Context(main, info_name="vib") as ctx:
        assert main.get_command(ctx, name).name == name
