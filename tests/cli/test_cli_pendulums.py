"""vib on bodies on pivots: what check, modes and estimate print of gravity's stiffness, and the bad
pendulums refused in one line each."""

from __future__ import annotations

import json
import math

import pytest

G = 9.80665
PENDULUM = "name: Pendulum\nbodies:\n  bob: {mass: 2, position: [0, -0.5], pivot: [0, 0]}\ngravity: true\n"


@pytest.fixture
def pendulum(tmp_path):
    path = tmp_path / "pendulum.yaml"
    path.write_text(PENDULUM)
    return str(path)


def test_vib_check_prints_what_gravity_adds_to_k(vib, pendulum):
    result = vib("check", pendulum)
    assert result.exit_code == 0, result.stderr
    line = next(x for x in result.stdout.splitlines() if x.startswith("Gravity's stiffness"))
    assert "bob.rz +9.80665 N·m/rad" in line  # m g l = 2·9.80665·0.5
    data = json.loads(vib("check", pendulum, "--format", "json").stdout)
    assert data["gravity_stiffness"] == {"bob.rz": pytest.approx(2 * G * 0.5, rel=1e-15)}
    assert data["stiffness_matrix"] == [[pytest.approx(2 * G * 0.5, rel=1e-15)]]


def test_vib_modes_prints_gravity_stiffness_and_root_g_over_l(vib, pendulum):
    result = vib("modes", pendulum, "--format", "json")
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["modes"][0]["omega_rad_s"] == pytest.approx(math.sqrt(G / 0.5), rel=1e-12)
    assert data["gravity_stiffness"] == {"bob.rz": pytest.approx(G, rel=1e-15)}
    assert "Gravity's stiffness through the pins" in vib("modes", pendulum).stdout


def test_vib_estimate_rayleigh_of_a_pendulum_is_root_g_over_l(vib, pendulum):
    result = vib("estimate", pendulum, "--method", "rayleigh", "--format", "json")
    assert result.exit_code == 0, result.stderr
    (estimate,) = json.loads(result.stdout)["estimates"]
    assert estimate["estimate_rad_s"][0] == pytest.approx(math.sqrt(G / 0.5), rel=1e-12)
    assert estimate["bound"] == "upper"
    assert "turned horizontal" in estimate["notes"][0]


BAD = {
    "a loop of pins": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: {on: b, at: [0, 0]}}\n"
                       "  b: {mass: 1, position: [0, -2], pivot: {on: a, at: [0, -1]}}\ngravity: true\n",
                       ["bodies.b.pivot.on", "loop (a → b → a)"]),
    "a pin to itself": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: {on: a, at: [0, 0]}}\n"
                        "gravity: true\n", ["bodies.a.pivot.on", "loop"]),
    "an unknown body": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: {on: cart, at: [0, 0]}}\n"
                        "gravity: true\n", ["bodies.a.pivot.on", "unknown body 'cart'"]),
    "no gravity, no spring": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: [0, 0]}\n",
                              ["bodies.a.pivot", "mechanism"]),
    "an inverted pendulum": ("bodies:\n  a: {mass: 1, position: [0, 1], pivot: [0, 0]}\ngravity: true\n",
                             ["bodies.a.pivot", "inverted pendulum", "unstable"]),
    "other dofs": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: [0, 0], dofs: [x, rz]}\n"
                   "gravity: true\n", ["bodies.a.dofs", "its one coordinate is rz"]),
    "in space": ("bodies:\n  a: {mass: 1, inertia: [1, 1, 1], position: [0, -1, 0], pivot: [0, 0]}\n"
                 "gravity: true\n", ["bodies.a.pivot", "planar only"]),
    "a point mass at its pivot": ("bodies:\n  a: {mass: 1, position: [0, 0], pivot: [0, 0]}\ngravity: true\n",
                                  ["bodies.a.pivot.at", "does not turn"]),
    "a pivot off the plane": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: {at: [0, 0, 1]}}\n"
                              "gravity: true\n", ["bodies.a.pivot.at", "z = 0"]),
    "a pivot without at": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: {on: ground}}\ngravity: true\n",
                           ["bodies.a.pivot", "needs 'at'"]),
    "a pivot of a number": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: 3}\ngravity: true\n",
                            ["bodies.a.pivot", "must be a point"]),
    "base motion": ("bodies:\n  a: {mass: 1, position: [0, -1], pivot: [0, 0]}\ngravity: true\n"
                    "base: {acceleration: {step: 1}, direction: x}\n", ["base", "on pivots"]),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_pendulum_is_one_line_exit_1(vib, tmp_path, assert_one_line_error, case):
    text, fragments = BAD[case]
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    command = ("response", str(path), "--t-end", "1") if case == "base motion" else ("modes", str(path))
    assert_one_line_error(vib(*command), 1, *fragments)
