"""Safe YAML reading with line numbers, duplicate-key and size checks.

Plain files (what generated files are) are read by the fast reader (:mod:`vibcli.io.fast_yaml`);
anything else by the full reader: libyaml's C parser (PyYAML's pure-Python one without it) gives
the events and :mod:`vibcli.io.compose` turns them straight into plain Python data and a line map,
so that every value's line is known, duplicate keys are errors (PyYAML keeps the last silently),
alias expansion ("billion laughs") is measured, not built, and nesting is refused at
``_MAX_DEPTH`` levels with its line (iteratively: libyaml's own composer recurses in C and crashes
the interpreter on some 50,000 nested brackets).  Memory: at most some 35 bytes per input byte for
the full reader (7 for its worst shape before this composer, one long flow list, which took 290
with PyYAML's composer; benchmarks/yaml_readers.py).
"""

from __future__ import annotations

import os
import re
import sys
import unicodedata
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ..errors import InputError
from ..text import one_line, shown
from .bounded import read_at_most
from .compose import MAX_ALIAS_NODES, MAX_DEPTH, TooDeep, compose, pyyaml
from .fast_yaml import parse_plain

if TYPE_CHECKING:
    import yaml

__all__ = ["MAX_BYTES", "MAX_FULL_BYTES", "MAX_ALIAS_NODES", "Document", "read_text", "parse_yaml", "shown",
           "one_line"]

#: Largest input accepted, in bytes (the plain subset, read by the fast reader: ~25 bytes of memory
#: per input byte for the whole command) ...
MAX_BYTES = 64 * 1024 * 1024
#: ... and largest input that needs the full reader (at most ~35 bytes of memory per byte, ~0.7 s of
#: CPU per MiB on a loaded two-core machine: 8 MiB is some 0.3 GB and 6 s).
MAX_FULL_BYTES = 8 * 1024 * 1024
_MAX_DEPTH = MAX_DEPTH

Path_ = tuple[Any, ...]


@dataclass(frozen=True)
class Document:
    """Parsed YAML: ``data`` plus the 1-based line of every key path.

    ``lines`` may be None with the ``text`` kept instead: the fast reader's line map is then
    rebuilt on the first :meth:`line` call (an error message), not held for every file.
    """

    source: str
    data: Any
    lines: dict[Path_, int] | None
    text: str | None = field(default=None, repr=False)

    def line(self, path: Path_) -> int | None:
        """Line of ``path`` or of its longest known prefix."""
        lines = self.lines
        if lines is None:
            parsed = parse_plain(self.text or "")
            lines = parsed[1] if parsed is not None else {}
            object.__setattr__(self, "lines", lines)
        for k in range(len(path), -1, -1):
            if path[:k] in lines:
                return lines[path[:k]]
        return None


def read_text(path: str) -> tuple[str, str]:
    """Read a UTF-8 file (``"-"``: stdin).  Returns ``(text, display_name)``.

    Refused: a directory, a missing or unreadable file, more than ``MAX_BYTES``,
    UTF-16 (by its byte-order mark), NUL bytes (binary), invalid UTF-8.
    """
    if path == "-":
        name = "<stdin>"
        if sys.stdin is None:
            raise InputError(f"{name}: standard input is closed")
        try:
            raw = read_at_most(sys.stdin.buffer, MAX_BYTES)
        except OSError as e:
            raise InputError(f"{name}: cannot read: {e.strerror or e}") from None
    else:
        name = one_line(path)
        target = path or "."  # as pathlib read it: "" is the current directory
        if os.path.isdir(target):
            raise InputError(f"{name}: is a directory, not a YAML file")
        try:
            with open(target, "rb") as fh:
                raw = read_at_most(fh, MAX_BYTES)
        except FileNotFoundError:
            raise InputError(f"{name}: no such file") from None
        except OSError as e:
            raise InputError(f"{name}: cannot read: {e.strerror or e}") from None
    if raw is None:
        raise InputError(f"{name}: larger than {MAX_BYTES // 2**20} MiB; not read")
    if raw.startswith((b"\xff\xfe\x00\x00", b"\x00\x00\xfe\xff")):
        raise InputError(f"{name}: UTF-32 text; save the file as UTF-8")
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise InputError(f"{name}: UTF-16 text; save the file as UTF-8")
    if b"\x00" in raw:
        raise InputError(f"{name}: binary file (contains NUL bytes), not YAML text")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = raw[: e.start].count(b"\n") + 1
        raise InputError(f"{name}:{line}: not UTF-8 text (byte 0x{raw[e.start]:02x})") from None
    return text, name


_KEY_LINE = re.compile(r"( *)([A-Za-z0-9_][^:#'\"\[\]{},]*?)(:)(.*)")


def _layout_problem(text: str, last: int) -> tuple[int, str] | None:
    """(line, what is wrong) of the first block-layout mistake on lines 1…``last``, or None.

    PyYAML reports a missing space after ':' or a wrong indentation where the parser gives up,
    often the next line, in its own words; this scan of plain ``key: value`` lines names the
    line at fault.  Anything but such lines (quotes, flow, lists) ends the scan: no guess.
    """
    levels = [0]
    opener = False  # the previous key line ended with ':' and may open a block
    previous = ""
    for number, raw in enumerate(text.splitlines()[:last], start=1):
        body = "" if raw.lstrip().startswith("#") else raw.split(" #", 1)[0].rstrip()
        if not body.strip():
            continue
        m = _KEY_LINE.fullmatch(body)
        if m is None:
            return None
        indent, key, value = len(m.group(1)), m.group(2), m.group(4)
        spaces = f"{indent} space{'s' if indent != 1 else ''}"
        if value and not value.startswith(" "):
            return number, (f"missing space after ':' in '{shown(key + ':' + value, 40)}' "
                            f"(write '{shown(key)}: {shown(value.strip(), 30)}')")
        if indent > levels[-1] and not opener:
            return number, (f"'{shown(key)}' is indented {spaces}, more than '{shown(previous)}' on the line "
                            f"before ({levels[-1]}): the keys of one mapping line up")
        if indent > levels[-1]:
            levels.append(indent)
        elif indent < levels[-1]:
            open_levels = list(levels)
            while levels and indent < levels[-1]:
                levels.pop()
            if not levels or indent != levels[-1]:
                shown_levels = " or ".join(str(v) for v in open_levels)
                return number, (f"'{shown(key)}' is indented {spaces}, which matches no enclosing level "
                                f"({shown_levels}): the keys of one mapping line up")
        opener = not value.strip()
        previous = key
    return None


def _syntax_error(e: yaml.MarkedYAMLError, text: str, source: str) -> InputError:
    """One line for a YAML syntax error: the line at fault, in plain words where it can."""
    mark = e.problem_mark or e.context_mark
    what = e.problem or e.context or "syntax error"
    rows = text.splitlines()
    if "maximum nesting depth" in what and mark is not None:  # libyaml ≥ 0.2.5's own limit
        return InputError(f"{source}:{mark.line + 1}: nested deeper than {_MAX_DEPTH} levels")
    if mark is not None and mark.line < len(rows) and "\t" in rows[mark.line][: mark.column + 1]:
        return InputError(f"{source}:{mark.line + 1}: YAML syntax error: tab character; YAML indents with "
                          f"spaces (column {mark.column + 1})")
    if mark is not None:
        problem = _layout_problem(text, mark.line + 1)
        if problem is not None:
            return InputError(f"{source}:{problem[0]}: YAML syntax error: {problem[1]}")
    notes = [f"column {mark.column + 1}"] if mark is not None else []
    context = e.context or ""
    if what.startswith("but found another document"):
        what = "several YAML documents ('---'); give one system per file"
    elif context.startswith("found duplicate anchor") and e.context_mark is not None:
        anchor = context.partition(";")[0].removeprefix("found duplicate anchor").strip()
        what = f"duplicate anchor {anchor}".rstrip()
        notes.append(f"first at line {e.context_mark.line + 1}")
    elif context and e.context_mark is not None and mark is not None and e.context_mark.line != mark.line:
        notes.append(f"{context} at line {e.context_mark.line + 1}")  # e.g. an unclosed quote or '{'
    line = f":{mark.line + 1}" if mark is not None else ""
    tail = f" ({'; '.join(notes)})" if notes else ""
    return InputError(f"{source}{line}: YAML syntax error: {shown(what, 200)}{tail}")


def parse_yaml(text: str, source: str, fast: bool = True) -> Document:
    """Parse one YAML document safely.

    Raises
    ------
    InputError
        Syntax errors (with the line), several documents, duplicate keys or
        anchors, control characters, values their tag cannot read
        (``!!float abc``, ``2024-13-45``), alias bombs, excessive nesting.

    ``fast``: try the plain-subset reader of ``_fastyaml`` first (same result,
    several times faster on long generated files).
    """
    plain = parse_plain(text, lines=False) if fast else None  # the fast reader; None: not plain
    if plain is not None:
        return Document(source, plain[0], None, text)
    if len(text) > MAX_FULL_BYTES:
        raise InputError(f"{source}: larger than {MAX_FULL_BYTES // 2**20} MiB and outside the plain YAML "
                         "subset (quotes, anchors, tags, lists with '-', multi-line flow, ...) that the fast "
                         f"reader takes up to {MAX_BYTES // 2**20} MiB; not read")
    yaml = pyyaml().yaml  # only outside the plain subset: a plain file never imports PyYAML
    try:
        composed = compose(text, source)
    except TooDeep as e:
        raise InputError(f"{source}:{e.mark.line + 1}: nested deeper than {_MAX_DEPTH} levels") from None
    except yaml.reader.ReaderError as e:
        if not isinstance(e.character, int):
            raise InputError(f"{source}: YAML error: {shown(e.reason, 200)}") from None
        at = text.find(chr(e.character))
        where = f"{source}:{text[:at].count(chr(10)) + 1}" if at >= 0 else source
        what = "control character" if unicodedata.category(chr(e.character)) == "Cc" else "character"
        raise InputError(f"{where}: {what} U+{e.character:04X} is not allowed in YAML text") from None
    except yaml.MarkedYAMLError as e:
        raise _syntax_error(e, text, source) from None
    except yaml.YAMLError as e:
        raise InputError(f"{source}: YAML error: {shown(str(e).splitlines()[0], 200)}") from None
    except RecursionError:
        raise InputError(f"{source}: nested too deeply") from None
    if composed is None:
        return Document(source, None, {})
    return Document(source, *composed)
