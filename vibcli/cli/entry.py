"""The ``vib`` program's entry point: Ctrl-C during start-up is one line, never a traceback.

Importing click, numpy and the subcommand takes some 100 ms; a SIGINT in that window would
raise KeyboardInterrupt inside an import and print a traceback.  Until the command line takes
over (``vibcli.cli.signals``, which makes a signal an exception so outputs are cleaned up), an
interrupt prints ``Interrupted.`` and exits 130 at once — nothing has been written yet.
"""

import _signal  # type: ignore[import-not-found]  # first, the C module itself (signal.py imports enum); no stub

try:  # the builtin C module behind os (os itself may not be imported yet, and must not be
    import posix as _os  # imported inside a signal handler that interrupted an import)
except ImportError:  # pragma: no cover - Windows
    import nt as _os  # type: ignore[no-redef]  # the same functions under Windows' name


def _interrupted_during_start_up(signum, frame):
    _os.write(2, b"Interrupted.\n")
    _os._exit(130)


_signal.signal(_signal.SIGINT, _interrupted_during_start_up)


#: glibc's mallopt parameters, and the values the vib process runs with.
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
_TRIM_BYTES, _MMAP_BYTES = 256 * 2**20, 32 * 2**20


def keep_freed_memory() -> bool:
    """Let the ``vib`` process keep the memory it frees for its next allocations (glibc only).

    glibc's malloc gives the arrays of one block of samples back to the system when they are freed
    (mapped ones at once, the heap's top above 128 KB–2× the last mapped size) and the next block's
    are faulted in afresh, page by page: some 20 000 faults and 0.3–0.5 s of a ``vib response`` of
    10⁵ × 200 samples on a virtual machine.  A batch process that exits soon keeps them instead:
    arrays below 32 MiB come from the heap, which is trimmed beyond 256 MiB free.  Only the command
    line does this (a library must not change its host's allocator).  Returns whether it was set.
    """
    import sys

    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        mallopt = ctypes.CDLL(None).mallopt  # absent from musl
    except (OSError, AttributeError):
        return False
    return bool(mallopt(_M_MMAP_THRESHOLD, _MMAP_BYTES)) and bool(mallopt(_M_TRIM_THRESHOLD, _TRIM_BYTES))


def main() -> None:
    """Run ``vib`` (the console script)."""
    from .app import main as vib
    from .threads import own_process

    keep_freed_memory()
    own_process()
    vib()
