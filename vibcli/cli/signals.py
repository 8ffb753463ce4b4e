"""Signals while a command runs: Ctrl-C (SIGINT), SIGTERM, SIGHUP and SIGQUIT end it cleanly.

Python's default for those signals kills the process on the spot, leaving the temporary file of an
``-o`` output behind (a 250 MB ``.vib-….tmp`` for a long response).  :func:`handle_signals` turns
each into a :class:`Terminated` exception while a command runs, so the output transaction removes
its temporary files and the command exits with 128 + the signal number, as a shell reports it.

SIGINT raises :class:`Terminated` too, not KeyboardInterrupt: click catches a KeyboardInterrupt
while it parses the command line and prints an empty line to stderr before its own Abort, which
made a Ctrl-C at that moment two lines ("" and "Interrupted.").
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager

from .status import signalled

__all__ = ["Terminated", "handle_signals", "SIGNALS"]

SIGNALS = tuple(getattr(signal, name) for name in ("SIGTERM", "SIGHUP", "SIGQUIT") if hasattr(signal, name))


class Terminated(BaseException):
    """A signal arrived (a BaseException, like KeyboardInterrupt): ``message`` is its one line on
    stderr, ``exit_code`` 128 + the signal number (130 for Ctrl-C)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum
        self.name = signal.Signals(signum).name
        self.exit_code = signalled(signum)
        self.message = ("Interrupted." if signum == signal.SIGINT
                        else f"{self.name}: stopped; no output was written.")


def _raise(signum: int, frame: object) -> None:
    raise Terminated(signum)


class _Relay:
    """Re-raises an interrupt that Python could not propagate (see :func:`handle_signals`)."""

    def __init__(self, previous_hook) -> None:
        self.previous_hook = previous_hook
        self.pending: list[int] = []

    def unraisable(self, info) -> None:
        # An interrupt raised inside a callback Python cannot propagate from (a weakref callback of
        # the import machinery, a __del__) would be printed as "Exception ignored" and lost.  Raising
        # it again here would be ignored the same way: a one-millisecond timer raises it where the
        # program runs.
        if info.exc_type is not None and issubclass(info.exc_type, (KeyboardInterrupt, Terminated)):
            lost = info.exc_value
            self.pending.append(lost.signum if isinstance(lost, Terminated) else int(signal.SIGINT))
            if hasattr(signal, "setitimer"):
                signal.setitimer(signal.ITIMER_REAL, 1e-3)
            return
        self.previous_hook(info)

    def alarm(self, signum: int, frame: object) -> None:
        if self.pending:
            again = self.pending.pop()
            self.pending.clear()
            raise Terminated(again)


def _install() -> dict:
    previous = {}
    for signum in (*SIGNALS, signal.SIGINT):
        previous[signum] = signal.signal(signum, _raise)
    return previous


@contextmanager
def handle_signals() -> Iterator[None]:
    """Within the block, SIGINT/SIGTERM/SIGHUP/SIGQUIT raise :class:`Terminated`; an interrupt Python
    could only print as "Exception ignored" is raised again.  On the way out every temporary
    output file is removed."""
    import sys

    try:
        previous = _install()
    except ValueError:  # not the main thread: leave the handlers alone
        yield
        return
    relay = _Relay(sys.unraisablehook)
    if hasattr(signal, "SIGALRM"):
        previous[signal.SIGALRM] = signal.signal(signal.SIGALRM, relay.alarm)
    sys.unraisablehook = relay.unraisable
    try:
        yield
    finally:
        sys.unraisablehook = relay.previous_hook
        if hasattr(signal, "setitimer"):
            signal.setitimer(signal.ITIMER_REAL, 0)
        files = sys.modules.get(f"{__package__.rpartition('.')[0]}.output.files")
        if files is not None:  # (not imported: nothing to remove, and no import on the way out)
            files.discard_all()
        for signum, handler in previous.items():
            signal.signal(signum, handler)
