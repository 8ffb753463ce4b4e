"""The catalogue of broken continuous-member files: each file in tests/bad_inputs/continuous through
``vib continuous``: the exit code, nothing on stdout, one ``Error: FILE:LINE: key: …`` line naming
what is wrong, and the file's bytes as they were (a wrong unit, an unknown end kind, an attachment
an end cannot carry, a missing property, …)."""

from __future__ import annotations

from pathlib import Path

import pytest

BAD = Path(__file__).resolve().parents[1] / "bad_inputs" / "continuous"
MANIFEST = BAD / "CATALOGUE.tsv"


def _rows() -> list[tuple[str, int, str]]:
    rows = []
    for line in MANIFEST.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            name, code, fragment = line.split("\t")
            rows.append((name, int(code), fragment))
    return rows


ROWS = _rows()


def test_the_catalogue_lists_every_file():
    assert sorted(name for name, _, _ in ROWS) == sorted(p.name for p in BAD.glob("*.yaml"))
    for _, code, fragment in ROWS:
        assert code in (1, 2) and len(fragment) >= 15


@pytest.mark.parametrize("name, code, fragment", ROWS, ids=[row[0] for row in ROWS])
def test_bad_continuous_file(vib, assert_one_line_error, name, code, fragment):
    path = BAD / name
    before = path.read_bytes()
    result = vib("continuous", str(path))
    assert_one_line_error(result, code, f"{path}{fragment}")
    assert path.read_bytes() == before
