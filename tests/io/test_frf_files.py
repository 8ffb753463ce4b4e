"""FRF files read back: a long path is named whole in an error, so that its file name shows."""

from __future__ import annotations

import pytest

from vibcli.errors import InputError
from vibcli.io.frf_files import read_frf


def test_an_error_names_a_long_path_whole(tmp_path):
    folder = tmp_path / ("a_folder_with_a_rather_long_name_" * 3)
    folder.mkdir()
    path = folder / "measured_frf.csv"
    path.write_text("f_hz,re_a,im_a\n1,0.5,x\n")
    with pytest.raises(InputError) as e:
        read_frf(str(path))
    assert str(path) in str(e.value) and "measured_frf.csv:2" in str(e.value)
