"""pint's registry from its disk cache: the same units as built afresh, in the user's cache directory.

A file with units pays for pint's registry: some 0.2 s to parse pint's definitions afresh, 0.02 s
from pint's own cache (``UnitRegistry(cache_folder=...)``).  The oracle of every test here is the
registry built without a cache: each command's output must be the same bytes from a cache just
written, from a cache read, from a damaged cache and where no cache can be written.  Each run is a
fresh process, its ``XDG_CACHE_HOME`` in the test's temporary directory.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pint

from vibcli.io.units import cache_folder

_EXAMPLES = Path(__file__).resolve().parent.parent.parent / "examples"

#: A file with units of every kind the registry converts (mass, stiffness, damping, force, length,
#: angle, frequency, time, torque), so that a wrong definition in a cache would show.
_MANY_UNITS = """\
name: Many units
masses: {m1: 2 slug, m2: 1500 g, m3: 3 lb}
springs:
  k1: {between: [ground, m1], k: 18 kN/m}
  k2: {between: [m1, m2], k: 100 lbf/in}
  k3: {between: [m2, m3], k: 2.5 N/mm}
dampers:
  c1: {between: [ground, m1], c: 10 lbf*s/ft}
forces:
  push: {on: m2, amplitude: 1 kip, frequency: 1500 rpm}
  kick: {on: m3, pulse: {amplitude: 2 ozf, duration: 5 ms}}
initial:
  displacement: {m1: 0.1 in, m2: 2 mm, m3: 0 m}
"""


def _runs(tmp_path: Path, cache_home: Path, *commands: list[str]) -> list[bytes]:
    """stdout of each ``vib`` command with the user's cache directory at ``cache_home``."""
    work = tmp_path / "work"
    work.mkdir(exist_ok=True)
    env = {**os.environ, "XDG_CACHE_HOME": str(cache_home)}
    outputs = []
    for args in commands:
        proc = subprocess.run([sys.executable, "-m", "vibcli", *args], capture_output=True, env=env,
                              cwd=work, timeout=120)
        assert proc.returncode == 0, proc.stderr
        outputs.append(proc.stdout)
    assert list(work.iterdir()) == []  # nothing written where vib runs
    return outputs


def _folder(cache_home: Path) -> Path:
    name = f"pint-{pint.__version__}-{sys.implementation.name}-{'.'.join(map(str, sys.version_info[:3]))}"
    return cache_home / "vibcli" / name


def test_units_are_the_same_from_a_new_cache_a_read_one_and_none(tmp_path):
    """Without a cache (XDG_CACHE_HOME a regular file: nothing can be written), writing the cache,
    then reading it: byte-identical output (every converted value in full precision, and US
    output); the cache is in the user's cache
    directory only, and its files are pint's, keyed by pint's version and the Fraction type."""
    system = tmp_path / "many.yaml"
    system.write_text(_MANY_UNITS)
    not_a_folder = tmp_path / "not-a-folder"
    not_a_folder.write_text("")
    cache_home = tmp_path / "cache"
    commands = (["check", str(system), "--format", "json"],
                ["modes", str(_EXAMPLES / "us_press.yaml"), "--units", "US", "--format", "csv"])
    afresh = _runs(tmp_path, not_a_folder, *commands)
    assert _runs(tmp_path, cache_home, *commands) == afresh  # the first run writes the cache
    assert _runs(tmp_path, cache_home, *commands) == afresh  # the next ones read it
    assert [p.name for p in cache_home.iterdir()] == ["vibcli"]
    assert [p for p in (cache_home / "vibcli").iterdir()] == [_folder(cache_home)]
    headers = [json.loads(p.read_text()) for p in _folder(cache_home).glob("*.json")]
    assert headers and all(h["pint_version"] == pint.__version__ and h["non_int_type"] == "Fraction"
                           for h in headers)
    assert all(p.stat().st_size > 0 for p in _folder(cache_home).glob("*.pickle"))


def test_a_damaged_cache_is_not_read(tmp_path):
    """Cut pickles (a run interrupted while another wrote them; pint writes its files in place) and
    a cache of other files: the definitions are read afresh, the output is the same bytes."""
    system = tmp_path / "many.yaml"
    system.write_text(_MANY_UNITS)
    not_a_folder = tmp_path / "not-a-folder"
    not_a_folder.write_text("")
    command = ["check", str(system), "--format", "json"]
    afresh = _runs(tmp_path, not_a_folder, command)
    cache_home = tmp_path / "cache"
    assert _runs(tmp_path, cache_home, command) == afresh
    for pickle in _folder(cache_home).glob("*.pickle"):
        data = pickle.read_bytes()
        pickle.write_bytes(data[: len(data) // 2])
    assert _runs(tmp_path, cache_home, command) == afresh
    for pickle in _folder(cache_home).glob("*.pickle"):
        pickle.write_bytes(b"")
    assert _runs(tmp_path, cache_home, command) == afresh


def test_the_cache_folder_is_in_the_users_cache_directory_and_names_the_versions(tmp_path, monkeypatch):
    """Under XDG_CACHE_HOME (tests/conftest.py puts it in a temporary directory), one folder per
    pint and Python version: another pint's cache is never this one's."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    folder = cache_folder("0.25.3")
    assert folder is not None and Path(folder).parent == tmp_path / "vibcli"
    assert Path(folder).name.startswith("pint-0.25.3-")
    assert cache_folder("0.24.4") != folder
    assert sys.implementation.name in Path(folder).name
