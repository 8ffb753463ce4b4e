"""Quoting user text in one-line messages."""

from __future__ import annotations

from typing import Any

__all__ = ["one_line", "shown"]

#: Longest user text quoted in a message (the rest is elided).
_SHOWN = 60


def one_line(text: str) -> str:
    r"""``text`` with line breaks and other control or invisible characters escaped.

    Messages quote names and values from the input: a key ``"a\nb"`` must not
    split a message over two lines (nor a ``\r`` move the cursor).
    """
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in text)


def shown(value: Any, limit: int = _SHOWN) -> str:
    """``value`` as text for a message: one line, at most ``limit`` characters."""
    text = one_line(str(value))
    if len(text) > limit:
        text = f"{text[:limit]}… ({len(text):,} characters)"
    return text
