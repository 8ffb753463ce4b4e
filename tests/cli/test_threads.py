"""The vib process's BLAS threads: one for the time marches of vib response, unless the user chose."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from vibcli.cli.threads import blas_threads

_PROBE = """
import numpy
from vibcli.cli import threads
if {own}:
    threads.own_process()
before = threads.blas_threads()
done = threads.one_blas_thread()
print(before, done, threads.blas_threads())
"""


def _probe(own: bool, **env: str) -> str:
    environment = {k: v for k, v in os.environ.items()
                   if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")}
    environment.update(env)
    return subprocess.run([sys.executable, "-c", _PROBE.format(own=own)], env=environment, check=True,
                          capture_output=True, text=True).stdout.strip()


needs_openblas = pytest.mark.skipif(not sys.platform.startswith("linux") or not blas_threads(),
                                    reason="no OpenBLAS found in this process")


@needs_openblas
def test_the_vib_process_sets_one_blas_thread():
    before, done, after = _probe(True, OPENBLAS_NUM_THREADS="", OMP_NUM_THREADS="").rsplit(" ", 2)
    assert done == "True" and after == "[1]"


@needs_openblas
@pytest.mark.parametrize("name", ["OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"])
def test_a_thread_count_the_user_chose_is_kept(name):
    assert _probe(True, **{name: "2"}) == "[2] False [2]"


@needs_openblas
def test_a_program_calling_vib_in_process_keeps_its_blas_threads():
    assert _probe(False, OPENBLAS_NUM_THREADS="2") == "[2] False [2]"
    before, done, after = _probe(False).rsplit(" ", 2)
    assert done == "False" and before == after
