"""Safe YAML reading with line numbers, duplicate-key and size checks.

The document is *composed* into nodes by PyYAML (libyaml's C parser when
available) and converted to plain Python data here, so that every value's
line is known, duplicate keys are errors (PyYAML keeps the last silently),
and alias expansion ("billion laughs") is measured before anything is built.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from ._errors import InputError

__all__ = ["MAX_BYTES", "MAX_ALIAS_NODES", "Document", "read_text", "parse_yaml"]

#: Largest input accepted, in bytes.
MAX_BYTES = 64 * 1024 * 1024
#: Most nodes that aliases may add beyond the file's own nodes.
MAX_ALIAS_NODES = 100_000
_MAX_DEPTH = 64

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_constructor = yaml.constructor.SafeConstructor()

Path_ = tuple[Any, ...]


@dataclass(frozen=True)
class Document:
    """Parsed YAML: ``data`` plus the 1-based line of every key path."""

    source: str
    data: Any
    lines: dict[Path_, int]

    def line(self, path: Path_) -> int | None:
        """Line of ``path`` or of its longest known prefix."""
        for k in range(len(path), -1, -1):
            if path[:k] in self.lines:
                return self.lines[path[:k]]
        return None


def read_text(path: str) -> tuple[str, str]:
    """Read a UTF-8 file (``"-"``: stdin).  Returns ``(text, display_name)``."""
    if path == "-":
        raw = sys.stdin.buffer.read(MAX_BYTES + 1)
        name = "<stdin>"
    else:
        p = Path(path)
        name = path
        if p.is_dir():
            raise InputError(f"{name}: is a directory, not a YAML file")
        try:
            with p.open("rb") as fh:
                raw = fh.read(MAX_BYTES + 1)
        except FileNotFoundError:
            raise InputError(f"{name}: no such file") from None
        except OSError as e:
            raise InputError(f"{name}: cannot read: {e.strerror or e}") from None
    if len(raw) > MAX_BYTES:
        raise InputError(f"{name}: larger than {MAX_BYTES // 2**20} MiB; not read")
    if b"\x00" in raw:
        raise InputError(f"{name}: binary file (contains NUL bytes), not YAML text")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = raw[: e.start].count(b"\n") + 1
        raise InputError(f"{name}:{line}: not UTF-8 text (byte 0x{raw[e.start]:02x})") from None
    return text, name


def _count(node: yaml.Node, memo: dict[int, int], active: set[int], depth: int, source: str) -> int:
    key = id(node)
    if key in memo:
        return memo[key]
    if key in active:
        raise InputError(f"{source}:{node.start_mark.line + 1}: recursive alias")
    if depth > _MAX_DEPTH:
        raise InputError(f"{source}:{node.start_mark.line + 1}: nested deeper than {_MAX_DEPTH} levels")
    active.add(key)
    total = 1
    if isinstance(node, yaml.SequenceNode):
        total += sum(_count(c, memo, active, depth + 1, source) for c in node.value)
    elif isinstance(node, yaml.MappingNode):
        total += sum(
            _count(k, memo, active, depth + 1, source) + _count(v, memo, active, depth + 1, source)
            for k, v in node.value
        )
    active.discard(key)
    memo[key] = total
    return total


def _build(node: yaml.Node, path: Path_, lines: dict[Path_, int], source: str) -> Any:
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.ScalarNode):
        try:
            return _constructor.construct_object(node, deep=True)
        except yaml.YAMLError as e:
            raise InputError(f"{source}:{node.start_mark.line + 1}: {e.problem or e}") from None
    if isinstance(node, yaml.SequenceNode):
        return [_build(c, (*path, i), lines, source) for i, c in enumerate(node.value)]
    out: dict[Any, Any] = {}
    first: dict[Any, int] = {}
    for knode, vnode in node.value:
        line = knode.start_mark.line + 1
        if not isinstance(knode, yaml.ScalarNode):
            raise InputError(f"{source}:{line}: a key must be a plain name, not a list or mapping")
        if knode.tag == "tag:yaml.org,2002:merge":
            raise InputError(f"{source}:{line}: merge keys ('<<') are not supported")
        key = _build(knode, (*path, "<key>"), {}, source)
        if not isinstance(key, str):
            key = str(key)
        if key in out:
            where = ".".join(str(p) for p in (*path, key))
            raise InputError(f"{source}:{line}: duplicate key '{where}' (first at line {first[key]})")
        first[key] = line
        lines[(*path, key)] = line
        out[key] = _build(vnode, (*path, key), lines, source)
    return out


def parse_yaml(text: str, source: str) -> Document:
    """Parse one YAML document safely.

    Raises
    ------
    InputError
        Syntax errors (with the line), several documents, duplicate keys,
        alias bombs, excessive nesting.
    """
    try:
        root = yaml.compose(text, Loader=_Loader)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = f":{mark.line + 1}" if mark is not None else ""
        what = e.problem or e.context or "syntax error"
        if mark is not None and mark.line < len(text.splitlines()):
            row = text.splitlines()[mark.line]
            if "\t" in row[: mark.column + 1]:
                what = "tab character; YAML indents with spaces"
        if what.startswith("but found another document"):
            what = "several YAML documents ('---'); give one system per file"
        col = f" (column {mark.column + 1})" if mark is not None else ""
        raise InputError(f"{source}{line}: YAML syntax error: {what}{col}") from None
    except yaml.YAMLError as e:
        raise InputError(f"{source}: YAML error: {str(e).splitlines()[0]}") from None
    except RecursionError:
        raise InputError(f"{source}: nested too deeply") from None
    if root is None:
        return Document(source, None, {})
    memo: dict[int, int] = {}
    expanded = _count(root, memo, set(), 0, source)
    if expanded > len(memo) + MAX_ALIAS_NODES:
        raise InputError(
            f"{source}: aliases expand to {expanded:,} nodes (limit {len(memo) + MAX_ALIAS_NODES:,});"
            " refusing an alias bomb"
        )
    lines: dict[Path_, int] = {}
    data = _build(root, (), lines, source)
    return Document(source, data, lines)
