"""``vib animate``: the GIF, SVG and HTML it writes, checked against the frame model."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import vibcli
from vibcli.output.animation import mode_frames
from vibcli.output.animation_writers import layout

SVG = "{http://www.w3.org/2000/svg}"
MASS_RGB = (0x4E, 0x79, 0xA7)


def _points(text: str) -> np.ndarray:
    return np.array([[float(v) for v in pair.split(",")] for pair in text.split()])


def test_gif_frames_size_and_motion(run, tmp_path):
    from PIL import Image, ImageChops

    out = tmp_path / "m.gif"
    result = run("animate", "--mode", "1", "-o", str(out))
    assert result.exit_code == 0, result.stderr
    lines = result.stdout.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"wrote {out}: mode 1: one period in 40 frames")
    frames = mode_frames(vibcli.default_system(), 1)
    lay = layout(frames)
    assert f"40 frames, {lay.width}×{lay.height} px" in lines[0]
    with Image.open(out) as im:
        assert im.n_frames == 40 and im.size == (lay.width, lay.height)
        assert im.info["loop"] == 0 and im.info["duration"] == 50
        images = []
        for k in range(im.n_frames):
            im.seek(k)
            images.append(im.convert("RGB"))
    for a, b in zip(images, images[1:]):
        assert ImageChops.difference(a, b).getbbox() is not None


def _block_centres(image, row: int) -> list[float]:
    """The centres of the runs of the blocks' colour along one pixel row."""
    pixels = np.asarray(image)[row].astype(int)
    inside = (np.abs(pixels - MASS_RGB).max(axis=1) <= 12).astype(int)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], inside, [0]])))
    return [(a + b) / 2 for a, b in zip(edges[::2], edges[1::2]) if b - a > 5]


@pytest.mark.parametrize("mode", [1, 2])
def test_gif_middle_frame_is_the_mirror_image(run, tmp_path, mode):
    """A standing mode: the blocks in frame 20 are where frame 0's are, mirrored about the rest
    positions (in pixels, to within the rasterisation), and both are where the frame model says."""
    from PIL import Image

    out = tmp_path / "m.gif"
    assert run("animate", "--mode", str(mode), "-o", str(out)).exit_code == 0
    frames = mode_frames(vibcli.default_system(), mode)
    lay = layout(frames)
    (ox, oy), unit = lay.origin[0], lay.scale[0]
    with Image.open(out) as im:
        im.seek(0)
        first = _block_centres(im.convert("RGB"), round(oy))
        im.seek(20)
        middle = _block_centres(im.convert("RGB"), round(oy))
    rest = ox + unit * np.array([1.0, 2.0])
    expected = ox + unit * frames.panels[0].positions[0, :, 0]
    np.testing.assert_allclose(first, expected, atol=0.75)
    np.testing.assert_allclose(np.array(middle) - rest, -(np.array(first) - rest), atol=0.75)
    assert np.abs(np.array(first) - rest).max() > 10  # the motion is visible


def test_svg_is_well_formed_and_animates_the_frame_model(run, tmp_path, examples):
    out = tmp_path / "modes.svg"
    system_file = examples / "tuned_absorber.yaml"
    assert run("animate", str(system_file), "--mode", "all", "--frames", "12", "-o", str(out)).exit_code == 0
    root = ET.parse(out).getroot()
    assert root.tag == f"{SVG}svg"
    frames = mode_frames(vibcli.load(system_file), "all", frames=12)
    lay = layout(frames)
    panels = root.findall(f"{SVG}g")
    assert len(panels) == len(frames.panels) == 2
    for i, (group, panel) in enumerate(zip(panels, frames.panels)):
        moving = sum(s.moves for s in panel.shapes)
        labelled = sum(s.moves and s.kind == "mass" for s in panel.shapes)
        animations = group.findall(f".//{SVG}animate")
        assert len(animations) == moving + 2 * labelled
        assert all(a.get("repeatCount") == "indefinite" and a.get("dur") == "0.6s" for a in animations)
        blocks = [e for e in group if e.get("class") == "mass"]
        assert len(blocks) == 2
        (ox, oy), unit = lay.origin[i], lay.scale[i]
        for j, block in enumerate(blocks):
            values = block.find(f"{SVG}animate").get("values").split(";")
            assert len(values) == 13 and values[-1] == values[0]  # the loop closes
            centres = np.array([_points(v).mean(axis=0) for v in values[:12]])
            model = panel.positions[:, j]
            np.testing.assert_allclose(centres[:, 0], ox + unit * model[:, 0], atol=0.006)
            np.testing.assert_allclose(centres[:, 1], oy - unit * model[:, 1], atol=0.006)
        title = group.find(f"{SVG}text").text
        assert title == panel.title


def test_svg_escapes_names(run, tmp_path):
    system = tmp_path / "odd.yaml"
    system.write_text('name: "a <b> & c"\nmasses: {m1: 1, m2: 1}\n'
                      'springs:\n  k1: {between: [ground, m1], k: 1}\n  k2: {between: [m1, m2], k: 1}\n')
    for name in ("odd.svg", "odd.html"):
        out = tmp_path / name
        result = run("animate", str(system), "-o", str(out))
        assert result.exit_code == 0, result.stderr
        text = out.read_text()
        assert "a &lt;b&gt; &amp; c" in text and "<b>" not in text
    ET.parse(tmp_path / "odd.svg")


def test_html_embeds_the_svg_without_network(run, tmp_path):
    out = tmp_path / "a.html"
    assert run("animate", "examples/torsional_shaft.yaml", "-o", str(out)).exit_code == 0
    text = out.read_text()
    assert text.startswith("<!DOCTYPE html>") and "<svg" in text and "<animate" in text
    assert "http://" not in text.replace('xmlns="http://www.w3.org/2000/svg"', "")
    assert "https://" not in text and "<script" not in text


def test_response_gif(run, tmp_path):
    from PIL import Image

    out = tmp_path / "r.gif"
    result = run("animate", "--response", "--frames", "30", "--fps", "15", "--speed", "3", "-o", str(out))
    assert result.exit_code == 0, result.stderr
    assert "response: 5.8 s of the system in 30 frames (2 s at 15 fps, speed ×3)" in result.stdout
    with Image.open(out) as im:
        assert im.n_frames == 30


def test_bodies_in_space_two_views(run, tmp_path, examples):
    out = tmp_path / "e.svg"
    assert run("animate", str(examples / "engine_mounts.yaml"), "--mode", "2", "-o", str(out)).exit_code == 0
    titles = [g.find(f"{SVG}text").text for g in ET.parse(out).getroot().findall(f"{SVG}g")]
    assert titles[0].endswith("(front, x–z)") and titles[1].endswith("(top, x–y)")


def test_mp4_without_ffmpeg_is_one_line(run, tmp_path, monkeypatch, assert_one_line_error):
    monkeypatch.setenv("PATH", str(tmp_path))
    result = run("animate", "-o", str(tmp_path / "a.mp4"))
    assert_one_line_error(result, 1, "MP4 needs ffmpeg on the PATH")
    assert not (tmp_path / "a.mp4").exists()


@pytest.mark.parametrize("args, fragments", [
    (["--frames", "5000"], ["--frames", "1<=x<=1000"]),
    (["--frames", "1"], ["--frames"]),
    (["--mode", "3"], ["--mode", "1..2"]),
    (["--mode", "x"], ["--mode", "not a mode number"]),
    (["--fps", "0"], ["--fps"]),
    (["--scale", "2"], ["--scale"]),
    (["--speed", "2"], ["--speed", "--response"]),
    (["--mode", "1", "--response"], ["--mode or --response"]),
])
def test_usage_errors(run, tmp_path, assert_one_line_error, args, fragments):
    out = tmp_path / "a.gif"
    result = run("animate", *args, "-o", str(out))
    assert_one_line_error(result, 2, *fragments[:1])
    assert not out.exists()


def test_unknown_format_and_matrix_systems(run, tmp_path, assert_one_line_error, examples):
    assert_one_line_error(run("animate", "-o", str(tmp_path / "a.avi")), 2,
                          "cannot tell the animation format of",
                          "from '.avi' (valid: .gif, .svg, .html, .htm, .mp4)")
    assert_one_line_error(run("animate", "-o", "-"), 2,
                          "cannot tell the animation format of '-' from no extension (valid: .gif")
    result = run("animate", str(examples / "bounce_pitch_matrix.yaml"), "-o", str(tmp_path / "a.svg"))
    assert_one_line_error(result, 1, "bounce_pitch_matrix.yaml", "matrices")


def test_help_has_an_example(run):
    assert "vib animate --mode all -o modes.svg" in run("animate", "--help").stdout


def test_mp4_pipes_the_gif_frames_to_ffmpeg(run, tmp_path, monkeypatch):
    """A stand-in ffmpeg (it checks the rate and copies its raw RGB input to its output file):
    every frame is sent, at the stated size."""
    import sys

    fake = tmp_path / "bin" / "ffmpeg"
    fake.parent.mkdir()
    fake.write_text(f"#!{sys.executable}\nimport sys\nargs = sys.argv[1:]\n"
                    "assert args[args.index('-r') + 1] == '12'\n"
                    "open(args[-1], 'wb').write(sys.stdin.buffer.read())\n")
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", str(fake.parent))
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    out = tmp_path / "a.mp4"
    result = run("animate", "--frames", "6", "--fps", "12", "-o", str(out))
    assert result.exit_code == 0, result.stderr
    lay = layout(mode_frames(vibcli.default_system(), 1, frames=6))
    assert out.stat().st_size == 6 * lay.width * lay.height * 3
    assert f"6 frames, {lay.width}×{lay.height} px" in result.stdout


def test_gif_says_when_alike_frames_are_merged(run, tmp_path):
    from PIL import Image

    out = tmp_path / "slow.gif"
    result = run("animate", "--frames", "400", "--scale", "0.05", "-o", str(out))
    assert result.exit_code == 0, result.stderr
    with Image.open(out) as im:
        stored = im.n_frames
        total = 0
        for k in range(stored):
            im.seek(k)
            total += im.info["duration"]
    assert stored < 400 and f"400 frames ({stored} distinct" in result.stdout
    assert total == 400 * 50  # 20 s: the timing is kept
