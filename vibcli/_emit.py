"""The one emitter: a Report goes out as a table, CSV or JSON.

rich is imported only in the table branch; warnings always go to stderr.
"""

from __future__ import annotations

import os
import sys
from typing import IO

from ._errors import VibError
from ._report import Report

__all__ = ["FORMATS", "emit"]

FORMATS = ("table", "csv", "json")


def _console(stream: IO[str]):
    from rich.console import Console

    is_tty = stream.isatty()
    # Not a terminal: plain text (no colour codes), wide enough not to wrap tables.
    return Console(file=stream, width=None if is_tty else int(os.environ.get("COLUMNS", 200)),
                   no_color=not is_tty or "NO_COLOR" in os.environ,
                   force_terminal=False if not is_tty else None, highlight=False, soft_wrap=False)


def emit(report: Report, fmt: str, stream: IO[str] | None = None) -> None:
    """Write ``report`` to ``stream`` (default stdout) in format ``fmt``."""
    out = sys.stdout if stream is None else stream
    for warning in report.warnings:
        print(f"Warning: {warning}", file=sys.stderr)
    if fmt == "json":
        import json

        try:  # built whole before anything is written: never a partial document
            text = json.dumps(report.data, indent=2, ensure_ascii=False, allow_nan=False)
        except ValueError:
            raise VibError("the result is not finite (NaN or inf): the system is too "
                           "ill-conditioned for double precision") from None
        out.write(text + "\n")
    elif fmt == "csv":
        import csv

        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(report.header)
        writer.writerows(report.rows)
    elif fmt == "table":
        report.render(_console(out))
    else:  # pragma: no cover - click restricts the choice
        raise ValueError(f"unknown format {fmt!r}")
