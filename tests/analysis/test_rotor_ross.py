"""The overhung rotor against ROSS (Petrobras' rotordynamics package, its Timoshenko shaft element
with gyroscopics, Nelson 1980): the same whirl frequencies, log decrements and senses.  ROSS is not
a dependency of vibcli: the test is skipped where it is not installed (``pip install
ross-rotordynamics``; its 2.3.0 needs plotly < 6)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import vibcli
from vibcli.analysis.rotor import whirl_modes


@pytest.fixture(scope="module")
def ross_rotor():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            import ross as rs
        except Exception as e:  # absent, or its plotly too new: either way no ROSS here
            pytest.skip(f"ROSS is not usable here ({type(e).__name__})")
    steel = rs.Material(name="Steel_vib_overhung", rho=7810, E=211e9, Poisson=0.3)
    shaft = [rs.ShaftElement(L=L, idl=0.0, odl=0.05, material=steel, shear_effects=True, rotary_inertia=True,
                             gyroscopic=True) for L in [0.5 / 8] * 8 + [0.25 / 4] * 4]
    disk = rs.DiskElement(n=12, m=32.6, Id=0.329, Ip=0.178)
    bearings = [rs.BearingElement(n=0, kxx=1e7, kyy=1e7, cxx=500, cyy=500),
                rs.BearingElement(n=8, kxx=1e7, kyy=1e7, cxx=0, cyy=0)]
    return rs.Rotor(shaft, [disk], bearings)


@pytest.mark.parametrize("rpm", [3000.0, 10000.0])
def test_overhung_rotor_whirls_as_in_ross(ross_rotor, examples, rpm):
    omega = rpm * math.pi / 30
    ours = whirl_modes(vibcli.load(str(examples / "overhung_rotor.yaml")), omega)
    theirs = ross_rotor.run_modal(speed=omega, num_modes=24)
    order = np.argsort(np.asarray(theirs.wd))[:6]
    wd, log_dec = np.asarray(theirs.wd)[order], np.asarray(theirs.log_dec)[order]
    assert np.all(np.abs(ours.omega_d[:6] - wd) <= 1e-8 * wd)
    assert np.all(np.abs(ours.log_dec[:6] - log_dec) <= 1e-6 * np.abs(log_dec))
    senses = np.asarray(theirs.whirl_direction())[order]
    assert [w.capitalize() for w in ours.whirl[:6]] == [str(w) for w in senses]
