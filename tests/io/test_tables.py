"""Force and record tables: splitting a table's text into its header and rows, by the shortcut for a
plain table (nothing to strip or skip) and by the line-by-line reading, agree on any text."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vibcli.io import tables
from vibcli.io.schema import SchemaError


def _line_by_line(text: str):
    """The reading of every line: stripped, blank and '#' lines skipped (and counted after the header)."""
    lines, skips, header = [], [], None
    for number, raw in enumerate(text.splitlines(), 1):
        body = raw.strip()
        if not body or body.startswith("#"):
            if header is not None:
                skips.append(len(lines))
            continue
        if header is None:
            header = (body, number)
            continue
        lines.append(body)
    return header, lines, skips


_pieces = st.sampled_from(["t,F", "0,1.5", "0.1,-2e-3", "", " ", "# note", "\t3,4 ", "\r", "\u2028", "\x85",
                           "1,2", "\xa05,6", "7,8\u3000"])


@settings(max_examples=400, deadline=None)
@given(st.lists(_pieces, max_size=12), st.sampled_from(["\n", "\r\n", "\n\n"]), st.booleans())
def test_a_table_splits_into_the_same_header_and_rows_either_way(pieces, newline, final):
    text = newline.join(pieces) + (newline if final else "")
    assert tables.split_lines(text, "t.csv", ("f",)) == _line_by_line(text)


def test_a_plain_table_beyond_the_row_limit_is_refused(monkeypatch):
    monkeypatch.setattr(tables, "MAX_TABLE_ROWS", 3)
    assert tables.split_lines("t,F\n0,1\n1,2\n2,3\n", "t.csv", ("f",))[1] == ["0,1", "1,2", "2,3"]
    with pytest.raises(SchemaError, match="more than 3 rows"):
        tables.split_lines("t,F\n0,1\n1,2\n2,3\n3,4\n", "t.csv", ("f",))
    with pytest.raises(SchemaError, match="more than 3 rows"):
        tables.split_lines("# x\nt,F\n0,1\n1,2\n2,3\n3,4\n", "t.csv", ("f",))
