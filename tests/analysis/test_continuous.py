"""Exact modes of one uniform member (analysis.continuous), each against an independent truth.

The truths: the textbook frequency equations (Rao, *Mechanical Vibrations*, 6th ed., ch. 8:
Table 8.4 for the beams, §8.4–8.5 for the bar with an end mass and the shaft with a disc)
solved here with mpmath at 30–50 digits; end-condition determinants written here from the
governing equations and Newton's law at the end bodies (not from the solver's state form);
closed forms (nπ, (2n − 1)π/2, the pinned–pinned Timoshenko quadratic); Rayleigh's theorems
(a mass lowers every frequency, a spring raises it, the roots interlace with the constrained
problem's); and the invariants of the modes (end conditions, the equations of motion in
integral form, mass orthogonality).
"""

from __future__ import annotations

import doctest
import functools
import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

import vibcli.analysis.continuous as continuous
from vibcli.analysis.continuous import continuous_modes, timoshenko_simply_supported
from vibcli.errors import ModelError, ParameterError
from vibcli.model.continuous import (
    AxialBar,
    End,
    EulerBernoulliBeam,
    TautString,
    TimoshenkoBeam,
    TorsionShaft,
)

# a beam with EI = ρA = L = 1 (then ω = (βL)² rad/s) and a steel one
UNIT = EulerBernoulliBeam(E=1.0, I=1.0, rho=1.0, A=1.0, L=1.0)
STEEL = EulerBernoulliBeam(E=210e9, I=8.33e-10, rho=7850.0, A=1e-4, L=0.5)

CANTILEVER = [1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547, 14.13716839104647]
FREE_FREE = [4.730040744862704, 7.853204624095838, 10.99560783800167]


def rel(a, b):
    return abs(a - b) / abs(b)


_GX, _GW = np.polynomial.legendre.leggauss(30)


def integrate(f, a, b, panels=64):
    """∫ₐᵇ f by composite 30-point Gauss–Legendre on ``panels`` equal panels (f vectorised):
    exact to rounding for the smooth shapes here, and other nodes than the solver's."""
    edges = np.linspace(a, b, panels + 1)
    half = np.diff(edges)[:, None] / 2
    x = (edges[:-1, None] + half * (_GX[None, :] + 1)).ravel()
    return float(np.sum((half * _GW[None, :]).ravel() * f(x)))


# -- mpmath truths ------------------------------------------------------------------------------

def eb_matrix(lam, left: dict, right: dict):
    """The 4×4 end-condition matrix of an Euler–Bernoulli beam (EI = ρA = L = 1) for
    w = C₁ cos λx + C₂ sin λx + C₃ cosh λx + C₄ sinh λx, in mpmath.

    Newton at an end body (M, J; springs k, kₜ) at x = 1: EI w‴ = (k − Mω²) w, EI w″ = (Jω² − kₜ) w′
    (the body's inertia and the spring push on the beam's end); at x = 0 the odd derivatives
    change sign.  Dimensionless: ω² = λ⁴, M → μ, J → j, k → K, kₜ → Kt.
    """
    lam = mp.mpf(lam)

    def d(x):
        c, s, ch, sh = mp.cos(lam * x), mp.sin(lam * x), mp.cosh(lam * x), mp.sinh(lam * x)
        return [[c, s, ch, sh], [-lam * s, lam * c, lam * sh, lam * ch],
                [-lam**2 * c, -lam**2 * s, lam**2 * ch, lam**2 * sh],
                [lam**3 * s, -lam**3 * c, lam**3 * sh, lam**3 * ch]]

    rows = []
    for x, end, sgn in ((0, left, -1), (1, right, 1)):
        v = d(x)
        shear = end.get("K", 0) - lam**4 * end.get("mu", 0)
        moment = lam**4 * end.get("j", 0) - end.get("Kt", 0)
        kind = end["kind"]
        if kind in ("pinned", "clamped"):
            rows.append(v[0])
        if kind in ("clamped", "sliding"):
            rows.append(v[1])
        if kind in ("free", "pinned"):
            rows.append([v[2][i] - sgn * moment * v[1][i] for i in range(4)])
        if kind in ("free", "sliding"):
            rows.append([v[3][i] - sgn * shear * v[0][i] for i in range(4)])
    return mp.matrix(rows)


def eb_root(lam0, left, right, dps=30):
    """The root of the end-condition determinant near lam0, the determinant divided by its rows'
    norms (Hadamard's bound) so that findroot's absolute tolerance is a relative one."""
    mp.mp.dps = dps

    def f(t):
        m = eb_matrix(t, left, right)
        scale = mp.fprod(mp.norm(m[i, :]) for i in range(m.rows))
        return mp.det(m) / scale
    start, width = mp.mpf(lam0), mp.mpf("1e-6")
    a, b = start * (1 - width), start * (1 + width)
    if mp.sign(f(a)) == mp.sign(f(b)):  # no root bracketed: Newton from the point itself
        return mp.findroot(f, start)
    # a bracketing solver: Newton's absolute tolerance fails on a steep determinant (f' ~ 1e8)
    return mp.findroot(f, (a, b), solver="illinois", verify=False)


def timoshenko_matrix(beam: TimoshenkoBeam, omega, left: str, right: str):
    """The 4×4 end-condition matrix of a Timoshenko beam with classical ends, in mpmath, from
    κGA(w″ − ψ′) + ρAω²w = 0, EIψ″ + κGA(w′ − ψ) + ρIω²ψ = 0 (Han, Benaroya & Wei 1999, eq. 61):
    w = cosh px, sinh px (q = p² > 0) or cos px, sin px (q = −p² < 0) for the two roots q of
    EI·κGA q² + ω²(κGA·ρI + EI·ρA) q + ρAω²(ρIω² − κGA) = 0, ψ from the first equation;
    free: M = EIψ′ = 0, Q = κGA(w′ − ψ) = 0; pinned: w = 0, M = 0; clamped: w = ψ = 0;
    sliding: ψ = 0, Q = 0.  An end given as a dict (kind "free", body M, J, springs k, kt) carries a
    body and springs: Hamilton's boundary terms with their energies ½Mẇ² + ½Jψ̇², ½kw² + ½kₜψ²
    give Q = ±(ω²M − k)w, M = ±(ω²J − kₜ)ψ (+ at x = L, − at x = 0; Rao's EI w‴ = −Mω²w at the
    Euler–Bernoulli limit, Q = −EI w‴).
    """
    E, G, inertia, A, rho, kappa, L = (mp.mpf(v) for v in (beam.E, beam.G, beam.I, beam.A, beam.rho,
                                                          beam.kappa, beam.L))
    w2 = mp.mpf(omega) ** 2
    kga, ei, rho_i = kappa * G * A, E * inertia, rho * inertia
    a, b, c = ei * kga, w2 * (kga * rho_i + ei * rho * A), rho * A * w2 * (rho_i * w2 - kga)
    disc = mp.sqrt(b * b - 4 * a * c)
    alpha = rho * A * w2 / kga
    cols = []
    for q in ((-b + disc) / (2 * a), (-b - disc) / (2 * a)):
        p = mp.sqrt(abs(q))
        if q > 0:
            k = (p * p + alpha) / p
            cols.append(lambda x, p=p, k=k: (mp.cosh(p * x), p * mp.sinh(p * x), k * mp.sinh(p * x),
                                             k * p * mp.cosh(p * x)))
            cols.append(lambda x, p=p, k=k: (mp.sinh(p * x), p * mp.cosh(p * x), k * mp.cosh(p * x),
                                             k * p * mp.sinh(p * x)))
        else:
            k = (-p * p + alpha) / p
            cols.append(lambda x, p=p, k=k: (mp.cos(p * x), -p * mp.sin(p * x), k * mp.sin(p * x),
                                             k * p * mp.cos(p * x)))
            cols.append(lambda x, p=p, k=k: (mp.sin(p * x), p * mp.cos(p * x), -k * mp.cos(p * x),
                                             k * p * mp.sin(p * x)))
    rows = []
    for x, end, sign in ((0, left, -1), (L, right, 1)):
        vals = [f(x) for f in cols]           # (w, w′, ψ, ψ′) of each basis function
        w = [v[0] for v in vals]
        psi = [v[2] for v in vals]
        moment = [ei * v[3] for v in vals]
        shear = [kga * (v[1] - v[2]) for v in vals]
        if isinstance(end, dict):
            body = w2 * end.get("M", 0) - end.get("k", 0)
            turn = w2 * end.get("J", 0) - end.get("kt", 0)
            rows += [[moment[i] - sign * turn * psi[i] for i in range(4)],
                     [shear[i] - sign * body * w[i] for i in range(4)]]
            continue
        rows += {"free": [moment, shear], "pinned": [w, moment], "clamped": [w, psi],
                 "sliding": [psi, shear]}[end]
    return mp.matrix(rows)


def timoshenko_root(beam, omega0, left, right, dps=40):
    mp.mp.dps = dps

    def f(om):
        m = timoshenko_matrix(beam, om, left, right)
        return mp.det(m) / mp.norm(m) ** 4
    return mp.findroot(f, mp.mpf(omega0))


# -- Euler–Bernoulli beams: the classical table ---------------------------------------------------

def test_cantilever_roots_are_the_published_values_and_the_roots_of_cos_cosh_plus_one():
    m = continuous_modes(UNIT, "clamped", "free")
    assert m.equation == "cos βL · cosh βL + 1 = 0"
    mp.mp.dps = 30
    for got, published in zip(m.beta_l, CANTILEVER):
        assert rel(got, published) < 1e-12
        exact = mp.findroot(lambda t: 1 + mp.cos(t) * mp.cosh(t), mp.mpf(published))
        assert rel(got, float(exact)) < 1e-12
    assert np.allclose(m.omega_n, m.beta_l**2, rtol=1e-14, atol=0)


def test_fifty_cantilever_roots_one_in_each_asymptotic_interval_none_missed_or_repeated():
    """(βL)ₙ → (2n − 1)π/2; cos λ + 1/cosh λ (the equation divided by cosh λ: no overflow) changes
    sign across every root within 1e-12 relative, and there is one root per interval."""
    m = continuous_modes(UNIT, "clamped", "free", count=50)
    lam = m.beta_l
    n = np.arange(1, 51)
    assert np.all(np.diff(lam) > 0)
    centre = (2 * n - 1) * np.pi / 2
    assert np.all(np.abs(lam - centre) < np.pi / 2)   # exactly one per interval of width π
    # λₙ − (2n − 1)π/2 ≈ ±2e^{−(2n−1)π/2}, down to the rounding of λₙ
    assert np.all(np.abs(lam[4:] - centre[4:]) < 2.01 * np.exp(-centre[4:]) + 1e-15 * centre[4:])
    mp.mp.dps = 40
    g = lambda t: mp.cos(t) + 1 / mp.cosh(t)  # noqa: E731
    for v in lam:
        lo, hi = mp.mpf(v) * (1 - mp.mpf(1e-12)), mp.mpf(v) * (1 + mp.mpf(1e-12))
        assert g(lo) * g(hi) < 0


def test_simply_supported_beam_is_n_pi_with_omega_n_squared_pi_squared():
    m = continuous_modes(STEEL, "pinned", "pinned", count=6)
    assert m.equation == "sin βL = 0"
    n = np.arange(1, 7)
    assert np.allclose(m.beta_l, n * np.pi, rtol=1e-12, atol=0)
    expected = n**2 * np.pi**2 * math.sqrt(STEEL.E * STEEL.I / (STEEL.rho * STEEL.A)) / STEEL.L**2
    assert np.allclose(m.omega_n, expected, rtol=1e-12, atol=0)
    assert np.allclose(m.f_hz, expected / (2 * np.pi), rtol=1e-12, atol=0)


def test_free_free_beam_has_two_rigid_modes_then_the_clamped_clamped_roots():
    ff = continuous_modes(UNIT, "free", "free", count=5)
    cc = continuous_modes(UNIT, "clamped", "clamped", count=3)
    assert ff.rigid_body_modes == 2 and cc.rigid_body_modes == 0
    assert list(ff.omega_n[:2]) == [0.0, 0.0] and list(ff.beta_l[:2]) == [0.0, 0.0]
    assert "2 rigid-body modes" in ff.notes[0]
    for got_ff, got_cc, published in zip(ff.beta_l[2:], cc.beta_l, FREE_FREE):
        assert rel(got_ff, published) < 1e-12 and rel(got_cc, published) < 1e-12
    assert ff.equation == cc.equation == "cos βL · cosh βL − 1 = 0"
    # the rigid modes: a translation and a rotation about the centre, mass-orthogonal
    x = np.linspace(0, 1, 11)
    assert np.allclose(ff.shape(0, x), 1.0, atol=1e-14)
    assert np.allclose(ff.shape(1, x), 2 * x - 1, atol=1e-14) or np.allclose(ff.shape(1, x), 1 - 2 * x,
                                                                              atol=1e-14)


def test_a_pinned_free_beam_rotates_rigidly_about_its_pin():
    beam = EulerBernoulliBeam(E=1.0, I=1.0, rho=1.0, A=1.0, L=2.0)
    for left, right, pin in (("pinned", "free", 0.0), ("free", "pinned", 2.0)):
        m = continuous_modes(beam, left, right, count=2)
        assert m.rigid_body_modes == 1 and m.omega_n[0] == 0.0
        assert m.notes == (f"1 rigid-body mode (ω = 0): rotation about x = {pin:g} m",)
        x = np.linspace(0, 2, 9)
        assert np.allclose(m.shape(0, x), np.abs(x - pin) / 2, atol=1e-14)
        assert rel(m.beta_l[1], 3.926602312047919) < 1e-12   # the root of tan βL = tanh βL


def test_clamped_pinned_beam():
    m = continuous_modes(UNIT, "clamped", "pinned", count=1)
    assert m.equation == "tan βL = tanh βL"
    assert rel(m.beta_l[0], 3.926602312047919) < 1e-12


TEXTBOOK = [  # (left, right, equation, its pole-free form f(λ), rigid-body modes)
    ("pinned", "free", "tan βL = tanh βL", lambda t: mp.sin(t) * mp.cosh(t) - mp.cos(t) * mp.sinh(t), 1),
    ("clamped", "sliding", "tan βL + tanh βL = 0",
     lambda t: mp.sin(t) * mp.cosh(t) + mp.cos(t) * mp.sinh(t), 0),
    ("sliding", "free", "tan βL + tanh βL = 0",
     lambda t: mp.sin(t) * mp.cosh(t) + mp.cos(t) * mp.sinh(t), 1),
    ("pinned", "sliding", "cos βL = 0", mp.cos, 0),
    ("sliding", "sliding", "sin βL = 0", mp.sin, 1),
]


@pytest.mark.parametrize("left, right, equation, f, rigid", TEXTBOOK)
def test_other_classical_pairs_solve_their_textbook_equation(left, right, equation, f, rigid):
    m = continuous_modes(UNIT, left, right, count=6)
    assert m.equation == equation and m.rigid_body_modes == rigid
    mp.mp.dps = 30
    elastic = m.beta_l[rigid:]
    assert np.all(np.diff(elastic) > 2.5)   # the roots of these equations are about π apart
    for v in elastic:
        assert rel(v, float(mp.findroot(f, mp.mpf(v)))) < 1e-12
    # the lowest one is the lowest positive root of f (nothing missed below it)
    grid = np.linspace(1e-3, elastic[0] * (1 - 1e-9), 400)
    signs = [mp.sign(f(mp.mpf(t))) for t in grid]
    assert len(set(signs)) == 1


# -- end bodies and springs -----------------------------------------------------------------------

def test_cantilever_with_a_tip_mass_solves_raos_equation():
    mu = 0.7
    mass = mu * STEEL.rho * STEEL.A * STEEL.L
    m = continuous_modes(STEEL, "clamped", End("free", mass=mass), count=6)
    assert m.equation.startswith("1 + cos βL · cosh βL + (M/ρAL)·βL·")
    mp.mp.dps = 30
    f = lambda t: 1 + mp.cos(t) * mp.cosh(t) + mu * t * (mp.cos(t) * mp.sinh(t) - mp.sin(t) * mp.cosh(t))  # noqa: E731
    for v in m.beta_l:
        assert rel(v, float(mp.findroot(f, mp.mpf(v)))) < 1e-12


def test_cantilever_with_tip_mass_and_rotary_inertia_solves_the_4x4_determinant():
    mu, j = 0.7, 0.05
    rho_a, length = STEEL.rho * STEEL.A, STEEL.L
    end = End("free", mass=mu * rho_a * length, rotary_inertia=j * rho_a * length**3)
    m = continuous_modes(STEEL, "clamped", end, count=6)
    for v in m.beta_l:
        exact = eb_root(v, {"kind": "clamped"}, {"kind": "free", "mu": mu, "j": j})
        assert rel(v, float(exact)) < 1e-12
    # and the closed form it states (the 2×2 determinant of the clamped-end solutions, multiplied out)
    assert "(M/ρAL)(J/ρAL³)·(βL)⁴·(1 − cos βL · cosh βL)" in m.equation
    mp.mp.dps = 30

    def closed(t):
        c, s, ch, sh = mp.cos(t), mp.sin(t), mp.cosh(t), mp.sinh(t)
        return (1 + c * ch + mu * t * (c * sh - s * ch) - j * t**3 * (s * ch + c * sh)
                + mu * j * t**4 * (1 - c * ch))
    for v in m.beta_l:
        assert rel(v, float(mp.findroot(closed, mp.mpf(v)))) < 1e-12


@pytest.mark.parametrize("left, right", [
    ({"kind": "free", "K": 50.0, "Kt": 3.0}, {"kind": "free", "K": 20.0}),
    ({"kind": "pinned", "Kt": 4.0, "j": 0.01}, {"kind": "sliding", "K": 7.0, "mu": 0.3}),
    ({"kind": "pinned"}, {"kind": "free", "K": 1e3, "mu": 2.0, "j": 0.02, "Kt": 0.5}),
])
def test_beams_on_end_springs_and_bodies_solve_the_4x4_determinant(left, right):
    def end(d):
        return End(d["kind"], mass=d.get("mu", 0.0), rotary_inertia=d.get("j", 0.0), spring=d.get("K", 0.0),
                   torsional_spring=d.get("Kt", 0.0))
    m = continuous_modes(UNIT, end(left), end(right), count=6)
    assert m.rigid_body_modes == 0
    assert m.equation.startswith("det of the 4×4 end-condition matrix = 0")
    for v in m.beta_l:
        assert rel(v, float(eb_root(v, left, right))) < 1e-12


def test_softly_supported_free_beam_keeps_full_accuracy_in_its_near_rigid_modes():
    """Springs 1e-8 of the beam's stiffness: bounce and rock at λ ≈ (2K)^¼, (6K)^¼ ≈ 0.012."""
    spring = End("free", spring=1e-8)
    m = continuous_modes(UNIT, spring, spring, count=4)
    assert m.rigid_body_modes == 0
    assert rel(m.beta_l[0], 2e-8 ** 0.25) < 1e-4 and rel(m.beta_l[1], 6e-8 ** 0.25) < 1e-4
    for v in m.beta_l:
        exact = eb_root(v, {"kind": "free", "K": 1e-8}, {"kind": "free", "K": 1e-8}, dps=50)
        assert rel(v, float(exact)) < 1e-12


# -- strings, bars, shafts ----------------------------------------------------------------------

BAR = AxialBar(E=70e9, rho=2700.0, A=3e-4, L=1.2)
C_BAR = math.sqrt(BAR.E / BAR.rho)


def test_fixed_free_bar_is_odd_multiples_of_pi_over_2():
    m = continuous_modes(BAR, "fixed", "free", count=5)
    n = np.arange(1, 6)
    assert m.equation == "cos βL = 0"
    assert np.allclose(m.omega_n, (2 * n - 1) * np.pi / 2 * C_BAR / BAR.L, rtol=1e-12, atol=0)


def test_fixed_fixed_and_free_free_bars():
    n = np.arange(1, 6)
    ff = continuous_modes(BAR, "fixed", "fixed", count=5)
    assert ff.equation == "sin βL = 0"
    assert np.allclose(ff.omega_n, n * np.pi * C_BAR / BAR.L, rtol=1e-12, atol=0)
    free = continuous_modes(BAR, "free", "free", count=5)
    assert free.rigid_body_modes == 1 and free.omega_n[0] == 0.0
    assert np.allclose(free.omega_n[1:], n[:4] * np.pi * C_BAR / BAR.L, rtol=1e-12, atol=0)


@pytest.mark.parametrize("ratio", [0.05, 1.0, 20.0])
def test_bar_with_an_end_mass_solves_beta_l_tan_beta_l_equals_rho_a_l_over_m(ratio):
    mass = BAR.rho * BAR.A * BAR.L / ratio
    m = continuous_modes(BAR, "fixed", End("free", mass=mass), count=5)
    assert m.equation == "βL · tan βL = ρAL/M"
    mp.mp.dps = 30
    f = lambda t: t * mp.sin(t) - ratio * mp.cos(t)  # noqa: E731  (tan form times cos: no poles)
    for k, v in enumerate(m.beta_l):
        assert k * np.pi < v < (k + 0.5) * np.pi        # one root in each (kπ, kπ + π/2)
        assert rel(v, float(mp.findroot(f, mp.mpf(v)))) < 1e-12
    assert np.allclose(m.omega_n, m.beta_l * C_BAR / BAR.L, rtol=1e-14, atol=0)


def test_shaft_with_a_disc_at_the_free_end_and_a_non_circular_section():
    shaft = TorsionShaft(G=80e9, rho=7800.0, J=2e-7, L=0.8, K_t=1.5e-7)
    disc = 0.02
    ratio = shaft.rho * shaft.J * shaft.L / disc
    m = continuous_modes(shaft, "fixed", End("free", rotary_inertia=disc), count=4)
    assert m.equation == "βL · tan βL = ρJL/J_d"
    mp.mp.dps = 30
    for v in m.beta_l:
        assert rel(v, float(mp.findroot(lambda t: t * mp.sin(t) - ratio * mp.cos(t), mp.mpf(v)))) < 1e-12
    c = math.sqrt(shaft.G * shaft.K_t / (shaft.rho * shaft.J))
    assert np.allclose(m.omega_n, m.beta_l * c / shaft.L, rtol=1e-14, atol=0)
    plain = continuous_modes(shaft, "fixed", "free", count=3)
    assert np.allclose(plain.omega_n, (2 * np.arange(1, 4) - 1) * np.pi / 2 * c / shaft.L, rtol=1e-12, atol=0)


def test_string_is_n_pi_sqrt_t_over_rho_a_over_l():
    s = TautString(T=120.0, rho_A=0.004, L=0.65)
    m = continuous_modes(s, "fixed", "fixed", count=8)
    n = np.arange(1, 9)
    assert np.allclose(m.omega_n, n * np.pi * math.sqrt(s.T / s.rho_A) / s.L, rtol=1e-12, atol=0)
    x = np.linspace(0, s.L, 9)
    # three equal extremes: the leftmost (x = L/6) is the one made +1
    assert np.allclose(m.shape(2, x), np.sin(3 * np.pi * x / s.L), atol=1e-12)
    assert abs(m.shape(2, s.L / 6) - 1) < 1e-12


def test_bar_free_at_both_ends_with_bodies_and_springs_solves_the_stated_equation():
    bar_mass = BAR.rho * BAR.A * BAR.L
    stiff = BAR.E * BAR.A / BAR.L
    left, right = End("free", mass=0.3 * bar_mass, spring=2.0 * stiff), End("free", mass=1.5 * bar_mass)
    m = continuous_modes(BAR, left, right, count=5)
    assert m.equation.startswith("(a₀a₁ − (βL)²) · sin βL + βL · (a₀ + a₁) · cos βL = 0")
    mp.mp.dps = 30

    def f(t):
        a0, a1 = 2.0 - 0.3 * t**2, -1.5 * t**2
        return (a0 * a1 - t**2) * mp.sin(t) + t * (a0 + a1) * mp.cos(t)
    for v in m.beta_l:
        assert rel(v, float(mp.findroot(f, mp.mpf(v)))) < 1e-12


# -- Timoshenko beams -----------------------------------------------------------------------------

THICK = TimoshenkoBeam(E=200e9, G=76.9e9, I=0.1**4 / 12, A=0.01, rho=7800.0, kappa=5 / 6, L=0.5)


def test_simply_supported_timoshenko_closed_form_against_an_independent_determinant():
    """Both spectra and the ω_c mode.  The quadratic is Han, Benaroya & Wei's (1999) hinged–hinged
    frequency equation, in the form Code_Aster's validation case V2.04.302 states it:
    Ω = [(g + j)λ² + 1 ∓ √((g − j)²λ⁴ + 2(g + j)λ² + 1)]/(2gj), λ = nπ, g = s², j = r²."""
    s = timoshenko_simply_supported(THICK, count=12)
    assert s.omega_c == pytest.approx(math.sqrt(THICK.kappa * THICK.G * THICK.A / (THICK.rho * THICK.I)),
                                      rel=1e-15)
    assert 0 in s.wave_number and 2 in s.spectrum and np.all(np.diff(s.omega_n) > 0)
    for omega, n, spec in zip(s.omega_n, s.wave_number, s.spectrum):
        if n == 0:   # w ≡ 0, ψ = const: Q = −κGAψ, and EIψ″ + κGA(0 − ψ) + ρIω²ψ = 0 gives ω = ω_c
            assert omega == s.omega_c
            continue
        # the second spectrum lies above ω_c; the first crosses it too (from n = 7 on here)
        assert spec == 1 or omega > s.omega_c
        assert rel(omega, float(timoshenko_root(THICK, omega, "pinned", "pinned"))) < 1e-12
    # the code_aster form of the lower root
    g = THICK.E * THICK.I / (THICK.kappa * THICK.G * THICK.A * THICK.L**2)
    j = THICK.I / (THICK.A * THICK.L**2)
    lam = np.arange(1, 4) * np.pi
    root = np.sqrt((g - j) ** 2 * lam**4 + 2 * (g + j) * lam**2 + 1)
    omega_ca = ((g + j) * lam**2 + 1 - root) / (2 * g * j)
    scale = THICK.E * THICK.I / (THICK.rho * THICK.A * THICK.L**4)
    assert np.allclose(s.omega_n[:3], np.sqrt(omega_ca * scale), rtol=1e-12, atol=0)


def test_timoshenko_general_solver_finds_both_spectra_of_the_simply_supported_beam():
    m = continuous_modes(THICK, "pinned", "pinned", count=14)
    s = timoshenko_simply_supported(THICK, count=14)
    assert np.allclose(m.omega_n, s.omega_n, rtol=1e-12, atol=0)
    assert m.omega_c == s.omega_c
    above = int((m.omega_n > m.omega_c).sum())
    assert above == 8 and f"{above} of these modes lie above it" in m.notes[-1]


@pytest.mark.parametrize("count", [3, 4])
def test_a_double_root_gets_two_mass_orthonormal_shapes_spanning_its_mode_space(count):
    """At L = πh/√(12(1 + κG/E)) the pinned–pinned beam's n = 1 root meets the ω_c mode:
    (nπ)² = 1/r² + 1/s² puts Ω = 1/(r²s²) on the n = 1 quadratic.  Both modes come back, at ω_c,
    mass-orthonormal, and spanning {w = sin πx/L, ψ ∝ cos πx/L} and {w = 0, ψ = const}."""
    h, e, g, kappa = 0.1, 200e9, 76.9e9, 5 / 6
    beam = TimoshenkoBeam(E=e, G=g, I=h**4 / 12, A=h * h, rho=7800.0, kappa=kappa,
                          L=math.pi * h / math.sqrt(12 * (1 + kappa * g / e)))
    # count 4: the Wittrick–Williams bisection splits the pair (3.5e-15 apart); count 3: it cannot
    m = continuous_modes(beam, "pinned", "pinned", count=count, normalization="mass")
    assert list(m.multiplicity[:3]) == [2, 2, 1]
    assert np.allclose(m.omega_n[:2], beam.omega_c, rtol=1e-12, atol=0)
    gram = _mass_gram(m, rho_a=beam.rho * beam.A, rho_i=beam.rho * beam.I)
    assert np.allclose(gram, np.eye(count), atol=1e-10)
    x = np.linspace(0.05, 0.95, 19) * beam.L
    for i in (0, 1):
        z = m.state(i, x)
        w, psi = z[..., 0], z[..., 1]
        # w = a·sin(πx/L), ψ = a·c·cos(πx/L) + b: a least-squares fit leaves nothing
        fit_w = np.linalg.lstsq(np.sin(np.pi * x / beam.L)[:, None], w, rcond=None)
        basis = np.stack([np.cos(np.pi * x / beam.L), np.ones_like(x)], axis=1)
        fit_psi = np.linalg.lstsq(basis, psi, rcond=None)
        assert np.abs(w - fit_w[0][0] * np.sin(np.pi * x / beam.L)).max() <= 1e-10 * np.abs(z).max()
        assert np.abs(psi - basis @ fit_psi[0]).max() <= 1e-10 * np.abs(psi).max()


@pytest.mark.parametrize("left, right", [("clamped", "free"), ("clamped", "clamped"), ("free", "free"),
                                         ("clamped", "pinned"), ("sliding", "free")])
def test_timoshenko_beam_against_an_independent_determinant_on_both_sides_of_omega_c(left, right):
    m = continuous_modes(THICK, left, right, count=12)
    assert m.equation.startswith("det of the 4×4 end-condition matrix of w and ψ = 0")
    assert (m.omega_n > m.omega_c).any() and (m.omega_n[m.rigid_body_modes:] < m.omega_c).any()
    for omega in m.omega_n[m.rigid_body_modes:]:
        assert rel(omega, float(timoshenko_root(THICK, omega, left, right))) < 1e-12


@pytest.mark.parametrize("left, right", [("clamped", "free"), ("free", "free")])
def test_timoshenko_roots_are_all_the_sign_changes_of_the_independent_determinant(left, right):
    """None missed on either side of ω_c: on a grid of 600 points in (0, ω_c) and in (ω_c, ω_max)
    (the basis of :func:`timoshenko_matrix` is continuous within each), every grid interval holds
    as many roots, modulo 2, as the determinant has sign changes across it."""
    m = continuous_modes(THICK, left, right, count=12)
    elastic = m.omega_n[m.rigid_body_modes:]
    top = elastic[-1] * 1.0001
    mp.mp.dps = 30

    def sign(om):
        mat = timoshenko_matrix(THICK, om, left, right)
        return mp.sign(mp.det(mat))
    for lo, hi in ((m.omega_c * 1e-3, m.omega_c * (1 - 1e-9)), (m.omega_c * (1 + 1e-9), top)):
        grid = np.linspace(lo, hi, 600)
        signs = [sign(om) for om in grid]
        for a, b, sa, sb in zip(grid[:-1], grid[1:], signs[:-1], signs[1:]):
            inside = int(((elastic > a) & (elastic <= b)).sum())
            assert inside % 2 == (1 if sa != sb else 0), (a, b, inside)


def test_timoshenko_beam_with_end_bodies_and_springs_against_the_independent_determinant():
    rho_al = THICK.rho * THICK.A * THICK.L
    tip = {"M": 0.6 * rho_al, "J": 0.02 * rho_al * THICK.L**2, "k": 3e8, "kt": 2e6}
    base = {"k": 5e9, "kt": 1e7}
    m = continuous_modes(THICK, End("free", spring=base["k"], torsional_spring=base["kt"]),
                         End("free", mass=tip["M"], rotary_inertia=tip["J"], spring=tip["k"],
                             torsional_spring=tip["kt"]), count=11)
    assert m.rigid_body_modes == 0 and (m.omega_n > m.omega_c).any()
    for omega in m.omega_n:
        assert rel(omega, float(timoshenko_root(THICK, omega, base, tip))) < 1e-12


def test_timoshenko_cantilever_tends_to_euler_bernoulli_as_one_over_slenderness_squared():
    """βL_T − βL_EB ≈ −c/S² (S = L/√(I/A)): the scaled difference settles as S doubles."""
    h = 0.1
    scaled = []
    for slenderness in (20, 40, 80, 160):
        beam = TimoshenkoBeam(E=200e9, G=76.9e9, I=h**4 / 12, A=h * h, rho=7800.0, kappa=5 / 6,
                              L=slenderness * h / math.sqrt(12))
        m = continuous_modes(beam, "clamped", "free", count=2)
        assert np.all(m.beta_l < CANTILEVER[:2])           # shear and rotary inertia lower frequencies
        scaled.append((m.beta_l - CANTILEVER[:2]) * slenderness**2)
    scaled = np.array(scaled)
    change = np.abs(np.diff(scaled, axis=0))
    ratio = change[1:] / change[:-1]                        # → 1/4: the next term is O(1/S⁴)
    assert np.all((0.2 < ratio) & (ratio < 0.35))
    assert rel(scaled[-1, 0], scaled[-2, 0]) < 2e-3


# -- mode shapes ----------------------------------------------------------------------------------

def test_mode_shapes_satisfy_the_end_conditions_and_the_equations_of_motion():
    """State (w, θ, Q, M) of a cantilever with a tip body and springs: the end conditions (Newton
    at the tip) to 1e-10 of each quantity's size, and w′ = θ, θ′ = M/EI, M′ = −Q, Q′ = −ρAω²w in
    integral form (quadrature of the returned state)."""
    rho_a, length, ei = STEEL.rho * STEEL.A, STEEL.L, STEEL.E * STEEL.I
    mass, inertia = 0.5 * rho_a * length, 0.03 * rho_a * length**3
    k, kt = 20 * ei / length**3, 2 * ei / length
    m = continuous_modes(STEEL, "clamped", End("free", mass=mass, rotary_inertia=inertia, spring=k,
                                               torsional_spring=kt), count=5)
    x = np.linspace(0, length, 401)
    for i, omega in enumerate(m.omega_n):
        z = m.state(i, x)
        size = np.abs(z).max(axis=0)
        w0, th0, _, _ = z[0]
        w1, th1, q1, m1 = z[-1]
        assert abs(w0) <= 1e-10 * size[0] and abs(th0) <= 1e-10 * size[1]
        assert abs(ei * 0 + q1 + (k - mass * omega**2) * w1) <= 1e-10 * size[2]
        assert abs(m1 + (kt - inertia * omega**2) * th1) <= 1e-10 * size[3]
        for a, b in ((0.0, 0.23), (0.11, 0.5)):
            za, zb = m.state(i, a), m.state(i, b)
            ints = [integrate(lambda t, c=c, i=i: m.state(i, t)[..., c], a, b) for c in range(4)]
            assert abs(zb[0] - za[0] - ints[1]) <= 1e-10 * size[0]
            assert abs(zb[1] - za[1] - ints[3] / ei) <= 1e-10 * size[1]
            assert abs(zb[3] - za[3] + ints[2]) <= 1e-10 * size[3]
            assert abs(zb[2] - za[2] + rho_a * omega**2 * ints[0]) <= 1e-10 * size[2]


def test_timoshenko_mode_shapes_satisfy_their_equations_and_ends():
    m = continuous_modes(THICK, "clamped", "free", count=8)
    kga, ei = THICK.kappa * THICK.G * THICK.A, THICK.E * THICK.I
    rho_a, rho_i = THICK.rho * THICK.A, THICK.rho * THICK.I
    x = np.linspace(0, THICK.L, 201)
    for i, omega in enumerate(m.omega_n):
        z = m.state(i, x)
        size = np.abs(z).max(axis=0)
        assert np.all(np.abs(z[0, :2]) <= 1e-10 * size[:2]) and np.all(np.abs(z[-1, 2:]) <= 1e-10 * size[2:])
        a, b = 0.07, 0.41
        za, zb = m.state(i, a), m.state(i, b)
        ints = [integrate(lambda t, c=c, i=i: m.state(i, t)[..., c], a, b) for c in range(4)]
        assert abs(zb[0] - za[0] - ints[1] - ints[2] / kga) <= 1e-10 * size[0]   # w′ = ψ + Q/κGA
        assert abs(zb[1] - za[1] - ints[3] / ei) <= 1e-10 * size[1]               # ψ′ = M/EI
        assert abs(zb[3] - za[3] + ints[2] + rho_i * omega**2 * ints[1]) <= 1e-10 * size[3]
        assert abs(zb[2] - za[2] + rho_a * omega**2 * ints[0]) <= 1e-10 * size[2]


def _mass_gram(m, tip_mass=0.0, tip_inertia=0.0, rho_a=1.0, rho_i=0.0):
    n, length = m.count, m.member.L
    g = np.zeros((n, n))
    for i in range(n):
        for j in range(i, n):
            v = integrate(lambda t, i=i, j=j: rho_a * m.shape(i, t) * m.shape(j, t)
                          + rho_i * m.state(i, t)[..., 1] * m.state(j, t)[..., 1], 0, length)
            zi, zj = m.state(i, length), m.state(j, length)
            g[i, j] = g[j, i] = v + tip_mass * zi[0] * zj[0] + tip_inertia * zi[1] * zj[1]
    return g


def test_modes_are_orthogonal_with_respect_to_the_mass_including_the_tip_body():
    rho_a, length = STEEL.rho * STEEL.A, STEEL.L
    mass, inertia = 0.8 * rho_a * length, 0.04 * rho_a * length**3
    m = continuous_modes(STEEL, "clamped", End("free", mass=mass, rotary_inertia=inertia), count=6,
                         normalization="mass")
    g = _mass_gram(m, mass, inertia, rho_a)
    assert np.allclose(np.diag(g), 1.0, rtol=1e-10, atol=0)
    assert np.allclose(m.modal_mass, 1.0, rtol=1e-12, atol=0)
    assert np.abs(g - np.diag(np.diag(g))).max() < 1e-10
    # without the tip terms they are not orthogonal: the test can tell
    plain = _mass_gram(m, 0.0, 0.0, rho_a)
    assert np.abs(plain - np.diag(np.diag(plain))).max() > 1e-3


def test_shaft_and_bar_modes_are_orthogonal_with_their_end_bodies():
    shaft = TorsionShaft(G=80e9, rho=7800.0, J=2e-7, L=0.8)
    disc = 0.02
    m = continuous_modes(shaft, End("free", rotary_inertia=0.3 * disc), End("free", rotary_inertia=disc,
                                                                           torsional_spring=4e3),
                         count=5, normalization="mass")
    assert m.state_names == ("θ", "torque")
    g = _mass_gram(m, rho_a=shaft.rho * shaft.J)
    left = np.array([m.shape(i, 0.0) for i in range(5)])
    g += 0.3 * disc * np.outer(left, left)
    right = np.array([m.shape(i, shaft.L) for i in range(5)])
    g += disc * np.outer(right, right)
    assert np.allclose(g, np.eye(5), atol=1e-10)
    bar_mass = BAR.rho * BAR.A * BAR.L
    b = continuous_modes(BAR, "fixed", End("free", mass=2 * bar_mass), count=5, normalization="mass")
    g = _mass_gram(b, rho_a=BAR.rho * BAR.A)
    tip = np.array([b.shape(i, BAR.L) for i in range(5)])
    assert np.allclose(g + 2 * bar_mass * np.outer(tip, tip), np.eye(5), atol=1e-10)


def test_free_free_and_timoshenko_modes_are_mass_orthogonal():
    ff = continuous_modes(UNIT, "free", "free", count=6, normalization="mass")
    g = _mass_gram(ff)
    assert np.allclose(g, np.eye(6), atol=1e-10)
    t = continuous_modes(THICK, "free", "free", count=7, normalization="mass")
    g = _mass_gram(t, rho_a=THICK.rho * THICK.A, rho_i=THICK.rho * THICK.I)
    assert np.allclose(g, np.eye(7), atol=1e-10)


@pytest.mark.parametrize("mode", [15, 16])   # βL = 48.7 and 51.8
def test_cantilever_shape_at_beta_l_about_50_matches_mpmath_at_50_digits(mode):
    """cosh βx − cos βx − σ(sinh βx − sin βx) in doubles loses every digit here (terms ~e⁵⁰ ≈ 5e21)."""
    m = continuous_modes(UNIT, "clamped", "free", count=mode + 1)
    mp.mp.dps = 50
    lam = mp.findroot(lambda t: 1 + mp.cos(t) * mp.cosh(t), mp.mpf(m.beta_l[mode]))
    sigma = (mp.cosh(lam) + mp.cos(lam)) / (mp.sinh(lam) + mp.sin(lam))

    def phi(x):
        x = mp.mpf(x)
        return mp.cosh(lam * x) - mp.cos(lam * x) - sigma * (mp.sinh(lam * x) - mp.sin(lam * x))
    x = np.linspace(0, 1, 301)
    exact = np.array([float(phi(t) / phi(1)) for t in x])
    got = m.shape(mode, x)
    assert abs(got[-1] - 1.0) < 1e-12                  # the tip is the largest deflection, made +1
    assert np.abs(got - exact).max() < 1e-10
    assert np.abs(got).max() <= 1 + 1e-12


def test_max_normalisation_makes_the_largest_value_plus_one():
    for m in (continuous_modes(UNIT, "pinned", "pinned", count=4),
              continuous_modes(THICK, "clamped", "clamped", count=4),
              continuous_modes(BAR, "fixed", End("free", mass=1.0), count=4)):
        x = np.linspace(0, m.member.L, 4001)
        for i in range(m.count):
            w = m.shape(i, x)
            k = int(np.argmax(w))
            lo, hi = x[max(k - 1, 0)], x[min(k + 1, len(x) - 1)]
            peak = -minimize_scalar(lambda t, m=m, i=i: -m.shape(i, t), bounds=(lo, hi), method="bounded",
                                    options={"xatol": 1e-12}).fun
            assert abs(max(peak, w[k]) - 1.0) < 1e-12 and w.min() >= -1 - 1e-12


def test_shape_is_vectorised_over_x_and_checks_its_arguments():
    m = continuous_modes(UNIT, "clamped", "free", count=3)
    x = np.linspace(0, 1, 12).reshape(3, 4)
    assert m.shape(1, x).shape == (3, 4) and m.state(1, x).shape == (3, 4, 4)
    assert np.allclose(m.shape(1, x).ravel(), [m.shape(1, float(v)) for v in x.ravel()], atol=0, rtol=0)
    with pytest.raises(ParameterError, match="^i: mode index must be 0..2"):
        m.shape(3, 0.5)
    with pytest.raises(ParameterError, match=r"x: positions must be within \[0, L\]"):
        m.shape(0, 1.5)


# -- Rayleigh: masses lower, springs raise; every root bracketed ------------------------------

@functools.cache
def reference(member, left, right, count):
    return continuous_modes(member, left, right, count=count)


@settings(max_examples=25, deadline=None)
@given(st.floats(-3, 3), st.floats(-3, 4))
def test_tip_mass_and_spring_move_every_root_the_right_way_and_solve_the_equation(log_mu, log_k):
    mu, k = 10.0**log_mu, 10.0**log_k
    plain = reference(UNIT, "clamped", "free", 5).beta_l
    pinned = reference(UNIT, "clamped", "pinned", 5).beta_l
    massive = continuous_modes(UNIT, "clamped", End("free", mass=mu), count=5).beta_l
    sprung = continuous_modes(UNIT, "clamped", End("free", spring=k), count=5).beta_l
    both = continuous_modes(UNIT, "clamped", End("free", mass=mu, spring=k), count=5).beta_l
    for lam in (massive, sprung, both):
        assert np.all(np.diff(lam) > 0)
    assert np.all(massive < plain) and np.all(sprung > plain) and np.all(sprung < pinned)
    # interlacing (a rank-one change): λₙ(μ) in (λ_{n−1}^{clamped–pinned}, λₙ^{clamped–free})
    lower = np.concatenate(([0.0], pinned[:-1]))
    assert np.all(massive > lower) and np.all(massive < plain)
    assert np.all(sprung > plain) and np.all(sprung < pinned)
    mp.mp.dps = 30
    for lam, m_, k_ in ((massive, mu, 0.0), (sprung, 0.0, k), (both, mu, k)):
        def f(t, m_=m_, k_=k_):
            a = k_ - m_ * t**4
            return t**3 * (1 + mp.cos(t) * mp.cosh(t)) - a * (mp.cos(t) * mp.sinh(t) - mp.sin(t) * mp.cosh(t))
        for v in lam:
            lo, hi = mp.mpf(v) * (1 - mp.mpf(1e-12)), mp.mpf(v) * (1 + mp.mpf(1e-12))
            assert f(lo) * f(hi) < 0                      # bracketed to 1e-12 relative


@settings(max_examples=25, deadline=None)
@given(st.floats(-2, 2), st.floats(-2, 3))
def test_bar_end_body_and_spring_rayleigh_and_the_closed_form(log_mu, log_k):
    mu, k = 10.0**log_mu, 10.0**log_k
    bar_mass, stiff = BAR.rho * BAR.A * BAR.L, BAR.E * BAR.A / BAR.L
    plain = reference(BAR, "fixed", "free", 4).omega_n
    heavy = continuous_modes(BAR, "fixed", End("free", mass=mu * bar_mass), count=4).omega_n
    stiffer = continuous_modes(BAR, "fixed", End("free", spring=k * stiff), count=4).omega_n
    assert np.all(heavy < plain) and np.all(stiffer > plain)
    lam = continuous_modes(BAR, "fixed", End("free", mass=mu * bar_mass, spring=k * stiff), count=4).beta_l
    assert np.all(np.diff(lam) > 0)
    mp.mp.dps = 30
    for v in lam:
        f = lambda t: t * mp.cos(t) + (k - mu * t**2) * mp.sin(t)  # noqa: E731
        assert rel(v, float(mp.findroot(f, mp.mpf(v)))) < 1e-12


@settings(max_examples=15, deadline=None)
@given(st.floats(-8, 6), st.floats(-8, 6), st.floats(-8, 4))
def test_springs_over_the_whole_accepted_range_give_the_determinants_roots(log_k0, log_k1, log_kt):
    """Free–free on two springs (and a torsional one), down to SPRING_MIN = 1e-8 where the bounce
    and rock modes sit at (βL)⁴ ≈ 2k, 6k: every root is the mpmath determinant's, none missed
    (the lowest four, increasing, each above the free–free beam's)."""
    k0, k1, kt = 10.0**log_k0, 10.0**log_k1, 10.0**log_kt
    left, right = {"kind": "free", "K": k0, "Kt": kt}, {"kind": "free", "K": k1}
    m = continuous_modes(UNIT, End("free", spring=k0, torsional_spring=kt), End("free", spring=k1), count=4)
    assert m.rigid_body_modes == 0 and np.all(np.diff(m.beta_l) > 0)
    assert np.all(m.beta_l[2:] > FREE_FREE[:2])     # springs raise every frequency (Rayleigh)
    for v in m.beta_l:
        assert rel(v, float(eb_root(v, left, right, dps=40))) < 1e-12


def test_timoshenko_beam_on_the_softest_springs():
    rho_al = THICK.rho * THICK.A * THICK.L
    ei_l3 = THICK.E * THICK.I / THICK.L**3
    spring = {"k": 2e-8 * ei_l3}
    m = continuous_modes(THICK, End("free", spring=spring["k"]), End("free", spring=spring["k"]), count=4)
    assert rel(m.omega_n[0], math.sqrt(2 * spring["k"] / rho_al)) < 1e-6        # the bounce
    for omega in m.omega_n:
        assert rel(omega, float(timoshenko_root(THICK, omega, spring, spring, dps=50))) < 1e-12


# -- bad input ------------------------------------------------------------------------------------

@pytest.mark.parametrize("make, key", [
    (lambda: EulerBernoulliBeam(E=-1.0, I=1.0, rho=1.0, A=1.0, L=1.0), "E"),
    (lambda: AxialBar(E=1.0, rho=float("nan"), A=1.0, L=1.0), "rho"),
    (lambda: TimoshenkoBeam(E=1.0, G=1.0, I=1.0, A=1.0, rho=1.0, kappa=1.5, L=1.0), "kappa"),
    (lambda: TorsionShaft(G=1.0, rho=1.0, J=1.0, L=1.0, K_t=0.0), "K_t"),
    (lambda: End("free", mass=-2.0), "mass"),
    (lambda: continuous_modes(UNIT, "fixed", "free"), "left.kind"),
    (lambda: continuous_modes(UNIT, "clamped", End("clamped", mass=1.0)), "right.mass"),
    (lambda: continuous_modes(UNIT, "pinned", End("pinned", spring=1.0)), "right.spring"),
    (lambda: continuous_modes(BAR, "fixed", End("free", rotary_inertia=1.0)), "right.rotary_inertia"),
    (lambda: continuous_modes(TorsionShaft(G=1.0, rho=1.0, J=1.0, L=1.0), End("free", mass=1.0), "fixed"),
     "left.mass"),
    (lambda: continuous_modes(UNIT, "clamped", End("free", mass=1e13)), "right.mass"),
    (lambda: continuous_modes(UNIT, End("free", spring=1e-12), "free"), "left.spring"),
    (lambda: continuous_modes(UNIT, "pinned", End("free", torsional_spring=1e-9)), "right.torsional_spring"),
    (lambda: continuous_modes(EulerBernoulliBeam(E=1.0, I=1.0, rho=1.0, A=1.0, L=1e-200), "pinned", "pinned"),
     "member"),
])
def test_bad_members_and_ends_are_model_errors_naming_their_key(make, key):
    with pytest.raises(ModelError) as err:
        make()
    assert err.value.key == key and "\n" not in str(err.value) and str(err.value).startswith(f"{key}: ")


@pytest.mark.parametrize("kwargs, key", [({"count": 0}, "count"), ({"count": 10_000}, "count"),
                                         ({"count": 2.5}, "count"),
                                         ({"normalization": "unit"}, "normalization")])
def test_bad_analysis_parameters_are_parameter_errors(kwargs, key):
    with pytest.raises(ParameterError) as err:
        continuous_modes(UNIT, "clamped", "free", **kwargs)
    assert err.value.parameter == key and "\n" not in str(err.value)


def test_the_module_doctests_pass():
    failures, tried = doctest.testmod(continuous)
    assert tried >= 6 and failures == 0
