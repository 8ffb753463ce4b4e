"""The BLAS threads of the command line's long time marches.

A march of ``vib response`` calls one matrix product per block of samples between the pure-Python
and numpy work of the block (the drive, the formatting of the CSV).  A threaded OpenBLAS wakes its
other threads for each product and lets them spin, waiting for the next one, long after it: on two
cores they take the processor from the thread that formats the output.  A 10⁵ × 200 response ran in
1.6–2.1 s of user time with one BLAS thread, 2.7–3.6 s with two (and more wall time).  Only the
``vib`` process does this (the console script calls :func:`own_process`; a program that calls the
command in-process, as the tests do, keeps its BLAS as it is), and not when the user chose a thread
count (``OPENBLAS_NUM_THREADS``, ``OMP_NUM_THREADS``).  One thread's products may differ from two
threads' in the last bit (as they do between machines of different core counts).
"""

from __future__ import annotations

import os
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from collections.abc import Callable

#: The runtime setters and getters of the OpenBLAS builds numpy ships or links (the scipy-openblas
#: wheels' prefixed, 64-bit-integer names first).
_NAMES = (("scipy_openblas_set_num_threads64_", "scipy_openblas_get_num_threads64_"),
          ("scipy_openblas_set_num_threads", "scipy_openblas_get_num_threads"),
          ("openblas_set_num_threads64_", "openblas_get_num_threads64_"),
          ("openblas_set_num_threads", "openblas_get_num_threads"))
_USER_SETTINGS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")
#: Whether this process is the ``vib`` console script's (set by :func:`own_process`).
_STATE = {"own": False}


def own_process() -> None:
    """Mark this process as the ``vib`` program's: :func:`one_blas_thread` may then set its BLAS."""
    _STATE["own"] = True


def _openblas_functions() -> list[tuple[Callable[[int], object], Callable[[], int]]]:
    """(set, get) of every OpenBLAS library this process has loaded (Linux: found in /proc/self/maps)."""
    if not sys.platform.startswith("linux"):
        return []
    try:
        with open("/proc/self/maps") as fh:
            paths = sorted({fields[5] for fields in (line.split(None, 5) for line in fh)
                            if len(fields) == 6 and "openblas" in fields[5].lower()})
    except OSError:
        return []
    import ctypes

    found = []
    for path in paths:
        try:
            lib = ctypes.CDLL(path.strip())
        except OSError:
            continue
        for set_name, get_name in _NAMES:
            setter, getter = getattr(lib, set_name, None), getattr(lib, get_name, None)
            if setter is not None and getter is not None:
                setter.argtypes, getter.restype = [ctypes.c_int], ctypes.c_int
                found.append((setter, getter))
                break
    return found


def blas_threads() -> list[int]:
    """The thread count of each OpenBLAS library loaded (empty when none is found)."""
    return [getter() for _, getter in _openblas_functions()]


def one_blas_thread() -> bool:
    """In the ``vib`` process (:func:`own_process`), make every loaded OpenBLAS use one thread,
    unless the user set a thread count; returns whether it did (see the module docstring)."""
    if not _STATE["own"] or any(os.environ.get(name) for name in _USER_SETTINGS):
        return False
    functions = _openblas_functions()
    for setter, _ in functions:
        setter(1)
    return bool(functions)
