"""The README's ```console sessions are the program's real output.

Text is compared exactly; every number is compared to a relative tolerance of 1e-12 (the last
digits of a LAPACK result change with the library's version and are not a contract).  A number
that is zero in one output and a rounding residue in the other is compared on the scale of the
largest number of its line.
"""

from __future__ import annotations

import math
import re
import shlex
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"
ROOT = README.parent
#: A number as vib prints it: an optional sign, digits with a point, an exponent.
NUMBER = re.compile(r"[-+−]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
RELATIVE = 1e-12


def sessions() -> list[tuple[str, str]]:
    blocks = re.findall(r"```console\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    out = []
    for block in blocks:
        command, _, expected = block.partition("\n")
        assert command.startswith("$ vib "), command
        out.append((command[2:], expected))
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


@pytest.mark.parametrize("command, expected", sessions(), ids=[c for c, _ in sessions()])
def test_readme_session_matches_actual_output(run, command, expected, monkeypatch, tmp_path):
    monkeypatch.chdir(ROOT)
    if " -o " in command:  # a session that writes a file writes it here, with the examples beside it
        (tmp_path / "examples").symlink_to(ROOT / "examples")
        monkeypatch.chdir(tmp_path)
    args = shlex.split(command)[1:]
    result = run(*args)
    problems = differences(result.stdout, expected)
    assert not problems, "\n".join(problems[:5])


def test_readme_has_sessions():
    assert len(sessions()) >= 3


@pytest.mark.parametrize("actual, expected, same", [
    ("41.94717746839538,27.936445443667832", "41.94717746839539,27.93644544366611", True),  # LAPACK digits
    ("x = 0.618 m", "x = 0.618 m", True),
    ("x = 0.6181 m", "x = 0.618 m", False),          # a real change in a number
    ("x = 0.618 kg", "x = 0.618 m", False),          # a change in the text
    ("1.0,2.1e-17", "1.0,0.0", True),                 # a rounding residue beside a number of size 1
    ("1.0,2.1e-9", "1.0,0.0", False),
    ("1\n2", "1", False),                             # a line more
    ("mode 1  -1.618", "mode 1  1.618", False),       # a sign is part of the number
])
def test_differences_compare_text_exactly_and_numbers_to_a_relative_tolerance(actual, expected, same):
    assert (differences(actual, expected) == []) is same
