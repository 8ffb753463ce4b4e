"""The fast plain-subset reader gives exactly what the full safe reader gives, or declines."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vibcli.io.fast_yaml import parse_plain
from vibcli.io.safe_yaml import Document, parse_yaml
from vibcli.io.templates import KINDS, template

#: For the parametrize lists (collected at import).
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
BAD = Path(__file__).resolve().parents[1] / "bad_inputs"


def paths(data, prefix=()):
    """Every key path of the data, containers included."""
    yield prefix
    if isinstance(data, dict):
        for k, v in data.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from paths(v, (*prefix, i))


def same_as_full(text: str) -> bool:
    """True when the fast reader accepted the text; asserts it matched the full reader."""
    fast = parse_plain(text)
    if fast is None:
        return False
    full = parse_yaml(text, "x.yaml", fast=False)
    assert fast[0] == full.data
    fast_doc = Document("x.yaml", fast[0], fast[1])
    every = list(paths(full.data))  # the full reader keeps a line only where it differs from its prefix's
    assert [fast_doc.line(p) for p in every] == [full.line(p) for p in every]
    return True


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.name)
def test_examples(path):
    same_as_full(path.read_text())


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("dof", [1, 2, 5])
def test_templates(kind, dof):
    same_as_full(template(kind, dof))


@pytest.mark.parametrize("char", ["\x07", "\x0b", "\x0c", "\x1c", "\x85", "\u2028", "\x7f"])
def test_control_characters_even_in_comments_go_to_the_full_reader(char):
    text = f"masses: {{a: 1}}  # note {char} here\nsprings: {{s: {{between: [ground, a], k: 1}}}}\n"
    assert parse_plain(text) is None


def test_the_plain_examples_take_the_fast_path(examples):
    accepted = [p.name for p in sorted(examples.glob("*.yaml")) if same_as_full(p.read_text())]
    assert "two_dof.yaml" in accepted and "three_mass_fixed_fixed.yaml" in accepted


@pytest.mark.parametrize("path", sorted(p for p in BAD.glob("*.yaml") if p.is_file()), ids=lambda p: p.name)
def test_bad_inputs_read_alike_or_are_declined(path):
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError:
        return
    try:
        parse_yaml(text, "x.yaml", fast=False)
    except Exception:  # the full reader refuses it: so must the fast one (by declining)
        assert parse_plain(text) is None
        return
    if parse_plain(text) is not None:
        assert same_as_full(text)


_name = st.from_regex(r"[a-z][a-z0-9_]{0,6}", fullmatch=True)
_scalar = st.one_of(
    st.integers(-10**6, 10**6).map(str),
    st.floats(-1e6, 1e6, allow_nan=False).map(lambda x: f"{x:.6f}"),
    st.sampled_from(["m", "2m", "0.5 m", "k/2", "3*k", "1e3", "1.0e-6", "ground", "yes", "null",
                     "0x1f", "012", "1_000", ".inf", "-.5", "+3", "2024-01-01", "12:30"]),
)
_value = st.one_of(
    _scalar,
    st.lists(_scalar, min_size=1, max_size=3).map(lambda xs: "[" + ", ".join(xs) + "]"),
    st.dictionaries(_name, _scalar, min_size=1, max_size=3).map(
        lambda d: "{" + ", ".join(f"{k}: {v}" for k, v in d.items()) + "}"),
    st.tuples(_name, _name, _scalar).map(lambda t: f"{{between: [{t[0]}, {t[1]}], k: {t[2]}}}"),
)


@st.composite
def documents(draw):
    lines = []
    for top in draw(st.lists(_name, min_size=1, max_size=4, unique=True)):
        if draw(st.booleans()):
            lines.append(f"{top}: {draw(_value)}")
        else:
            lines.append(f"{top}:" + draw(st.sampled_from(["", "  # note"])))
            for key in draw(st.lists(_name, min_size=0, max_size=4, unique=True)):
                lines.append(f"  {key}: {draw(_value)}")
        if draw(st.booleans()):
            lines.append(draw(st.sampled_from(["", "# comment", "   "])))
    return "\n".join(lines) + "\n"


@settings(max_examples=300, deadline=None)
@given(documents())
def test_generated_plain_documents(text):
    same_as_full(text)
