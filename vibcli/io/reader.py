"""Reading a system: a file (or stdin) → YAML → the schema → a System; errors with file and line.

Every error is an :class:`~vibcli.errors.InputError` whose message is one line:
``<file>:<line>: <key.path>: <what is wrong>``, quoting at most some 60 characters of the input,
escaped.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from ..errors import InputError, ModelError
from ..model.build import default_system
from ..model.system import System
from ..text import one_line
from .safe_yaml import parse_yaml, read_text
from .schema import build
from .values import SchemaError, dotted

__all__ = ["load", "loads"]

#: Longest message of the model (whose messages may quote many names) before it is cut.
_MAX_MESSAGE = 500


def _where(document: Any, path: tuple[Any, ...]) -> str:
    line = document.line(path)
    return f"{document.source}:{line}" if line else document.source


def loads(text: str, source: str = "<string>", directory: str | None = None) -> System:
    """The System a YAML text describes.

    Parameters
    ----------
    text : str
        The YAML document (the format of docs/yaml.md).
    source : str
        How errors name it (a file name, ``"<stdin>"``).
    directory : str, optional
        The folder that load tables (``table: load.csv``) are relative to; default the current
        directory.

    Raises
    ------
    InputError
        ``"<source>:<line>: <key>: <what is wrong>"``, one line.

    Examples
    --------
    >>> import vibcli
    >>> s = vibcli.loads("masses: {m1: 1}\\nsprings: {k1: {between: [ground, m1], k: 4}}\\n")
    >>> s.dofs, float(vibcli.modes(s).omega_n[0])
    (('m1',), 2.0)
    """
    document = parse_yaml(text, source)
    try:
        with np.errstate(all="ignore"):  # extreme values are refused by name, not as numpy warnings
            system = build(document.data, document.source, directory)
        return _located(system, document) if system.warnings else system
    except SchemaError as e:
        key = f" {dotted(e.path)}:" if e.path else ""
        raise InputError(f"{_where(document, e.path)}:{key} {e.message}") from None
    except ModelError as e:
        keys = tuple(e.key.split(".")) if e.key else ()
        path = tuple(int(p) if p.isdigit() else p for p in keys)
        message = one_line(str(e))  # the model quotes names as given, line breaks and all
        if len(message) > _MAX_MESSAGE:
            message = f"{message[:_MAX_MESSAGE]}… ({len(message):,} characters)"
        raise InputError(f"{_where(document, path)}: {message}") from None


def _located(system: System, document: Any) -> System:
    """The system with each warning ``"key.path: message"`` prefixed by the file and line of the key."""
    import dataclasses

    located = []
    for warning in system.warnings:
        key, _, message = warning.partition(": ")
        path = tuple(int(p) if p.isdigit() else p for p in key.split("."))
        located.append(f"{_where(document, path)}: {key}: {one_line(message)}")
    return dataclasses.replace(system, warnings=tuple(located))


def load(path: str | os.PathLike | None = None) -> System:
    """The System in a YAML file.

    Parameters
    ----------
    path : str or path-like, optional
        The file (``"-"``: standard input); ``None``: the built-in default, the lecture notes'
        two-mass chain ground–k–m–k–m (m = 1 kg, k = 1 N/m).  Load tables named in the file are
        read relative to the file's folder (from standard input: the current directory); the
        System's ``sources`` are the file and those tables.

    Raises
    ------
    InputError
        The file is missing, unreadable, too large, not UTF-8 YAML, or describes no valid system;
        the message names the file, the line and the key.

    Examples
    --------
    >>> import vibcli
    >>> vibcli.load().dofs
    ('m1', 'm2')
    """
    if path is None:
        return default_system()
    path = os.fspath(path)
    text, source = read_text(path)
    system = loads(text, source, None if path == "-" else os.path.dirname(path) or None)
    if path == "-":
        return system
    import dataclasses

    return dataclasses.replace(system, sources=(path, *system.sources))
