"""Reading a whole input file of bounded size without allocating the bound.

``fh.read(limit + 1)`` allocates ``limit + 1`` bytes whatever the file's size (64 MiB for a table
of three rows); :func:`read_at_most` asks the file system for a regular file's size and reads
exactly that, and reads a stream (stdin, a FIFO) in chunks.
"""

from __future__ import annotations

import os
import stat
from typing import BinaryIO

__all__ = ["read_at_most"]

_CHUNK = 1 << 20


def read_at_most(fh: BinaryIO, limit: int) -> bytes | bytearray | None:
    """The bytes of ``fh`` to its end, or None when there are more than ``limit`` (a regular file's
    size is looked up first: a file over the limit is not read at all)."""
    try:
        info = os.fstat(fh.fileno())
    except (OSError, AttributeError, ValueError):  # no file descriptor (an in-memory stream)
        info = None
    if info is not None and stat.S_ISREG(info.st_mode):
        if info.st_size > limit:
            return None
        raw = fh.read(info.st_size + 1)  # one byte more: a file that grew since is noticed
        if len(raw) <= info.st_size:
            return raw
        buf = bytearray(raw)  # it grew: read on, in chunks
    else:
        buf = bytearray()
    while len(buf) <= limit:
        chunk = fh.read(min(_CHUNK, limit + 1 - len(buf)))
        if not chunk:
            return buf
        buf += chunk
    return None
