"""The frequency response of a spinning rotor, H(ω) = (K − ω²M + iω(C + ΩG))⁻¹, against the closed
form of an overhung disc on a massless cantilever (the 4×4 of its tip's y, z, ry, rz)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vibcli
from vibcli.model.forms import assemble
from vibcli.model.members import Node
from vibcli.model.rotor import Bearing, RotorDisc, RotorShaft, Spin

LATERAL = ("y", "z", "ry", "rz")
E, D, L = 2.0e11, 0.03, 0.4
A, I = math.pi * D**2 / 4, math.pi * D**4 / 64  # noqa: E741 (the second moment of area)
M_DISC, IP, ID, C_DAMPER = 10.0, 0.12, 0.07, 40.0


def _overhung(speed):
    """The disc at the tip of a massless clamped shaft (one element: exact), a damper c at the tip."""
    return assemble("overhung disc", [
        Node("A", (0.0, 0.0, 0.0), LATERAL, LATERAL), Node("C", (L, 0.0, 0.0), LATERAL, ()),
        RotorShaft("s", ("A", "C"), E, None, A, I, 0.0, "x", "euler-bernoulli", None),
        RotorDisc("d", "C", M_DISC, IP, ID),
        Bearing("damper", "C", ((0.0, 0.0), (0.0, 0.0)), ((C_DAMPER, 0.0), (0.0, C_DAMPER))),
        Spin("rotor", "x", speed)])


def _closed_form(omega, speed):
    """H over (y, z, ry, rz) by hand: the cantilever's tip stiffness in the planes (y, rz), rz = dy/dx,
    and (z, ry), ry = −dz/dx (a = 12EI/L³, b = 6EI/L², c = 4EI/L), the disc's m and Id, the damper on
    y and z, and the disc's gyroscopic moments Id r̈y + Ip Ω ṙz and Id r̈z − Ip Ω ṙy."""
    a, b, c = 12 * E * I / L**3, 6 * E * I / L**2, 4 * E * I / L
    K = np.array([[a, 0, 0, -b], [0, a, b, 0], [0, b, c, 0], [-b, 0, 0, c]], dtype=float)
    M = np.diag([M_DISC, M_DISC, ID, ID])
    C = np.diag([C_DAMPER, C_DAMPER, 0.0, 0.0])
    G = np.zeros((4, 4))
    G[2, 3], G[3, 2] = IP, -IP
    return np.array([np.linalg.inv(K - w * w * M + 1j * w * (C + speed * G)) for w in omega])


def _order(system):
    return [system.dofs.index(f"C.{c}") for c in LATERAL]


@pytest.mark.parametrize("rpm", [3000.0, 20000.0])
def test_spinning_rotors_frf_is_the_closed_form_with_its_gyroscopic_coupling(rpm):
    speed = rpm * math.pi / 30
    system = _overhung(speed)
    f = np.linspace(1.0, 200.0, 397)
    expected = _closed_form(2 * np.pi * f, speed)
    index = _order(system)
    for j, dof in enumerate(LATERAL):
        H = vibcli.frf(system, input=f"C.{dof}", f_hz=f)[:, index]
        assert np.abs(H - expected[:, :, j]).max() <= 1e-9 * np.abs(expected[:, :, j]).max()
    # the force on y moves z (the gyroscopic coupling), which the non-spinning H cannot
    assert np.abs(expected[:, 1, 0]).max() > 1e-3 * np.abs(expected[:, 0, 0]).max()


def test_gyroscopic_frf_transposes_with_the_sense_of_the_spin():
    """G skew: Z(Ω)ᵀ = Z(−Ω), so H_zy at +Ω is H_yz at −Ω (Maxwell's reciprocity with the spin reversed)."""
    f = np.linspace(5.0, 150.0, 50)
    ahead = vibcli.frf(_overhung(1500.0), input="C.y", f_hz=f)
    behind = vibcli.frf(_overhung(-1500.0), input="C.z", f_hz=f)
    system = _overhung(1500.0)
    y, z = system.dofs.index("C.y"), system.dofs.index("C.z")
    assert np.abs(ahead[:, z] - behind[:, y]).max() <= 1e-9 * np.abs(ahead[:, z]).max()


def test_rotor_at_zero_speed_has_the_non_spinning_frf():
    f = np.linspace(1.0, 200.0, 101)
    system = _overhung(0.0)
    index = _order(system)
    expected = _closed_form(2 * np.pi * f, 0.0)
    H = vibcli.frf(system, input="C.y", f_hz=f)[:, index]
    assert np.abs(H - expected[:, :, 0]).max() <= 1e-9 * np.abs(expected[:, :, 0]).max()


def test_spinning_rotors_frf_features_are_its_grid_peaks():
    """The peaks of a spinning rotor's |H| are the whirl frequencies near which it resonates, not the
    non-spinning natural frequencies: each named peak is a maximum of the closed form's |H_yy|."""
    speed = 20000 * math.pi / 30
    system = _overhung(speed)
    f = np.linspace(1.0, 200.0, 2000)
    H = vibcli.frf(system, input="C.y", f_hz=f)
    y = system.dofs.index("C.y")
    features = [e for e in vibcli.frf_features(system, H, f, input="C.y", dofs=[y]) if e.kind == "peak"]
    step = 2 * np.pi * (f[1] - f[0])
    assert features
    for e in features:  # within half a grid step of the closed form's maximum near it
        w = np.linspace(e.omega_rad_s - 2 * step, e.omega_rad_s + 2 * step, 4001)
        mag = np.abs(_closed_form(w, speed)[:, 0, 0])
        assert 0 < np.argmax(mag) < len(w) - 1
        assert abs(w[int(np.argmax(mag))] - e.omega_rad_s) <= step / 2
