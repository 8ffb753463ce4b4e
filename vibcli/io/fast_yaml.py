"""A fast reader for the plain subset of YAML that system files are made of.

Long generated files (100,000 masses and springs) are lines such as
``  m1: 1.0`` and ``  k1: {between: [ground, m1], k: 1.0}``.  PyYAML spends
tens of microseconds per node on them; this reader handles exactly that
subset — block mappings by indentation, one-line flow mappings and sequences
of plain scalars, comments — and returns ``None`` for anything else (quotes,
anchors, tags, block sequences, multi-line flow, special words such as
``yes`` or ``.nan``, ...), which then goes through the full safe parser.  On
what it accepts it gives the same data and the same line numbers (for every
path, through ``Document.line``) as the full parser; tests/test_fastyaml.py
checks that on every example, template, bad input and generated documents.
"""

from __future__ import annotations

import math
import re
from typing import Any

__all__ = ["parse_plain"]

Path_ = tuple[Any, ...]
_MAX_DEPTH = 32  # deeper block nesting goes to the full parser (which limits it, with the line)

# Characters that make a line "not plain": quotes, anchors, aliases, tags, block scalars,
# directives, merge keys, tabs, and YAML's reserved characters.
_NOT_PLAIN = re.compile(r"""['"&*!|>%@`\t?]|<<|^\s*-(\s|$)|^---|^\.\.\.""")
_KEY = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*\Z")
_INT = re.compile(r"[-+]?(?:0|[1-9][0-9]*)\Z")
# PyYAML's float: a signed exponent only, and no sign before a bare ".5"
_FLOAT = re.compile(r"(?:[-+]?[0-9]+\.[0-9]*|\.[0-9]+)(?:[eE][-+][0-9]+)?\Z")
# Plain scalars PyYAML would read as something other than a string: leave them to it.
_SPECIAL = re.compile(
    r"(?i:y|n|yes|no|true|false|on|off|null|~|\.inf|[-+]\.inf|\.nan)\Z"
    r"|[-+]?0[0-9bxo_]|[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+|[0-9]{4}-[0-9]|.*_"
)
_PLAIN_TEXT = re.compile(r"[A-Za-z0-9_.+\-/*() ]+\Z")
# One "key: value" item of a flow mapping whose values are scalars or flat lists.
_MAP_ITEM = re.compile(r"[^,\[\]]+?:\s*(?:\[[^\[\]]*\]|[^,\[\]]*)")


class _NotPlain(Exception):
    """The document leaves the plain subset: use the full parser."""


_SCALARS: dict[str, Any] = {}  # plain scalars repeat a lot in generated files


def _scalar(text: str) -> Any:
    try:
        return _SCALARS[text]
    except KeyError:
        pass
    value = _resolve(text)
    if len(_SCALARS) < 100_000:
        _SCALARS[text] = value
    return value


def _resolve(text: str) -> Any:
    if not text or not _PLAIN_TEXT.match(text) or text != text.strip():
        raise _NotPlain
    if text[0] in "-?:" and (len(text) == 1 or text[1] == " "):  # indicators ("[m1, - m2]"), not text
        raise _NotPlain
    if _INT.match(text):
        if len(text) > 300:
            raise _NotPlain  # far beyond a float: the full reader words the error
        return int(text)
    if _FLOAT.match(text):
        value = float(text)
        if value in (math.inf, -math.inf) or (value == 0 and text.lower().partition("e")[0].strip("+-0.")):
            raise _NotPlain  # out of range: the full reader quotes it as written
        return value
    if _SPECIAL.match(text):
        raise _NotPlain
    return text


def _split_items(body: str) -> list[str]:
    """Split ``a, [b, c], d`` at top-level commas."""
    items, depth, start = [], 0, 0
    for i, c in enumerate(body):
        if c in "[{":
            depth += 1
        elif c in "]}":
            depth -= 1
            if depth < 0:
                raise _NotPlain
        elif c == "," and depth == 0:
            items.append(body[start:i].strip())
            start = i + 1
    if depth:
        raise _NotPlain
    last = body[start:].strip()
    if last:
        items.append(last)
    elif items:
        raise _NotPlain  # a trailing comma
    return items


_FLAT = re.compile(r"[^\[\]{}]*\Z")  # no nested brackets


def _flow(text: str, path: Path_, line: int, lines: dict[Path_, int], depth: int = 0) -> Any:
    if depth > 8:
        raise _NotPlain
    if text.startswith("["):
        return _flow_list(text, path, line, lines, depth)
    if text.startswith("{"):
        return _flow_map(text, path, line, lines, depth)
    if any(c in text for c in "[]{},:#"):
        raise _NotPlain
    return _scalar(text)


def _flow_list(text: str, path: Path_, line: int, lines: dict[Path_, int], depth: int) -> list:
    if not text.endswith("]"):
        raise _NotPlain
    inner = text[1:-1]
    if _FLAT.match(inner):  # the common case: a list of scalars
        items = [item.strip() for item in inner.split(",")] if inner.strip() else []
        if any(not item for item in items):
            raise _NotPlain
    else:
        items = _split_items(inner)
    return [_flow(item, (*path, i), line, lines, depth + 1) for i, item in enumerate(items)]


def _flow_map(text: str, path: Path_, line: int, lines: dict[Path_, int], depth: int) -> dict:
    if not text.endswith("}"):
        raise _NotPlain
    out: dict[str, Any] = {}
    inner = text[1:-1]
    if "{" in inner or "[[" in inner.replace(" ", ""):
        items = _split_items(inner)
    else:
        items = [m.group(0).strip() for m in _MAP_ITEM.finditer(inner)]
        if ",".join(items).replace(" ", "") != inner.replace(" ", "").rstrip(","):
            items = _split_items(inner)
    for item in items:
        key, sep, value = item.partition(":")
        if value[:1] != " ":  # "k:100" is one scalar for PyYAML (not k: 100), "c:[1]" an error
            raise _NotPlain
        key, value = key.strip(), value.strip()
        if not sep or not _KEY.match(key) or key in out or not value:
            raise _NotPlain
        out[key] = _flow(value, (*path, key), line, lines, depth + 1)
    return out


class _NoLines(dict):
    """A line map that keeps nothing (the lines are found again only if an error needs one)."""

    def __setitem__(self, key: Path_, value: int) -> None:
        pass

    def setdefault(self, key: Path_, default: int | None = None) -> int | None:
        return default


def parse_plain(text: str, lines: bool = True) -> tuple[Any, dict[Path_, int]] | None:
    """Data and line map of a plain-subset document, or None when it is not one.

    The line map holds the line of every block key; what a one-line flow value
    contains has that line too, found by ``Document.line``'s longest-prefix lookup.
    ``lines=False`` keeps no map (an empty one is returned): a 100,000-mass file then needs
    some 5 bytes of memory fewer per input byte, and the map is rebuilt only for an error.
    """
    try:
        return _parse(text, {} if lines else _NoLines())
    except (_NotPlain, ValueError, OverflowError):  # the full reader is the authority
        return None


# The two line shapes of long generated files, matched whole (one regex call per line):
# "name: scalar" and "name: {key: [a, b], key: scalar}".
_TOKEN = r"[A-Za-z0-9_.+\-/*()]+"
_NAME = r"[A-Za-z0-9_][A-Za-z0-9_.\-]*"
_SCALAR_LINE = re.compile(rf"({_NAME}): +({_TOKEN}(?: {_TOKEN})*)")
# (A ':' is read as a value indicator here only when a space follows it: "k:100" is the one scalar
# 'k:100' for PyYAML and libyaml refuses "c:[1]", so the patterns ask for ": +".)
_PAIR_LINE = re.compile(rf"({_NAME}): +\{{ *({_NAME}) *: +\[ *({_TOKEN}) *, *({_TOKEN}) *\] *, *"
                        rf"({_NAME}) *: +({_TOKEN}) *\}}")
_BLOCK_ITEM_OR_MARKER = re.compile(r"^(?:[ ]*-(?:[ ]|$)|---|\.\.\.)", re.M)


# Characters the full reader refuses or treats as line breaks (even inside comments).
_CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\u2028\u2029\ufeff\ufffe\uffff\ud800-\udfff]")


def _maybe_not_plain(text: str) -> bool:
    """Whether any line might leave the plain subset (fast scans; comments are not excluded)."""
    return (any(c in text for c in "'\"&*!|>%@`\t?") or "<<" in text
            or _BLOCK_ITEM_OR_MARKER.search(text) is not None)


def _parse(text: str, lines: dict[Path_, int]) -> tuple[Any, dict[Path_, int]]:
    if _CONTROL.search(text) or "\t" in text:
        raise _NotPlain  # the full reader says which character, on which line (tabs: even alone)
    reader = _Block(lines, has_comments="#" in text)
    if not reader.has_comments and _maybe_not_plain(text):
        raise _NotPlain
    reader.check_each_line = reader.has_comments and _maybe_not_plain(text)
    for number, raw in enumerate(text.splitlines(), start=1):
        reader.line(number, raw)
    return reader.finish()


class _Block:
    """The block structure of a plain document, one line at a time."""

    def __init__(self, lines: dict[Path_, int], has_comments: bool) -> None:
        self.lines = lines
        self.root: dict[str, Any] = {}
        self.stack: list[tuple[int, dict[str, Any], Path_]] = [(-1, self.root, ())]  # (indent, mapping, path)
        self.pending: tuple[int, dict[str, Any], str, Path_, int] | None = None  # a "key:" awaiting children
        self.first_line: int | None = None
        self.has_comments = has_comments
        self.check_each_line = False

    def _content(self, raw: str) -> str:
        if self.has_comments:
            hash_at = raw.find("#")
            if hash_at >= 0:
                if hash_at and raw[hash_at - 1] != " ":
                    raise _NotPlain
                raw = raw[:hash_at]
        return raw.rstrip() if raw[-1:] in (" ", "\t") or self.has_comments else raw

    def _open(self, indent: int) -> None:
        """A pending "key:" gets the block that starts at ``indent``, or null."""
        assert self.pending is not None  # called when a "key:" is pending
        p_indent, p_map, p_key, p_path, p_line = self.pending
        self.pending = None
        if indent > p_indent:
            if len(self.stack) > _MAX_DEPTH:
                raise _NotPlain  # the full parser refuses it with the line
            child: dict[str, Any] = {}
            p_map[p_key] = child
            self.lines.setdefault(p_path, p_line)
            self.stack.append((indent, child, p_path))
        else:
            p_map[p_key] = None

    def line(self, number: int, raw: str) -> None:
        content = self._content(raw)
        if not content:
            return
        if self.check_each_line and _NOT_PLAIN.search(content):
            raise _NotPlain
        body = content.lstrip(" ")
        indent = len(content) - len(body)
        if self.first_line is None:
            self.first_line = number
            if indent:
                raise _NotPlain
        if self.pending is not None:
            self._open(indent)
        stack = self.stack
        while indent < stack[-1][0]:
            stack.pop()
        level, mapping, path = stack[-1]
        if indent != level:
            if len(stack) == 1 and level == -1 and indent == 0:
                stack[-1] = (0, mapping, path)
            else:
                raise _NotPlain
        self._entry(body, number, indent, mapping, path)

    def _entry(self, body: str, number: int, indent: int, mapping: dict[str, Any], path: Path_) -> None:
        lines = self.lines
        m = _SCALAR_LINE.fullmatch(body)
        if m:
            key = m.group(1)
            if key in mapping:
                raise _NotPlain  # the full parser reports duplicate keys with both lines
            where = (*path, key)  # a local: mypy reads lines[(*a, b)] as 3.11's lines[*a, b]
            lines[where] = number
            mapping[key] = _scalar(m.group(2))
            return
        m = _PAIR_LINE.fullmatch(body)
        if m:
            key, list_key, a, b, value_key, value = m.groups()
            if key in mapping or list_key == value_key:
                raise _NotPlain
            where = (*path, key)
            lines[where] = number  # the flow contents share the key's line
            mapping[key] = {list_key: [_scalar(a), _scalar(b)], value_key: _scalar(value)}
            return
        key, sep, value = body.partition(":")
        if not sep or not _KEY.match(key) or (value and not value.startswith(" ")) or key in mapping:
            raise _NotPlain
        value = value.strip()
        key_path = (*path, key)
        lines[key_path] = number
        if not value:
            self.pending = (indent, mapping, key, key_path, number)
            mapping[key] = None
            return
        mapping[key] = _flow(value, key_path, number, lines)

    def finish(self) -> tuple[Any, dict[Path_, int]]:
        if self.pending is not None:
            self.pending[1][self.pending[2]] = None
        if self.first_line is None:
            raise _NotPlain  # empty: the full parser says so
        self.lines[()] = self.first_line
        return self.root, self.lines
