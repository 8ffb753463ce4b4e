"""Output files: the CSV writer (non-finite numbers refused; every value once, exactly, in its place; a
large file written by a second thread) and the order of a commit."""

from __future__ import annotations

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vibcli.errors import VibError
from vibcli.output.csv_text import format_rows, write_csv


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
    from vibcli.output import csv_text

    monkeypatch.setattr(csv_text, "_THREADED_AFTER", 100_000)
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
    from vibcli.output import csv_text

    monkeypatch.setattr(csv_text, "_THREADED_AFTER", 100_000)
    stream = _FileStream(tmp_path / "out.csv", fail_at=8)
    with pytest.raises(OSError, match="No space left on device"):
        write_csv(stream, ["a"] * 40, _blocks())
    stream.file.close()
    assert stream.threads[-1] == "vib-csv-writer" and len(stream.threads) == 8  # none after the failure
    assert _writer_threads() == []


def test_a_failure_of_the_rows_stops_the_writer_thread(tmp_path, monkeypatch):
    from vibcli.output import csv_text

    monkeypatch.setattr(csv_text, "_THREADED_AFTER", 100_000)

    def blocks():
        yield from _blocks(6)
        raise VibError("the result is not finite")

    stream = _FileStream(tmp_path / "out.csv")
    with pytest.raises(VibError, match="not finite"):
        write_csv(stream, ["a"] * 40, blocks())
    stream.file.close()
    assert "vib-csv-writer" in stream.threads and _writer_threads() == []


def test_a_failing_device_leaves_the_other_files_notes_and_warnings_unwritten(tmp_path, capsys):
    """The commit writes what can fail first: /dev/full fails before the regular file is renamed
    into place, and nothing is printed; the error names the output as it was given."""
    import os

    from vibcli.output.files import Outputs

    if not os.path.exists("/dev/full"):
        pytest.skip("needs /dev/full (Linux)")
    out = Outputs()
    out.file(str(tmp_path / "table.csv")).write(b"a\n")
    out.file("/dev/full").write(b"b\n")
    out.note("wrote table.csv")
    out.warn("a warning")
    with pytest.raises(OSError) as error:
        out.commit()
    assert error.value.filename == "/dev/full" and error.value.strerror == "No space left on device"
    assert list(tmp_path.iterdir()) == []
    assert capsys.readouterr() == ("", "")


def test_notes_and_warnings_come_after_the_files(tmp_path, capsys):
    from vibcli.output.files import Outputs

    out = Outputs()
    out.file(str(tmp_path / "table.csv")).write(b"a\n")
    out.note("wrote table.csv")
    out.warn("a warning")
    out.commit()
    assert (tmp_path / "table.csv").read_bytes() == b"a\n"
    assert capsys.readouterr() == ("wrote table.csv\n", "Warning: a warning\n")


def _orjson_rows(block: np.ndarray) -> bytes:
    """The CSV lines orjson writes for a block (the writer's format above its Python size)."""
    import orjson

    text = orjson.dumps(np.ascontiguousarray(block, dtype=np.float64), option=orjson.OPT_SERIALIZE_NUMPY)
    return text[2:-2].replace(b"],[", b"\n") + b"\n"


def _special_floats() -> np.ndarray:
    """Every decimal exponent of double range with short and 17-digit mantissas, both signs, and the
    extremes (zero, the smallest subnormal and normal, the largest double)."""
    values = [float(f"{m}e{x}") for m in ("1", "2.5", "9.999999999999999", "1.2345678901234567")
              for x in range(-324, 309)]
    values += [0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 1e-5, 1e-4, 1e15, 1e16]
    values = np.array(values)
    values = values[np.isfinite(values)]
    return np.concatenate([values, -values])


def test_the_python_float_text_is_orjsons_and_reads_back():
    """The Python formatter (blocks of up to 1024 values, so that start-up skips orjson's import)
    writes exactly orjson's text, which reads back as the same double: random bit patterns (every
    finite double is as likely as its pattern), values at every decimal exponent, and the decimal
    and exponent boundaries (orjson writes 10⁻⁵ as 0.00001, repr as 1e-05)."""
    import orjson

    from vibcli.output.csv_text import float_text

    bits = np.random.default_rng(20261223).integers(0, 2**64, 200_000, dtype=np.uint64, endpoint=False)
    random = bits.view(np.float64)
    values = np.concatenate([random[np.isfinite(random)], _special_floats()])
    expected = orjson.dumps(values, option=orjson.OPT_SERIALIZE_NUMPY)[1:-1].decode().split(",")
    texts = [float_text(v) for v in values.tolist()]
    mismatched = [(v, t, e) for v, t, e in zip(values.tolist(), texts, expected) if t != e]
    assert mismatched == []
    assert all(float(t) == v for v, t in zip(values.tolist(), texts))
    assert [float_text(v) for v in (1e-05, -1.5e-05, 1e-06, 1e-4, 1e16, 1e15)] == [
        "0.00001", "-0.000015", "1e-6", "0.0001", "1e+16", "1000000000000000.0"]


def test_small_and_large_blocks_are_written_alike():
    """A block at the Python writer's limit and one just above it (orjson) give the bytes orjson
    gives, so a CSV does not depend on its size."""
    from vibcli.output.csv_text import format_rows

    values = _special_floats()
    for rows, cols in ((1, 7), (2, 7), (128, 8), (129, 8), (1000, 3)):
        block = np.resize(values, (rows, cols))
        assert format_rows(block) == _orjson_rows(block)
    assert format_rows(np.empty((0, 3))) == b""
