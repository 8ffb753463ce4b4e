"""The figure of ``vib sweep``: the natural frequencies against the varied value (the veering diagram)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from matplotlib.typing import LineStyleType

from .figures import (
    FIGSIZE,
    MAX_LEGEND_ENTRIES,
    escape_text,
    figure,
    legend,
    num,
    suptitle,
)

__all__ = ["sweep_figure"]

#: Lines of the second parameter of a 2-D grid drawn (evenly chosen among its values).
_MAX_LINES = 4


def sweep_figure(result: Any, *, title: str = "", log: bool = False,
                 unit: str = "") -> Figure:
    """Draw ω of each mode against the first varied value (and the FRF peak below, if computed).

    Parameters
    ----------
    result : SweepResult
    title : str
    log : bool
        Logarithmic parameter axis.
    unit : str
        The unit of the first parameter, for its axis label (none: no unit shown).
    """
    first = result.shape[0]
    lines = result.values.shape[0] // first
    chosen = np.unique(np.linspace(0, lines - 1, min(lines, _MAX_LINES)).round().astype(int))
    peak = result.peak_magnitude is not None
    with figure(FIGSIZE) as fig:
        if peak:
            axes = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [2, 1]})
        else:
            axes = [fig.subplots()]
        ax = axes[0]
        handles = []
        styles: list[LineStyleType] = ["-", "--", ":", "-."]
        for s, line in enumerate(chosen):
            rows = slice(line * first, (line + 1) * first)
            x = result.values[rows, 0]
            for j in range(result.omega_n.shape[1]):
                (h,) = ax.plot(x, result.omega_n[rows, j], linestyle=styles[s % len(styles)], linewidth=1.3,
                               color=f"C{j % 10}", marker="." if first <= 30 else None)
                if s == 0:
                    handles.append(h)
            if peak:
                axes[1].semilogy(x, result.peak_magnitude[rows], linestyle=styles[s % len(styles)],
                                 color="k")
        ax.set_ylabel("ω (rad/s)")
        axes[-1].set_xlabel(escape_text(result.parameters[0] + (f" ({unit})" if unit else "")))
        if log:
            axes[-1].set_xscale("log")
        if peak:
            axes[1].set_ylabel("peak |H|")
        n = len(handles)
        k = min(n, MAX_LEGEND_ENTRIES)
        tracked = "mode" if result.order == "shape" else "ω rank"
        labels = [f"{tracked} {j + 1}" for j in range(k)]
        handles = handles[:k]
        if len(result.parameters) > 1:  # the second parameter's lines: a legend of styles, inside
            from matplotlib.lines import Line2D

            second = result.values[chosen * first, 1]
            inside = ax.legend([Line2D([], [], color="k", linestyle=styles[i]) for i in range(len(second))],
                               [num(v) for v in second], title=escape_text(result.parameters[1]), loc="best",
                               fontsize=8, title_fontsize=8)
            ax.add_artist(inside)
        legend(ax, handles, labels, hidden=n - k)
        if title:
            suptitle(fig, title)
        return fig
