"""The README's ```console sessions are the program's real output.  The machinery (and how numbers
are compared) is tests/doc_sessions.py."""

from __future__ import annotations

import pytest
from doc_sessions import README, check, differences, sessions, unique

SESSIONS = unique([README])


@pytest.mark.parametrize("session", SESSIONS, ids=[s.command for s in SESSIONS])
def test_readme_session_matches_actual_output(run, session, monkeypatch, tmp_path):
    problems = check(session, run, monkeypatch, tmp_path)
    assert not problems, "\n".join(problems[:5])


def test_readme_has_sessions():
    assert len(sessions(README)) >= 3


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
