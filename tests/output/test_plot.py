"""Figures: files of the right format and pixel size, not blank, labelled; no import-time matplotlib."""

from __future__ import annotations

import struct
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET

import matplotlib
import matplotlib.image
import numpy as np
import pytest

import vibcli
import vibcli.output.figures as vfigures
import vibcli.output.plot as vplot
from vibcli import VibError
from vibcli.analysis.free import free_vibration
from vibcli.analysis.grid import default_time_grid
from vibcli.analysis.spectrum import amplitude_spectrum, find_peaks

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
#: 6.4 × 4.8 in at 150 dpi
PNG_SIZE = (960, 720)


@pytest.fixture(scope="module")
def default_run():
    """Modes, the response from x(0) = (0, 1), v(0) = 0 and its spectrum with peaks, as docs/ uses."""
    system = vibcli.default_system()
    modal = vibcli.modes(system)
    grid = default_time_grid(modal)
    response = free_vibration(modal, np.array([0.0, 1.0]), np.zeros(2)).evaluate(grid.times())
    spectrum = amplitude_spectrum(response.displacement, grid.dt)
    peaks = find_peaks(spectrum, system.dofs, modal.omega_n)
    return system, modal, response, spectrum, peaks


def _draw(kind: str, run, path) -> None:
    system, modal, response, spectrum, peaks = run
    if kind == "modes":
        vfigures.save(vplot.modes_figure(modal), path)
    elif kind == "response":
        vfigures.save(vplot.response_figure(response, system.dofs, "m", title="Free vibration"), path)
    else:
        figure = vplot.spectrum_figure(spectrum, system.dofs, peaks, modal.omega_n, "m", title="Spectrum")
        vfigures.save(figure, path)


def png_size(data: bytes) -> tuple[int, int]:
    """Width and height from the PNG's IHDR chunk."""
    assert data[:8] == PNG_MAGIC
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def assert_not_blank(path) -> None:
    rgb = matplotlib.image.imread(path)[..., :3]
    rgb8 = (rgb * 255).round().astype(np.uint32)
    colours = np.unique((rgb8[..., 0] << 16) | (rgb8[..., 1] << 8) | rgb8[..., 2])
    assert len(colours) > 20, f"only {len(colours)} distinct colours"
    ink = np.any(rgb < 0.97, axis=-1).mean()  # the background is white
    assert 0.02 < ink < 0.6, f"{ink:.1%} of the pixels are not background"


@pytest.mark.parametrize("kind", ["modes", "response", "spectrum"])
@pytest.mark.parametrize("fmt", ["png", "svg", "pdf"])
def test_each_plot_writes_a_valid_file_of_the_format_named_by_the_extension(kind, fmt, default_run,
                                                                           tmp_path):
    path = tmp_path / f"{kind}.{fmt}"
    _draw(kind, default_run, path)
    data = path.read_bytes()
    if fmt == "png":
        assert png_size(data) == PNG_SIZE
        assert matplotlib.image.imread(path).shape[:2] == PNG_SIZE[::-1]
        assert_not_blank(path)
    elif fmt == "svg":
        root = ET.fromstring(data)
        assert root.tag == "{http://www.w3.org/2000/svg}svg"
        assert root.get("width") == "460.8pt" and root.get("height") == "345.6pt"  # 6.4 × 4.8 in
        assert len(root.findall(".//{http://www.w3.org/2000/svg}path")) > 20
    else:
        assert data.startswith(b"%PDF-")
        assert data.rstrip().endswith(b"%%EOF")
        assert b"/MediaBox [ 0 0 460.8 345.6 ]" in data
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temporary file left


def test_uppercase_extension_and_pathlike_accepted(default_run, tmp_path):
    path = tmp_path / "MODES.PNG"
    _draw("modes", default_run, path)
    assert png_size(path.read_bytes()) == PNG_SIZE


@pytest.mark.parametrize("kind", ["modes", "response", "spectrum"])
@pytest.mark.parametrize("name", ["figure.jpg", "figure", "figure.png.txt"])
def test_unknown_extension_is_an_error_naming_the_valid_ones(kind, name, default_run, tmp_path):
    path = tmp_path / name
    with pytest.raises(VibError, match=r"valid: \.png, \.svg, \.pdf") as info:
        _draw(kind, default_run, path)
    assert "\n" not in str(info.value)
    assert not path.exists()


def test_unwritable_path_is_a_vib_error(default_run, tmp_path):
    with pytest.raises(VibError, match="cannot write .*missing"):
        _draw("response", default_run, tmp_path / "missing" / "r.png")


def test_missing_matplotlib_gives_the_install_hint(monkeypatch, default_run, tmp_path):
    for name in [m for m in sys.modules if m == "matplotlib" or m.startswith("matplotlib.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib → ImportError
    with pytest.raises(VibError, match=r'^plotting needs matplotlib: pip install "vibcli\[plot\]"$'):
        vplot.require_matplotlib()
    with pytest.raises(VibError, match="plotting needs matplotlib"):
        _draw("modes", default_run, tmp_path / "m.png")


def test_importing_vibcli_does_not_import_matplotlib_until_a_plot_is_drawn(tmp_path):
    code = textwrap.dedent(f"""
        import sys
        import vibcli, vibcli.output.plot, vibcli.io.templates
        loaded = sorted(m for m in sys.modules if m.split(".")[0] == "matplotlib")
        assert not loaded, loaded
        figure = vibcli.output.plot.modes_figure(vibcli.modes(vibcli.default_system()))
        vibcli.output.figures.save(figure, {str(tmp_path / "m.png")!r})
        assert "matplotlib" in sys.modules
        assert "matplotlib.pyplot" not in sys.modules, "pyplot was imported"
        print("ok")
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_global_matplotlib_settings_are_left_as_they_were(default_run, tmp_path):
    before = dict(matplotlib.rcParams)
    with matplotlib.rc_context({"savefig.bbox": "tight", "font.size": 4}):  # a user's odd settings
        _draw("spectrum", default_run, tmp_path / "s.png")
        assert matplotlib.rcParams["font.size"] == 4
        assert png_size((tmp_path / "s.png").read_bytes()) == PNG_SIZE  # "tight" not used
    assert dict(matplotlib.rcParams) == before


def _texts(ax) -> list[str]:
    return [t.get_text() for t in ax.texts]


def test_mode_panels_show_ratios_names_and_frequencies(default_run):
    _, modal, *_ = default_run
    fig = vplot.modes_figure(modal)
    ax1, ax2 = fig.axes
    assert ax1.get_title() == "Mode 1: $\\omega$ = 0.618 rad/s (0.09836 Hz)"
    assert ax2.get_title() == "Mode 2: $\\omega$ = 1.618 rad/s (0.2575 Hz)"
    assert _texts(ax1) == ["0.618", "1"]
    assert _texts(ax2) == ["\u22121.618", "1"]
    for ax in (ax1, ax2):
        assert [t.get_text() for t in ax.get_xticklabels()] == ["m1", "m2"]
        assert list(ax.get_xticks()) == [1, 2]
        assert ax.get_ylabel() == "amplitude ratio"
        lo, hi = ax.get_ylim()
        assert lo < 0 < hi
    assert "m2 = 1" in fig.get_supxlabel()
    assert "two-mass" in fig.get_suptitle().lower()


def test_rigid_body_mode_is_labelled(examples):
    system = vibcli.load(str(examples / "free_free_pair.yaml"))
    titles = [ax.get_title() for ax in vplot.modes_figure(vibcli.modes(system)).axes]
    assert titles[0] == "Mode 1: rigid-body mode ($\\omega$ = 0)"
    assert titles[1].startswith("Mode 2: $\\omega$ = 31.62 rad/s")


def test_many_modes_are_capped_in_a_grid_with_a_note(chain, tmp_path):
    modal = vibcli.modes(chain(15, "fixed-free"))
    path = tmp_path / "modes.png"
    vfigures.save(vplot.modes_figure(modal), path)
    width, height = vplot.modes_figure_size(15)
    assert (width, height) == (9.6, 8.8)  # 4 rows × 3 columns
    assert png_size(path.read_bytes()) == (round(width * vplot.DPI), round(height * vplot.DPI))
    assert_not_blank(path)


def test_many_modes_figure_content(chain):
    fig = vplot.modes_figure(vibcli.modes(chain(15, "fixed-free")))
    assert len(fig.axes) == vplot.MAX_MODE_PANELS
    assert fig.axes[-1].get_title().startswith("Mode 12\n")
    assert "First 12 of 15 modes shown" in fig.get_supxlabel()
    for ax in fig.axes:  # 15 names do not fit a third of the width: every other one
        labels = [t.get_text() for t in ax.get_xticklabels()]
        assert labels[0] == "m1" and 2 <= len(labels) < 15


def test_response_draws_every_dof_with_legend_and_units(default_run):
    system, _, response, *_ = default_run
    fig = vplot.response_figure(response, system.dofs, "m", title="Free vibration")
    (ax,) = fig.axes
    assert ax.get_xlabel() == "t (s)"
    assert ax.get_ylabel() == "$x$ (m)"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["m1", "m2"]
    for i, line in enumerate(ax.lines[:2]):
        np.testing.assert_array_equal(line.get_xdata(), response.t)
        np.testing.assert_array_equal(line.get_ydata(), response.displacement[:, i])
    assert ax.get_xlim() == (0.0, response.t[-1])
    assert fig.get_suptitle() == "Free vibration"


def test_torsional_response_is_labelled_in_radians(examples):
    modal = vibcli.modes(vibcli.load(str(examples / "torsional_shaft.yaml")))
    r = free_vibration(modal, np.ones(2), np.zeros(2)).evaluate(np.linspace(0, 1, 50))
    fig = vplot.response_figure(r, modal.system.dofs, modal.system.units.coordinate)
    assert fig.axes[0].get_ylabel() == "$\\theta$ (rad)"


def test_response_dof_names_must_match(default_run, tmp_path):
    _, _, response, *_ = default_run
    with pytest.raises(VibError, match="2 DOFs but 3 names"):
        vplot.response_figure(response, ("a", "b", "c"), "m")


def test_spectrum_marks_natural_frequencies_and_annotates_peaks(default_run):
    system, modal, _, spectrum, peaks = default_run
    fig = vplot.spectrum_figure(spectrum, system.dofs, peaks, modal.omega_n, "m")
    (ax,) = fig.axes
    assert ax.get_xlabel() == "f (Hz)"
    assert ax.get_ylabel() == "amplitude (m)"
    texts = _texts(ax)
    assert "$\\omega_{1}$ = 0.618 rad/s" in texts
    assert "$\\omega_{2}$ = 1.618 rad/s" in texts
    assert "0.09836 Hz" in texts and "0.2575 Hz" in texts
    vertical = sorted(line.get_xdata()[0] for line in ax.lines
                      if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1])
    np.testing.assert_allclose(vertical, modal.f_hz, rtol=1e-11)
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend[:2] == ["m1", "m2"] and "natural frequency" in legend
    # the axis ends past the highest mode, well before Nyquist; every peak is in view
    assert modal.f_hz[-1] < ax.get_xlim()[1] < spectrum.f_hz[-1]
    assert max(p.amplitude for p in peaks) < ax.get_ylim()[1]


def test_spectrum_labels_do_not_overlap(default_run):
    system, modal, _, spectrum, peaks = default_run
    fig = vplot.spectrum_figure(spectrum, system.dofs, peaks, modal.omega_n, "m")
    fig = fig
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    (ax,) = fig.axes
    boxes = [t.get_window_extent(renderer) for t in ax.texts]
    frame = ax.get_window_extent(renderer)
    for i, a in enumerate(boxes):
        assert frame.x0 <= a.x0 and a.x1 <= frame.x1 and frame.y0 <= a.y0 and a.y1 <= frame.y1
        for b in boxes[i + 1:]:
            assert not a.overlaps(b)


def test_envelope_keeps_extremes_of_long_series():
    t = np.arange(1_000_003) * 1e-3
    x = np.column_stack([np.sin(7 * t), np.cos(3 * t)])
    x[123_457, 0] = 5.0  # a one-sample spike survives
    tt, xx = vfigures.envelope(t, x, 10_000)
    assert len(tt) <= 10_010 and xx.shape == (len(tt), 2)
    np.testing.assert_array_equal(xx.max(axis=0), x.max(axis=0))
    np.testing.assert_array_equal(xx.min(axis=0), x.min(axis=0))
    assert np.all(np.diff(tt) >= 0) and tt[0] == t[0] and tt[-1] == t[-1]
    head_t, head_x = t[:100], x[:100]
    assert vfigures.envelope(head_t, head_x, 10_000) == (head_t, head_x)  # short series: untouched
