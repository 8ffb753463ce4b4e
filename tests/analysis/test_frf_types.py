"""FRF types: mobility V/F = iωH and accelerance A/F = −ω²H, and the features of the |H| shown.

Expected values: a direct dense solve of (K − ω²M + iωC)x = e per frequency (numpy, not the
library's batched solver), and the closed forms of a single oscillator m, c, k: |iωH| =
1/|c + i(mω − k/ω)| is largest at ωₙ exactly, 1/c high, for any ζ; |−ω²H| = 1/|k/ω² − m + ic/ω| is
largest at ωₙ/√(1 − 2ζ²), 1/(2ζm√(1 − ζ²)) high (ζ < 1/√2).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vibcli import Damper, ParameterError, Spring, default_system, frf, frf_features, network_system
from vibcli.analysis.damped import damping_matrix
from vibcli.analysis.frf import FRF_TYPES, frf_of_type


def _chain(rng, n):
    masses = {f"m{i + 1}": float(rng.uniform(0.5, 3.0)) for i in range(n)}
    names = ["ground", *masses]
    springs = [Spring(f"k{i}", (names[i], names[i + 1]), float(rng.uniform(100, 900))) for i in range(n)]
    dampers = [Damper(f"c{i}", (names[i], names[i + 1]), float(rng.uniform(0.5, 5.0))) for i in range(n)]
    return network_system("chain", masses, springs + dampers)


def _sdof(m, k, zeta):
    c = 2 * zeta * math.sqrt(k * m)
    return network_system("sdof", {"m": m}, [Spring("k", ("ground", "m"), k),
                                             Damper("c", ("ground", "m"), c)])


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_mobility_and_accelerance_are_iw_and_minus_w2_times_a_direct_solve(seed):
    rng = np.random.default_rng(seed)
    system = _chain(rng, 4)
    M, K = system.mass_matrix, system.stiffness_matrix
    C = damping_matrix(system)
    f = np.sort(rng.uniform(0.01, 5.0, 37))
    e = np.zeros(4)
    e[2] = 1.0
    direct = np.array([np.linalg.solve(K - (2 * np.pi * x) ** 2 * M + 2j * np.pi * x * C, e) for x in f])
    iw = 2j * np.pi * f[:, None]
    for kind, expected in (("receptance", direct), ("mobility", iw * direct),
                           ("accelerance", iw**2 * direct)):
        H = frf(system, input="m3", f_hz=f, type=kind)
        np.testing.assert_allclose(H, expected, rtol=1e-10, atol=1e-14 * np.abs(expected).max(), err_msg=kind)
    np.testing.assert_allclose(frf(system, input=2, f_hz=f, type="accelerance"),
                               -((2 * np.pi * f[:, None]) ** 2) * frf(system, input=2, f_hz=f), rtol=1e-14)


@pytest.mark.parametrize("zeta", [0.01, 0.05, 0.2, 0.5, 0.9, 1.5])
def test_an_oscillators_mobility_peaks_at_its_natural_frequency_for_any_damping(zeta):
    m, k = 2.0, 800.0
    w_n, c = math.sqrt(k / m), 2 * zeta * math.sqrt(k * m)
    system = _sdof(m, k, zeta)
    f = np.linspace(0.2 * w_n, 3 * w_n, 20001) / (2 * math.pi)
    H = frf(system, f_hz=f, type="mobility")
    (peak,) = [e for e in frf_features(system, H, f) if e.kind == "peak"]
    assert peak.omega_rad_s == pytest.approx(w_n, rel=1e-6)
    assert peak.magnitude == pytest.approx(1 / c, rel=1e-6)
    receptance_peaks = [e for e in frf_features(system, frf(system, f_hz=f), f) if e.kind == "peak"]
    if zeta < 1 / math.sqrt(2):  # the receptance's own peak, ωₙ√(1 − 2ζ²): elsewhere once ζ is not tiny
        assert receptance_peaks[0].omega_rad_s == pytest.approx(w_n * math.sqrt(1 - 2 * zeta**2), rel=1e-6)
    else:  # no interior receptance peak at all: |H| falls from ω = 0
        assert receptance_peaks == []


@pytest.mark.parametrize("zeta", [0.02, 0.1, 0.3])
def test_an_oscillators_accelerance_peaks_above_its_natural_frequency(zeta):
    m, k = 2.0, 800.0
    w_n = math.sqrt(k / m)
    system = _sdof(m, k, zeta)
    f = np.linspace(0.2 * w_n, 3 * w_n, 20001) / (2 * math.pi)
    features = frf_features(system, frf(system, f_hz=f, type="accelerance"), f)
    (peak,) = [e for e in features if e.kind == "peak"]
    assert peak.omega_rad_s == pytest.approx(w_n / math.sqrt(1 - 2 * zeta**2), rel=1e-6)
    assert peak.magnitude == pytest.approx(1 / (2 * zeta * m * math.sqrt(1 - zeta**2)), rel=1e-6)


def test_undamped_types_share_the_exact_resonances_and_antiresonances():
    system = default_system()  # ω = (√5 ∓ 1)/2 rad/s; m1's zero at 1 rad/s
    f = np.linspace(0.05, 0.4, 2000)
    exact = {}
    for kind in FRF_TYPES:
        features = frf_features(system, frf(system, input="m1", f_hz=f, type=kind), f, input="m1")
        exact[kind] = [(e.dof, e.kind, e.omega_rad_s) for e in features if e.exact]
    assert exact["mobility"] == exact["receptance"] == exact["accelerance"]
    assert [w for d, kind, w in exact["receptance"] if d == "m1"] == pytest.approx(
        [(math.sqrt(5) - 1) / 2, 1.0, (math.sqrt(5) + 1) / 2], rel=1e-12)


def test_a_type_is_refused_under_base_motion_or_when_unknown():
    system = default_system()
    with pytest.raises(ParameterError) as info:
        frf(system, f_hz=[0.1], base=True, type="mobility")
    assert info.value.parameter == "type" and "transmissibility" in str(info.value)
    for bad in ("velocity", "Mobility", ""):
        with pytest.raises(ParameterError) as info:
            frf(system, f_hz=[0.1], type=bad)
        assert info.value.parameter == "type"
        with pytest.raises(ParameterError):
            frf_of_type(np.ones((1, 1)), [1.0], bad)
