"""Output files: the CSV writer (non-finite numbers refused; every value once, exactly, in its place)."""

from __future__ import annotations

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vibcli.errors import VibError
from vibcli.output.files import format_rows, write_csv


def test_the_csv_writer_refuses_non_finite_values():
    with pytest.raises(VibError, match="not finite"):
        write_csv(io.BytesIO(), ["a"], [np.array([[1.0], [np.nan]])])


def _reference_rows(block: np.ndarray) -> bytes:
    """The writer's earlier form: the 2-D array through orjson, b"],[" replaced by newlines."""
    import orjson

    text = orjson.dumps(np.ascontiguousarray(block), option=orjson.OPT_SERIALIZE_NUMPY)
    return text[2:-2].replace(b"],[", b"\n") + b"\n"


_finite = st.floats(allow_nan=False, allow_infinity=False)


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 40), st.integers(1, 70), st.data())
def test_format_rows_writes_each_value_once_in_its_row_and_column(rows, cols, data):
    # Both ways of cutting orjson's text into lines (short rows: commas to newlines; rows of 32 or more
    # columns: the rows' slices joined) against the replace of b"],[" and against reading the text back.
    values = data.draw(st.lists(_finite, min_size=rows * cols, max_size=rows * cols))
    block = np.array(values, dtype=float).reshape(rows, cols)
    text = format_rows(block)
    assert text == _reference_rows(block)
    lines = text.decode("ascii").split("\n")
    assert lines[-1] == "" and len(lines) == rows + 1
    back = np.array([[float(v) for v in line.split(",")] for line in lines[:-1]])
    assert back.shape == (rows, cols) and np.array_equal(back, block + 0.0)  # exact, -0.0 == 0.0


def test_format_rows_of_a_strided_block_is_the_block_made_contiguous():
    block = np.arange(60.0).reshape(6, 10) / 7
    assert format_rows(block[::2, 1::3]) == _reference_rows(block[::2, 1::3])
    assert format_rows(np.zeros((0, 3))) == b""


class _FileStream:
    """A real file's stream (it has a descriptor) that records the threads writing to it and fails
    (disk full) from its ``fail_at``-th write on, if given."""

    def __init__(self, path, fail_at: int | None = None) -> None:
        self.file = open(path, "w+b")  # noqa: SIM115 - closed by the test
        self.threads: list[str] = []
        self.fail_at = fail_at

    def fileno(self) -> int:
        return self.file.fileno()

    def write(self, data: bytes) -> int:
        import threading

        self.threads.append(threading.current_thread().name)
        if self.fail_at is not None and len(self.threads) >= self.fail_at:
            raise OSError(28, "No space left on device")
        return self.file.write(data)


def _blocks(count: int = 12):
    rng = np.random.default_rng(7)
    return [rng.standard_normal((900, 40)) * 10.0 ** rng.integers(-30, 30, (900, 40)) for _ in range(count)]


def _writer_threads() -> list:
    import threading

    return [t for t in threading.enumerate() if t.name == "vib-csv-writer"]


def test_a_large_csv_file_is_written_by_a_second_thread_in_order(tmp_path, monkeypatch):
    from vibcli.output import files

    monkeypatch.setattr(files, "_THREADED_AFTER", 100_000)
    header = [f"c{j}" for j in range(40)]
    expected = io.BytesIO()
    assert write_csv(expected, header, _blocks()) == 12 * 900  # no descriptor: all in this thread
    stream = _FileStream(tmp_path / "out.csv")
    seen = []
    assert write_csv(stream, header, _blocks(), progress=seen.append) == 12 * 900
    stream.file.close()
    assert (tmp_path / "out.csv").read_bytes() == expected.getvalue()
    assert seen == [900] * 12
    assert stream.threads[0] == "MainThread" and "vib-csv-writer" in stream.threads
    assert _writer_threads() == []


def test_a_write_that_fails_in_the_writer_thread_fails_write_csv(tmp_path, monkeypatch):
    from vibcli.output import files

    monkeypatch.setattr(files, "_THREADED_AFTER", 100_000)
    stream = _FileStream(tmp_path / "out.csv", fail_at=8)
    with pytest.raises(OSError, match="No space left on device"):
        write_csv(stream, ["a"] * 40, _blocks())
    stream.file.close()
    assert stream.threads[-1] == "vib-csv-writer" and len(stream.threads) == 8  # none after the failure
    assert _writer_threads() == []


def test_a_failure_of_the_rows_stops_the_writer_thread(tmp_path, monkeypatch):
    from vibcli.output import files

    monkeypatch.setattr(files, "_THREADED_AFTER", 100_000)

    def blocks():
        yield from _blocks(6)
        raise VibError("the result is not finite")

    stream = _FileStream(tmp_path / "out.csv")
    with pytest.raises(VibError, match="not finite"):
        write_csv(stream, ["a"] * 40, blocks())
    stream.file.close()
    assert "vib-csv-writer" in stream.threads and _writer_threads() == []
