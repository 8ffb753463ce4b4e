"""Figures of nonlinear responses: the harmonic-balance curve (unstable branches dashed, the backbone, the
jumps), the phase plane and the Poincaré section."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from .figures import FIGSIZE, MAX_LEGEND_ENTRIES, escape_text, figure, legend, require_matplotlib, suptitle

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..analysis.harmonic_balance import NonlinearFRF

__all__ = ["nfrf_figure", "phase_figure"]


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """The runs [start, stop) of equal values of ``mask``, each extended by one point into the next so
    that the drawn segments join."""
    edges = np.flatnonzero(np.diff(mask.astype(int))) + 1
    starts = [0, *edges.tolist()]
    stops = [*edges.tolist(), len(mask)]
    return [(a, min(b + 1, len(mask))) for a, b in zip(starts, stops)]


def nfrf_figure(result: NonlinearFRF, dofs: Sequence[str], title: str = "") -> Figure:
    """The first-harmonic amplitude of each DOF against the forcing frequency (Hz): stable branches
    solid, unstable dashed, the backbone dotted, the jumps of sweeps up and down marked by arrows."""
    require_matplotlib()
    f = result.omega / (2 * math.pi)
    with figure(FIGSIZE) as fig:
        ax = fig.subplots()
        from matplotlib.lines import Line2D

        handles, labels = [], []
        shown = list(range(min(len(dofs), MAX_LEGEND_ENTRIES)))
        for i in shown:
            color = f"C{i % 10}"
            for a, b in _runs(result.stable):
                ax.plot(f[a:b], result.amplitude[a:b, i], color=color, linewidth=1.3,
                        linestyle="-" if result.stable[a] else "--")
            bb = result.backbone
            if bb is not None and len(bb.omega):
                ax.plot(bb.omega / (2 * math.pi), bb.amplitude[:, i], color=color, linestyle=":",
                        linewidth=1.0)
            handles.append(Line2D([], [], color=color))
            labels.append(escape_text(dofs[i]))
        handles += [Line2D([], [], color="0.3", linestyle="--"), Line2D([], [], color="0.3", linestyle=":")]
        labels += ["unstable", "backbone"]
        if result.folds:
            for fold in result.folds:
                fz = fold.omega / (2 * math.pi)
                ax.axvline(fz, color="0.6", linewidth=0.6, zorder=0)
                ax.annotate(f"jump {fold.jump or '?'} ({'sweep ' + fold.sweep})\n{fz:.4g} Hz",
                            (fz, float(np.max(fold.amplitude))), textcoords="offset points", xytext=(4, 4),
                            fontsize=7, color="0.25")
        ax.set_xlabel("f (Hz)")
        ax.set_ylabel("first-harmonic amplitude (m)")
        ax.set_xlim(float(f.min()), float(f.max()))
        ax.set_ylim(bottom=0)
        if title:
            suptitle(fig, title)
        legend(ax, handles, labels, hidden=len(dofs) - len(shown))
        return fig


def phase_figure(x: np.ndarray, v: np.ndarray, dof: str, unit: str, title: str = "",
                 section: tuple[np.ndarray, np.ndarray] | None = None) -> Figure:
    """The phase plane (x, ẋ) of one DOF; with ``section`` (x, ẋ at the forcing period's multiples), the
    Poincaré section's points over a faint trajectory."""
    require_matplotlib()
    with figure(FIGSIZE) as fig:
        ax = fig.subplots()
        if section is None:
            ax.plot(x, v, linewidth=0.9)
            ax.plot(x[:1], v[:1], "o", markersize=4, color="C1", label="start")
        else:
            ax.plot(x, v, linewidth=0.5, color="0.8")
            ax.plot(section[0], section[1], "o", markersize=3, color="C3", label="every forcing period")
        ax.set_xlabel(f"{escape_text(dof)} ({escape_text(unit)})")
        ax.set_ylabel(f"velocity of {escape_text(dof)} ({escape_text(unit)}/s)")
        ax.legend(loc="best", fontsize=8)
        if title:
            suptitle(fig, title)
        return fig
