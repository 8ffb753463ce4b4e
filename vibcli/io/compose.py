"""The full YAML reader's composer: the parser's events straight to plain Python data and a line map.

PyYAML's own composer builds a node for every value (with two marks each: some 300 bytes) and its
constructor then keeps every node it has seen; on a long flow list ``[1,1,1,…]`` that made 290
bytes of memory per byte of input.  This composer keeps no node: each event becomes its value at
once (plain scalars that repeat are resolved once), nesting is a stack of open collections
(iterative: refused at ``MAX_DEPTH`` levels with its line), and the line map holds a key path
only where its line differs from that of its longest recorded prefix (what
:meth:`vibcli.io.safe_yaml.Document.line` looks up), so a one-line list costs one entry.

Aliases share their anchor's value (no copy): their expanded size is counted (``MAX_ALIAS_NODES``
beyond the file's own nodes, "billion laughs"), as is their expanded depth; a path inside an
alias has the line of the alias.  Errors, in the order the previous composer raised them: YAML
syntax (the parser, and the composer's duplicate anchor, undefined alias, several documents,
as :class:`yaml.MarkedYAMLError`), nesting, then a recursive alias, an alias bomb, and the first
value error (a value its tag cannot read, a duplicate key, a key that is a list or a mapping, a
merge key), as :class:`~vibcli.errors.InputError` naming the line.
"""

from __future__ import annotations

import math
from functools import cache
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any, Protocol

from ..errors import InputError
from ..text import shown

if TYPE_CHECKING:
    import yaml

    class _Event(Protocol):
        """An event as the parser gives it: always marked (PyYAML's stubs allow no mark)."""

        anchor: str | None
        start_mark: yaml.Mark
        end_mark: yaml.Mark

    class _Scalar(_Event, Protocol):
        tag: str | None
        implicit: tuple[bool, bool]
        value: str
        style: str | None

    class _Alias(_Event, Protocol):
        anchor: str

__all__ = ["compose", "MAX_DEPTH", "MAX_ALIAS_NODES", "TooDeep"]

#: Most nesting levels below the top (a deeper value is refused with its line).
MAX_DEPTH = 64
#: Most nodes that aliases may add beyond the file's own nodes.
MAX_ALIAS_NODES = 100_000

Path_ = tuple[Any, ...]
_STR = "tag:yaml.org,2002:str"
_MERGE = "tag:yaml.org,2002:merge"
#: (tag, text) → value of scalars already read (immutable values only: str, int, float, bool, None,
#: dates, bytes), bounded.
_VALUES: dict[tuple[str, str], Any] = {}
_TAGS: dict[tuple[str, tuple[bool, bool]], str] = {}
_CACHE_MAX = 100_000
_CACHED_LENGTH = 64  # longer texts are read each time (the caches never hold much of a file)


class TooDeep(Exception):
    """Nesting deeper than :data:`MAX_DEPTH`; carries the mark of the value at fault."""

    def __init__(self, mark: yaml.Mark) -> None:
        super().__init__(mark)
        self.mark = mark


@cache
def pyyaml() -> SimpleNamespace:
    """PyYAML's parts this composer uses, imported on first use: a plain file (the fast reader's,
    :mod:`vibcli.io.fast_yaml`) never pays PyYAML's import (some 20 ms of every start-up).

    ``Events``: the parser of a text (libyaml's C parser; PyYAML's pure-Python one without it);
    ``constructor``/``resolver``: PyYAML's safe ones, for scalar values and implicit tags.
    """
    import yaml
    import yaml.events as ev

    if hasattr(yaml, "CSafeLoader"):

        class Events(yaml.cyaml.CParser):  # type: ignore[name-defined]  # the stubs do not re-export it
            """libyaml's C parser: the events."""

    else:  # pragma: no cover - PyYAML without libyaml

        class Events(yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser):  # type: ignore[no-redef]
            """PyYAML's pure-Python parser: the events."""

            def __init__(self, stream: str) -> None:
                yaml.reader.Reader.__init__(self, stream)
                yaml.scanner.Scanner.__init__(self)
                yaml.parser.Parser.__init__(self)

    return SimpleNamespace(
        yaml=yaml, Events=Events, constructor=yaml.constructor.SafeConstructor(),
        resolver=yaml.resolver.Resolver(), ComposerError=yaml.composer.ComposerError,
        ScalarNode=yaml.ScalarNode, YAMLError=yaml.YAMLError, Alias=ev.AliasEvent,
        DocumentEnd=ev.DocumentEndEvent, MappingEnd=ev.MappingEndEvent, MappingStart=ev.MappingStartEvent,
        Scalar=ev.ScalarEvent, SequenceEnd=ev.SequenceEndEvent, SequenceStart=ev.SequenceStartEvent,
        StreamEnd=ev.StreamEndEvent, StreamStart=ev.StreamStartEvent)


def _dotted(path: Path_) -> str:
    return ".".join(shown(p) for p in path)


def _tag(event: _Scalar) -> str:
    tag = event.tag
    if tag is not None and tag != "!":
        return tag
    key = (event.value, event.implicit)
    try:
        return _TAGS[key]
    except KeyError:
        y = pyyaml()
        tag = y.resolver.resolve(y.ScalarNode, event.value, event.implicit)
        if len(_TAGS) < _CACHE_MAX and len(event.value) <= _CACHED_LENGTH:
            _TAGS[key] = tag
        return tag


def scalar(event: _Scalar, tag: str, path: Path_, source: str) -> Any:
    """The Python value of a scalar; a value its tag cannot read is an InputError at its line."""
    if tag == _STR:
        return event.value
    key = (tag, event.value)
    try:
        return _VALUES[key]
    except KeyError:
        pass
    where = f"{source}:{event.start_mark.line + 1}:" + (f" {_dotted(path)}:" if path else "")
    kind = tag.rpartition(":")[2] if tag.startswith("tag:yaml.org,2002:") else tag
    y = pyyaml()
    constructor = y.constructor
    node = y.ScalarNode(tag, event.value, event.start_mark, event.end_mark, style=event.style)
    try:
        value = constructor.construct_object(node, deep=True)
    except y.YAMLError as e:
        raise InputError(f"{where} {shown(e.problem or e, 200)}") from None
    except Exception:  # noqa: BLE001 - any failure of a constructor is a bad value, not a crash
        # PyYAML's constructors raise ValueError, TypeError, KeyError, AttributeError, OverflowError
        # or IndexError on e.g. "!!float abc", "2001-13-45", "0b_", "!!int ''", "!!int '-'" or an
        # integer of more than 4,300 digits (Python's limit).
        digits = event.value.lstrip("+-").replace("_", "")
        if kind == "int" and digits.isdigit() and len(digits) > 4300:
            raise InputError(f"{where} an integer of {len(digits):,} digits is too large") from None
        raise InputError(f"{where} '{shown(event.value)}' is not a valid {kind}") from None
    finally:  # the constructor remembers every node it built: forget them
        constructor.constructed_objects.clear()
        constructor.recursive_objects.clear()
        constructor.deep_construct = False
    if isinstance(value, float) and math.isinf(value) and "inf" not in event.value.lower():
        raise InputError(f"{where} {shown(event.value)} is not a finite number")  # 1.0e+400: inf
    if len(_VALUES) < _CACHE_MAX and len(event.value) <= _CACHED_LENGTH and isinstance(
            value, (str, int, float, bool, type(None), bytes)):
        _VALUES[key] = value
    return value


class _Open:
    """An open collection: its value, key path, line (for pruning its children's), what it
    counts (expanded nodes, depth below it), its anchor, and a mapping's pending key; ``is_key``:
    it is a mapping's key (refused, counted only)."""

    __slots__ = ("value", "path", "line", "count", "height", "anchor", "mapping", "key", "key_line",
                 "first", "index", "is_key", "start")

    def __init__(self, value: Any, path: Path_, line: int, anchor: str | None, mapping: bool, is_key: bool,
                 start: int) -> None:
        self.value = value
        self.path = path
        self.line = line
        self.count = 1
        self.height = 0
        self.anchor = anchor
        self.mapping = mapping
        self.key: Any = _NO_KEY
        self.key_line = 0
        self.first: dict[Any, int] = {}
        self.index = 0
        self.is_key = is_key
        self.start = start


_NO_KEY = object()
_MISSING = object()
#: The pending key of a mapping whose key was refused (its value is counted, not stored).
_SKIPPED = object()
_EMPTY = object()


class _Anchor:
    """What an anchor names: its value, expanded size and depth, line, and (a scalar) its text."""

    __slots__ = ("value", "count", "height", "line", "mark", "scalar", "open")

    def __init__(self, line: int, mark: yaml.Mark) -> None:
        self.value: Any = None
        self.count = 1
        self.height = 0
        self.line = line
        self.mark = mark
        self.scalar: str | None = None
        self.open = True


class _Composer:
    def __init__(self, source: str) -> None:
        self.source = source
        self.lines: dict[Path_, int] = {}
        self.stack: list[_Open] = []
        self.anchors: dict[str, _Anchor] = {}
        self.distinct = 0
        self.root: Any = None
        self.root_count = 0
        self.deferred: list[InputError | None] = [None, None]  # [a recursive alias or depth, a value error]

    # -- errors raised once the whole document parsed (the previous composer's order) -----------------

    def _defer(self, error: InputError, which: int = 1) -> None:
        if self.deferred[which] is None:
            self.deferred[which] = error

    def finish(self) -> None:
        if self.deferred[0] is not None:
            raise self.deferred[0]
        limit = self.distinct + MAX_ALIAS_NODES
        if self.root_count > limit:
            raise InputError(f"{self.source}: aliases expand to {self.root_count:,} nodes (limit {limit:,});"
                             " refusing an alias bomb")
        if self.deferred[1] is not None:
            raise self.deferred[1]

    # -- where a node goes ----------------------------------------------------------------------------

    def _enter(self, line: int, own_line: bool, mark: yaml.Mark) -> tuple[Path_, int]:
        """The key path of the value starting at ``line`` and the line its path has (recorded only
        where it differs from its parent's); ``own_line``: a scalar with text, at its own line even
        as a mapping's value (a collection there is at its key's line)."""
        stack = self.stack
        if not stack:
            self.lines[()] = line
            return (), line
        if len(stack) > MAX_DEPTH:
            raise TooDeep(mark)
        top = stack[-1]
        if top.mapping:
            path = (*top.path, top.key)
            final = line if own_line else top.key_line
            if final != top.line:
                self.lines[path] = final
            else:
                self.lines.pop(path, None)
            return path, final
        path = (*top.path, top.index)
        if line != top.line:
            self.lines[path] = line
        return path, line

    def _attach(self, value: Any, count: int, height: int) -> None:
        stack = self.stack
        if not stack:
            self.root, self.root_count = value, count
            return
        top = stack[-1]
        top.count += count
        if height + 1 > top.height:
            top.height = height + 1
        if top.mapping:
            if top.key is not _NO_KEY and self.deferred[1] is None:
                top.value[top.key] = value
            top.key = _NO_KEY
        else:
            top.value.append(value)
            top.index += 1

    def _key(self, top: _Open, text: str | None, value: Any, tag: str, line: int) -> None:
        """A mapping's key (``text``: the scalar as written; None: not a scalar)."""
        source = self.source
        key: Any = _NO_KEY
        if text is None:
            self._defer(InputError(f"{source}:{line}: a key must be a plain name, not a list or mapping"))
        elif tag == _MERGE:
            self._defer(InputError(f"{source}:{line}: merge keys ('<<') are not supported"))
        else:
            key = value if isinstance(value, str) else text  # as written: "null", not "None"
            if key in top.first:
                self._defer(InputError(f"{source}:{line}: duplicate key '{_dotted((*top.path, key))}' "
                                       f"(first at line {top.first[key]})"))
                key = _NO_KEY
            else:
                top.first[key] = line
                if line != top.line:
                    where = (*top.path, key)  # a local: mypy reads lines[(*a, b)] as 3.11's lines[*a, b]
                    self.lines[where] = line
        top.key = key if key is not _NO_KEY else _SKIPPED
        top.key_line = line

    # -- the events ----------------------------------------------------------------------------------

    def run(self, events: Any) -> None:
        y = pyyaml()
        get = events.get_event
        event = get()
        if type(event) is y.StreamStart:
            event = get()
        if type(event) is y.StreamEnd:
            self.root = _EMPTY
            return
        document = event
        self.node(get)
        end = get()
        if type(end) is not y.DocumentEnd:  # pragma: no cover - the parser guarantees it
            raise y.ComposerError(None, None, "expected the end of the document", end.start_mark)
        event = get()
        if type(event) is not y.StreamEnd:
            raise y.ComposerError("expected a single document in the stream", document.start_mark,
                                  "but found another document", event.start_mark)

    def node(self, get: Any) -> None:
        """Compose the nodes of one document: every event up to its root's end."""
        stack = self.stack
        on_scalar, on_start, on_end, on_alias = self._scalar, self._start, self._end, self._alias
        y = pyyaml()
        ScalarEvent, AliasEvent = y.Scalar, y.Alias  # the event classes, local names in the loop
        SequenceStartEvent, MappingStartEvent = y.SequenceStart, y.MappingStart
        SequenceEndEvent, MappingEndEvent = y.SequenceEnd, y.MappingEnd
        while True:
            event = get()
            kind = type(event)
            if kind is ScalarEvent:
                on_scalar(event)
            elif kind is SequenceStartEvent or kind is MappingStartEvent:
                on_start(event, kind is MappingStartEvent)
            elif kind is SequenceEndEvent or kind is MappingEndEvent:
                on_end()
            elif kind is AliasEvent:
                on_alias(event)
            else:  # pragma: no cover - the parser sends nothing else inside a document
                raise y.ComposerError(None, None, f"unexpected {kind.__name__}", event.start_mark)
            if not stack:
                return

    def _scalar(self, event: _Scalar) -> None:
        self.distinct += 1
        text = event.value
        tag = event.tag
        if tag is None or tag == "!":
            tag = _TAGS.get((text, event.implicit)) or _tag(event)
        stack = self.stack
        top = stack[-1] if stack else None
        if event.anchor is None and top is not None and (not top.mapping or top.key is not _NO_KEY):
            self._item(top, event, text, tag)  # the common case: a value in an open collection
            return
        line = event.start_mark.line + 1
        anchor = event.anchor
        if anchor is not None:
            self._anchor(anchor, event, line)
        if top is not None and top.mapping and top.key is _NO_KEY:  # a key
            if len(stack) > MAX_DEPTH:
                raise TooDeep(event.start_mark)
            value = self._value(event, tag, top.path) if tag != _MERGE else None
            self._key(top, text, value, tag, line)
            top.count += 1
        else:
            path, _ = self._enter(line, bool(text or event.style), event.start_mark)
            value = self._value(event, tag, path)
            self._attach(value, 1, 0)
        if anchor is not None:
            self._close_anchor(anchor, value, 1, 0, text)

    def _item(self, top: _Open, event: _Scalar, text: str, tag: str) -> None:
        """A scalar without an anchor in an open sequence, or as a mapping's value (``_enter`` and
        ``_attach`` inline: the loop of long files)."""
        if len(self.stack) > MAX_DEPTH:
            raise TooDeep(event.start_mark)
        line = event.start_mark.line + 1
        value = text if tag == _STR else _VALUES.get((tag, text), _MISSING)
        lines = self.lines
        if top.mapping:
            key = top.key
            path = (*top.path, key)
            if value is _MISSING:
                value = self._value(event, tag, path)
            final = line if (text or event.style) else top.key_line
            if final != top.line:
                lines[path] = final
            else:
                lines.pop(path, None)
            if key is not _SKIPPED and self.deferred[1] is None:
                top.value[key] = value
            top.key = _NO_KEY
        else:
            if value is _MISSING:
                value = self._value(event, tag, (*top.path, top.index))
            if line != top.line:
                where = (*top.path, top.index)
                lines[where] = line
            top.value.append(value)
            top.index += 1
        top.count += 1
        if not top.height:
            top.height = 1

    def _start(self, event: Any, mapping: bool) -> None:
        self.distinct += 1
        line = event.start_mark.line + 1
        anchor = event.anchor
        if anchor is not None:
            self._anchor(anchor, event, line)
        stack = self.stack
        top = stack[-1] if stack else None
        is_key = top is not None and top.mapping and top.key is _NO_KEY
        if is_key:
            assert top is not None  # is_key says so
            if len(stack) > MAX_DEPTH:
                raise TooDeep(event.start_mark)
            path, eff = (*top.path, _SKIPPED), top.line  # refused once it ends: counted only
        else:
            path, eff = self._enter(line, False, event.start_mark)
        stack.append(_Open({} if mapping else [], path, eff, anchor, mapping, is_key, line))

    def _end(self) -> None:
        stack = self.stack
        done = stack.pop()
        if done.anchor is not None:
            self._close_anchor(done.anchor, done.value, done.count, done.height, None)
        if done.is_key:
            top = stack[-1]
            self._key(top, None, None, "", done.start)
            top.count += done.count
        else:
            self._attach(done.value, done.count, done.height)

    def _value(self, event: _Scalar, tag: str, path: Path_) -> Any:
        try:
            return scalar(event, tag, path, self.source)
        except InputError as e:
            self._defer(e)
            return None

    def _anchor(self, anchor: str, event: Any, line: int) -> None:
        if anchor in self.anchors:
            raise pyyaml().ComposerError(f"found duplicate anchor {anchor!r}; first occurrence",
                                         self.anchors[anchor].mark, "second occurrence", event.start_mark)
        self.anchors[anchor] = _Anchor(line, event.start_mark)

    def _close_anchor(self, anchor: str, value: Any, count: int, height: int, text: str | None) -> None:
        a = self.anchors[anchor]
        a.value, a.count, a.height, a.scalar, a.open = value, count, height, text, False

    def _alias(self, event: _Alias) -> None:
        name = event.anchor
        a = self.anchors.get(name)
        if a is None:
            raise pyyaml().ComposerError(None, None, f"found undefined alias {name!r}", event.start_mark)
        line = event.start_mark.line + 1
        if a.open:
            self._defer(InputError(f"{self.source}:{a.line}: recursive alias (a node inside itself)"), 0)
            count, height, value = 1, 0, None
        else:
            count, height, value = a.count, a.height, a.value
        stack = self.stack
        if len(stack) + height > MAX_DEPTH:
            self._defer(InputError(f"{self.source}:{line}: nested deeper than {MAX_DEPTH} levels"), 0)
        top = stack[-1] if stack else None
        if top is not None and top.mapping and top.key is _NO_KEY:
            self._key(top, a.scalar, value, "", line)
            top.count += count
            return
        self._enter(line, False, event.start_mark)
        self._attach(value, count, height)


def compose(text: str, source: str) -> tuple[Any, dict[Path_, int]] | None:
    """(data, line map) of the one YAML document in ``text``, or None when there is none.

    Raises
    ------
    yaml.MarkedYAMLError
        A syntax error, a duplicate anchor, an undefined alias, several documents.
    TooDeep
        More than :data:`MAX_DEPTH` levels.
    InputError
        A recursive alias, an alias bomb, a value its tag cannot read, a duplicate key, a key that
        is a list or a mapping, a merge key.
    """
    composer = _Composer(source)
    events = pyyaml().Events(text)
    try:
        composer.run(events)
    finally:
        events.dispose()
    if composer.root is _EMPTY:
        return None
    composer.finish()
    return composer.root, composer.lines
