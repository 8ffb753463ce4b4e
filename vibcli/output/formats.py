"""The one emitter: a Report goes out as a table, CSV or JSON, each format one small class in
:data:`REGISTRY`.

The text is built whole before anything is written (never a partial document), encoded for the
stream (ASCII transliteration where the stream's encoding cannot hold ω, ₀ or ─), and handed to
the command's :class:`~vibcli._output.Outputs` transaction with the report's warnings, which are
printed only when the command succeeds.  rich is imported only in the table branch.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterable
from typing import Any

import numpy as np

from ..errors import VibError
from ..text import encode_for
from .csv_text import format_rows
from .files import Outputs, orjson_module
from .reports import NumericRows, Report

__all__ = ["FORMATS", "REGISTRY", "JsonFormat", "CsvFormat", "TableFormat", "emit", "render",
           "terminal_width"]

_MIN_COLUMNS, _MAX_COLUMNS = 10, 100_000


def terminal_width(is_tty: bool) -> int:
    """Table width: a usable ``COLUMNS`` (an integer 10…100000), else the terminal's, else 200.

    An unusable ``COLUMNS`` (empty, 0, negative, not a number) is ignored.
    """
    text = os.environ.get("COLUMNS", "").strip()
    if text.isdigit() and _MIN_COLUMNS <= int(text) <= _MAX_COLUMNS:
        return int(text)
    if is_tty:
        try:
            return max(_MIN_COLUMNS, os.get_terminal_size(sys.stdout.fileno()).columns)
        except (OSError, ValueError, AttributeError):
            return 80
    return 200


def _stdout_is_tty() -> bool:
    try:
        return sys.stdout is not None and sys.stdout.isatty()
    except (ValueError, OSError):
        return False


class JsonFormat:
    """One JSON document: ``report.data``, indented, finite numbers only (orjson; the json module for
    an exact integer beyond 64 bits)."""

    name = "json"

    def render(self, report: Report, is_tty: bool) -> str:
        if not _all_finite(report.data):  # orjson writes NaN as null: refuse it first
            raise VibError("the result is not finite (NaN or inf): the system is too "
                           "ill-conditioned for double precision")
        orjson = orjson_module()
        try:
            option = orjson.OPT_INDENT_2 | orjson.OPT_SERIALIZE_NUMPY
            return orjson.dumps(report.data, option=option).decode("utf-8") + "\n"
        except TypeError:  # an integer beyond 64 bits (an exact polynomial coefficient): the json module
            import json

            text = json.dumps(report.data, indent=2, ensure_ascii=False, allow_nan=False, default=_plain)
            return text + "\n"


class CsvFormat:
    """``report.header`` and ``report.rows`` (a float block by the fast writer)."""

    name = "csv"

    def render(self, report: Report, is_tty: bool) -> str:
        import csv
        import io

        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(report.header)
        if isinstance(report.rows, NumericRows):
            return buffer.getvalue() + _numeric_csv(report.rows)
        writer.writerows(report.rows)
        return buffer.getvalue()


class TableFormat:
    """The report's rich renderer (rich imported here only), colour only on a terminal."""

    name = "table"

    def render(self, report: Report, is_tty: bool) -> str:
        import io

        from rich.console import Console

        buffer = io.StringIO()
        # markup and emoji off: names from the input are printed as written, never as markup
        console = Console(file=buffer, width=terminal_width(is_tty), force_terminal=is_tty,
                          no_color=not is_tty or "NO_COLOR" in os.environ, markup=False, emoji=False,
                          highlight=False, soft_wrap=False)
        report.render(console)
        return buffer.getvalue()


#: The format registry: name → formatter (``render(report, is_tty) -> str``).  A new format is a
#: class here and its entry; a format only some reports have (``vib derive``'s LaTeX) is in the
#: report's own ``extra``.
REGISTRY = {f.name: f for f in (TableFormat(), CsvFormat(), JsonFormat())}
FORMATS = tuple(REGISTRY)


def render(report: Report, fmt: str, *, is_tty: bool = False) -> str:
    """The report as text in format ``fmt`` (built whole; raises VibError if not finite)."""
    if fmt in report.extra:
        return report.extra[fmt]()
    if fmt not in REGISTRY:  # pragma: no cover - click restricts the choice
        raise ValueError(f"unknown format {fmt!r}")
    return REGISTRY[fmt].render(report, is_tty)


def _plain(value: object) -> object:
    """What the json module writes for a value it does not know: an array as a list, else a float."""
    return value.tolist() if isinstance(value, np.ndarray) else float(value)  # type: ignore[arg-type]


def _all_finite(data: object) -> bool:
    """Whether every float in a JSON-like structure (arrays included) is finite (lists of floats
    checked at C speed)."""
    import math
    from itertools import chain

    stack = [data]
    while stack:
        item = stack.pop()
        if isinstance(item, float):
            if not math.isfinite(item):
                return False
        elif isinstance(item, np.ndarray):
            if item.dtype.kind == "f" and not np.isfinite(item).all():
                return False
        elif isinstance(item, dict):
            stack.extend(item.values())
        elif isinstance(item, (list, tuple)):
            flat: Iterable[Any] = item
            if item and type(item[0]) is list and item[0] and type(item[0][0]) is float:
                flat = chain.from_iterable(item)  # a list of [re, im] pairs or of rows
            elif not (item and type(item[0]) is float):
                stack.extend(item)
                continue
            try:
                if not all(map(math.isfinite, flat)):
                    return False
            except (TypeError, OverflowError):  # not all floats (an exact integer beyond double range)
                stack.extend(item)
    return True


def _numeric_csv(rows: NumericRows) -> str:
    """The rows as CSV text: label cells as written, the float block by the fast writer (orjson,
    the shortest round-trip text; NaN as an empty cell), assembled in bytes from slices of the
    writer's text (one copy, then one decoding: not a str per line split and joined again)."""
    values = np.asarray(rows.values, dtype=float)
    empty = np.isnan(values)
    gaps = np.flatnonzero(empty.any(axis=1)).tolist()  # rare: a rigid mode's period, an ω_d that is none
    body = format_rows(np.where(empty, 0.0, values) if gaps else values)
    if not rows.labels and not gaps:
        return body.decode("ascii")
    ends = np.flatnonzero(np.frombuffer(body, dtype=np.uint8) == 0x0A).tolist()
    starts = [0, *(e + 1 for e in ends[:-1])]
    view = memoryview(body)
    pieces: list = []
    holes = set(gaps)
    for i, (a, b) in enumerate(zip(starts, ends)):
        if rows.labels:
            pieces.append(",".join([*(str(c) for c in rows.labels[i]), ""]).encode("utf-8"))
        if i in holes:  # put the empty cells back
            cells = bytes(view[a:b]).split(b",")
            for j in np.flatnonzero(empty[i]):
                cells[j] = b""
            pieces.append(b",".join(cells) + b"\n")
        else:
            pieces.append(view[a:b + 1])
    return b"".join(pieces).decode("utf-8")


def emit(report: Report, fmt: str, outputs: Outputs) -> None:
    """Render ``report`` and queue it (and its warnings) in the command's output transaction."""
    text = render(report, fmt, is_tty=_stdout_is_tty())
    stream = outputs.stdout()
    encoding = getattr(sys.stdout, "encoding", None) or "utf-8"
    stream.write(encode_for(text, encoding, json=fmt == "json"))
    for warning in report.warnings_in(fmt):
        outputs.warn(warning)
