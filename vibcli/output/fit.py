"""The report of ``vib fit``: each fitted mode's frequency, damping ratio, shape and (curve fits) modal
constants; against a model, the MAC matrix and the modes it pairs."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..analysis.lscf import STABLE_RUN
from ..analysis.mac import ModePairs
from ..analysis.modal_fit import FittedModes
from .notation import format_number
from .reports import Report

__all__ = ["fit_report"]

_METHODS = {"peak": "peak picking", "lscf": "LSCF poles and LSFD constants", "circle": "circle fits"}


def _notes(method: str, kind: str, order: int | None) -> list[str]:
    if method == "peak":
        return [f"peak picking on the {kind}: ωₙ and ζ from each peak's half-power points, exact for one "
                "mode of that type; closely spaced or heavily damped modes need a curve fit",
                "shape: each channel's imaginary part of H at the peak, the largest 1"]
    unit = {"receptance": "the FRF's unit × (rad/s)²", "mobility": "the FRF's unit × rad/s",
            "accelerance": "the FRF's unit"}[kind]
    constant = (f"modal constant C ({unit}): the receptance of a mode is C/(ωₙ² − ω² + 2iζωₙω); shape: the "
                "constants, the largest 1")
    if method == "lscf":
        return [f"LSCF poles (z-domain common denominator) of orders 1 to {order}; a mode: a pole of "
                f"order {order} stable in f (1 %), ζ (5 %) and shape (MAC ≥ 0.98) through {STABLE_RUN} "
                "orders below",
                "modal constants by LSFD with upper and lower residuals", constant]
    return ["circle fit of each mode's mobility near its peak (Ewins): ωₙ where the angle sweeps fastest, "
            "ζ from the angles of the points either side, the modal constant from the diameter", constant]


def fit_report(fit: FittedModes, channels: tuple[str, ...], *, source: str, kind: str, digits: int = 4,
               order: int | None = None, pairs: ModePairs | None = None,
               model_channels: tuple[str, ...] = ()) -> Report:
    """The report of ``vib fit``.

    JSON keys: ``source``, ``method`` (``peak``, ``lscf``, ``circle``), ``frf_type``, ``channels``,
    ``order`` (lscf), ``modes`` (``mode``, ``f_hz``, ``omega_rad_s``, ``damping_ratio``, ``shape``:
    per channel in ``channels`` order, the largest 1; curve fits also ``modal_constant_re`` and
    ``modal_constant_im`` per channel), ``notes``; with a model, ``mac`` (rows the fitted modes,
    columns the model's, at the channels ``mac_channels``) and ``pairs`` (``mode``, ``model_mode``,
    ``mac``, ``f_hz``, ``model_f_hz``, ``frequency_difference``: (f − f_model)/f_model).
    CSV: ``mode,f_hz,damping_ratio`` then ``shape_NAME`` per channel.
    """
    curve = fit.modal_constants is not None
    modes = _modes(fit)
    notes = _notes(fit.method, kind, order)
    data: dict[str, Any] = {"source": source, "method": fit.method, "frf_type": kind,
                            "channels": list(channels)}
    if order is not None:
        data["order"] = order
    data["modes"] = modes
    if pairs is not None:
        data["mac_channels"] = list(model_channels)
        data["mac"] = pairs.mac.tolist()
        data["pairs"] = [{"mode": int(i) + 1, "model_mode": int(j) + 1, "mac": float(pairs.mac[i, j]),
                          "f_hz": float(ft), "model_f_hz": float(fm), "frequency_difference": float(d)}
                         for i, j, ft, fm, d in zip(pairs.test, pairs.model, pairs.f_test_hz,
                                                    pairs.f_model_hz, pairs.frequency_difference)]
    data["notes"] = notes
    header = ["mode", "f_hz", "damping_ratio", *(f"shape_{c}" for c in channels)]
    rows = [[m["mode"], m["f_hz"], m["damping_ratio"], *m["shape"]] for m in modes]

    def render(console: Any) -> None:
        from rich import box
        from rich.table import Table

        how = _METHODS[fit.method] + (f", order {order}" if order is not None else "")
        console.print(f"{source}: {len(modes)} mode{'s' if len(modes) != 1 else ''} by {how} ({kind})",
                      highlight=False)
        table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
        for title in ("mode", "f (Hz)", "ζ", *channels):
            table.add_column(title, justify="right")
        for m in modes:
            shape = (format_number(v, digits) for v in m["shape"])
            table.add_row(str(m["mode"]), format_number(m["f_hz"], digits),
                          format_number(m["damping_ratio"], digits), *shape)
        console.print(table)
        if curve and modes:
            _render_constants(console, modes, channels, digits)
        if pairs is not None:
            _render_mac(console, pairs, digits, model_channels)
        for note in notes:
            console.print(f"Note: {note}", highlight=False)

    return Report(data, header, rows, render)


def _modes(fit: FittedModes) -> list[dict[str, Any]]:
    modes: list[dict[str, Any]] = []
    for k in range(len(fit.f_hz)):
        mode: dict[str, Any] = {"mode": k + 1, "f_hz": float(fit.f_hz[k]),
                                "omega_rad_s": float(2 * np.pi * fit.f_hz[k]),
                                "damping_ratio": float(fit.damping_ratio[k]),
                                "shape": fit.mode_shapes[:, k].tolist()}
        if fit.modal_constants is not None:
            mode["modal_constant_re"] = fit.modal_constants[:, k].real.tolist()
            mode["modal_constant_im"] = fit.modal_constants[:, k].imag.tolist()
        modes.append(mode)
    return modes


def _render_constants(console: Any, modes: list[dict[str, Any]], channels: tuple[str, ...], digits: int
                      ) -> None:
    from rich import box
    from rich.table import Table

    console.print("Modal constants C (re, im):", highlight=False)
    constants = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
    for title in ("mode", *channels):
        constants.add_column(title, justify="right")
    for m in modes:
        constants.add_row(str(m["mode"]), *(f"{format_number(a, digits)}, {format_number(b, digits)}"
                                            for a, b in zip(m["modal_constant_re"], m["modal_constant_im"])))
    console.print(constants)


def _render_mac(console: Any, pairs: ModePairs, digits: int, model_channels: tuple[str, ...]) -> None:
    from rich import box
    from rich.table import Table

    console.print(f"MAC against the model at {', '.join(model_channels)} (rows: fitted modes, columns: the "
                  "model's):", highlight=False)
    matrix = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
    matrix.add_column("mode", justify="right")
    for j in range(pairs.mac.shape[1]):
        matrix.add_column(f"model {j + 1}", justify="right")
    for i in range(pairs.mac.shape[0]):
        matrix.add_row(str(i + 1), *(format_number(float(v), digits) for v in pairs.mac[i]))
    console.print(matrix)
    paired = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
    for title in ("mode", "model mode", "MAC", "f (Hz)", "model f (Hz)", "Δf (%)"):
        paired.add_column(title, justify="right")
    for i, j, ft, fm, d in zip(pairs.test, pairs.model, pairs.f_test_hz, pairs.f_model_hz,
                               pairs.frequency_difference):
        paired.add_row(str(int(i) + 1), str(int(j) + 1), format_number(float(pairs.mac[i, j]), digits),
                       format_number(float(ft), digits), format_number(float(fm), digits),
                       format_number(100 * float(d), digits))
    console.print(paired)
