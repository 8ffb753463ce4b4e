"""Figures of the structural and shock outputs (matplotlib, only for ``--plot``)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .figures import FIGSIZE, escape_text, figure, require_matplotlib, suptitle

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["srs_figure", "psd_figure", "rsa_figure", "participation_figure"]


def srs_figure(result: Any, title: str = "") -> Figure:
    """The maximax absolute-acceleration SRS with its primary and residual parts (log–log), and the
    pseudo-velocity, against frequency.

    Parameters
    ----------
    result : SrsResult
    title : str
    """
    require_matplotlib()
    f = result.f_hz
    with figure(FIGSIZE) as fig:
        ax, ax_v = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [2, 1]})
        ax.loglog(f, result.absolute_acceleration, linewidth=1.8, color="black", label="maximax")
        primary = np.maximum(result.primary_positive, result.primary_negative)
        residual = np.maximum(result.residual_positive, result.residual_negative)
        ax.loglog(f, np.where(primary > 0, primary, np.nan), linewidth=1.0, linestyle="--", label="primary")
        ax.loglog(f, np.where(residual > 0, residual, np.nan), linewidth=1.0, linestyle=":", label="residual")
        top = float(np.max(result.absolute_acceleration))
        if top > 0:  # a residual that has died away would squash the spectrum: three decades shown
            ax.set_ylim(max(float(np.min(result.absolute_acceleration)) / 3, top * 1e-3), top * 2)
        ax.set_ylabel("absolute acceleration")
        ax.legend(loc="best", fontsize="small")
        ax_v.loglog(f, result.pseudo_velocity, linewidth=1.2)
        ax_v.set_ylabel("pseudo-velocity")
        ax_v.set_xlabel("oscillator natural frequency f (Hz)")
        ax_v.set_xlim(float(f[0]), float(f[-1]))
        for a in (ax, ax_v):
            a.grid(True, which="both", linewidth=0.3)
        if title:
            suptitle(fig, escape_text(title))
        return fig


def psd_figure(result: Any, title: str = "") -> Figure:
    """The input PSD and each DOF's acceleration PSD (log–log), with the RMS in the legend.

    Parameters
    ----------
    result : RandomResult
    title : str
    """
    require_matplotlib()
    f = result.f_hz
    keep = f > 0
    with figure(FIGSIZE) as fig:
        ax = fig.subplots()
        g = result.input_psd[keep]
        ax.loglog(f[keep], np.where(g > 0, g, np.nan), color="black", linewidth=1.0, linestyle="--",
                  label="input")
        for i, dof in enumerate(result.dofs[:10]):
            column = result.psd_acceleration[keep, i]
            ax.loglog(f[keep], np.where(column > 0, column, np.nan), linewidth=1.2,
                      label=f"{escape_text(dof)}: {result.rms_acceleration[i]:.3g} m/s² rms")
        ax.set_xlabel("f (Hz)")
        ax.set_ylabel("acceleration PSD ((m/s²)²/Hz)" + (", absolute" if result.base else ""))
        ax.set_xlim(float(f[keep][0]), float(f[keep][-1]))
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(loc="best", fontsize="small")
        if title:
            suptitle(fig, escape_text(title))
        return fig


def rsa_figure(result: Any, periods: np.ndarray, sa: np.ndarray, title: str = "") -> Figure:
    """The design spectrum with the modes' (T, Sa) marked, and each DOF's peak displacement per mode
    and combined.

    Parameters
    ----------
    result : RsaResult
    periods, sa : ndarray, shape (R,)
        The spectrum's rows (s, m/s²).
    title : str
    """
    require_matplotlib()
    with figure((FIGSIZE[0] * 1.5, FIGSIZE[1])) as fig:
        ax, ax_u = fig.subplots(1, 2)
        ax.plot(periods, sa, color="black", linewidth=1.2, label="spectrum")
        ax.plot(result.period_s, result.sa, "o", color="tab:red", label="modes")
        for j, (t, s) in enumerate(zip(result.period_s[:10], result.sa[:10])):
            ax.annotate(str(j + 1), (t, s), textcoords="offset points", xytext=(4, 4), fontsize="small")
        ax.set_xlabel("period T (s)")
        ax.set_ylabel("pseudo-acceleration Sa (m/s²)")
        ax.set_xlim(0, float(periods[-1]))
        ax.set_ylim(bottom=0)
        ax.grid(True, linewidth=0.3)
        ax.legend(loc="best", fontsize="small")
        levels = np.arange(1, len(result.dofs) + 1)
        ax_u.plot(result.combined_displacement, levels, marker="s", markersize=8, color="0.7", linewidth=4,
                  label=result.combination.upper(), zorder=1)
        for j in range(min(len(result.period_s), 6)):
            ax_u.plot(result.displacement[j], levels, marker="o", markersize=4, linewidth=1.0,
                      label=f"mode {j + 1}", zorder=2)
        ax_u.axvline(0, color="grey", linewidth=0.5)
        ax_u.set_yticks(levels, [escape_text(d) for d in result.dofs] if len(result.dofs) <= 20 else None)
        ax_u.set_xlabel("peak displacement relative to the ground (m)")
        ax_u.grid(True, linewidth=0.3)
        ax_u.legend(loc="best", fontsize="small")
        if title:
            suptitle(fig, escape_text(title))
        return fig


def participation_figure(modal: Any, part: Any, title: str = "") -> Figure:
    """Each mode's effective-mass fraction (bars) and the cumulative fraction (line) against mode
    number, with the codes' 90 % line.

    Parameters
    ----------
    modal : ModalResult
        The modes (for their frequencies on the axis labels).
    part : Participation
    title : str
    """
    require_matplotlib()
    count = min(len(part.effective_mass), 60)
    modes = np.arange(1, count + 1)
    with figure(FIGSIZE) as fig:
        ax = fig.subplots()
        ax.bar(modes, 100 * part.effective_mass_fraction[:count], color="tab:blue", label="effective mass")
        ax.plot(modes, 100 * part.cumulative_mass_fraction[:count], "o-", color="black", label="cumulative")
        ax.axhline(90, color="tab:red", linewidth=0.8, linestyle="--", label="90 %")
        if count <= 12:
            ax.set_xticks(modes, [f"{j}\n{f:.3g} Hz" for j, f in zip(modes, modal.f_hz[:count])])
        ax.set_xlabel("mode")
        where = f"({part.direction})" if part.direction else "moving with the ground"
        ax.set_ylabel(f"% of the total mass {where}")
        ax.set_ylim(0, 105)
        ax.grid(True, axis="y", linewidth=0.3)
        ax.legend(loc="center right", fontsize="small")
        if title:
            suptitle(fig, escape_text(title))
        return fig
