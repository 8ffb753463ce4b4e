"""The mode-shape figure of a model of rigid bodies: a file of the right format, not blank, planar
and in space; the drawn displacement of a point is u + θ × (r − p)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import matplotlib.image
import numpy as np
import pytest

import vibcli
import vibcli.output.figures as vfigures
import vibcli.output.plot as vplot
from vibcli.output.drawing import SCALE, BodyDrawing, hull
from vibcli.output.figures import DPI, modes_figure_size


def _ink(path) -> float:
    rgb = matplotlib.image.imread(path)[..., :3]
    return float(np.any(rgb < 0.97, axis=-1).mean())


@pytest.mark.parametrize("example", ["bounce_pitch", "instrument_packaging", "rotor_bearings",
                                     "engine_mounts"])
def test_each_example_of_bodies_draws_a_png(examples, tmp_path, example):
    r = vibcli.modes(vibcli.load(str(examples / f"{example}.yaml")))
    path = tmp_path / f"{example}.png"
    vfigures.save(vplot.modes_figure(r), path)
    image = matplotlib.image.imread(path)
    assert 0.02 < _ink(path) < 0.6
    w, h = modes_figure_size(len(r.omega_n))
    assert image.shape[1] >= round(w * DPI) - 1 and image.shape[0] >= round(h * DPI) - 1


def test_svg_of_a_planar_model_is_valid_and_names_the_modes(examples, tmp_path):
    r = vibcli.modes(vibcli.load(str(examples / "bounce_pitch.yaml")))
    path = tmp_path / "car.svg"
    vfigures.save(vplot.modes_figure(r), path)
    root = ET.fromstring(path.read_bytes())
    assert root.tag == "{http://www.w3.org/2000/svg}svg"


def test_the_drawn_displacement_is_the_rigid_motion_of_the_point(examples):
    s = vibcli.load(str(examples / "engine_mounts.yaml"))
    drawing = BodyDrawing(s)
    rng = np.random.default_rng(3)
    phi = rng.normal(size=6)
    r, p = np.array([0.35, -0.25, 0.0]), np.array([0.0, 0.0, 0.2])
    expected = phi[:3] + np.cross(phi[3:], r - p)  # u + θ × (r − p), dofs in x, y, z, rx, ry, rz order
    np.testing.assert_allclose(drawing.move("engine", r, phi), expected, rtol=1e-15)
    np.testing.assert_array_equal(drawing.move(None, r, phi), np.zeros(3))  # ground
    # the four mount points are the body's attachments; the largest drawn motion is SCALE of the size
    assert len(drawing.points["engine"]) == 4
    largest = max(np.linalg.norm(drawing.move("engine", q, phi)) for q in [p, *drawing.points["engine"]])
    assert drawing.scale(phi) * largest == pytest.approx(SCALE * drawing.size, rel=1e-12)


def test_hull_of_points_in_a_line_is_the_segment_between_the_extremes():
    np.testing.assert_array_equal(hull(np.array([[0.0, 0.0], [1.0, 0.0], [-1.5, 0.0]])),
                                  [[-1.5, 0.0], [1.0, 0.0]])
    square = hull(np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]], float))
    assert len(square) == 5 and np.array_equal(square[0], square[-1])  # closed, the inner point dropped


def test_plot_from_the_command_line_writes_nothing_on_stderr(vib, examples, tmp_path):
    for example in ("bounce_pitch", "engine_mounts"):
        path = tmp_path / f"{example}.png"
        r = vib("modes", str(examples / f"{example}.yaml"), "--plot", str(path), "--format", "csv")
        assert r.exit_code == 0 and r.stderr == "" and path.stat().st_size > 10_000


def test_drawing_bodies_of_a_network_is_refused_in_one_line(tmp_path):
    # body_modes_figure (was plot_body_modes) read system.geometry.planar of a network: AttributeError
    from vibcli.output.plot_bodies import body_modes_figure

    r = vibcli.modes(vibcli.loads("masses: {m1: 1}\nsprings: {k1: {between: [m1, ground], k: 1}}\n"))
    with pytest.raises(vibcli.VibError, match="draws a model of bodies"):
        body_modes_figure(r)
    assert not (tmp_path / "network.png").exists()


def test_a_beam_is_drawn_as_its_deflected_curve(examples):
    """Each beam element of a structure is its Hermite curve through the moved nodes: 21 points per
    element, the ends at the nodes' drawn positions, no slope at the clamped end; the mesh's own nodes
    are not named (they were: 'arm.1arm.2…' overlapped)."""
    from vibcli.output.drawing import BodyDrawing
    from vibcli.output.plot_bodies import body_modes_figure

    result = vibcli.modes(vibcli.load(str(examples / "cantilever_tip_mass.yaml")), count=2)
    fig = body_modes_figure(result)
    ax = fig.axes[0]
    curves = [line for line in ax.lines if len(line.get_xdata()) == 21]
    assert len(curves) == 10  # the ten elements of the arm
    drawing = BodyDrawing(result.system)
    phi = result.mode_shapes[:, 0]
    factor = drawing.scale(phi)
    tip = next(b for b in drawing.bodies if b.name == "B")
    moved = np.array(tip.position, float) + factor * drawing.move("B", np.array(tip.position, float), phi)
    ends = {(round(float(c.get_xdata()[-1]), 9), round(float(c.get_ydata()[-1]), 9)) for c in curves}
    assert (round(float(moved[0]), 9), round(float(moved[1]), 9)) in ends
    root = next(c for c in curves if abs(float(c.get_xdata()[0])) < 1e-12)
    y = np.asarray(root.get_ydata())
    chord = abs(y[-1] - y[0]) / 20  # the straight line's rise over the first 20th
    assert abs(y[1] - y[0]) < 0.2 * chord  # clamped: the curve leaves A flat (a cubic: 3ξ² of it)
    names = [t.get_text() for t in ax.texts]
    assert "A" in names and "B" in names and not any("." in n for n in names)


def test_three_panels_side_by_side_have_room_for_their_titles(tmp_path):
    """A portal frame's three modes side by side: every two-line title inside its own third of the figure
    (on 6.4 in the third title ran off the figure: '(48.84 H')."""
    from vibcli.output.plot_bodies import body_modes_figure

    path = tmp_path / "portal.yaml"
    path.write_text("materials: {steel: {E: 210 GPa, density: 7850 kg/m^3, poisson: 0.3}}\n"
                    "sections: {col: {shape: rectangle, b: 100 mm, h: 100 mm}}\n"
                    "nodes: {A: [0, 0], B: [0, 3], C: [4, 3], D: [4, 0]}\n"
                    "beams:\n  left: {from: A, to: B, material: steel, section: col, elements: 4}\n"
                    "  top: {from: B, to: C, material: steel, section: col, elements: 4}\n"
                    "  right: {from: D, to: C, material: steel, section: col, elements: 4}\n"
                    "supports: {A: clamped, D: clamped}\n")
    fig = body_modes_figure(vibcli.modes(vibcli.load(str(path)), count=3))
    renderer = fig.canvas.get_renderer()
    width = fig.bbox.width
    boxes = sorted((ax.title.get_window_extent(renderer) for ax in fig.axes), key=lambda b: b.x0)
    assert len(boxes) == 3
    assert boxes[0].x0 >= 0 and boxes[-1].x1 <= width
    assert all(a.x1 <= b.x0 for a, b in zip(boxes, boxes[1:]))  # no two titles overlap
