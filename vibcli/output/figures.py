"""What every figure shares: the style, the formats, an Agg figure without pyplot, saving into the
command's output transaction, and the layout helpers (legends, titles, labels that avoid each other).

matplotlib is imported only inside the functions, so importing this module stays cheap; it is an
optional dependency (the ``plot`` extra) and :func:`require_matplotlib` turns its absence into a
one-line :class:`~vibcli.errors.VibError`.  Every figure is drawn under matplotlib's default
style plus :data:`RC` (a user's matplotlibrc does not change it), at :data:`FIGSIZE` inches and
:data:`DPI` for PNG, with text of at least 9 pt.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from contextlib import contextmanager
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from ..errors import VibError
from .artifacts import KINDS, write
from .files import Outputs

if TYPE_CHECKING:  # pragma: no cover
    from collections.abc import Iterable, Iterator

    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["FORMATS", "FIGSIZE", "DPI", "MAX_MODE_PANELS", "MAX_LEGEND_ENTRIES", "MAX_PEAK_MARKERS",
           "MAX_POINTS",
           "require_matplotlib", "modes_figure_size", "figure", "write_figure", "save"]

#: Output formats, chosen by the path's extension.
FORMATS = KINDS["figure"].extensions
#: Size of the response and spectrum figures (and of mode figures with up to 4 modes), inches.
FIGSIZE = (6.4, 4.8)
#: Resolution of PNG output, dots per inch: 6.4 × 4.8 in → 960 × 720 px.
DPI = 150
#: At most this many modes get a panel; a note in the figure says when more exist.
MAX_MODE_PANELS = 12
#: At most this many DOFs are named in a legend (the rest are drawn, and counted in the legend).
MAX_LEGEND_ENTRIES = 10
#: More peaks than this are not marked (nor their frequencies written).
MAX_PEAK_MARKERS = 100
#: Longer series are reduced to a min/max envelope of about this many points (≪ 1 px per point).
MAX_POINTS = 20_000

LABEL_BOX = {"boxstyle": "square,pad=0.1", "facecolor": "white", "edgecolor": "none", "alpha": 0.85}
INSTALL_HINT = 'plotting needs matplotlib: pip install "vibcli[plot]"'
FONT_PT = 9  # smallest text in a figure
CHAR_PT = 0.62 * FONT_PT  # typical width of a digit or letter at that size
RC: dict[str, Any] = {
    "font.family": "sans-serif",
    "font.sans-serif": ["DejaVu Sans"],
    "mathtext.fontset": "dejavusans",
    "font.size": 10,
    "axes.titlesize": 10,
    "axes.labelsize": 10,
    "xtick.labelsize": FONT_PT,
    "ytick.labelsize": FONT_PT,
    "legend.fontsize": FONT_PT,
    "figure.titlesize": 11,
    "figure.facecolor": "white",
    "axes.facecolor": "white",
    "savefig.facecolor": "white",
    "savefig.transparent": False,
    "savefig.bbox": "standard",  # never "tight": the pixel size is FIGSIZE × DPI
    "savefig.dpi": DPI,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linewidth": 0.6,
    "svg.hashsalt": "vibcli",  # reproducible SVG ids
    "svg.fonttype": "path",  # SVG text as paths: looks the same without the fonts
    "pdf.fonttype": 42,
    "text.usetex": False,
}


def require_matplotlib() -> None:
    """Raise :class:`VibError` with an install hint when matplotlib cannot be imported."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise VibError(INSTALL_HINT) from None


def panel_grid(count: int) -> tuple[int, int]:
    """Rows and columns of the mode panels for ``count`` (≤ MAX_MODE_PANELS) modes."""
    if count <= 3:
        return max(count, 1), 1
    if count <= 4:
        return 2, 2
    if count <= 6:
        return 3, 2
    if count <= 9:
        return 3, 3
    return 4, 3


def modes_figure_size(modes: int) -> tuple[float, float]:
    """Width and height in inches of :func:`plot_modes`' figure for a system with ``modes`` modes.

    6.4 × 4.8 in up to 4 modes; larger grids get 2.2 in per row and 3.2 in per column.
    """
    rows, cols = panel_grid(min(modes, MAX_MODE_PANELS))
    return (round(max(FIGSIZE[0], 3.2 * cols), 2), round(max(FIGSIZE[1], 2.2 * rows), 2))


@contextmanager
def figure(figsize: tuple[float, float]) -> Iterator[Figure]:
    """A fresh Figure on an Agg canvas, drawn under vibcli's style; nothing global survives."""
    require_matplotlib()
    import matplotlib.style
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    with matplotlib.style.context(["default", RC]):
        fig = Figure(figsize=figsize, dpi=DPI, layout="constrained")
        FigureCanvasAgg(fig)
        yield fig


def write_figure(fig: Figure, stream: IO[bytes], fmt: str, name: str = "the figure") -> None:
    """Write ``fig`` to ``stream`` in format ``fmt`` (``"png"``, ``"svg"`` or ``"pdf"``), under the
    style it was drawn in (the same bytes whatever the user's matplotlibrc says); ``name``, the
    file as the user gave it, is named by the errors.  The figure entry of
    :data:`vibcli.output.artifacts.KINDS`."""
    import matplotlib.style

    metadata = {"png": {"Software": None}, "svg": {"Date": None}, "pdf": {"CreationDate": None}}[fmt]
    try:
        with matplotlib.style.context(["default", RC]):
            fig.savefig(stream, format=fmt, dpi=DPI, metadata=metadata)
    except OSError as e:
        raise VibError(f"cannot write '{name}': {e.strerror or e}") from None
    except (OverflowError, ValueError):  # matplotlib's transforms on values near 1e308
        raise VibError(f"the figure '{name}' cannot be drawn: its values are beyond what the "
                       "plotting library's transforms hold (near the top of double range); rescale the "
                       "units") from None


def save(fig: Figure, path: str | os.PathLike[str]) -> None:
    """Write ``fig`` to ``path`` atomically (never a partial file), its extension (``.png``,
    ``.svg``, ``.pdf``) picking the format: for a script or a notebook; a command writes through
    its own output transaction (:func:`vibcli.output.artifacts.write`)."""
    name = os.fspath(path)
    try:
        with Outputs() as outputs:
            write(outputs, "figure", name, fig)
    except OSError as e:
        raise VibError(f"cannot write '{name}': {e.strerror or e}") from None


def escape_text(s: str) -> str:
    """User text (names, titles) shown literally: ``$`` must not start mathtext."""
    return s.replace("$", r"\$")


def num(v: float, digits: int = 4) -> str:
    """``v`` to ``digits`` significant figures, as the tables print it (with a true minus sign)."""
    if v == 0:
        return "0"
    return f"{v:.{digits}g}".replace("-", "\u2212")


def subscript(j: int) -> str:
    return rf"$\omega_{{{j}}}$"


def envelope(x: np.ndarray, y: np.ndarray, max_points: int = MAX_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """Reduce (x, y) with y of shape (N, k) to a min/max envelope of about ``max_points`` points.

    Each bin of consecutive samples keeps its minimum and maximum, so peaks and
    the extent of fast oscillations survive; a bin is far below a pixel wide.
    """
    n = len(x)
    if n <= max_points:
        return x, y
    size = -(-n // (max_points // 2))
    bins = n // size
    used = bins * size
    block = y[:used].reshape(bins, size, -1)
    ys = np.stack([block.min(axis=1), block.max(axis=1)], axis=1).reshape(2 * bins, -1)
    xb = x[:used].reshape(bins, size)
    xs = np.stack([xb[:, 0], xb[:, -1]], axis=1).reshape(-1)
    return np.concatenate([xs, x[used:]]), np.concatenate([ys, y[used:]])


def streamed_envelope(blocks: Iterable[tuple[np.ndarray, np.ndarray]], n: int,
                      max_points: int = MAX_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """:func:`envelope` of a series given in consecutive blocks (x (b,), y (b, k)) of ``n`` samples
    in all, holding one block and one bin at a time: the same arrays as ``envelope`` of the whole."""
    if n <= max_points:
        parts = list(blocks)
        return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    size = -(-n // (max_points // 2))
    used = n // size * size
    xs: list[np.ndarray] = []
    ys: list[np.ndarray] = []
    rest_x: list[np.ndarray] = []
    rest_y: list[np.ndarray] = []
    carry_x, carry_y = np.zeros(0), None
    seen = 0
    for x, y in blocks:
        y = y.reshape(len(x), -1)
        inside = max(0, min(len(x), used - seen))  # of this block, the samples binned
        seen += len(x)
        if inside < len(x):
            rest_x.append(x[inside:])
            rest_y.append(y[inside:])
        x, y = x[:inside], y[:inside]
        if carry_y is not None:
            x, y = np.concatenate([carry_x, x]), np.concatenate([carry_y, y])
        whole = len(x) // size * size
        if whole:
            bins = whole // size
            block = y[:whole].reshape(bins, size, -1)
            ys.append(np.stack([block.min(axis=1), block.max(axis=1)], axis=1).reshape(2 * bins, -1))
            xb = x[:whole].reshape(whole // size, size)
            xs.append(np.stack([xb[:, 0], xb[:, -1]], axis=1).reshape(-1))
        carry_x, carry_y = x[whole:], y[whole:]
    return np.concatenate(xs + rest_x), np.concatenate(ys + rest_y)


def legend(ax: Axes, handles: list, labels: list[str], hidden: int = 0) -> None:
    """One legend just above the axes (outside the data), in as few rows as fit."""
    if hidden:
        from matplotlib.lines import Line2D

        handles = [*handles, Line2D([], [], linestyle="none")]
        labels = [*labels, f"… and {hidden} more"]
    import matplotlib.figure

    figure = ax.get_figure()
    assert isinstance(figure, matplotlib.figure.Figure)  # our axes are a figure's (no subfigures)
    ncols = legend_columns(labels, figure.get_figwidth() * 72 - 40)
    ax.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=ncols,
              frameon=False, borderaxespad=0.2, columnspacing=1.5)


def legend_columns(labels: Sequence[str], width_pt: float) -> int:
    """The most legend columns (filled column by column, as matplotlib does) that fit ``width_pt``."""
    widths = [len(s) * CHAR_PT + 30 for s in labels]  # handle, padding and text
    for ncols in range(len(labels), 1, -1):
        rows = -(-len(labels) // ncols)
        total = sum(max(widths[c * rows:(c + 1) * rows], default=0.0) + 15 for c in range(ncols))
        if total <= width_pt:
            return ncols
    return 1


def suptitle(fig: Figure, text: str) -> None:
    """A figure title, wrapped to the figure's width."""
    import textwrap

    width = max(20, int((fig.get_figwidth() * 72 - 30) / (0.6 * 11)))
    text = escape_text(text)
    if len(text) > width and ": " in text:  # break after "name:" first
        head, tail = text.split(": ", 1)
        parts = [head + ":", tail]
    else:
        parts = [text]
    fig.suptitle("\n".join(textwrap.fill(part, width) for part in parts))


def tick_step(names: Sequence[str], width_pt: float) -> int:
    """Label every step-th DOF so that the names fit side by side in ``width_pt``."""
    slot = max(len(s) for s in names) * CHAR_PT + 8
    return max(1, math.ceil(len(names) * slot / max(width_pt, 1.0)))


def label_digits(n: int, width_pt: float) -> int | None:
    """Significant figures of the amplitude labels that fit n per ``width_pt`` (None: no labels)."""
    slot = width_pt / max(n, 1)
    for digits in (4, 3, 2):
        # sign, "0.", digits, and a little space
        if slot >= (digits + 3) * CHAR_PT + 4:
            return digits
    return None


LABEL_PLACES = ((6, 3, "left", "bottom"), (6, 15, "left", "bottom"), (-6, 3, "right", "bottom"),
                 (6, 27, "left", "bottom"), (-6, 15, "right", "bottom"), (6, -4, "left", "top"),
                 (-6, -4, "right", "top"), (6, -16, "left", "top"))


def avoid_overlaps(fig: Figure, ax: Axes, notes: list, obstacles: list) -> None:
    """Move each annotation in ``notes`` to the first place in LABEL_PLACES inside the axes that
    overlaps neither ``obstacles`` nor the notes placed before it (measured after the layout)."""
    if not notes:
        return
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]  # the Agg canvas's (not the base's)
    frame = ax.get_window_extent(renderer)
    placed = [o.get_window_extent(renderer) for o in obstacles]
    for note in notes:
        for dx, dy, ha, va in LABEL_PLACES:
            note.xyann = (dx, dy)
            note.set_horizontalalignment(ha)
            note.set_verticalalignment(va)
            box = note.get_window_extent(renderer)
            inside = (box.x0 >= frame.x0 and box.x1 <= frame.x1 and box.y0 >= frame.y0
                      and box.y1 <= frame.y1)
            if inside and not any(box.overlaps(other) for other in placed):
                break
        else:
            note.xyann = (6, 3)
            note.set_horizontalalignment("left")
            note.set_verticalalignment("bottom")
            box = note.get_window_extent(renderer)
        placed.append(box)
