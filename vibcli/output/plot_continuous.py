"""The mode shapes of one uniform member (``vib continuous --plot``): each mode's displacement along
the member, one panel per mode.  matplotlib is imported only when a figure is drawn."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..analysis.continuous import ContinuousModes
from .figures import MAX_MODE_PANELS, escape_text, figure, modes_figure_size, num, panel_grid

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["continuous_figure", "SAMPLES"]

#: Points of each drawn shape.
SAMPLES = 401


def continuous_figure(result: ContinuousModes, name: str) -> Figure:
    """The mode shapes of ``result``, a panel each (at most MAX_MODE_PANELS), x in m along the member.

    Each panel shows the shape (normalised as the result is), the zero line, and ω (rad/s), f (Hz)
    and βL in its title.
    """
    shown = min(result.count, MAX_MODE_PANELS)
    rows, cols = panel_grid(shown)
    x = np.linspace(0.0, result.member.L, SAMPLES)
    x[-1] = result.member.L
    with figure(modes_figure_size(shown)) as fig:
        axes = fig.subplots(rows, cols, squeeze=False)
        for j in range(rows * cols):
            ax = axes[j // cols][j % cols]
            if j >= shown:
                ax.remove()
                continue
            ax.axhline(0.0, color="0.6", linewidth=0.8)
            ax.plot(x, result.shape(j, x), color="C0")
            omega = float(result.omega_n[j])
            f = num(float(result.f_hz[j]))
            what = "rigid body" if omega == 0 else (f"ω = {num(omega)} rad/s, f = {f} Hz"
                                                    f"\nβL = {num(float(result.beta_l[j]), 6)}")
            ax.set_title(f"Mode {j + 1}: {what}", fontsize=9)
            ax.set_xlim(0.0, result.member.L)
            ax.set_xlabel("x (m)")
        fig.suptitle(escape_text(f"{name}: {result.member.what}, {result.left.kind}–{result.right.kind}"))
    return fig
