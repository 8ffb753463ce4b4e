"""FRF files read back: a long path named whole in an error; UFF FRFs (type 58, function 4) written by
pyuff read back and fitted, and the UFF files vib refuses."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from vibcli.errors import InputError
from vibcli.io.frf_files import read_frf, read_uff_frf


def test_an_error_names_a_long_path_whole(tmp_path):
    folder = tmp_path / ("a_folder_with_a_rather_long_name_" * 3)
    folder.mkdir()
    path = folder / "measured_frf.csv"
    path.write_text("f_hz,re_a,im_a\n1,0.5,x\n")
    with pytest.raises(InputError) as e:
        read_frf(str(path))
    assert str(path) in str(e.value) and "measured_frf.csv:2" in str(e.value)


def _frf_set(name, f, h, ord_type=6):
    return {"type": 58, "binary": 0, "func_type": 4, "rsp_node": 1, "rsp_dir": 3, "ref_dir": 3, "ref_node": 1,
            "data": np.asarray(h), "x": np.asarray(f, dtype=float), "id1": name, "rsp_ent_name": name,
            "ref_ent_name": "ref", "abscissa_spacing": 1, "abscissa_spec_data_type": 18,
            "ordinate_spec_data_type": 12, "orddenom_spec_data_type": 13, "ord_data_type": ord_type}


def receptance(f_hz, modes):
    """Σ A/(ωₙ² − ω² + 2iζωₙω) of (f_n Hz, ζ, A) modes at f_hz."""
    w = 2 * np.pi * np.asarray(f_hz)
    return sum(a / ((2 * np.pi * fn) ** 2 - w**2 + 2j * z * (2 * np.pi * fn) * w) for fn, z, a in modes)


def test_a_uff_frf_written_by_pyuff_is_read_back_and_fitted(tmp_path, run):
    pyuff = pytest.importorskip("pyuff")
    f = 1.0 + 0.025 * np.arange(761)  # 1 … 20 Hz: a step ASCII 58's 8 digits hold exactly
    modes = [(5.0, 0.02, 1.0), (12.0, 0.01, -0.5)]
    h1, h2 = receptance(f, modes), receptance(f, [(5.0, 0.02, 0.6), (12.0, 0.01, 0.8)])
    path = tmp_path / "test.uff"
    pyuff.UFF(str(path)).write_sets([_frf_set("tip", f, h1), _frf_set("mid", f, h2)], mode="overwrite")
    frf = read_uff_frf(str(path))
    assert frf.channels == ("tip", "mid") and frf.coherence is None
    np.testing.assert_allclose(frf.f_hz, f, rtol=1e-12)
    np.testing.assert_allclose(frf.frf, np.column_stack([h1, h2]), rtol=1e-10)  # ASCII 58: 13 digits
    r = run("fit", str(path), "--method", "lscf", "--order", "10", "--format", "json")
    assert r.exit_code == 0, r.stderr
    found = sorted(m["f_hz"] for m in json.loads(r.stdout)["modes"])
    np.testing.assert_allclose(found, [5.0, 12.0], rtol=1e-6)


def test_a_uff_file_of_no_or_mismatched_frfs_is_one_line(tmp_path):
    pyuff = pytest.importorskip("pyuff")
    f = np.linspace(1.0, 2.0, 8)
    cases = {"real.uff": ([_frf_set("h", f, np.ones(8), ord_type=4)], "FRF 1 (h): real values"),
             "apart.uff": ([_frf_set("a", f, np.ones(8) + 0j), _frf_set("b", f + 0.1, np.ones(8) + 0j)],
                           "FRF 2 (b): its frequencies are not the first FRF's")}
    for name, (sets, fragment) in cases.items():
        pyuff.UFF(str(tmp_path / name)).write_sets(sets, mode="overwrite")
        with pytest.raises(InputError, match=re.escape(fragment)):
            read_uff_frf(str(tmp_path / name))
    (tmp_path / "junk.uff").write_text("    -1\n    58\nnot a data set\n")
    with pytest.raises(InputError, match="junk.uff: "):
        read_uff_frf(str(tmp_path / "junk.uff"))
