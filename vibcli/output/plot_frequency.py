"""Figures in the frequency domain: the amplitude spectrum with its peaks, and the FRF (Bode: |H| and
phase; Nyquist: Im H against Re H; Re H and Im H against f)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import VibError
from .figures import (
    CHAR_PT,
    FIGSIZE,
    FONT_PT,
    LABEL_BOX,
    MAX_LEGEND_ENTRIES,
    MAX_PEAK_MARKERS,
    avoid_overlaps,
    envelope,
    escape_text,
    figure,
    legend,
    num,
    require_matplotlib,
    subscript,
    suptitle,
)

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from ..analysis.spectrum import Peak, Spectrum

__all__ = ["spectrum_figure", "frf_figure", "frf_nyquist_figure", "frf_real_imag_figure"]


def _peak_groups(peaks: Sequence[Peak]) -> list[Peak]:
    """The highest peak of each mode (or of each distinct frequency when unmatched)."""
    best: dict[Any, Peak] = {}
    for p in peaks:
        key = p.mode if p.mode else round(p.f_hz, 12)
        if key not in best or p.amplitude > best[key].amplitude:
            best[key] = p
    return sorted(best.values(), key=lambda p: p.f_hz)


def _frequency_labels(omega: np.ndarray, f_n: np.ndarray, f_max: float,
                      width_pt: float) -> list[tuple[float, str, bool, int]]:
    """Labels "ωⱼ = … rad/s" of the natural-frequency lines: (f, text, left of the line, row).

    Each label sits right of its line (left when it would leave the axes), in the
    first row, counted down from the top, where it overlaps no other label.
    """
    per_pt = f_max / max(width_pt, 1.0)  # Hz per point
    f_modes = np.round(omega / (2 * math.pi), 12)
    occupied: list[list[tuple[float, float]]] = []
    out = []
    for fj in f_n:
        modes = [j + 1 for j in np.flatnonzero(f_modes == fj)]
        names = ", ".join(subscript(j) for j in modes)
        text = f"{names} = {num(2 * math.pi * float(fj))} rad/s"
        chars = len(f" = {num(2 * math.pi * float(fj))} rad/s") + 2.5 * len(modes)
        width = (chars * CHAR_PT + 8) * per_pt
        left = fj + width > f_max
        span = (fj - width, fj) if left else (fj, fj + width)
        row = next((r for r, taken in enumerate(occupied)
                    if all(span[1] < a or span[0] > b for a, b in taken)), len(occupied))
        if row == len(occupied):
            occupied.append([])
        occupied[row].append(span)
        out.append((float(fj), text, left, row))
    return out


def spectrum_figure(spectrum: Spectrum, dofs: Sequence[str], peaks: Sequence[Peak], omega_n: np.ndarray,
                    coordinate_unit: str, title: str = "") -> Figure:
    """Draw the amplitude spectrum of every DOF against frequency.

    The natural frequencies are dashed vertical lines labelled ωⱼ = … rad/s; the
    detected peaks are marked in their DOF's colour and annotated with their
    frequency in Hz (once per mode, at its highest peak).  The frequency axis
    ends at 1.5 × the highest natural frequency or peak (at most at Nyquist).

    Parameters
    ----------
    spectrum : Spectrum
        ``f_hz`` shape (nf,), ``amplitude`` shape (nf, n).
    dofs : sequence of str, length n
        DOF names, for the legend.
    peaks : sequence of Peak
        From :func:`vibcli._spectrum.find_peaks`.
    omega_n : ndarray, shape (m,)
        Natural frequencies in rad/s (rigid-body modes, ω = 0, are not marked).
    coordinate_unit : str
        Unit of the amplitudes (``"m"``, ``"rad"``, ...), for the y label.
    title : str, optional
        Shown above the plot.

    Raises
    ------
    VibError
        matplotlib missing, mismatched shapes.

    Notes
    -----
    :data:`FIGSIZE` inches, PNG at :data:`DPI`.
    """
    require_matplotlib()
    f = np.asarray(spectrum.f_hz, dtype=float)
    amp = np.asarray(spectrum.amplitude, dtype=float).reshape(len(f), -1)
    dofs = list(dofs)
    if amp.shape[1] != len(dofs):
        raise VibError(f"the spectrum has {amp.shape[1]} DOFs but {len(dofs)} names were given")
    omega = np.asarray(omega_n, dtype=float)
    f_n = np.unique(np.round(omega[omega > 0] / (2 * math.pi), 12))
    nyquist = float(f[-1]) if len(f) else 1.0
    interest = [*f_n, *(p.f_hz for p in peaks)]
    f_max = min(nyquist, 1.5 * max(interest)) if interest else nyquist
    visible = f <= f_max * (1 + 1e-12)
    ff, aa = envelope(f[visible], amp[visible])
    top = float(aa.max()) if aa.size else 1.0
    if peaks:
        top = max(max(p.amplitude for p in peaks), float(aa[ff >= 2 * spectrum.resolution_hz].max(
            initial=0.0)))
    top = top if top > 0 else 1.0

    with figure(FIGSIZE) as fig:
        from matplotlib.lines import Line2D
        from matplotlib.transforms import blended_transform_factory

        ax = fig.subplots()
        lines = []
        colors = {}
        for i, dof in enumerate(dofs):
            (line,) = ax.plot(ff, aa[:, i], linewidth=1.3 if len(dofs) <= 4 else 0.9, label=escape_text(dof))
            lines.append(line)
            colors[dof] = line.get_color()
        ax.set_xlim(0.0, f_max)
        width_pt = (FIGSIZE[0] - 1.0) * 72  # the axes' width, without the y labels
        freq_labels = _frequency_labels(omega, f_n, f_max, width_pt) if len(f_n) <= 8 else []
        rows = 1 + max((row for *_, row in freq_labels), default=0)
        ax.set_ylim(0.0, (1.3 + 0.08 * (rows - 1)) * top)
        ax.set_xlabel("f (Hz)")
        ax.set_ylabel(f"amplitude ({escape_text(coordinate_unit)})")

        trans = blended_transform_factory(ax.transData, ax.transAxes)
        for fj in f_n:
            ax.axvline(fj, color="0.35", linestyle="--", linewidth=0.9, zorder=1)
        obstacles = []
        for fj, text, left, row in freq_labels:
            obstacles.append(ax.annotate(
                text, (fj, 1.0), xycoords=trans, xytext=(-3 if left else 3, -3 - 13 * row),
                textcoords="offset points", ha="right" if left else "left", va="top",
                fontsize=FONT_PT, color="0.15", zorder=6,
                bbox=LABEL_BOX))
        marked = len(peaks) <= MAX_PEAK_MARKERS
        if marked:
            for p in peaks:
                ax.plot([p.f_hz], [p.amplitude], "o", color=colors.get(p.dof, "k"), markersize=5,
                        markeredgecolor="black", markeredgewidth=0.6, zorder=5)
        groups = _peak_groups(peaks) if marked else []
        notes = []
        if len(groups) <= 8:
            notes = [ax.annotate(f"{num(p.f_hz)} Hz", (p.f_hz, p.amplitude), xytext=(6, 3),
                                 textcoords="offset points", ha="left", va="bottom", fontsize=FONT_PT,
                                 zorder=7, bbox=LABEL_BOX)
                     for p in groups]
        if title:
            suptitle(fig, title)
        k = min(len(dofs), MAX_LEGEND_ENTRIES)
        handles = lines[:k]
        labels = [escape_text(d) for d in dofs[:k]]
        if len(f_n):
            handles.append(Line2D([], [], color="0.35", linestyle="--", linewidth=0.9))
            labels.append("natural frequency")
        if peaks and marked:
            handles.append(Line2D([], [], marker="o", color="0.6", markeredgecolor="black",
                                  markeredgewidth=0.6, linestyle="none", markersize=5))
            labels.append("peak (refined between bins)")
        legend(ax, handles, labels, hidden=len(dofs) - k)
        avoid_overlaps(fig, ax, notes, obstacles)
        return fig


def frf_figure(f_hz: np.ndarray, H: np.ndarray, dofs: Sequence[str], unit: str, title: str = "",
               quantity: str = "H") -> Figure:
    """Draw |H| (log scale) and its phase against frequency for each DOF.

    Parameters
    ----------
    f_hz : ndarray, shape (N,)
        Frequencies in Hz.
    H : ndarray of complex, shape (N, k)
        Receptance (m/N), mobility, accelerance or transmissibility, one column per name in ``dofs``.
    dofs : sequence of str, length k
    unit : str
        Unit of |H| for the y label (``"m/N"``, ``"1"``).
    title : str, optional
    quantity : str, optional
        What the columns are, for the labels: ``"H"``, or ``"F_T/F"`` for forces to ground.
    """
    require_matplotlib()
    f, H, dofs = _frf_columns(f_hz, H, dofs)
    with figure(FIGSIZE) as fig:
        ax_mag, ax_phase = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [2, 1]})
        lines = []
        with np.errstate(divide="ignore"):
            for i, dof in enumerate(dofs):
                mag = np.abs(H[:, i])
                (line,) = ax_mag.semilogy(f, np.where(mag > 0, mag, np.nan), linewidth=1.2,
                                          label=escape_text(dof))
                ax_phase.plot(f, np.degrees(np.angle(H[:, i])), linewidth=1.0, color=line.get_color())
                lines.append(line)
        ax_mag.set_ylabel(f"|{escape_text(quantity)}| ({escape_text(unit)})")
        ax_phase.set_ylabel("phase (deg)")
        ax_phase.set_yticks([-180, -90, 0, 90, 180])
        ax_phase.set_xlabel("f (Hz)")
        ax_phase.set_xlim(float(f[0]), float(f[-1]))
        if title:
            suptitle(fig, title)
        k = min(len(dofs), MAX_LEGEND_ENTRIES)
        legend(ax_mag, lines[:k], [escape_text(d) for d in dofs[:k]], hidden=len(dofs) - k)
        return fig


def _frf_columns(f_hz: np.ndarray, H: np.ndarray,
                 dofs: Sequence[str]) -> tuple[np.ndarray, np.ndarray, list[str]]:
    f = np.asarray(f_hz, dtype=float)
    H = np.asarray(H).reshape(len(f), -1)
    dofs = list(dofs)
    if H.shape[1] != len(dofs):
        raise VibError(f"the FRF has {H.shape[1]} columns but {len(dofs)} names were given")
    return f, H, dofs


def frf_nyquist_figure(f_hz: np.ndarray, H: np.ndarray, dofs: Sequence[str], unit: str,
                       title: str = "", quantity: str = "H") -> Figure:
    """Draw the Nyquist plot of each DOF's FRF: Im H against Re H, equal scales on both axes.

    Each curve starts at a circle (the lowest frequency of the grid) and its direction of rising
    frequency is shown by an arrow where |H| is largest.  Parameters as :func:`frf_figure`.
    """
    require_matplotlib()
    f, H, dofs = _frf_columns(f_hz, H, dofs)
    with figure(FIGSIZE) as fig:
        ax = fig.subplots()
        lines = []
        for i, dof in enumerate(dofs):
            re, im = H[:, i].real, H[:, i].imag
            (line,) = ax.plot(re, im, linewidth=1.2, label=escape_text(dof))
            color = line.get_color()
            ax.plot(re[:1], im[:1], "o", color=color, markersize=4, markerfacecolor="none")
            mid = min(int(np.argmax(np.abs(H[:, i]))), len(f) - 2)
            if len(f) > 2:
                ax.annotate("", (re[mid + 1], im[mid + 1]), xytext=(re[mid], im[mid]),
                            arrowprops={"arrowstyle": "->", "color": color, "lw": 1.2})
            lines.append(line)
        ax.axhline(0.0, color="0.6", linewidth=0.6, zorder=0)
        ax.axvline(0.0, color="0.6", linewidth=0.6, zorder=0)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel(f"Re {escape_text(quantity)} ({escape_text(unit)})")
        ax.set_ylabel(f"Im {escape_text(quantity)} ({escape_text(unit)})")
        if title:
            suptitle(fig, title)
        k = min(len(dofs), MAX_LEGEND_ENTRIES)
        legend(ax, lines[:k], [escape_text(d) for d in dofs[:k]], hidden=len(dofs) - k)
        return fig


def frf_real_imag_figure(f_hz: np.ndarray, H: np.ndarray, dofs: Sequence[str], unit: str,
                         title: str = "", quantity: str = "H") -> Figure:
    """Draw Re H (top) and Im H (bottom) of each DOF's FRF against frequency, linear scales.

    Parameters as :func:`frf_figure`.
    """
    require_matplotlib()
    f, H, dofs = _frf_columns(f_hz, H, dofs)
    with figure(FIGSIZE) as fig:
        ax_re, ax_im = fig.subplots(2, 1, sharex=True)
        lines = []
        for i, dof in enumerate(dofs):
            (line,) = ax_re.plot(f, H[:, i].real, linewidth=1.2, label=escape_text(dof))
            ax_im.plot(f, H[:, i].imag, linewidth=1.2, color=line.get_color())
            lines.append(line)
        for ax in (ax_re, ax_im):
            ax.axhline(0.0, color="0.6", linewidth=0.6, zorder=0)
        ax_re.set_ylabel(f"Re {escape_text(quantity)} ({escape_text(unit)})")
        ax_im.set_ylabel(f"Im {escape_text(quantity)} ({escape_text(unit)})")
        ax_im.set_xlabel("f (Hz)")
        ax_im.set_xlim(float(f[0]), float(f[-1]))
        if title:
            suptitle(fig, title)
        k = min(len(dofs), MAX_LEGEND_ENTRIES)
        legend(ax_re, lines[:k], [escape_text(d) for d in dofs[:k]], hidden=len(dofs) - k)
        return fig
