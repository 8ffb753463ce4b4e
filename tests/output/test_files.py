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
