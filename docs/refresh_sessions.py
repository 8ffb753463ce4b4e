"""Rewrite every ```console session in README.md and the docs pages with the program's actual output.

    python docs/refresh_sessions.py            # README.md and docs/**/*.md
    python docs/refresh_sessions.py docs/modes.md

tests/test_readme.py and tests/test_docs.py fail when a session and the real output differ; this
script is how to bring the pages up to date after an intended change of output.
"""

from __future__ import annotations

import re
import shlex
import sys
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"
sys.path.insert(0, str(README.parent))  # this checkout's vibcli, not another one installed

from click.testing import CliRunner  # noqa: E402

from vibcli.cli import main  # noqa: E402


def refresh(text: str) -> str:
    """The page with every session's output replaced; a command that fails is an error (the
    page is not written), so a session is never silently blanked."""
    runner = CliRunner()
    failed = []

    def run(match: re.Match) -> str:
        command = match.group(1)
        if " -o " in command:  # as tests/doc_sessions.py runs it: in a scratch folder
            import os
            import tempfile

            here = os.getcwd()
            with tempfile.TemporaryDirectory() as scratch:
                os.symlink(os.path.join(here, "examples"), os.path.join(scratch, "examples"))
                os.chdir(scratch)
                try:
                    result = runner.invoke(main, shlex.split(command)[1:], prog_name="vib")
                finally:
                    os.chdir(here)
        else:
            result = runner.invoke(main, shlex.split(command)[1:], prog_name="vib")
        if result.exit_code != 0:
            failed.append(f"{command}: exit {result.exit_code}: {result.stderr.strip()}")
        body = "\n".join(line.rstrip() for line in result.stdout.splitlines())
        return f"```console\n$ {command}\n{body}\n```"

    out = re.sub(r"```console\n\$ (.*?)\n.*?```", run, text, flags=re.S)
    if failed:
        raise SystemExit("not refreshed; these sessions failed:\n" + "\n".join(failed))
    return out


if __name__ == "__main__":
    import os

    paths = [Path(a).resolve() for a in sys.argv[1:]]
    os.chdir(README.parent)
    for path in paths or [README, *sorted((README.parent / "docs").rglob("*.md"))]:
        text = path.read_text(encoding="utf-8")
        if "```console" in text:
            path.write_text(refresh(text), encoding="utf-8")
