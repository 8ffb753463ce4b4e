"""The shock response spectrum against closed forms and a tight ODE solution."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

import vibcli
from vibcli import ParameterError
from vibcli.analysis.oscillators import oscillator_response, smallwood
from vibcli.analysis.peaks import PEAK_TOLERANCE
from vibcli.analysis.srs import srs


def _ivp_rows(t, a, f, zeta):
    """z, ÿ at the rows by DOP853 (rtol 1e-12), restarted at every row (the input is linear between)."""
    w = 2 * np.pi * f
    y = [0.0, 0.0]
    out = [(0.0, 0.0)]
    for k in range(len(t) - 1):
        s = (a[k + 1] - a[k]) / (t[k + 1] - t[k])

        def rhs(tt, y, k=k, s=s):
            return [y[1], -(a[k] + s * (tt - t[k])) - 2 * zeta * w * y[1] - w * w * y[0]]

        y = solve_ivp(rhs, (t[k], t[k + 1]), y, method="DOP853", rtol=1e-12, atol=1e-15).y[:, -1]
        out.append((y[0], y[1]))
    z, v = np.array(out).T
    return z, -2 * zeta * w * v - w * w * z


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.3])
@pytest.mark.parametrize("uniform", [True, False])
def test_exact_response_against_solve_ivp(zeta, uniform):
    rng = np.random.default_rng(1313)
    t = np.linspace(0.0, 0.4, 161) if uniform else np.sort(np.append(rng.uniform(0, 0.4, 158), [0, 0.4]))
    a = rng.normal(size=t.size)
    a[0] = 0.8  # a jump at the start: the oscillator is at rest at the first row
    acc, z = oscillator_response(t, a, 11.0, zeta)
    z_ref, acc_ref = _ivp_rows(t, a, 11.0, zeta)
    assert np.abs(z - z_ref).max() <= 1e-9 * np.abs(z_ref).max()
    assert np.abs(acc - acc_ref).max() <= 1e-9 * np.abs(acc_ref).max()


def test_smallwood_filter_equals_the_exact_march():
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 1.0, 1001)
    a = rng.normal(size=t.size)
    acc, z, _ = smallwood(a, 1e-3, 0.05 * 2 * np.pi * 37, 2 * np.pi * 37 * math.sqrt(1 - 0.05**2))
    t2 = t.copy()
    t2[1:-1] += rng.uniform(-1e-7, 1e-7, t.size - 2)  # unequal rows: the march
    acc2, z2 = oscillator_response(t2, a, 37.0, 0.05)
    assert np.abs(acc - acc2).max() < 1e-3 * np.abs(acc).max()  # the rows moved by 1e-7 s
    acc3, z3 = oscillator_response(t, a, 37.0, 0.05)  # uniform: the filter
    np.testing.assert_allclose(acc3, acc, rtol=0, atol=1e-12 * np.abs(acc).max())


def _half_sine_undamped(r):
    """Maximax |ÿ|/A of an undamped oscillator (f, ω) under a half-sine base pulse A sin(πt/T), r = fT.

    Derived by hand: with Ω = π/T, during the pulse ÿ = Aω²/(ω² − Ω²)·(sin Ωt − (Ω/ω) sin ωt); after
    it the free vibration has amplitude 2AΩω|cos(ωT/2)|/|ω² − Ω²| = A·4r|cos πr|/|4r² − 1|.
    """
    w, W = 2 * np.pi * r, np.pi  # T = 1
    tt = np.linspace(0, 1, 200_001)
    primary = np.abs(w * w / (w * w - W * W) * (np.sin(W * tt) - W / w * np.sin(w * tt))).max()
    residual = 4 * r * abs(math.cos(math.pi * r)) / abs(4 * r * r - 1)
    return max(primary, residual)


def test_half_sine_undamped_against_the_closed_form():
    T, A = 0.011, 981.0
    t = np.linspace(0.0, T, 2201)
    a = A * np.sin(np.pi * t / T)
    r = np.array([0.05, 0.1, 0.2, 0.3, 0.4, 0.45, 0.6, 0.7, 0.8, 0.9, 1.0, 1.3, 1.7, 2.2, 3.1, 5.0, 8.0])
    result = srs(t, a, r / T, damping=0.0)
    expected = np.array([_half_sine_undamped(x) for x in r])
    ratio = result.absolute_acceleration / A
    assert np.all(ratio <= expected * (1 + 1e-5))
    assert np.all(ratio >= expected * (1 - PEAK_TOLERANCE - 1e-5))
    # the published shape (Harris, Shock and Vibration Handbook): its peak ≈ 1.77 near fT ≈ 0.8
    fine = np.linspace(0.6, 1.0, 41)
    peak = srs(t, a, fine / T, damping=0.0).absolute_acceleration / A
    assert peak.max() == pytest.approx(1.77, abs=0.01)
    assert 0.75 <= fine[np.argmax(peak)] <= 0.9


def test_sinusoid_at_resonance_gives_q_times_a():
    f, A, zeta = 25.0, 3.0, 0.05
    t = np.linspace(0.0, 8.0, 8 * 25 * 40 + 1)  # 200 periods (e^{−ζω·8 s} ≈ 4e-28)
    result = srs(t, A * np.sin(2 * np.pi * f * t), [f], damping=zeta)
    # the rows are linear between samples, h = T/40: the fundamental of that input is A·sinc²(πfh)
    # (its harmonics at 39f, 41f pass at ~1e-3 of it), then |transmissibility| at ω = ωₙ: ≈ Q·A
    x = math.pi * f * (t[1] - t[0])
    fundamental = A * (math.sin(x) / x) ** 2
    steady = fundamental * math.sqrt(1 + (2 * zeta) ** 2) / (2 * zeta)
    assert steady / (A / (2 * zeta)) == pytest.approx(1, abs=3e-3)  # ≈ Q·A
    value = result.absolute_acceleration[0]
    assert steady * (1 - PEAK_TOLERANCE - 2e-4) <= value <= steady * (1 + 2e-4)
    z = fundamental / (2 * zeta) / (2 * np.pi * f) ** 2
    assert z * (1 - PEAK_TOLERANCE - 2e-4) <= result.relative_displacement[0] <= z * (1 + 2e-4)
    omega_z = 2 * np.pi * f * result.relative_displacement[0]
    assert result.pseudo_velocity[0] == pytest.approx(omega_z, rel=1e-15)


def test_residual_in_closed_form_against_a_long_free_decay():
    t = np.linspace(0.0, 0.01, 101)
    a = 50.0 * np.sin(np.pi * t / 0.01)
    zeta, f = 0.1, 30.0
    r = srs(t, a, [f], damping=zeta)
    # the free decay after the pulse, by solve_ivp over 40 periods at 2000 samples per period
    w = 2 * np.pi * f
    z_ref, acc_ref = _ivp_rows(t, a, f, zeta)
    z0, v0 = z_ref[-1], -(acc_ref[-1] + w * w * z_ref[-1]) / (2 * zeta * w)
    tt = np.linspace(0, 40 / f, 80_001)
    sol = solve_ivp(lambda s, y: [y[1], -2 * zeta * w * y[1] - w * w * y[0]], (0, tt[-1]), [z0, v0],
                    t_eval=tt, method="DOP853", rtol=1e-12, atol=1e-15)
    acc = -2 * zeta * w * sol.y[1] - w * w * sol.y[0]
    assert r.residual_positive[0] == pytest.approx(max(acc.max(), 0), rel=1e-6)
    assert r.residual_negative[0] == pytest.approx(max(-acc.min(), 0), rel=1e-6)


def test_bad_records():
    with pytest.raises(ParameterError, match="at least 2 rows"):
        srs(np.array([0.0]), np.array([1.0]))
    with pytest.raises(ParameterError, match="increase"):
        srs(np.array([0.0, 1.0, 1.0]), np.array([1.0, 2.0, 3.0]))
    with pytest.raises(ParameterError, match="not finite"):
        srs(np.array([0.0, 1.0]), np.array([1.0, np.nan]))
    with pytest.raises(ParameterError, match="damping"):
        srs(np.array([0.0, 1.0]), np.array([1.0, 0.0]), [1.0], damping=1.0)


def test_floor_srs_of_a_stiff_support_is_the_record_srs():
    # a 1 kg mass on a 2000 Hz spring: the floor moves with the ground below ~200 Hz
    k = (2 * np.pi * 2000.0) ** 2
    s = vibcli.loads(f"masses: {{m: 1}}\nsprings: {{k: {{between: [ground, m], k: {k!r}}}}}\n"
                     "damping: {ratio: 0.05}\n")
    t = np.linspace(0.0, 0.011, 221)
    a = 9.81 * np.sin(np.pi * t / 0.011)
    f = np.array([10.0, 40.0, 80.0])
    floor = vibcli.floor_srs(s, "m", t, a, f, 0.05)
    plain = srs(t, a, f, 0.05)
    np.testing.assert_allclose(floor.absolute_acceleration, plain.absolute_acceleration, rtol=5e-3)


def test_floor_srs_against_a_cascade_by_solve_ivp():
    # floor: an SDOF at 8 Hz, ζ = 0.2, on the base; oscillator at 20 Hz, ζ = 0.05, on the floor
    fs, zs, f, zeta = 8.0, 0.2, 20.0, 0.05
    k = 2 * (2 * np.pi * fs) ** 2
    s = vibcli.loads(f"masses: {{m: 2}}\nsprings: {{k: {{between: [ground, m], k: {k!r}}}}}\n"
                     f"damping: {{ratio: {zs!r}}}\n")
    t = np.linspace(0.0, 0.05, 501)
    a = 10.0 * np.sin(np.pi * t / 0.05)
    result = vibcli.floor_srs(s, "m", t, a, [f], zeta)
    ws, w = 2 * np.pi * fs, 2 * np.pi * f

    def rhs(tt, y):
        ag = 10.0 * math.sin(math.pi * tt / 0.05) if tt <= 0.05 else 0.0
        floor_abs = -2 * zs * ws * y[1] - ws * ws * y[0]  # ẍ_floor (absolute)
        return [y[1], -ag - 2 * zs * ws * y[1] - ws * ws * y[0],
                y[3], -floor_abs - 2 * zeta * w * y[3] - w * w * y[2]]

    tt = np.linspace(0, 3.0, 300_001)
    sol = solve_ivp(rhs, (0, 3.0), [0, 0, 0, 0], t_eval=tt, method="DOP853", rtol=1e-11, atol=1e-14,
                    max_step=1e-3)
    peak = np.abs(-2 * zeta * w * sol.y[3] - w * w * sol.y[2]).max()
    assert result.absolute_acceleration[0] == pytest.approx(peak, rel=3e-3)


# -- the certified peaks against dense references, where they are tightest ----------------------------

#: How far the dense references may be from the exact peaks (their rounding; measured ≤ 1e-12 between
#: the DOP853 and matrix-exponential forms on these records).
ORACLE = 1e-10


def _assert_peaks(result, reference, j=slice(None)):
    """Every spectrum of ``result`` at most PEAK_TOLERANCE (of the maximax) below the dense reference,
    and never above it but for the reference's own error."""
    for value, scale in (("absolute_acceleration", "absolute_acceleration"),
                         ("relative_displacement", "relative_displacement"),
                         ("primary_positive", "absolute_acceleration"),
                         ("primary_negative", "absolute_acceleration"),
                         ("residual_positive", "absolute_acceleration"),
                         ("residual_negative", "absolute_acceleration")):
        got, ref, top = getattr(result, value)[j], reference[value][j], reference[scale][j]
        assert np.all(got >= ref - (PEAK_TOLERANCE + ORACLE) * top), (value, (got - ref) / top)
        assert np.all(got <= ref + ORACLE * top), (value, (got - ref) / top)


def _burst(rate=5000.0, cycles=4):
    t = np.arange(0, cycles / 1000 + 1e-12, 1 / rate)
    return t, np.sin(2 * np.pi * 1000 * t)


@pytest.mark.parametrize("zeta", [0.9, 0.2])
def test_a_burst_at_heavy_damping_against_dop853(dense_peaks, zeta):
    """A 1 kHz burst at 5 samples per cycle: at ζ = 0.9 the absolute acceleration peaks where the
    sampled values do not show it (the input's kinks), and |z| was 0.58 % low before the peaks
    were certified (1e-4 in acceleration; the note said 1.2e-6)."""
    t, a = _burst()
    f = np.array([26.2, 46.0, 180.0, 500.0, 1000.0, 2500.0])
    _assert_peaks(srs(t, a, f, zeta), dense_peaks(t, a, f, zeta, method="dop853"))


def test_a_long_smooth_record_at_low_damping(dense_peaks):
    """A chirp of 20,001 uniform rows: the rounding of the rows' times split some intervals in two
    parts and not others, and the filter for equal steps ran on them (21 % low at 21.7 Hz)."""
    t = np.linspace(0.0, 2.0, 20_001)
    a = np.sin(2 * np.pi * (1 + 5 * t) * t)
    f = np.array([3.0, 10.0, 21.658, 60.0])
    _assert_peaks(srs(t, a, f, 0.05), dense_peaks(t, a, f, 0.05))


def test_el_centro_against_the_exact_solution(dense_peaks, examples):
    from vibcli.io.curves import read_record

    t, a = read_record(str(examples / "el_centro_1940_ns.csv"))
    a = a * 9.80665
    f = np.array([0.7, 4.0, 23.0])
    _assert_peaks(srs(t, a, f, 0.05), dense_peaks(t, a, f, 0.05))


def test_the_floor_spectrum_against_a_converged_cascade(dense_peaks, examples):
    """The floor of the shear frame under El Centro: before, its acceleration was sampled at 64
    points per period of the highest mode and taken as linear between (up to 1.6e-4 low here)."""
    from vibcli.analysis.damped import damping_matrix
    from vibcli.io.curves import read_record
    from vibcli.model.support import influence

    t, a = read_record(str(examples / "el_centro_1940_ns.csv"))
    a = a * 9.80665
    s = vibcli.load(str(examples / "shear_frame.yaml"))
    f = np.array([1.5, 4.0, 12.7])
    result = vibcli.floor_srs(s, "floor3", t, a, f, 0.05)
    floor = (s.mass_matrix, damping_matrix(s), s.stiffness_matrix, influence(s), s.dofs.index("floor3"))
    reference = dense_peaks(t, a, f, 0.05, floor=floor, tail=30.0)  # e^-15 of the floor's motion left
    _assert_peaks(result, reference)
    assert result.duration == pytest.approx(t[-1] - t[0], rel=1e-15)


@settings(max_examples=25, deadline=None, derandomize=True)
@given(rows=st.integers(2, 24), uniform=st.booleans(), zeta=st.floats(0.0, 0.95),
       f_t=st.floats(0.05, 8.0), seed=st.integers(0, 2**31 - 1))
def test_random_records_against_the_exact_solution(dense_peaks, rows, uniform, zeta, f_t, seed):
    """Random records (any spacing, a jump at the start), damping from 0 to 0.95, oscillators from
    1/20 to 8 cycles per record length: every peak within the stated bound of the exact one."""
    rng = np.random.default_rng(seed)
    spaced = np.sort(np.append(rng.uniform(0, 0.1, rows - 2), [0, 0.1]))
    t = np.linspace(0.0, 0.1, rows) if uniform else spaced
    assume((np.diff(t) > 0).all())
    a = rng.normal(size=rows) * 10.0 ** rng.uniform(-3, 3)
    f = np.array([f_t / 0.1])
    _assert_peaks(srs(t, a, f, zeta), dense_peaks(t, a, f, zeta))


def test_a_floor_needs_a_damped_model():
    from vibcli import ModelError

    s = vibcli.loads("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 100}}\n")
    with pytest.raises(ModelError, match="damped model"):
        vibcli.floor_srs(s, "m", np.array([0.0, 0.1]), np.array([1.0, 0.0]), [1.0])
