"""The ```console sessions of the README and of the docs pages, and how their text is compared.

A helper module, not a test module: tests/test_readme.py and tests/test_docs.py parametrize over
its sessions at collection time (where a fixture cannot help), and ``pythonpath`` in
pyproject.toml puts this folder on ``sys.path`` for them.

Text is compared exactly; every number is compared to a relative tolerance of 1e-12 (the last
digits of a LAPACK result change with the library's version and are not a contract).  A number
that is zero in one output and a rounding residue in the other is compared on the scale of the
largest number of its line.

A session shown on two pages with the same output is run once, where it is first shown (the
README, then the docs pages in name order): :func:`unique`.
"""

from __future__ import annotations

import math
import re
import shlex
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
DOCS = ROOT / "docs"
#: A number as vib prints it: an optional sign, digits with a point, an exponent.
NUMBER = re.compile(r"[-+−]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
RELATIVE = 1e-12
_BLOCK = re.compile(r"```console\n(.*?)```", re.S)


@dataclass(frozen=True)
class Session:
    """One ```console block: the page it is on (relative to the repository), the line of its
    ``$ vib ...`` command, the command and the output the page shows."""

    page: str
    line: int
    command: str
    expected: str

    @property
    def id(self) -> str:
        return f"{self.page}:{self.line}: {self.command}"


def pages() -> list[Path]:
    """The README, then every docs page (``docs/**/*.md``) in name order."""
    return [README, *sorted(DOCS.rglob("*.md"))]


def sessions(path: Path) -> list[Session]:
    """The sessions of one page, in order."""
    text = path.read_text(encoding="utf-8")
    out = []
    for match in _BLOCK.finditer(text):
        command, _, expected = match.group(1).partition("\n")
        line = text.count("\n", 0, match.start()) + 2
        assert command.startswith("$ vib "), f"{path.name}:{line}: not a '$ vib ' command: {command!r}"
        out.append(Session(path.relative_to(ROOT).as_posix(), line, command[2:], expected))
    return out


def unique(paths: list[Path] | None = None) -> list[Session]:
    """Every session of ``paths`` (default :func:`pages`) whose command and output were not shown
    before on an earlier page or earlier on the same one: each distinct session once."""
    seen: set[tuple[str, str]] = set()
    out = []
    for path in pages() if paths is None else paths:
        for session in sessions(path):
            key = (session.command, session.expected)
            if key not in seen:
                seen.add(key)
                out.append(session)
    return out


def _numbers(line: str) -> tuple[list[str], list[float]]:
    """The line's text between its numbers, and the numbers."""
    values = [float(m.group().replace("−", "-")) for m in NUMBER.finditer(line)]
    return NUMBER.split(line), values


def differences(actual: str, expected: str) -> list[str]:
    """The lines of ``actual`` that differ from ``expected`` in their text or in a number by more
    than :data:`RELATIVE` (empty when they are the same output)."""
    a_lines = [line.rstrip() for line in actual.splitlines()]
    e_lines = [line.rstrip() for line in expected.splitlines()]
    if len(a_lines) != len(e_lines):
        return [f"{len(a_lines)} lines, expected {len(e_lines)}"]
    out = []
    for number, (a, e) in enumerate(zip(a_lines, e_lines), 1):
        (a_text, a_values), (e_text, e_values) = _numbers(a), _numbers(e)
        scale = max((abs(v) for v in e_values), default=0.0)
        close = all(math.isclose(x, y, rel_tol=RELATIVE, abs_tol=RELATIVE * scale)
                    for x, y in zip(a_values, e_values))
        same = a_text == e_text and len(a_values) == len(e_values) and close
        if not same:
            out.append(f"line {number}:\n  actual   {a}\n  expected {e}")
    return out


def check(session: Session, run, monkeypatch, tmp_path: Path) -> list[str]:
    """Run ``session`` in-process (``run``: the conftest fixture) from the repository root, or,
    when it writes a file (``-o``), from ``tmp_path`` with the examples beside it; the
    :func:`differences` of its output from the page's."""
    monkeypatch.chdir(ROOT)
    if " -o " in session.command:
        (tmp_path / "examples").symlink_to(ROOT / "examples")
        monkeypatch.chdir(tmp_path)
    result = run(*shlex.split(session.command)[1:])
    problems = differences(result.stdout, session.expected)
    if result.exit_code != 0:
        problems.insert(0, f"exit {result.exit_code}: {result.stderr.strip()}")
    return problems
