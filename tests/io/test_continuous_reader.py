"""The continuous-member file: units on every key converted exactly to SI, each kind's keys, the
ends and what they carry."""

from __future__ import annotations

import pytest

from vibcli.errors import InputError
from vibcli.io.continuous import END_DIMENSIONS, MEMBER_DIMENSIONS, MEMBER_KEYS, loads_continuous
from vibcli.model.continuous import AxialBar, EulerBernoulliBeam, TautString, TimoshenkoBeam, TorsionShaft


def test_units_are_converted_to_si():
    f = loads_continuous("member: {kind: beam, length: 500 mm, E: 30e6 psi, density: 7.85 g/cm^3,\n"
                         "         A: 1 cm^2, I: 0.0833 cm^4}\n"
                         "ends: {left: clamped, right: {kind: free, mass: 2 lb, rotary_inertia: 10 kg*cm^2,\n"
                         "       spring: 5 kN/m, torsional_spring: 2 N*m/rad}}\n")
    m = f.member
    assert isinstance(m, EulerBernoulliBeam)
    assert m.L == pytest.approx(0.5, rel=1e-15) and m.rho == pytest.approx(7850, rel=1e-15)
    assert m.E == pytest.approx(30e6 * 4.4482216152605 / 0.0254**2, rel=1e-14)
    assert m.A == pytest.approx(1e-4, rel=1e-15) and m.I == pytest.approx(0.0833e-8, rel=1e-15)
    r = f.right
    assert r.mass == pytest.approx(2 * 0.45359237, rel=1e-15) and r.rotary_inertia == pytest.approx(1e-3)
    assert (r.spring, r.torsional_spring) == (5000.0, 2.0)
    assert f.name == "<string>" and f.theory == "euler-bernoulli" and f.kind == "beam"


def test_plain_numbers_are_si():
    f = loads_continuous("name: Bar\nmember: {kind: bar, length: 2, E: 2.1e11, density: 7850, A: '1/10000'}\n"
                         "ends: {left: fixed, right: {kind: free, mass: 0}}\n")
    assert f.member == AxialBar(E=2.1e11, rho=7850.0, A=1e-4, L=2.0) and f.right.mass == 0 and f.name == "Bar"


def test_each_kind_makes_its_member():
    s = loads_continuous("member: {kind: string, length: 1, tension: 1 kN, mass_per_length: 10 g/m}\n"
                         "ends: {left: fixed, right: fixed}\n").member
    assert s == TautString(T=1000.0, rho_A=0.01, L=1.0)
    t = loads_continuous("member: {kind: shaft, length: 1, G: 80 GPa, density: 7800, J: 2e-8, Kt: 1e-8}\n"
                         "ends: {left: fixed, right: {kind: free, rotary_inertia: 0.1}}\n").member
    assert t == TorsionShaft(G=80e9, rho=7800.0, J=2e-8, L=1.0, K_t=1e-8)
    b = loads_continuous("member: {kind: beam, theory: timoshenko, length: 1, E: 260 GPa, poisson: 0.3,\n"
                         "         density: 7800, A: 0.01, I: 1e-5, shear_coefficient: 0.85}\n"
                         "ends: {left: pinned, right: sliding}\n").member
    assert isinstance(b, TimoshenkoBeam) and b.G == pytest.approx(100e9, rel=1e-15) and b.kappa == 0.85


def test_every_key_with_a_dimension_has_one():
    keys = {k for required, optional in MEMBER_KEYS.values() for k in (*required, *optional)}
    assert keys - set(MEMBER_DIMENSIONS) == {"poisson", "shear_coefficient"}
    assert set(END_DIMENSIONS) == {"mass", "rotary_inertia", "spring", "torsional_spring"}


@pytest.mark.parametrize("text, fragment", [
    ("member: {kind: bar, length: 1 s, E: 1, density: 1, A: 1}\nends: {left: fixed, right: free}\n",
     "<string>:1: member.length: expected a length (m), got '1 s' (a time)"),
    ("member: {kind: bar, length: 1, E: 1, density: 1 kg/m, A: 1}\nends: {left: fixed, right: free}\n",
     "member.density: expected a density (kg/m³), got '1 kg/m'"),
    ("member: {kind: bar, length: 1, E: 1, density: 1, A: 1}\nends: {left: fixed}\n",
     "<string>:2: ends: has no 'right'"),
    ("member: {kind: bar, length: 1, E: 1, density: 1, A: 1}\nends: {left: fixed, right: {mass: 1}}\n",
     "<string>:2: ends.right: has no 'kind' (fixed, free)"),
    ("member: {kind: bar, length: 1, E: 1, density: 1, A: 1, theory: timoshenko}\n"
     "ends: {left: fixed, right: free}\n",
     "member.theory: a bar has no theory"),
    ("member: {kind: beam, length: 1, E: 1, density: 1, A: 1, I: 1}\nends: {left: fixed, right: free}\n",
     "ends.left: unknown end 'fixed' for an Euler–Bernoulli beam"),
])
def test_errors_name_the_line_and_the_key(text, fragment):
    with pytest.raises(InputError) as e:
        loads_continuous(text)
    assert fragment in str(e.value) and "\n" not in str(e.value)
