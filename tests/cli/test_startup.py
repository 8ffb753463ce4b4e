"""Start-up: what a plain ``vib modes`` imports.

Shell loops call vib hundreds of times, so its start-up is a feature (benchmarks/startup.py: the
goal is ``vib modes --format csv`` within 1.25 × ``python -c "import numpy"``).  Each run below is
a fresh interpreter without ``site`` (an editable install's path hook imports pathlib and urllib
there, which a user's install does not), with the package and its dependencies on the path; an
import hook records, for each module the run must not import, the chain of modules importing it.
"""

from __future__ import annotations

import ast
import os
import site
import subprocess
import sys
from pathlib import Path

import pytest

import vibcli

_ROOT = Path(vibcli.__file__).resolve().parent.parent
_EXAMPLES = Path(__file__).resolve().parent.parent.parent / "examples"

#: What start-up must not pay for: PyYAML (a plain file is read by the fast reader), rich (only
#: the table), scipy, and the stdlib modules urllib, json (orjson imports it: only JSON output) and
#: decimal (only as the standard library's fractions imports it: the model's exact arithmetic).
_HEAVY = ("yaml", "rich", "scipy", "sympy", "pint", "matplotlib", "urllib", "json", "decimal")

_PROBE = r"""
import sys

watched = set(sys.argv[1].split(","))
seen = {}


class Watch:
    '''Records, for the first import of a watched module, the modules importing it (innermost first).'''

    def find_spec(self, name, path=None, target=None):
        if name in watched and name not in seen:
            chain, frame = [], sys._getframe(1)
            while frame is not None:
                module = frame.f_globals.get("__name__", "?")
                if not module.startswith(("importlib", "_frozen_importlib")) and module not in chain[-1:]:
                    chain.append(module)
                frame = frame.f_back
            seen[name] = chain
        return None


sys.meta_path.insert(0, Watch())
sys.argv = ["vib", *sys.argv[2:]]
from vibcli.cli.entry import main

try:
    main()
except SystemExit as e:
    code = None if e.code is None else int(e.code)  # an IntEnum (ExitStatus) has no literal repr
with open(RECORD, "w") as f:
    f.write(repr({"code": code, "seen": seen}))
"""


def _imports(tmp_path: Path, *args: str, watched: tuple[str, ...] = _HEAVY) -> dict[str, list[str]]:
    """Run ``vib ARGS`` in a fresh interpreter; {watched module: importers} of what it imported."""
    record = tmp_path / "record.txt"
    probe = _PROBE.replace("RECORD", repr(str(record)))
    paths = [str(_ROOT), *site.getsitepackages(), site.getusersitepackages()]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(paths)}
    proc = subprocess.run([sys.executable, "-S", "-c", probe, ",".join(watched), *args],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
    assert proc.returncode == 0, proc.stderr
    result = ast.literal_eval(record.read_text())
    assert result["code"] in (0, None) and proc.stdout, proc.stderr
    return result["seen"]


def _unwanted(seen: dict[str, list[str]], allowed: set[str]) -> dict[str, list[str]]:
    return {name: chain for name, chain in seen.items()
            if name not in allowed and not (name == "decimal" and chain[:1] == ["fractions"])}


@pytest.mark.parametrize(("args", "allowed"), [
    (["modes", "--format", "csv"], set()),
    (["modes"], {"rich"}),
    (["modes", "--format", "json"], {"json"}),
    (["modes", str(_EXAMPLES / "two_dof.yaml"), "--format", "csv"], set()),
    (["modes", str(_EXAMPLES / "three_mass_fixed_fixed.yaml")], {"rich"}),
], ids=["csv", "table", "json", "file-csv", "file-table"])
def test_a_plain_vib_modes_imports_nothing_heavy(tmp_path, args, allowed):
    """The default system and a file without units, in every format: no PyYAML, scipy, urllib or
    decimal (but the fractions' own), rich only for the table, json only for JSON output (orjson's)."""
    unwanted = _unwanted(_imports(tmp_path, *args), allowed)
    assert unwanted == {}, "imported, innermost importer first: " + "; ".join(
        f"{name} <- {' <- '.join(chain[:6])}" for name, chain in unwanted.items())


#: The model's modules that a network (the default system) does not need: the elements placed in
#: space, the damping kinds given whole (matrix, modal, Rayleigh), the bodies' geometry, the body and
#: structure builders.  Each dataclass costs some 3-4 M instructions to create at import.
_NOT_FOR_A_NETWORK = ("vibcli.model.elements", "vibcli.model.damping", "vibcli.model.geometry",
                      "vibcli.model.dense", "vibcli.model.structure", "vibcli.model.protocols")


@pytest.mark.parametrize("args", [["modes", "--format", "csv"], ["modes"]], ids=["csv", "table"])
def test_the_default_vib_modes_loads_only_the_network_model(tmp_path, args):
    """The default system is a network of point masses and springs: start-up pays for neither the
    rigid bodies and springs at points, nor damping kinds it does not have, nor the bodies' builders."""
    seen = _imports(tmp_path, *args, watched=_NOT_FOR_A_NETWORK)
    assert seen == {}, "imported, innermost importer first: " + "; ".join(
        f"{name} <- {' <- '.join(chain[:6])}" for name, chain in seen.items())


def test_the_probe_sees_an_import(tmp_path):
    """The hook works: a file that needs the full YAML reader (an anchor) imports PyYAML."""
    (tmp_path / "anchored.yaml").write_text("masses: {m1: &m 1, m2: *m}\n"
                                            "springs: {k1: {between: [ground, m1], k: 1}, "
                                            "k2: {between: [m1, m2], k: 1}}\n")
    seen = _imports(tmp_path, "modes", "anchored.yaml", "--format", "csv")
    assert "vibcli.io.compose" in seen["yaml"], seen


def test_a_network_file_loads_neither_the_structure_reader_nor_its_elements(tmp_path):
    """The structure form (nodes, members) is read by io.frames, loaded by name only for a file with
    nodes: a file of masses and springs does not pay for it (some 30 M instructions)."""
    (tmp_path / "two.yaml").write_text("masses: {m1: 1, m2: 1}\nsprings: {k1: {between: [ground, m1], k: 1}, "
                                       "k2: {between: [m1, m2], k: 1}}\n")
    seen = _imports(tmp_path, "modes", "two.yaml", "--format", "csv",
                    watched=("vibcli.io.frames", "vibcli.model.members", "vibcli.model.finite_elements"))
    assert seen == {}, seen
