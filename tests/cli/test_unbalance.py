"""vib unbalance: a rotor's steady unbalance response, its orbits, bearing forces and deflected shape,
against the Jeffcott rotor's closed forms and the bearings' k·x + c·ẋ."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

E, D, LENGTH, MASS, C_DAMPER, ME = 200e9, 0.03, 0.6, 10.0, 40.0, 1e-3
I_AREA = math.pi * D**4 / 64
K_SHAFT = 192 * E * I_AREA / LENGTH**3   # the clamped–clamped shaft under a central load

JEFFCOTT = f"""name: Jeffcott rotor
materials: {{light: {{E: 200 GPa, density: 1.0e-9 kg/m^3, poisson: 0.3}}}}
sections: {{shaft: {{shape: circle, d: 30 mm}}}}
nodes: {{A: [0, 0, 0], C: [{LENGTH / 2}, 0, 0], B: [{LENGTH}, 0, 0]}}
supports: {{A: clamped, B: clamped}}
rotor: {{axis: x, speed: 0}}
shafts:
  s1: {{from: A, to: C, material: light, section: shaft, elements: 1, theory: euler-bernoulli}}
  s2: {{from: C, to: B, material: light, section: shaft, elements: 1, theory: euler-bernoulli}}
discs:
  d: {{at: C, mass: {MASS}, polar_inertia: 0.12, diametral_inertia: 0.07}}
bearings:
  damper: {{at: C, k: 0, c: {C_DAMPER}}}
unbalance:
  u: {{at: C, me: {ME} kg*m}}
"""


@pytest.fixture
def jeffcott(tmp_path):
    """A disc centred on a (nearly) massless shaft clamped at both ends (its mass 10⁻¹³ of the disc's)."""
    path = tmp_path / "jeffcott.yaml"
    path.write_text(JEFFCOTT)
    return str(path)


def _csv(result):
    assert result.exit_code == 0, result.stderr
    lines = result.stdout.splitlines()
    header = lines[0].split(",")
    return header, np.array([[float(v) for v in line.split(",")] for line in lines[1:]])


def test_jeffcott_amplitude_and_phase_are_the_textbook_ones(run, jeffcott):
    """The disc's amplitude (me/m) r²/√((1 − r²)² + (2ζr)²), r = Ω/ωₙ, lagging by arctan(2ζr/(1 − r²)):
    90° at resonance."""
    wn = math.sqrt(K_SHAFT / MASS)
    zeta = C_DAMPER / (2 * math.sqrt(K_SHAFT * MASS))
    header, rows = _csv(run("unbalance", jeffcott, "--speed", f"0..{3 * wn!r}rad/s", "--points", "7",
                            "--format", "csv"))
    r = rows[:, header.index("speed_rpm")] * math.pi / 30 / wn
    expected = ME / MASS * r**2 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)
    for column in ("C.y_amp_m", "C.z_amp_m", "C_major_m", "C_minor_m"):
        assert np.allclose(rows[:, header.index(column)], expected, rtol=1e-9, atol=1e-300), column
    lag = -np.radians(rows[1:, header.index("C.y_phase_deg")])
    assert np.allclose(lag, np.arctan2(2 * zeta * r[1:], 1 - r[1:] ** 2), rtol=1e-9, atol=0)
    assert r[2] == pytest.approx(1.0, rel=1e-12)
    assert rows[2, header.index("C.y_phase_deg")] == pytest.approx(-90.0, rel=1e-9)
    # the damper carries c·Ω·x (a circle: the same magnitude all round)
    speed = r * wn
    assert np.allclose(rows[:, header.index("damper_force_n")], C_DAMPER * speed * expected, rtol=1e-9,
                       atol=1e-300)


def test_an_isotropic_rotors_orbits_are_circles(run, examples):
    """Isotropic bearings and an axisymmetric shaft: the response whirls forward on a circle at every
    node (minor = major), and the isotropic bearings carry √(k² + (cΩ)²) × its radius."""
    result = run("unbalance", str(examples / "overhung_rotor.yaml"), "--speed", "500..10000rpm", "--points",
                 "40", "--format", "json")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["amplitude"] == "0-peak"
    speed = np.array(data["speed_rpm"]) * math.pi / 30
    nodes = {n["node"]: n for n in data["nodes"]}
    for n in nodes.values():
        major, minor = np.array(n["major_m"]), np.array(n["minor_m"])
        assert np.allclose(minor, major, rtol=1e-9, atol=0), n["node"]
        assert np.allclose(np.array(n["y_amplitude_m"]), major, rtol=1e-9, atol=0)
    bearings = {b["name"]: b for b in data["bearings"]}
    for name, node, k, c in (("b1", "A", 1.0e7, 500.0), ("b2", "B", 1.0e7, 0.0)):
        radius = np.array(nodes[node]["major_m"])
        expected = np.sqrt(k * k + (c * speed) ** 2) * radius
        assert np.allclose(bearings[name]["force_n"], expected, rtol=1e-9, atol=0), name
        assert np.allclose(bearings[name]["force_min_n"], expected, rtol=1e-9, atol=0), name


def test_bearing_force_is_k_x_plus_c_xdot_at_its_node(run, examples, tmp_path):
    """An anisotropic bearing (kyy ≠ kzz, a cross-coupled kyz): its force's largest magnitude over a
    revolution, sampled in time from the response at its node, is the reported one."""
    text = (examples / "overhung_rotor.yaml").read_text().replace(
        "b1: {at: A, kyy: 1.0e7, kzz: 1.0e7, cyy: 500, czz: 500}",
        "b1: {at: A, kyy: 1.0e7, kzz: 4.0e7, kyz: 2.0e6, cyy: 500, czz: 900}")
    path = tmp_path / "anisotropic.yaml"
    path.write_text(text)
    data = json.loads(run("unbalance", str(path), "--speed", "1000..9000rpm", "--points", "5",
                          "--format", "json").stdout)
    node = next(n for n in data["nodes"] if n["node"] == "A")
    force = next(b for b in data["bearings"] if b["name"] == "b1")["force_n"]
    K = np.array([[1.0e7, 2.0e6], [0.0, 4.0e7]])
    C = np.diag([500.0, 900.0])
    t = np.linspace(0, 2 * np.pi, 200001)
    for i, rpm in enumerate(data["speed_rpm"]):
        w = rpm * math.pi / 30
        q = np.array([node[f"{c}_amplitude_m"][i] * np.exp(1j * math.radians(node[f"{c}_phase_deg"][i]))
                      for c in ("y", "z")])
        x = (q[:, None] * np.exp(1j * t[None, :])).real      # over one revolution, Ωt = t
        v = (1j * w * q[:, None] * np.exp(1j * t[None, :])).real
        f = K @ x + C @ v
        assert np.sqrt((f * f).sum(axis=0)).max() == pytest.approx(force[i], rel=1e-8)
        if i:
            assert node["minor_m"][i] < 0.99 * node["major_m"][i]  # an ellipse now


def test_deflected_shape_and_bending_moment_of_the_jeffcott_rotor(run, jeffcott):
    """At a speed, the clamped–clamped massless shaft under the disc's force P = k·x: the bending moment
    PL/8 at the ends and at the centre."""
    result = run("unbalance", jeffcott, "--at", "2000rpm", "--format", "json")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    shape = {s["node"]: s for s in data["shape"]}
    assert [s["node"] for s in data["shape"]] == ["A", "C", "B"]
    assert [s["position_m"] for s in data["shape"]] == pytest.approx([0, LENGTH / 2, LENGTH], rel=1e-12)
    x = shape["C"]["major_m"]
    r = 2000 * math.pi / 30 / math.sqrt(K_SHAFT / MASS)
    zeta = C_DAMPER / (2 * math.sqrt(K_SHAFT * MASS))
    assert x == pytest.approx(ME / MASS * r**2 / math.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2), rel=1e-9)
    for n in "ACB":
        assert shape[n]["moment_n_m"] == pytest.approx(K_SHAFT * x * LENGTH / 8, rel=1e-9), n
    assert shape["A"]["major_m"] == 0 and shape["B"]["major_m"] == 0


def test_outputs_to_a_file_and_the_table(run, examples, tmp_path):
    path = str(examples / "overhung_rotor.yaml")
    out = tmp_path / "u.csv"
    result = run("unbalance", path, "--speed", "0..10000rpm", "--points", "11", "-o", str(out))
    assert result.exit_code == 0, result.stderr and result.stdout == ""
    header = out.read_text().splitlines()[0].split(",")
    assert header[:3] == ["speed_rpm", "A.y_amp_m", "A.y_phase_deg"] and header[-2:] == ["b1_force_n",
                                                                                         "b2_force_n"]
    table = run("unbalance", path, "--speed", "0..10000rpm", "--points", "11")
    assert "0-peak" in table.stdout and "b2 (N)" in table.stdout
    assert "0-peak" in run("unbalance", "--help").stdout


def test_unbalance_refusals_are_one_line(run, examples, tmp_path, assert_one_line_error):
    path = str(examples / "overhung_rotor.yaml")
    balanced = tmp_path / "balanced.yaml"
    balanced.write_text((examples / "overhung_rotor.yaml").read_text().split("unbalance:")[0])
    assert_one_line_error(run("unbalance", str(balanced), "--speed", "0..1000rpm"), 1, "balanced.yaml",
                          "unbalance", "has no unbalance")
    assert_one_line_error(run("unbalance", path, "--speed", "5000..1000rpm"), 2, "--speed", "larger")
    assert_one_line_error(run("unbalance", path), 2, "--speed", "--at")
    assert_one_line_error(run("unbalance", path, "--speed", "0..10rpm", "--at", "5rpm"), 2, "--speed", "--at")
    assert_one_line_error(run("unbalance", path, "--at", "-5rpm"), 2, "--at")
    assert_one_line_error(run("unbalance", str(examples / "two_dof.yaml"), "--at", "5rpm"), 1, "not a rotor")
