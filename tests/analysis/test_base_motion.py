"""Support motion with each kind of damping: modal, Rayleigh and a damping matrix act on the
deformation x − r·y, dampers through their own links to ground — in the FRF, the steady harmonic
response and the time domain alike, under a support displacement and a support acceleration.

The references are independent of vibcli's load vectors: the closed-form transmissibility, Rao's
worked example, and the relative-coordinate equation M ü + C u̇ + K u = −M r ÿ (solved by
``numpy.linalg.solve`` per frequency, or by ``solve_ivp`` at rtol 1e-12 in time) with M, C, K, r
assembled here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import vibcli

SDOF = """
masses: {m: 1.0}
springs: {k: {between: [ground, m], k: 1.0}}
"""


def _transmissibility(zeta: float, r: float) -> float:
    """|X/Y| = √((1 + (2ζr)²)/((1 − r²)² + (2ζr)²)): a mass on a spring and a damper to a moving base."""
    return math.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r * r) ** 2 + (2 * zeta * r) ** 2))


def _sdof(damping: str) -> vibcli.System:
    return vibcli.loads(SDOF + damping + "\n")


# -- the frequency domain: the closed form and Rao's car on a rough road -----------------------

@pytest.mark.parametrize("damping", ["damping: {ratio: 0.1}", "damping: {alpha: 0.2}",
                                     "damping: {beta: 0.2}",
                                     "dampers: {c: {between: [ground, m], c: 0.2}}"])
def test_sdof_transmissibility_is_the_closed_form_for_every_kind_of_damping(damping):
    """ζ = 0.1 at ωn = 1 rad/s four ways: a ratio, α = 2ζωn, β = 2ζ/ωn, a dashpot c = 2ζ√(km).
    Modal and Rayleigh damping used to act on the absolute velocity (5.000, 0.3304, 0.1246)."""
    s = _sdof(damping)
    r = np.array([1.0, 2.0, 3.0])
    H = vibcli.frf(s, f_hz=r / (2 * math.pi), base=True)[:, 0]
    expected = [_transmissibility(0.1, x) for x in r]  # 5.0990, 0.35586, 0.14537
    np.testing.assert_allclose(np.abs(H), expected, rtol=1e-12)
    # the phase too: X/Y = (1 + 2iζr)/(1 − r² + 2iζr)
    np.testing.assert_allclose(H, (1 + 0.2j * r) / (1 - r * r + 0.2j * r), rtol=1e-12)


@settings(max_examples=60, deadline=None)
@given(zeta=st.floats(0.0, 2.0), r=st.floats(0.05, 5.0), modal=st.booleans())
def test_modal_and_rayleigh_transmissibility_over_zeta_and_r(zeta, r, modal):
    if zeta == 0 and abs(r - 1) < 1e-3:
        return  # the undamped resonance: unbounded
    s = _sdof(f"damping: {{ratio: {zeta!r}}}" if modal else f"damping: {{beta: {2 * zeta!r}}}")
    H = vibcli.frf(s, f_hz=[r / (2 * math.pi)], base=True)[0, 0]
    assert abs(H) == pytest.approx(_transmissibility(zeta, r), rel=1e-10)


RAO_CAR = """
name: Rao's car on a rough road
masses: {car: 1200}
springs: {suspension: {between: [ground, car], k: 400000}}
damping: {ratio: 0.5}
base: {amplitude: 0.05, omega_rad_s: %r}
"""
#: Rao, Mechanical Vibrations (5th ed.), Example 3.9, "automobile moving on a rough road": 1200 kg on
#: k = 400 kN/m with ζ = 0.5, at 20 km/h over a road of amplitude 0.05 m and wavelength 6 m
#: (Ω = 2π·v/λ = 5.818 rad/s, r = 0.3187): X = 0.05505 m.
RAO_OMEGA = 2 * math.pi * (20e3 / 3600) / 6
RAO_X = 0.05505


def test_rao_car_on_a_rough_road_frf_and_steady_state():
    s = vibcli.loads(RAO_CAR % RAO_OMEGA)
    H = vibcli.frf(s, f_hz=[RAO_OMEGA / (2 * math.pi)], base=True)[0, 0]
    assert 0.05 * abs(H) == pytest.approx(RAO_X, rel=1e-4)  # the textbook's four digits
    r = RAO_OMEGA / math.sqrt(400000 / 1200)
    assert 0.05 * abs(H) == pytest.approx(0.05 * _transmissibility(0.5, r), rel=1e-12)
    # the time response's steady state (the harmonic base block) is the same amplitude
    steady = vibcli.solve(s).dynamic.steady_amplitude[0, 0]
    assert steady == pytest.approx(0.05 * _transmissibility(0.5, r), rel=1e-12)


def test_rao_car_on_the_command_line(run, tmp_path):
    path = tmp_path / "car.yaml"
    path.write_text(RAO_CAR % RAO_OMEGA)
    f = RAO_OMEGA / (2 * math.pi)
    out = run("frf", str(path), "--base", "--f-min", repr(f), "--f-max", repr(2 * f), "--points", "2",
              "--format", "csv")
    assert out.exit_code == 0, out.stderr
    row = out.stdout.splitlines()[1].split(",")
    assert 0.05 * float(row[2]) == pytest.approx(RAO_X, rel=1e-4)


TWO_DOF = """
masses: {m1: 2.0, m2: 1.0}
springs:
  k1: {between: [ground, m1], k: 300}
  k2: {between: [m1, m2], k: 100}
"""
DAMPINGS = ["damping: {ratios: [0.05, 0.3]}", "damping: {alpha: 0.8, beta: 0.004}"]


@pytest.mark.parametrize("damping", DAMPINGS)
def test_two_dof_transmissibility_is_the_relative_motion_plus_the_ground(damping):
    """X/Y = r + U/Y, U/Y = ω²(K − ω²M + iωC)⁻¹ M r: the relative form, solved here."""
    s = vibcli.loads(TWO_DOF + damping)
    M, K = np.diag([2.0, 1.0]), np.array([[400.0, -100.0], [-100.0, 100.0]])
    C = vibcli.damping_matrix(s)
    if "alpha" in damping:
        np.testing.assert_allclose(C, 0.8 * M + 0.004 * K, rtol=1e-14)
    r = np.ones(2)
    f = np.geomspace(0.2, 8.0, 57)
    H = vibcli.frf(s, f_hz=f, base=True)
    for w, h in zip(2 * np.pi * f, H):
        expected = r + w * w * np.linalg.solve(K - w * w * M + 1j * w * C, M @ r)
        np.testing.assert_allclose(h, expected, rtol=1e-10)


def test_bodies_transmissibility_along_an_axis_with_rayleigh_damping(examples):
    """Rao's car drawn as a bar on two springs, Rayleigh damping, the ground moving along y:
    r = (1, 0) (the bar translates with the ground), X/Y = r + ω²Z⁻¹Mr."""
    text = (examples / "bounce_pitch.yaml").read_text() + "damping: {alpha: 0.5, beta: 0.01}\n"
    s = vibcli.loads(text)
    M, K = np.diag([1000.0, 810.0]), np.array([[40000.0, -15000.0], [-15000.0, 67500.0]])
    C = 0.5 * M + 0.01 * K
    r = np.array([1.0, 0.0])
    f = np.linspace(0.1, 3.0, 30)
    H = vibcli.frf(s, f_hz=f, base="y")
    for w, h in zip(2 * np.pi * f, H):
        np.testing.assert_allclose(h, r + w * w * np.linalg.solve(K - w * w * M + 1j * w * C, M @ r),
                                   rtol=1e-10, atol=1e-13)


# -- the time domain: displacement and acceleration of one motion, the relative equation ---------

def _relative_ivp(ivp, M, C, K, r, t, y0=0.0, v0=0.0, accel=None):
    """u = x − r·y from u(0) = −r·y(0⁺), u̇(0) = −r·ẏ(0⁺) (the masses at rest as the support
    starts): M ü + C u̇ + K u = −M r ÿ(t)."""
    force = None if accel is None else (lambda tt: -(M @ r) * accel(tt))
    return ivp(M, C, K, -r * y0, -r * v0, t, force)


@pytest.mark.parametrize("damping", DAMPINGS)
def test_a_support_moving_at_constant_speed_as_displacement_and_as_acceleration(damping, ivp):
    """The support starts moving at V = 0.1 m/s: a displacement ramp V·t, or an acceleration impulse
    V at t = 0 — one motion.  Both give u = x − r·y of the relative equation from u̇(0) = −rV (which
    decays to 0: the structure follows the ground); a damper on the absolute velocity would leave
    the steady lag −K⁻¹C r V instead."""
    M, K = np.diag([2.0, 1.0]), np.array([[400.0, -100.0], [-100.0, 100.0]])
    r = np.ones(2)
    t = np.linspace(0.0, 6.0, 241)
    as_displacement = vibcli.loads(TWO_DOF + damping + "\nbase: {displacement: {ramp: {slope: 0.1}}}\n")
    as_acceleration = vibcli.loads(TWO_DOF + damping + "\nbase: {acceleration: {impulse: 0.1}}\n")
    C = vibcli.damping_matrix(as_displacement)
    u, _ = _relative_ivp(ivp, M, C, K, r, t, v0=0.1)
    scale = float(np.abs(u).max())
    for s in (as_displacement, as_acceleration):
        rel = vibcli.response(s, t, relative=True).displacement
        absolute = vibcli.response(s, t).displacement
        np.testing.assert_allclose(rel, u, rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(absolute, u + np.outer(0.1 * t, r), rtol=0, atol=1e-9 * scale)


@pytest.mark.parametrize("damping", DAMPINGS)
def test_a_harmonic_support_displacement_against_the_relative_equation(damping, ivp):
    """y = Y sin Ωt from t = 0 (a Fourier series, and the harmonic base block): the support starts
    with velocity YΩ, then ÿ = −YΩ² sin Ωt."""
    M, K = np.diag([2.0, 1.0]), np.array([[400.0, -100.0], [-100.0, 100.0]])
    r, Y, W = np.ones(2), 0.02, 9.0
    t = np.linspace(0.0, 5.0, 201)
    series = vibcli.loads(TWO_DOF + damping + f"\nbase: {{displacement: {{periodic: {{omega_rad_s: {W}, "
                          f"series: [[0], [0, {Y}]]}}}}}}\n")
    harmonic = vibcli.loads(TWO_DOF + damping + f"\nbase: {{amplitude: {Y}, omega_rad_s: {W}}}\n")
    C = vibcli.damping_matrix(series)
    u, _ = _relative_ivp(ivp, M, C, K, r, t, v0=Y * W, accel=lambda tt: -Y * W * W * math.sin(W * tt))
    scale = float(np.abs(u).max())
    for s in (series, harmonic):
        x = vibcli.response(s, t).displacement
        np.testing.assert_allclose(x - np.outer(Y * np.sin(W * t), r), u, rtol=0, atol=1e-9 * scale)


def test_a_support_acceleration_pulse_against_the_relative_equation(ivp):
    M, K = np.diag([2.0, 1.0]), np.array([[400.0, -100.0], [-100.0, 100.0]])
    r = np.ones(2)
    s = vibcli.loads(TWO_DOF + DAMPINGS[0] + "\nbase: {acceleration: {pulse: {amplitude: 3.0, duration: 0.4, "
                     "shape: half-sine}}}\n")
    t = np.linspace(0.0, 4.0, 161)
    u, _ = _relative_ivp(ivp, M, vibcli.damping_matrix(s), K, r, t,
                         accel=lambda tt: 3.0 * math.sin(math.pi * tt / 0.4) if tt < 0.4 else 0.0)
    np.testing.assert_allclose(vibcli.response(s, t, relative=True).displacement, u, rtol=0,
                               atol=1e-9 * float(np.abs(u).max()))


# -- dashpots: through their own links to ground ---------------------------------------------------

DASHPOTS = """
masses: {m1: 1.0, m2: 2.0, m3: 1.5}
springs:
  k1: {between: [ground, m1], k: 40}
  k2: {between: [m2, m3], k: 30}
dampers:
  c1: {between: [m1, m2], c: 0.8}
  c2: {between: [m2, ground], c: 0.5}
"""


def test_dashpots_under_the_same_motion_as_displacement_and_as_acceleration(ivp):
    """m2–m3 is held to ground by dampers only (c1 to m1, c2 to ground): it is dragged along, r = 1
    there too.  The absolute equation M ẍ + C ẋ + K x = k_g·y + c_g·ẏ with the dashpots' own links,
    assembled here, against the support moving at V = 0.2 m/s (ramp, or impulse of acceleration)."""
    M = np.diag([1.0, 2.0, 1.5])
    K = np.array([[40.0, 0, 0], [0, 30, -30], [0, -30, 30]])
    C = np.array([[0.8, -0.8, 0], [-0.8, 1.3, 0], [0, 0, 0]])
    k_g, c_g = np.array([40.0, 0, 0]), np.array([0, 0.5, 0])
    V = 0.2
    t = np.linspace(0.0, 8.0, 161)
    x, _ = ivp(M, C, K, np.zeros(3), np.zeros(3), t,
               lambda tt: k_g * V * tt + c_g * V if tt > 0 else np.zeros(3))
    scale = float(np.abs(x).max())
    for motion in ("displacement: {ramp: {slope: 0.2}}", "acceleration: {impulse: 0.2}"):
        s = vibcli.loads(DASHPOTS + f"base: {{{motion}}}\n")
        np.testing.assert_allclose(vibcli.response(s, t).displacement, x, rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(vibcli.response(s, t, relative=True).displacement, x - V * t[:, None],
                                   rtol=0, atol=1e-9 * scale)


def test_dashpot_transmissibility_of_the_quarter_car(examples):
    """The quarter car (shock absorber between body and wheel, tyre to ground): X/Y =
    Z⁻¹(k_g + iωc_g) with k_g = (0, k_tyre), c_g = 0, assembled here."""
    s = vibcli.load(examples / "quarter_car.yaml")
    M = np.diag([250.0, 35.0])
    K = np.array([[16000.0, -16000.0], [-16000.0, 176000.0]])
    C = np.array([[1000.0, -1000.0], [-1000.0, 1000.0]])
    f = np.geomspace(0.1, 30.0, 41)
    H = vibcli.frf(s, f_hz=f, base=True)
    for w, h in zip(2 * np.pi * f, H):
        np.testing.assert_allclose(h, np.linalg.solve(K - w * w * M + 1j * w * C, [0.0, 160000.0]),
                                   rtol=1e-10)
