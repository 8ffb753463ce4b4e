"""The exit statuses of ``vib``, in one place (the README's "Errors and exit codes").

A user's mistake is never :attr:`ExitStatus.INTERNAL`: bad data is 1, a bad option 2; 70 is a bug
(``EX_SOFTWARE`` of sysexits.h).  A signal ends the command with 128 + its number, as a shell
reports it (:func:`signalled`).
"""

from __future__ import annotations

from enum import IntEnum

__all__ = ["ExitStatus", "signalled"]


class ExitStatus(IntEnum):
    """What ``vib``'s exit status says.

    Examples
    --------
    >>> int(ExitStatus.USAGE), int(signalled(15))
    (2, 143)
    """

    SUCCESS = 0       #: the command did what it was asked
    ERROR = 1         #: bad data: a system file, a table, a record, a value (one line on stderr)
    USAGE = 2         #: a bad option or argument (click's usage errors too)
    INTERNAL = 70     #: a bug in vib (one line; VIB_DEBUG=1 shows the traceback)
    SIGNAL = 128      #: the base of 128 + n for a command ended by signal n
    INTERRUPTED = 130  #: Ctrl-C (SIGINT)
    BROKEN_PIPE = 141  #: the reader of stdout went away (``vib ... | head``), as SIGPIPE would


def signalled(signum: int) -> int:
    """The exit status of a command ended by signal ``signum``: 128 + ``signum``."""
    return int(ExitStatus.SIGNAL) + signum
