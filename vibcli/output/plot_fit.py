"""Figures of ``vib fit``: the stability chart of an LSCF fit, and the FRF its modes rebuild beside the
measured one."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..analysis.lscf import DAMPING_TOL, FREQUENCY_TOL, MAC_TOL, StabilityChart
from .figures import FIGSIZE, MAX_LEGEND_ENTRIES, escape_text, figure, legend, suptitle

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["stability_figure", "fitted_frf_figure"]


def stability_figure(chart: StabilityChart, f_hz: np.ndarray, frf: np.ndarray, chosen_f_hz: Sequence[float],
                     title: str = "") -> Figure:
    """The stability chart: each pole of each model order at its frequency, marked by how it compares
    with the order below — new (·), stable in frequency (o), in frequency and damping (◇), in all
    three with its shape (+, bold) — the chosen modes as vertical lines, Σ|H| of the channels behind
    on a logarithmic axis of its own.

    Parameters
    ----------
    chart : StabilityChart
    f_hz : ndarray, shape (N_f,)
    frf : ndarray of complex, shape (N_f, c)
    chosen_f_hz : sequence of float
        The modes the fit chose (Hz).
    title : str
    """
    with figure((FIGSIZE[0] * 1.25, FIGSIZE[1])) as fig:
        ax = fig.subplots()
        behind = ax.twinx()
        total = np.sum(np.abs(frf), axis=1)
        behind.plot(f_hz, total, color="0.6", linewidth=0.9, zorder=1)
        if (total > 0).any():
            behind.set_yscale("log")
        behind.set_ylabel("Σ|H|", color="0.45")
        behind.tick_params(axis="y", colors="0.45")
        ax.set_zorder(behind.get_zorder() + 1)
        ax.patch.set_visible(False)
        new = ~chart.stable_f
        only_f = chart.stable_f & ~chart.stable_damping
        f_and_d = chart.stable_damping & ~chart.stable_shape
        handles = [
            ax.scatter(chart.f_hz[new], chart.order[new], s=6, color="0.55", marker=".", label="new"),
            ax.scatter(chart.f_hz[only_f], chart.order[only_f], s=16, facecolors="none",
                       edgecolors="tab:blue", linewidths=0.8, marker="o",
                       label=f"stable in f ({FREQUENCY_TOL:.0%})"),
            ax.scatter(chart.f_hz[f_and_d], chart.order[f_and_d], s=18, facecolors="none",
                       edgecolors="tab:orange", linewidths=0.9, marker="D",
                       label=f"f and ζ ({DAMPING_TOL:.0%})"),
            ax.scatter(chart.f_hz[chart.stable_shape], chart.order[chart.stable_shape], s=30, color="tab:red",
                       linewidths=1.3, marker="+", label=f"f, ζ and shape (MAC ≥ {MAC_TOL:g})"),
        ]
        for f in chosen_f_hz:
            ax.axvline(float(f), color="tab:green", linewidth=0.8, linestyle="--", zorder=0)
        ax.set_xlim(float(f_hz[0]), float(f_hz[-1]))
        from matplotlib.ticker import MaxNLocator

        top = int(chart.order.max()) if len(chart.order) else 1
        ax.set_ylim(0, top + 1)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel("f (Hz)")
        ax.set_ylabel("model order (pole pairs)")
        ax.grid(True, which="major", alpha=0.25)
        legend(ax, handles, [str(h.get_label()) for h in handles])
        if title:
            suptitle(fig, title)
        return fig


def _phase(f_hz: np.ndarray, H: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(f, phase in degrees) with a gap (NaN) where the phase wraps between ±180°, so that a wrap is not
    drawn as a vertical line across the axes."""
    phase = np.degrees(np.angle(H))
    wraps = np.flatnonzero(np.abs(np.diff(phase)) > 180) + 1
    return np.insert(f_hz.astype(float), wraps, np.nan), np.insert(phase, wraps, np.nan)


def fitted_frf_figure(f_hz: np.ndarray, measured: np.ndarray, rebuilt: np.ndarray, names: Sequence[str],
                      title: str = "") -> Figure:
    """The measured FRF (solid) and the one the fitted modes rebuild (dashed, the same colour): |H| on a
    logarithmic axis and the phase in degrees against f.

    Parameters
    ----------
    f_hz : ndarray, shape (N_f,)
    measured, rebuilt : ndarray of complex, shape (N_f, c)
    names : sequence of str, length c
    title : str
    """
    with figure((FIGSIZE[0], FIGSIZE[1] * 1.2)) as fig:
        axes = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [2.2, 1]})
        lines: list[Any] = []
        shown = min(len(names), MAX_LEGEND_ENTRIES)
        for j in range(measured.shape[1]):
            (line,) = axes[0].plot(f_hz, np.abs(measured[:, j]), linewidth=1.0)
            color = line.get_color()
            axes[0].plot(f_hz, np.abs(rebuilt[:, j]), linewidth=1.2, linestyle="--", color="black", alpha=0.7)
            axes[1].plot(*_phase(f_hz, measured[:, j]), linewidth=0.9, color=color)
            axes[1].plot(*_phase(f_hz, rebuilt[:, j]), linewidth=1.0, linestyle="--", color="black",
                         alpha=0.7)
            lines.append(line)
        if (np.abs(measured) > 0).any():
            axes[0].set_yscale("log")
        axes[0].set_ylabel("|H|")
        axes[1].set_ylabel("phase (°)")
        axes[1].set_ylim(-180, 180)
        axes[1].set_yticks([-180, -90, 0, 90, 180])
        axes[1].set_xlabel("f (Hz)")
        axes[1].set_xlim(float(f_hz[0]), float(f_hz[-1]))
        for ax in axes:
            ax.grid(True, which="major", alpha=0.3)
        (fitted,) = axes[0].plot([], [], linestyle="--", color="black", alpha=0.7)
        legend(axes[0], [*lines[:shown], fitted], [*(escape_text(n) for n in names[:shown]), "fitted modes"],
               len(names) - shown)
        if title:
            suptitle(fig, title)
        return fig
