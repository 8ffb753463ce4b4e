"""UFF files (``.uff``, ``.unv``) read by pyuff, the optional extra ``vibcli[uff]``: the data sets of
type 58 of one function type (1 a time record, 4 an FRF), for the record and FRF readers."""

from __future__ import annotations

from typing import Any

from ..errors import InputError
from ..text import shown

__all__ = ["uff_data_sets"]


def uff_data_sets(path: str, name: str, function_type: int, what: str) -> list[tuple[int, dict[str, Any]]]:
    """(index, data set) of each data set 58 of ``function_type`` in the UFF file at ``path`` (its size
    checked before); ``name`` how errors name the file, ``what`` the data sets wanted ("time record").

    Raises
    ------
    InputError
        pyuff missing, a file pyuff cannot parse, or none of the data sets wanted.
    """
    try:
        import pyuff
    except ImportError:
        raise InputError(f"{name}: reading a UFF file needs pyuff: pip install \"vibcli[uff]\"") from None
    try:
        uff = pyuff.UFF(path)
        types = list(uff.get_set_types())
        sets = [uff.read_sets(i) for i, kind in enumerate(types) if int(kind) == 58]
    except Exception as e:  # pyuff raises bare Exceptions for what it cannot parse
        raise InputError(f"{name}: not a UFF file vib reads: {shown(str(e), 120)}") from None
    chosen = [(i, d) for i, d in enumerate(sets) if int(d.get("func_type", -1)) == function_type]
    if not chosen:
        raise InputError(f"{name}: no {what} (a data set 58 of function type {function_type}) among its "
                         f"{len(types)} data sets")
    return chosen
