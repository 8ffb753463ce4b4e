"""The rotor elements' matrices against the published ones (Nelson & McVaugh 1976; ROSS's shaft element)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vibcli.model.rotor import RotorShaft, disc_properties, shaft_matrices
from vibcli.model.sections import cowper

E, RHO, NU = 211e9, 7810.0, 0.3
D, L = 0.05, 0.0625
A, I = math.pi * D**2 / 4, math.pi * D**4 / 64


def _nelson_mcvaugh(rho: float, A: float, I: float, E: float, L: float):
    """The Euler–Bernoulli (Rayleigh) shaft element of Nelson & McVaugh (1976), written out over
    (v₁, w₁, θy₁, θz₁, v₂, w₂, θy₂, θz₂) with θz = dv/dx, θy = −dw/dx (their B, Γ = our θy, θz)."""
    # in one plane, over (v₁, θ₁, v₂, θ₂), θ = dv/dx
    mt = rho * A * L / 420 * np.array([[156, 22 * L, 54, -13 * L], [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                                        [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    mr = rho * I / (30 * L) * np.array([[36, 3 * L, -36, 3 * L], [3 * L, 4 * L**2, -3 * L, -L**2],
                                         [-36, -3 * L, 36, -3 * L], [3 * L, -L**2, -3 * L, 4 * L**2]])
    k = E * I / L**3 * np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                                  [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    y, z = [0, 3, 4, 7], [1, 2, 5, 6]   # (v, θz) and (w, θy): θy = −dw/dx flips the rotations' sign
    s = np.diag([1.0, -1.0, 1.0, -1.0])
    M, K, G = np.zeros((8, 8)), np.zeros((8, 8)), np.zeros((8, 8))
    for target, block in ((M, mt + mr), (K, k)):
        target[np.ix_(y, y)] = block
        target[np.ix_(z, z)] = s @ block @ s
    # G = 2ρI ∫ (N_θyᵀ N_θz − N_θzᵀ N_θy) dx: the polar inertia per length 2ρI times the rotary shapes'
    g = 2 * mr  # ρI/(15L)·[[36, 3L, …]]: Nelson & McVaugh's G
    G[np.ix_(y, z)] = g @ s
    G[np.ix_(z, y)] = -s @ g
    return M, K, G


def test_euler_bernoulli_shaft_is_nelson_mcvaughs():
    M, K, G = shaft_matrices(E, I, A, RHO, L, 0.0)
    for ours, theirs in zip((M, K, G), _nelson_mcvaugh(RHO, A, I, E, L)):
        assert np.abs(ours - theirs).max() <= 1e-12 * np.abs(theirs).max()
    assert np.abs(G + G.T).max() == 0.0


def test_timoshenko_shaft_is_ross():
    """ROSS's ShaftElement (Timoshenko, rotary inertia, gyroscopic; its lateral DOFs x, y, α, β are
    our a, b, ra, rb for a spin about its z) gives the same M, K, G to 1e-12."""
    rs = pytest.importorskip("ross")
    steel = rs.Material(name="Steel_vib", rho=RHO, E=E, Poisson=NU)
    element = rs.ShaftElement(L=L, idl=0.0, odl=D, material=steel, shear_effects=True, rotary_inertia=True,
                              gyroscopic=True)
    lateral = [0, 1, 3, 4, 6, 7, 9, 10]
    G_s = E / (2 * (1 + NU))
    phi = 12 * E * I / (cowper("circle", NU, 0.0) * G_s * A * L**2)
    assert phi == pytest.approx(element.phi, rel=1e-14)
    for ours, theirs in zip(shaft_matrices(E, I, A, RHO, L, phi), (element.M(), element.K(), element.G())):
        theirs = theirs[np.ix_(lateral, lateral)]
        assert np.abs(ours - theirs).max() <= 1e-12 * np.abs(theirs).max()


def test_timoshenko_shaft_reduces_to_euler_bernoulli_without_shear():
    shaft = RotorShaft("s", ("A", "B"), E, E / 2.6, A, I, RHO, "x", "timoshenko", 0.886)
    assert shaft.phi(L) > 0
    M0, K0, G0 = shaft_matrices(E, I, A, RHO, L, 0.0)
    M1, K1, G1 = shaft_matrices(E, I, A, RHO, L, 1e-9)
    for a, b in ((M0, M1), (K0, K1), (G0, G1)):
        assert np.abs(a - b).max() <= 1e-8 * np.abs(a).max()


def test_shaft_element_moves_rigidly_without_strain_and_spins_its_polar_inertia():
    """A rigid tilt about the element's centre stores no strain energy, and its gyroscopic coupling
    is the polar inertia 2ρIL of the element (the kinetic energy of the spin is exact)."""
    phi = 0.7
    M, K, G = shaft_matrices(E, I, A, RHO, L, phi)
    # rotation θz = 1 about the centre: v = x − L/2, θz = 1 (over a, b, ra, rb per node)
    tilt_z = np.array([-L / 2, 0, 0, 1, L / 2, 0, 0, 1])
    tilt_y = np.array([0, L / 2, 1, 0, 0, -L / 2, 1, 0])  # θy = 1: w = −(x − L/2)
    for q in (tilt_z, tilt_y):
        assert np.abs(K @ q).max() <= 1e-6 * np.abs(K).max() * L
    # rotary kinetic energy of the rigid tilt: ½ ρ(IL + A L³/12)
    assert tilt_z @ M @ tilt_z == pytest.approx(RHO * (I * L + A * L**3 / 12), rel=1e-12)
    assert tilt_y @ G @ tilt_z == pytest.approx(2 * RHO * I * L, rel=1e-12)


def test_disc_from_its_dimensions():
    m, ip, i_d = disc_properties(7800.0, 0.3, 0.05, 0.04)
    assert m == pytest.approx(7800 * math.pi * (0.3**2 - 0.05**2) / 4 * 0.04, rel=1e-15)
    # Ip = ½m(R² + r²), Id = ¼m(R² + r²) + m w²/12
    R, r = 0.15, 0.025
    assert ip == pytest.approx(m * (R**2 + r**2) / 2, rel=1e-14)
    assert i_d == pytest.approx(m * (R**2 + r**2) / 4 + m * 0.04**2 / 12, rel=1e-14)
