"""The README: its ```console sessions (the three-command tour) are the program's real output, and
its links to the docs pages lead to pages that exist.  The machinery is tests/doc_sessions.py."""

from __future__ import annotations

import re

import pytest
from doc_sessions import README, ROOT, check, sessions, unique

TOUR = unique([README])


@pytest.mark.parametrize("session", TOUR, ids=[s.command for s in TOUR])
def test_readme_session_matches_actual_output(run, session, monkeypatch, tmp_path):
    problems = check(session, run, monkeypatch, tmp_path)
    assert not problems, "\n".join(problems[:5])


def test_readme_has_a_three_command_tour():
    assert len(sessions(README)) >= 3


def test_readme_links_lead_to_files_that_exist():
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", README.read_text(encoding="utf-8"))
    local = [link for link in links if "://" not in link]
    assert any(link.startswith("docs/") for link in local), "the README links to no docs page"
    missing = [link for link in local if not (ROOT / link).exists()]
    assert not missing, f"README links to missing files: {missing}"
