"""Rewrite every ```console session in README.md with the program's actual output.

    python docs/refresh_readme.py

tests/test_readme.py fails when a session and the real output differ; this script is how to
bring the README up to date after an intended change of output.
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

from click.testing import CliRunner

from vibcli.cli import main

README = Path(__file__).resolve().parent.parent / "README.md"


def refresh(text: str) -> str:
    runner = CliRunner()

    def run(match: re.Match) -> str:
        command = match.group(1)
        result = runner.invoke(main, shlex.split(command)[1:], prog_name="vib")
        body = "\n".join(line.rstrip() for line in result.stdout.splitlines())
        return f"```console\n$ {command}\n{body}\n```"

    return re.sub(r"```console\n\$ (.*?)\n.*?```", run, text, flags=re.S)


if __name__ == "__main__":
    import os

    os.chdir(README.parent)
    README.write_text(refresh(README.read_text(encoding="utf-8")), encoding="utf-8")
