"""Exceptions raised by vibcli's core and loader.

Every error a user can cause is a :class:`VibError`, a ``ValueError``
subclass, so library callers can catch it like any other bad value.  The
CLI turns it into one line on stderr and exit code 1 (in one place,
``cli._VibGroup.invoke``).
"""

from __future__ import annotations

__all__ = ["VibError", "ModelError", "InputError"]


class VibError(ValueError):
    """Base class of every error vibcli reports to a user."""


class ModelError(VibError):
    """The system description is physically or structurally invalid.

    Parameters
    ----------
    message : str
        What is wrong, in one line.
    key : str, optional
        Dotted path of the offending entry in the input, e.g. ``"masses.m1"``.
    """

    def __init__(self, message: str, key: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.key = key

    def __str__(self) -> str:
        return f"{self.key}: {self.message}" if self.key else self.message


class InputError(VibError):
    """The input file cannot be read or parsed (missing, not YAML, too big ...)."""
