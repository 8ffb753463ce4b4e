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


def test_the_vib_process_keeps_the_memory_it_frees_where_glibc_allows(tmp_path):
    # In a process of its own (the setting is the process's): on glibc mallopt accepts both values,
    # and a response written afterwards is the same as without the setting.
    import subprocess
    import sys

    code = ("import sys; from vibcli.cli import entry; ok = entry.keep_freed_memory(); "
            "print(ok, entry._MMAP_BYTES, entry._TRIM_BYTES)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    glibc = sys.platform.startswith("linux") and __import__("platform").libc_ver()[0] == "glibc"
    assert out.split() == [str(glibc), str(32 * 2**20), str(256 * 2**20)]
    runs = []
    for run in ("from vibcli.cli.entry import main", "from vibcli.cli.app import main"):  # with, without
        path = tmp_path / f"{len(runs)}.csv"
        argv = ["vib", "response", "--t-end", "30", "--dt", "0.01", "-o", str(path)]
        subprocess.run([sys.executable, "-c", f"import sys; {run}; sys.argv = {argv!r}; main()"], check=True)
        runs.append(path.read_bytes())
    assert runs[0] == runs[1] and runs[0].count(b"\n") == 3002


def test_every_command_has_a_whole_sentence_in_the_command_list():
    """vib --help (and the docs' CLI reference) list each command by its short help: a sentence that
    fits the list (click cut the docstrings' first lines at 45 characters, mid-sentence)."""
    from vibcli.cli.app import COMMANDS, main

    ctx = click.Context(main)
    for name in COMMANDS:
        text = main.get_command(ctx, name).get_short_help_str(limit=200)
        assert text.endswith(".") and "..." not in text and len(text) <= 66, (name, text)
