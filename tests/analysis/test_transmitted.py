"""The force transmitted to ground and the isolation table.

Expected values: the single oscillator's transmissibility TR = √(1 + (2ζr)²)/√((1 − r²)² + (2ζr)²)
(force to ground over exciting force, through a spring and a damper to ground; and the same
ratio |X/Y| under support motion), its crossover TR = 1 at r = √2 for any ζ, the static deflection
g/ωₙ²; for random chains a dense direct solve (numpy) of each DOF's response, and Newton's law of
the whole network: the total force to ground is F + ω²·Σ mᵢXᵢ (the force the masses do not take up).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vibcli import Damper, ParameterError, Spring, default_system, load, network_system
from vibcli.analysis.damped import damping_matrix
from vibcli.analysis.transmitted import (
    STANDARD_GRAVITY,
    ground_attachments,
    isolation,
    transmitted_features,
    transmitted_force,
)

M_KG, K_N_M = 2.0, 800.0
W_N = math.sqrt(K_N_M / M_KG)


def _sdof(zeta):
    c = 2 * zeta * math.sqrt(K_N_M * M_KG)
    parts = [Spring("k", ("ground", "m"), K_N_M), *([Damper("c", ("ground", "m"), c)] if zeta else [])]
    return network_system("sdof", {"m": M_KG}, parts)


def _tr(r, zeta):
    return math.sqrt(1 + (2 * zeta * r) ** 2) / math.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


@pytest.mark.parametrize("zeta", [0.0, 0.02, 0.1, 0.5, 1.3])
@pytest.mark.parametrize("r", [0.1, 0.7, 1.0, math.sqrt(2), 2.0, 5.5, 40.0])
def test_an_oscillators_transmissibility_is_the_textbook_one(zeta, r):
    if zeta == 0 and r == 1.0:
        return  # unbounded: refused as a resonance on the grid
    system = _sdof(zeta)
    f_hz = r * W_N / (2 * math.pi)
    iso = isolation(system, f_hz)
    assert iso.names == (("k", "c", "total") if zeta else ("k", "total"))
    assert iso.frequency_ratio == pytest.approx(r, rel=1e-12)
    assert iso.transmissibility[-1] == pytest.approx(_tr(r, zeta), rel=1e-12)
    assert iso.efficiency_percent[-1] == pytest.approx((1 - _tr(r, zeta)) * 100, rel=1e-12, abs=1e-10)
    assert iso.static_deflection_m == pytest.approx(STANDARD_GRAVITY * M_KG / K_N_M, rel=1e-12)  # mg/k
    base = isolation(system, f_hz, base=True)
    assert base.names == ("m",) and base.transmissibility[0] == pytest.approx(_tr(r, zeta), rel=1e-12)


def test_modal_damping_transmits_through_its_share_c_r(tmp_path):
    zeta, r = 0.07, 2.5
    path = tmp_path / "box.yaml"
    path.write_text(f"masses: {{m: {M_KG}}}\nsprings: {{k: {{between: [ground, m], k: {K_N_M}}}}}\n"
                    f"damping: {{ratio: {zeta}}}\n")
    system = load(path)
    (spring, damping) = ground_attachments(system)
    assert (spring.kind, damping.kind, damping.name) == ("spring", "damping", "damping.m")
    assert damping.c == pytest.approx(2 * zeta * math.sqrt(K_N_M * M_KG), rel=1e-12)
    iso = isolation(system, r * W_N / (2 * math.pi))
    assert iso.transmissibility[-1] == pytest.approx(_tr(r, zeta), rel=1e-12)


@pytest.mark.parametrize("zeta", [0.01, 0.2, 0.9])
def test_an_oscillators_crossover_is_at_root_two_for_any_damping(zeta):
    system = _sdof(zeta)
    f = np.linspace(0.2, 3.0, 301) * W_N / (2 * math.pi)
    t = transmitted_force(system, f_hz=f)
    (cross,) = [e for e in transmitted_features(system, t) if e.kind == "crossover"]
    assert cross.dof == "total" and cross.exact
    assert cross.omega_rad_s == pytest.approx(math.sqrt(2) * W_N, rel=1e-12)


@pytest.mark.parametrize("seed", [4, 5, 6])
def test_attachments_sum_to_the_total_that_newtons_law_gives(seed):
    rng = np.random.default_rng(seed)
    n = 4
    masses = {f"m{i + 1}": float(rng.uniform(0.5, 3.0)) for i in range(n)}
    names = ["ground", *masses]
    parts = [Spring(f"k{i}", (names[i], names[i + 1]), float(rng.uniform(100, 900))) for i in range(n)]
    parts += [Spring("k_end", ("m4", "ground"), 300.0), Spring("k_mid", ("ground", "m2"), 150.0)]
    parts += [Damper("c_end", ("ground", "m4"), 3.0), Damper("c12", ("m1", "m2"), 2.0)]
    system = network_system("chain", masses, parts)
    f = np.sort(rng.uniform(0.05, 6.0, 29))
    t = transmitted_force(system, input="m3", f_hz=f)
    assert [a.name for a in t.attachments] == ["k0", "k_end", "k_mid", "c_end"]
    M, K, C = system.mass_matrix, system.stiffness_matrix, damping_matrix(system)
    e = np.zeros(n)
    e[2] = 1.0
    omega = 2 * np.pi * f
    X = np.array([np.linalg.solve(K - w**2 * M + 1j * w * C, e) for w in omega])
    for j, a in enumerate(t.attachments):
        np.testing.assert_allclose(t.ratio[:, j], (a.k + 1j * omega * a.c) * X[:, a.dof], rtol=1e-10)
    newton = 1 + omega**2 * (X @ np.diag(M))
    np.testing.assert_allclose(t.ratio.sum(axis=1), newton, rtol=1e-9)
    np.testing.assert_allclose(t.total, newton, rtol=1e-9)


def test_an_undamped_chain_has_exact_resonances_and_zeros_of_its_ground_force():
    system = default_system()  # ground–k–m1–k–m2, m = k = 1: ω = (√5 ∓ 1)/2; F_T/F = k₁H₁₁ = (1 − ω²)/det
    f = np.linspace(0.05, 0.4, 500)
    result = transmitted_force(system, f_hz=f)
    features = [e for e in transmitted_features(system, result) if e.dof == "total"]
    exact = [(e.kind, e.omega_rad_s) for e in features if e.kind in ("resonance", "antiresonance")]
    assert [k for k, _ in exact] == ["resonance", "antiresonance", "resonance"]
    assert [w for _, w in exact] == pytest.approx([(math.sqrt(5) - 1) / 2, 1.0, (math.sqrt(5) + 1) / 2],
                                                  rel=1e-12)
    # |1 − ω²| = |ω⁴ − 3ω² + 1|: ω² = 2 (1 − ω² = det) and ω² = 2 ± √2 (ω² − 1 = det)
    crossings = sorted(e.omega_rad_s for e in features if e.kind == "crossover")
    expected = [math.sqrt(2 - math.sqrt(2)), math.sqrt(2), math.sqrt(2 + math.sqrt(2))]
    assert crossings == pytest.approx(expected, rel=1e-12)


def test_refusals_name_their_parameter(examples):
    for name in ("bounce_pitch_matrix.yaml", "engine_mounts.yaml", "free_free_pair.yaml"):
        with pytest.raises(ParameterError) as info:
            transmitted_force(load(examples / name))
        assert info.value.parameter == "transmitted"
    for bad in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(ParameterError) as info:
            isolation(default_system(), bad)
        assert info.value.parameter == "f_hz"
    with pytest.raises(ParameterError) as info:
        isolation(default_system(), 1.0, input="m1", base=True)
    assert info.value.parameter == "input"
