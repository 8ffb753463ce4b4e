"""Fitted modes: the JSON that ``vib fit --format json`` writes, read back as measured modes.

Keys read: ``modes`` (a list, each with ``f_hz`` and, optionally, ``shape``: one number per entry
of ``channels``) and ``channels`` (the names of the measured points).  The file's size is checked
before it is read; every error is one line naming the file and the key.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from typing import Any

import numpy as np

from ..errors import InputError
from ..model.measured import MeasuredModes
from ..text import one_line

__all__ = ["read_fitted_modes", "MAX_FITTED_BYTES"]

#: The largest fitted-modes file read.
MAX_FITTED_BYTES = 16 * 2**20


def _fail(path: str, message: str) -> InputError:
    return InputError(f"{one_line(path)}: {message}")  # the whole path: its tail names the file


def _number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _document(path: str) -> Any:
    try:
        size = os.path.getsize(path)
    except OSError as e:
        raise _fail(path, f"cannot read it: {e.strerror or e}") from None
    if size > MAX_FITTED_BYTES:
        raise _fail(path, f"{size:,} bytes: larger than {MAX_FITTED_BYTES:,} for a file of fitted modes")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, UnicodeDecodeError) as e:
        raise _fail(path, f"cannot read it: {e}") from None
    except json.JSONDecodeError as e:
        raise _fail(path, f"line {e.lineno}: not JSON ({e.msg}): write it with vib fit --format json"
                    ) from None


def read_fitted_modes(path: str, points: Mapping[str, str] | None = None) -> MeasuredModes:
    """The modes of a ``vib fit`` JSON file; with ``points`` ({channel: model DOF}), their shapes at
    those DOFs (the channels not named are left out).

    Raises
    ------
    InputError
        The file missing, too large, not JSON, a mode without a positive ``f_hz``, a shape of
        the wrong length, a channel in ``points`` the file does not have.
    """
    data = _document(path)
    modes = data.get("modes") if isinstance(data, dict) else None
    if not isinstance(modes, list) or not modes:
        raise _fail(path, "modes: a list of fitted modes is missing (the JSON of vib fit --format json)")
    f_hz = []
    for k, mode in enumerate(modes):
        f: Any = mode.get("f_hz") if isinstance(mode, dict) else None
        if not _number(f) or not f > 0:
            raise _fail(path, f"modes[{k}].f_hz: a positive frequency (Hz) is missing, got {f!r}")
        f_hz.append(float(f))
    if points is None:
        return MeasuredModes(np.array(f_hz))
    return MeasuredModes(np.array(f_hz), _shapes(path, data, modes, points), tuple(points.values()))


def _shapes(path: str, data: dict, modes: list, points: Mapping[str, str]) -> np.ndarray:
    channels = data.get("channels")
    if not isinstance(channels, list) or not all(isinstance(c, str) for c in channels):
        raise _fail(path, "channels: the names of the measured points are missing (needed with --points)")
    for name in points:
        if name not in channels:
            raise _fail(path, f"channels: no channel '{name}' (it has {', '.join(channels)})")
    rows = [channels.index(name) for name in points]
    shapes = np.zeros((len(rows), len(modes)))
    for k, mode in enumerate(modes):
        shape = mode.get("shape")
        if not isinstance(shape, list) or len(shape) != len(channels) or not all(_number(v) for v in shape):
            raise _fail(path, f"modes[{k}].shape: {len(channels)} finite numbers (one per channel) expected")
        shapes[:, k] = [float(shape[i]) for i in rows]
    return shapes
