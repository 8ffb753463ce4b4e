"""The catalogue of broken inputs: every file in tests/bad_inputs through every subcommand.

``tests/bad_inputs/CATALOGUE.tsv`` lists each file with the exit code and a fragment of the one-line
message the user should get.  Each entry runs through ``vib modes``, ``vib response``,
``vib spectrum``, ``vib frf``, ``vib check``, ``vib static``, ``vib estimate`` and ``vib derive``
(the subcommands that read a system), which must all exit with that code, print nothing on stdout
and exactly one line on stderr: ``Error: `` + the file name + the fragment, no traceback; and leave
the file's bytes as they were (and the load tables' in ``tables/``, which the ``table_*.yaml``
files name).

A case whose fix lies outside the loader goes into ``XFAIL`` (file, subcommand) with the reason, so
the suite stays green until it is fixed (``strict``: a fix that makes it pass is noticed).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from vibcli.io.safe_yaml import MAX_BYTES

BAD = Path(__file__).resolve().parents[1] / "bad_inputs"
MANIFEST = BAD / "CATALOGUE.tsv"
#: The load tables the catalogue's table_*.yaml files name (CSV, not system files themselves).
TABLES = BAD / "tables"
#: Broken files of vib continuous, not system files: their own catalogue (test_continuous_bad_inputs.py).
CONTINUOUS = BAD / "continuous"
SUBCOMMANDS = ("modes", "response", "spectrum", "frf", "check", "static", "estimate", "derive")

#: (file, subcommand) -> reason, for cases whose fix lies outside vibcli/io.
XFAIL: dict[tuple[str, str], str] = {}


def read_manifest() -> list[tuple[str, int, str]]:
    """The catalogue's rows: (file, exit code, message fragment); '#' lines and the header skipped."""
    rows = []
    for number, line in enumerate(MANIFEST.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.startswith("#") or line.startswith("file\t"):
            continue
        fields = line.split("\t")
        assert len(fields) == 3, f"CATALOGUE.tsv:{number}: expected 3 tab-separated fields, got {fields}"
        rows.append((fields[0], int(fields[1]), fields[2]))
    return rows


def snapshot(path: Path) -> dict[str, bytes]:
    """The bytes of a file, or of every file in a directory (the is_a_directory.yaml case)."""
    if path.is_dir():
        return {p.name: p.read_bytes() for p in sorted(path.iterdir())}
    return {path.name: path.read_bytes()}


ROWS = read_manifest()


def test_catalogue_lists_every_file_and_only_files_that_exist():
    names = [name for name, _, _ in ROWS]
    assert len(names) == len(set(names)), "a file is listed twice"
    on_disk = {p.name for p in BAD.iterdir() if p not in (MANIFEST, TABLES, CONTINUOUS)}
    assert set(names) == on_disk, (f"not listed: {sorted(on_disk - set(names))}; "
                                   f"listed but missing: {sorted(set(names) - on_disk)}")
    for path in BAD.iterdir():  # git keeps no empty directory: a directory holds only its .gitkeep
        if path.is_dir() and path not in (TABLES, CONTINUOUS):
            assert [p.name for p in path.iterdir()] == [".gitkeep"], path
    assert len(names) >= 45


def test_every_fragment_is_specific():
    for name, code, fragment in ROWS:
        assert code in (1, 2), name
        assert len(fragment) >= 15 and fragment == fragment.strip(), (name, fragment)


@pytest.mark.parametrize("subcommand", SUBCOMMANDS)
@pytest.mark.parametrize("name, code, fragment", ROWS, ids=[row[0] for row in ROWS])
def test_bad_input(assert_one_line_error, vib, request, name, code, fragment, subcommand):
    if (name, subcommand) in XFAIL:
        request.applymarker(pytest.mark.xfail(reason=XFAIL[name, subcommand], strict=True))
    path = BAD / name
    before = snapshot(path), snapshot(TABLES)
    result = vib(subcommand, str(path))
    assert_one_line_error(result, code, fragment, str(path))
    assert (snapshot(path), snapshot(TABLES)) == before, "the input (or a table) was modified"


@pytest.fixture(scope="module")
def huge_file(tmp_path_factory) -> Path:
    """A file one byte over the 64 MiB limit: YAML comments after a valid system."""
    path = tmp_path_factory.mktemp("huge") / "huge.yaml"
    head = b"masses: {m1: 1}\nsprings: {k1: {between: [ground, m1], k: 1}}\n"
    line = b"#" * 1023 + b"\n"
    with path.open("wb") as fh:
        fh.write(head)
        size = len(head)
        while size + len(line) <= MAX_BYTES:
            fh.write(line)
            size += len(line)
        fh.write(b"#" * (MAX_BYTES + 1 - size))
    assert path.stat().st_size == MAX_BYTES + 1 > 64 * 2**20
    return path


@pytest.mark.parametrize("subcommand", SUBCOMMANDS)
def test_file_over_64_mib_is_refused_unread(assert_one_line_error, vib, huge_file, subcommand):
    size = huge_file.stat().st_size
    result = vib(subcommand, str(huge_file))
    assert_one_line_error(result, 1, ": larger than 64 MiB; not read", str(huge_file))
    assert huge_file.stat().st_size == size


PAIR = "springs: {s: {between: [ground, a], k: 1}, t: {between: [a, b], k: 1}}\n"


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_default_grid_that_cannot_be_sampled_is_a_usage_error(assert_one_line_error, vib, tmp_path):
    path = tmp_path / "wide.yaml"
    path.write_text("masses: {a: 1e-150, b: 1e150}\n" + PAIR)
    assert vib("modes", str(path), "--format", "csv").exit_code == 0  # a valid system
    result = vib("spectrum", str(path))
    assert_one_line_error(result, 2, "--samples", str(path))


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_response_that_overflows_is_an_error(assert_one_line_error, vib, tmp_path):
    path = tmp_path / "huge_initial.yaml"
    # amplitudes 1.5 times those of x(0) = (1e308, -1e308), ẋ(0) = (1e308, 0), whose largest
    # displacement, 1.73e308, is within double range (that response is computed)
    path.write_text("masses: {a: 1, b: 1}\n" + PAIR
                    + "initial: {displacement: {a: 1.5e308, b: -1.5e308}, velocity: {a: 1.5e308}}\n")
    result = vib("spectrum", str(path))
    assert_one_line_error(result, 1, "initial", str(path))
