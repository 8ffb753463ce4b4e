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
