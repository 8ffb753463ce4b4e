"""Output files: atomic replacement and a fast streaming CSV writer.

A file named with ``-o`` is written to a temporary file beside it and renamed
into place only when complete, so an error, a full disk or Ctrl-C never
leaves a truncated CSV (an existing file is left as it was).

Numbers are formatted by orjson (Rust, the Ryu algorithm): the shortest text
that reads back as the same float64, about 8× faster than ``numpy.savetxt``.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import IO

import numpy as np

__all__ = ["check_output_path", "open_output", "format_rows", "write_csv"]


def check_output_path(path: str | None, inputs: Sequence[str | None] = ()) -> str | None:
    """Why ``path`` cannot be written (a message), or None when it is fine."""
    if path is None or path == "-":
        return None
    target = Path(path)
    if target.is_dir():
        return f"'{path}' is a directory"
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        return f"directory '{parent}' does not exist"
    if not os.access(parent, os.W_OK):
        return f"directory '{parent}' is not writable"
    for source in inputs:
        if source and source != "-" and Path(source).exists() and target.exists():
            if os.path.samefile(source, target):
                return f"'{path}' is the input file; refusing to overwrite it"
    return None


def _mode_for(target: Path) -> int:
    if target.exists():
        return target.stat().st_mode & 0o7777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


@contextmanager
def open_output(path: str | None) -> Iterator[IO[bytes]]:
    """A binary stream to ``path`` (atomic), or stdout for None or ``"-"``."""
    if path is None or path == "-":
        sys.stdout.flush()
        yield sys.stdout.buffer
        sys.stdout.buffer.flush()
        return
    target = Path(path)
    fd, tmp = tempfile.mkstemp(dir=target.parent if str(target.parent) else ".",
                               prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as stream:
            yield stream
        os.chmod(tmp, _mode_for(target))
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def format_rows(block: np.ndarray) -> bytes:
    """CSV lines of a 2-D float array, each value the shortest round-trip text.

    Parameters
    ----------
    block : ndarray, shape (rows, cols)
        Finite float64 values.
    """
    import orjson

    if block.shape[0] == 0:
        return b""
    text = orjson.dumps(np.ascontiguousarray(block, dtype=np.float64),
                        option=orjson.OPT_SERIALIZE_NUMPY)
    # b"[[a,b],[c,d]]" → b"a,b\nc,d\n"
    return text[2:-2].replace(b"],[", b"\n") + b"\n"


def write_csv(stream: IO[bytes], header: Sequence[str], blocks: Iterable[np.ndarray],
              progress: Callable[[int], object] | None = None) -> int:
    """Write a header and float blocks (each shape (rows, len(header))); returns rows written.

    ``progress``, if given, is called with the number of rows of each block.
    """
    stream.write((",".join(header) + "\n").encode("utf-8"))
    total = 0
    for block in blocks:
        stream.write(format_rows(block))
        total += block.shape[0]
        if progress is not None:
            progress(block.shape[0])
    return total
