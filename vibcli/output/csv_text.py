"""Numbers as CSV text, fast: blocks of floats formatted by orjson (the shortest round-trip text, as
Python's repr) and cut into rows, and :func:`write_csv`, which streams a header and blocks of rows to
a binary stream (past its first 8 MiB a file's text goes through a writer thread)."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable, Sequence
from typing import IO

import numpy as np

from ..errors import VibError
from .files import orjson_module

__all__ = ["format_rows", "float_text", "write_csv"]

#: Values formatted at once by the CSV writer (a piece that stays in the processor's cache).
_FORMAT_VALUES = 2**16
#: Blocks of at most this many values are formatted in Python (the same text): importing orjson, and
#: the json module it imports, takes longer than formatting them (``vib modes --format csv``).
_PYTHON_VALUES = 1024
#: Columns from which format_rows joins the rows' text slice by slice (fewer: commas to newlines).
_LONG_ROW = 32
#: CSV bytes written in the caller's thread before a file's text goes through a writer thread (a small
#: output starts no thread).
_THREADED_AFTER = 2**23


def format_rows(block: np.ndarray) -> bytes:
    """CSV lines of a 2-D float array, each value the shortest round-trip text.

    Parameters
    ----------
    block : ndarray, shape (rows, cols)
        Finite float64 values (a non-finite value is refused: CSV columns are numbers).
    """
    if block.shape[0] == 0:
        return b""
    block = np.ascontiguousarray(block, dtype=np.float64)
    if not np.isfinite(block).all():
        raise VibError("the result is not finite (NaN or inf): it overflows double precision")
    if block.size <= _PYTHON_VALUES:
        return "".join(",".join(map(float_text, row)) + "\n" for row in block.tolist()).encode("ascii")
    orjson = orjson_module()
    cols = block.shape[1]
    if cols >= _LONG_ROW:  # b"[[a,b],[c,d]]": each row's text up to its "]" (no other "]" but the last)
        text = orjson.dumps(block, option=orjson.OPT_SERIALIZE_NUMPY)
        ends = _row_ends(text, cols)
        starts = [2, *(e + 3 for e in ends[:-1])]
        view = memoryview(text)
        return b"\n".join([*(view[a:b] for a, b in zip(starts, ends)), b""])  # (b"": the last newline)
    # b"[a,b,c,d]": every cols-th "," a newline, the "]" the last one.  (Cutting "],[" with bytes.replace
    # scans a 3-byte pattern at ~0.6 GB/s, slower than orjson formats the numbers: 2.5 ms per 1.5 MB,
    # against 0.4 ms (long rows) and 1.2 ms (short ones) here.)
    text = orjson.dumps(block.reshape(-1), option=orjson.OPT_SERIALIZE_NUMPY)
    out = np.frombuffer(text, dtype=np.uint8)[1:].copy()
    out[-1] = 0x0A
    out[np.flatnonzero(out == 0x2C)[cols - 1::cols]] = 0x0A
    return out.tobytes()


def _row_ends(text: bytes, cols: int) -> list[int]:
    """Where each row's "]" is in orjson's text of a 2-D array, b"[[a,b],[c,d]]", of ``cols`` columns.

    Each by ``bytes.find`` (memchr) from the shortest a row's text can be (cols digits, cols − 1
    commas) past the row's start: 2.5x faster than comparing every byte with numpy and its nonzero.
    """
    ends = []
    find, last, shortest = text.find, len(text) - 1, 2 * cols - 1
    at = find(b"]", 2 + shortest - 1)
    while 0 <= at < last:  # (the last "]" closes the array)
        ends.append(at)
        at = find(b"]", at + 3 + shortest - 1)
    return ends


def float_text(value: float) -> str:
    """The shortest text that reads back as the finite float ``value``, written as orjson writes it
    (the CSV writer's format): ``repr``'s digits, with ``1e-7`` for ``1e-07`` and ``0.00001`` for
    ``1e-05`` (orjson writes exponents from 10⁻⁵ to 10¹⁵ as decimals, ``repr`` from 10⁻⁴)."""
    text = repr(value)
    mantissa, e, exponent = text.partition("e")
    if not e:
        return text
    power = int(exponent)
    if power == -5:
        sign = "-" if mantissa[0] == "-" else ""
        return f"{sign}0.0000{mantissa.lstrip('-').replace('.', '')}"
    return f"{mantissa}e{'+' if power > 0 else '-'}{abs(power)}"


def write_csv(stream: IO[bytes], header: Sequence[str], blocks: Iterable[np.ndarray],
              progress: Callable[[int], object] | None = None) -> int:
    """Write a header and float blocks (each shape (rows, len(header))); returns rows written.

    ``progress``, if given, is called with the number of rows of each block.  Past the first
    ``_THREADED_AFTER`` bytes, a file's (a stream with a descriptor) text is written by a second
    thread (:class:`_Writer`), while this one computes and formats the next rows.
    """
    stream.write((",".join(header) + "\n").encode("utf-8"))
    total = written = 0
    rows = max(1, _FORMAT_VALUES // max(len(header), 1))
    writer: _Writer | None = None
    try:
        for block in blocks:
            for start in range(0, block.shape[0], rows):  # in pieces that stay in cache: 2.5x faster
                text = format_rows(block[start:start + rows])
                if writer is not None:
                    writer.write(text)
                    continue
                stream.write(text)
                written += len(text)
                if written > _THREADED_AFTER and _has_descriptor(stream):
                    writer = _Writer(stream)
            total += block.shape[0]
            if progress is not None:
                progress(block.shape[0])
    except BaseException:
        if writer is not None:
            writer.close(abort=True)
        raise
    if writer is not None:
        writer.close()
    return total


def _has_descriptor(stream: IO[bytes]) -> bool:
    try:
        stream.fileno()
    except (AttributeError, OSError, ValueError):  # io.UnsupportedOperation is both
        return False
    return True


class _Writer:
    """``stream.write`` of each piece in a second thread, in order, at most ``depth`` pieces waiting.

    A file's write releases the GIL while the kernel copies the piece (some 0.5 s of a 390 MB CSV):
    the thread that formats the next piece meanwhile keeps the other core busy.  An error of a write
    is raised by the next :meth:`write` or by :meth:`close`; the pieces after it are dropped.
    """

    def __init__(self, stream: IO[bytes], depth: int = 4) -> None:
        import queue

        self._stream = stream
        self._queue: queue.Queue = queue.Queue(maxsize=depth)
        self._error: BaseException | None = None
        self._abort = False
        self._thread = threading.Thread(target=self._run, name="vib-csv-writer", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while True:
            data = self._queue.get()
            if data is None:
                return
            if self._error is None and not self._abort:
                try:
                    self._stream.write(data)
                except BaseException as error:  # raised in the caller's thread
                    self._error = error

    def _raise(self) -> None:
        if self._error is not None:
            error, self._error = self._error, None
            self._abort = True
            self._finish()
            raise error

    def write(self, data: bytes) -> None:
        self._raise()
        self._queue.put(data)

    def _finish(self) -> None:
        if self._thread.is_alive():
            self._queue.put(None)  # the thread drains the queue, so this never blocks for long
            self._thread.join()

    def close(self, abort: bool = False) -> None:
        """Wait for the pieces written (``abort``: drop those not yet written); raise a write's error
        (unless ``abort``)."""
        if abort:
            self._abort = True
            self._finish()
            return
        self._finish()
        self._raise()
