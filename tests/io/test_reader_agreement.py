"""One grammar: the fast plain-subset reader and the full safe reader agree on every document.

A differential fuzz: the examples, mutated by inserting and deleting the pieces of YAML syntax
that trip readers (':' without a space, '- ' inside a flow list, quotes, tabs, anchors, ...).
Whenever the fast reader accepts a document, the full reader must accept it too and give the same
data and the same line for every key path; whenever the full reader refuses one, the fast reader
must decline it (it never reads what the full reader refuses).  Seeded: 400 mutants per run by
default (``VIB_FUZZ_EXAMPLES`` for a longer one).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from vibcli.io.fast_yaml import parse_plain
from vibcli.io.safe_yaml import Document, parse_yaml

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").glob("*.yaml"))
TEXTS = [p.read_text(encoding="utf-8") for p in EXAMPLES]
PIECES = [":", ": ", ":1", "-", "- ", "[", "]", "{", "}", ",", ", ", " ", "  ", "\n", "\n  ", "#", " #", "'",
          '"', "&a ", "*a", "!!str ", "!!float ", "\t", "|", ">", "?", "? ", "---\n", "...\n", "%", "@", "`",
          "\\", "yes", "~", "<<: ", "\r\n", "0x", ".inf", "k:100", ",- m2", "{", "1e3", "m", "_x", "é"]
COUNT = int(os.environ.get("VIB_FUZZ_EXAMPLES", "400"))


def paths(data, prefix=()):
    """Every key path of the data, containers included."""
    yield prefix
    if isinstance(data, dict):
        for k, v in data.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from paths(v, (*prefix, i))


def check(text: str) -> str:
    """Assert the readers agree on ``text``; returns what happened (for the statistics)."""
    fast = parse_plain(text)
    try:
        full = parse_yaml(text, "x.yaml", fast=False)
    except Exception:  # noqa: BLE001 - any refusal of the full reader
        assert fast is None, f"the fast reader read what the full reader refuses: {text!r}"
        return "both refuse"
    if fast is None:
        return "fast declines"
    assert fast[0] == full.data, f"different data for {text!r}: {fast[0]!r} != {full.data!r}"
    document = Document("x.yaml", fast[0], fast[1])
    every = list(paths(full.data))  # the full reader keeps a line only where it differs from its prefix's
    assert [document.line(p) for p in every] == [full.line(p) for p in every], f"different lines for {text!r}"
    return "same"


@st.composite
def mutants(draw):
    text = draw(st.sampled_from(TEXTS))
    for _ in range(draw(st.integers(1, 3))):
        i = draw(st.integers(0, len(text)))
        if draw(st.booleans()) and draw(st.booleans()):
            text = text[:i] + text[i + draw(st.integers(1, 3)):]
        else:
            text = text[:i] + draw(st.sampled_from(PIECES)) + text[i:]
    return text


@settings(max_examples=COUNT, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(mutants())
def test_the_readers_agree_on_mutated_examples(text):
    check(text)


@pytest.mark.parametrize("text", [
    "k1: {between: [ground, m1], k:100}\n",      # 'k:100' is a key for PyYAML, not k = 100
    "k1:{between: [ground, m1], k: 1}\n",        # a block key needs ': '
    "a: [m1,- m2]\n",                            # '- ' is an indicator, not text
    "a: [m1, -m2]\n",                            # '-m2' is text
    "b: {c:[1, 2]}\n",                           # libyaml refuses ':' before '[' in a flow mapping
    "name: q\nmasses: {m1: 1}\n",
    'name: "q"\nmasses: {m1: 1}\n',
])
def test_the_cases_found_by_hand(text):
    check(text)
