"""Output files: the CSV writer (no non-finite numbers in numeric CSV) and the order of a commit."""

from __future__ import annotations

import io

import numpy as np
import pytest

from vibcli.errors import VibError
from vibcli.output.files import write_csv


def test_the_csv_writer_refuses_non_finite_values():
    with pytest.raises(VibError, match="not finite"):
        write_csv(io.BytesIO(), ["a"], [np.array([[1.0], [np.nan]])])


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

    from vibcli.output.files import float_text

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
    from vibcli.output.files import format_rows

    values = _special_floats()
    for rows, cols in ((1, 7), (2, 7), (128, 8), (129, 8), (1000, 3)):
        block = np.resize(values, (rows, cols))
        assert format_rows(block) == _orjson_rows(block)
    assert format_rows(np.empty((0, 3))) == b""
