"""Figures of the mode shapes and the time response (each a pure function of a result and a path).

Each draws one :class:`matplotlib.figure.Figure` on an Agg canvas (no pyplot, so no global figure
registry) and writes it to the path (or the command's output stream), whose extension picks the
format (``.png``, ``.svg`` or ``.pdf``).  The spectrum and FRF figures are in
:mod:`vibcli.output.plot_frequency`; the shared machinery in :mod:`vibcli.output.figures`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..errors import VibError
from .figures import (
    DPI,
    FIGSIZE,
    FONT_PT,
    FORMATS,
    MAX_LEGEND_ENTRIES,
    MAX_MODE_PANELS,
    envelope,
    escape_text,
    figure,
    label_digits,
    legend,
    modes_figure_size,
    num,
    panel_grid,
    require_matplotlib,
    suptitle,
    tick_step,
)
from .plot_bodies import body_modes_figure
from .plot_frequency import frf_figure, spectrum_figure  # noqa: F401 - drawn from here too

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..analysis.free import TimeResponse
    from ..analysis.modal import ModalResult

__all__ = ["FORMATS", "FIGSIZE", "DPI", "MAX_MODE_PANELS", "require_matplotlib",
           "modes_figure_size", "modes_figure", "response_figure", "spectrum_figure", "frf_figure"]


def _normalization_note(result: ModalResult, shown: int) -> str:
    dofs = result.system.dofs
    if result.normalization == "max":
        note = "Mode shapes normalized so that the largest component is +1"
    elif result.normalization == "mass":
        note = "Mode shapes mass-normalized: φᵀMφ = 1"
    else:
        note = (f"Mode shapes normalized so that {escape_text(dofs[-1])} = 1: "
                f"the values are the amplitude ratios Aᵢ/A({escape_text(dofs[-1])})")
        moved = [j for j in range(shown) if result.reference_dof[j] != len(dofs) - 1]
        if moved:
            note += "\n" + "; ".join(
                f"mode {j + 1}: {escape_text(dofs[result.reference_dof[j]])} = 1 "
                f"({escape_text(dofs[-1])} at a node)" for j in moved[:3]
            ) + ("; …" if len(moved) > 3 else "")
    n = len(result.omega_n)
    if shown < n:
        note += f"\nFirst {shown} of {n} modes shown"
    return note


def _mode_panel(ax: Axes, result: ModalResult, j: int, width_pt: float, network: bool,
                two_line: bool) -> None:
    dofs = result.system.dofs
    n = len(dofs)
    phi = result.mode_shapes[:, j]
    x = np.arange(1, n + 1)
    omega = float(result.omega_n[j])
    rigid = j < result.rigid_body_modes or omega == 0.0
    color = "0.45" if rigid else "C0"

    ax.axhline(0.0, color="0.25", linewidth=0.9, zorder=1)
    if network and n > 1:  # the displaced chain: the masses joined in file order
        ax.plot(x, phi, color=color, linewidth=0.9, linestyle=":", zorder=2)
    ax.vlines(x, 0.0, phi, color=color, linewidth=2.2 if n <= 40 else 1.2, zorder=3)
    ax.plot(x, phi, "o", color=color, markersize=6 if n <= 40 else 2.5, zorder=4)

    lo, hi = min(float(phi.min()), 0.0), max(float(phi.max()), 0.0)
    span = (hi - lo) or 1.0
    digits = label_digits(n, width_pt)
    if digits is not None:
        for xi, v in zip(x, phi):
            up = v >= 0
            ax.annotate(num(float(v), digits), (xi, v), xytext=(0, 4 if up else -4),
                        textcoords="offset points", ha="center", va="bottom" if up else "top",
                        fontsize=FONT_PT, zorder=5)
    pad = 0.32 if digits is not None else 0.08
    ax.set_ylim(lo - pad * span, hi + pad * span)
    ax.set_xlim(0.4, n + 0.6)

    step = tick_step(dofs, width_pt)
    ticks = x[::step]
    ax.set_xticks(ticks, [escape_text(dofs[i - 1]) for i in ticks])
    ax.grid(False, axis="x")
    ax.tick_params(axis="x", length=0 if step == 1 else 3)

    sep = "\n" if two_line else ": "
    if rigid:
        ax.set_title(f"Mode {j + 1}{sep}rigid-body mode (" + r"$\omega$ = 0)")
    else:
        f = omega / (2 * math.pi)
        ax.set_title(f"Mode {j + 1}{sep}" + r"$\omega$" + f" = {num(omega)} rad/s ({num(f)} Hz)")


def modes_figure(result: ModalResult) -> Figure:
    """Draw the mode shapes, one panel per mode.

    Each panel shows the DOFs' amplitudes as a displaced chain: a stem per DOF
    at positions 1 … n (DOF names on the x axis), the zero line, the amplitude
    ratios written at the stems, and ω (rad/s) and f (Hz) in the title;
    rigid-body modes are labelled as such.  At most :data:`MAX_MODE_PANELS`
    modes are drawn (the first ones, with a note).

    Parameters
    ----------
    result : ModalResult
        Shapes as normalized there (the labels are the numbers of the table).

    Raises
    ------
    VibError
        matplotlib missing.

    Notes
    -----
    The figure is :func:`modes_figure_size` inches (6.4 × 4.8 up to 4 modes),
    PNG at :data:`DPI` dots per inch.
    """
    require_matplotlib()
    if result.system.geometry is not None:  # rigid bodies: the drawing itself, undeformed and in each mode
        return body_modes_figure(result)
    n_modes = len(result.omega_n)
    shown = min(n_modes, MAX_MODE_PANELS)
    rows, cols = panel_grid(shown)
    size = modes_figure_size(n_modes)
    width_pt = (size[0] / cols - 0.75) * 72  # panel width without the y tick labels
    network = result.system.units.kind != "matrix"
    with figure(size) as fig:
        axes = fig.subplots(rows, cols, squeeze=False)
        for j in range(rows * cols):
            ax = axes[j // cols][j % cols]
            if j >= shown:
                ax.remove()
                continue
            _mode_panel(ax, result, j, width_pt, network, two_line=cols >= 3)
            if j % cols == 0:
                ax.set_ylabel("φ (mass-normalized)" if result.normalization == "mass"
                              else "amplitude ratio")
        name = result.system.name
        if name:
            suptitle(fig, name)
        fig.supxlabel(_normalization_note(result, shown), fontsize=FONT_PT)
        return fig


def _symbol(coordinate_unit: str) -> str:
    return r"$\theta$" if coordinate_unit == "rad" else r"$x$"


def response_figure(response: TimeResponse, dofs: Sequence[str], coordinate_unit: str, title: str = "",
                    reduced: bool = False) -> Figure:
    """Draw the displacement xᵢ(t) of every DOF on a shared time axis.

    Parameters
    ----------
    response : TimeResponse
        ``t`` shape (N,) in s, ``displacement`` shape (N, n).
    dofs : sequence of str, length n
        DOF names, for the legend (the first :data:`MAX_LEGEND_ENTRIES` are named).
    coordinate_unit : str
        Unit of the displacements (``"m"``, ``"rad"``, ...), for the y label.
    title : str, optional
        Shown above the plot.
    reduced : bool
        The response is already its envelope (:func:`~vibcli.output.figures.streamed_envelope`
        of a long series, computed block by block): drawn as given.

    Raises
    ------
    VibError
        matplotlib missing, mismatched shapes.

    Notes
    -----
    :data:`FIGSIZE` inches, PNG at :data:`DPI`.  Series longer than
    :data:`MAX_POINTS` samples are drawn as their min/max envelope.
    """
    require_matplotlib()
    t = np.asarray(response.t, dtype=float)
    x = np.asarray(response.displacement, dtype=float).reshape(len(t), -1)
    dofs = list(dofs)
    if x.shape[1] != len(dofs):
        raise VibError(f"the response has {x.shape[1]} DOFs but {len(dofs)} names were given")
    tt, xx = (t, x) if reduced else envelope(t, x)
    with figure(FIGSIZE) as fig:
        ax = fig.subplots()
        lines = []
        for i, dof in enumerate(dofs):
            (line,) = ax.plot(tt, xx[:, i], linewidth=1.3 if len(dofs) <= 4 else 0.9, label=escape_text(dof))
            lines.append(line)
        ax.axhline(0.0, color="0.25", linewidth=0.8, zorder=1)
        if len(t):
            ax.set_xlim(float(t[0]), float(t[-1]) if len(t) > 1 else float(t[0]) + 1.0)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(f"{_symbol(coordinate_unit)} ({escape_text(coordinate_unit)})")
        if title:
            suptitle(fig, title)
        k = min(len(dofs), MAX_LEGEND_ENTRIES)
        legend(ax, lines[:k], [escape_text(d) for d in dofs[:k]], hidden=len(dofs) - k)
        return fig
