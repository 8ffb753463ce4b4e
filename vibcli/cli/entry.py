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


def main() -> None:
    """Run ``vib`` (the console script)."""
    from .app import main as vib

    vib()
