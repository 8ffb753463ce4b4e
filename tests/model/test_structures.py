"""Structures read from the system file against independent truth: the exact frequencies of the
continuous members (closed forms and vibcli.analysis.continuous, itself checked against the
textbooks' roots), the convergence rate of the elements, the flexibility matrix of a simply
supported beam, and the invariance of a frame turned in its plane."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vibcli
from vibcli.analysis.continuous import continuous_modes, timoshenko_simply_supported
from vibcli.model import sections
from vibcli.model.continuous import End, EulerBernoulliBeam, TimoshenkoBeam, TorsionShaft

E, RHO, NU, LENGTH = 200e9, 7850.0, 0.3, 1.2
B, H = 0.05, 0.01
AREA, IZ = B * H, B * H**3 / 12
CANTILEVER = (1.875104068711961, 4.694091132974175, 7.854757438237613)   # cos βL cosh βL = −1
CLAMPED_CLAMPED = 4.730040744862704                                      # cos βL cosh βL = 1


FLAT = f"{{shape: rectangle, b: {B}, h: {H}}}"


def beam_file(elements: int, supports: str, extra: str = "", section: str = FLAT, length: float = LENGTH,
              member: str = "beams", more: str = "") -> str:
    return (f"materials:\n  steel: {{E: {E}, density: {RHO}, poisson: {NU}}}\nsections:\n  s: {section}\n"
            f"nodes:\n  A: [0, 0]\n  B: [{length}, 0]\n"
            f"{member}:\n  arm: {{from: A, to: B, material: steel, section: s, elements: {elements}{more}}}\n"
            f"supports:\n{supports}\n{extra}")


def omega(text: str, count: int | None = None) -> np.ndarray:
    return np.sort(vibcli.modes(vibcli.loads(text), count=count).omega_n)


def beta_l(w: np.ndarray, length: float = LENGTH) -> np.ndarray:
    """(βL) = (ω²ρAL⁴/EI)^(1/4) of the flat bar's bending."""
    return (w**2 * RHO * AREA * length**4 / (E * IZ)) ** 0.25


def test_a_cantilever_has_the_textbook_roots_and_its_error_falls_as_h4():
    errors = []
    for n in (4, 8, 16):
        w = omega(beam_file(n, "  A: clamped"))[:3]     # the first axial mode lies above the third bending
        errors.append(beta_l(w) / np.array(CANTILEVER) - 1)
    errors = np.array(errors)
    assert np.all(errors > 0)                           # consistent mass: each ω is an upper bound
    assert np.abs(errors[-1]).max() < 6e-5
    rate = np.log2(errors[1][:2] / errors[2][:2])       # ω's error ~ h⁴ (cubic Hermite elements)
    assert np.all((rate > 3.8) & (rate < 4.3)), rate
    fine = beta_l(omega(beam_file(40, "  A: clamped"))[:3])
    np.testing.assert_allclose(fine, CANTILEVER, rtol=1e-6)   # 40 elements: βL high by 5e-7 at most


def test_a_simply_supported_beam_has_n2_pi2_sqrt_ei_over_rho_a_over_l2():
    w = omega(beam_file(40, "  A: [x, y]\n  B: [y]"))[:3]
    exact = np.arange(1, 4) ** 2 * math.pi**2 * math.sqrt(E * IZ / (RHO * AREA)) / LENGTH**2
    assert np.all(w >= exact)
    np.testing.assert_allclose(w, exact, rtol=5e-6)      # 40 elements: the third high by 2.1e-6


def test_a_clamped_clamped_beam_has_its_first_root_4_730041():
    w = omega(beam_file(40, "  A: clamped\n  B: clamped"))[0]
    assert beta_l(np.array([w]))[0] == pytest.approx(CLAMPED_CLAMPED, rel=1e-7)   # 40 elements: 6.8e-8


def test_a_cantilever_with_a_tip_mass_inertia_and_spring_is_the_continuous_beams(examples):
    tip = ("bodies:\n  tip: {mass: 2.5, inertia: 0.001, at: B}\n"
           "springs:\n  k1: {between: [ground, B], k: 5000, direction: y}")
    exact = continuous_modes(EulerBernoulliBeam(E=E, I=IZ, rho=RHO, A=AREA, L=LENGTH), "clamped",
                             End("free", mass=2.5, rotary_inertia=0.001, spring=5000.0), count=3).omega_n
    np.testing.assert_allclose(omega(beam_file(40, "  A: clamped", tip))[:3], exact, rtol=1e-6)  # 6.6e-7
    # the example file (10 elements) is as docs/structures.md says: high by 3.9e-7, 1.7e-5, 1.7e-4
    example = vibcli.load(str(examples / "cantilever_tip_mass.yaml"))
    w = np.sort(vibcli.modes(example).omega_n)
    np.testing.assert_allclose(w[:3] / exact - 1, [3.9e-7, 1.7e-5, 1.7e-4], rtol=0.03)
    np.testing.assert_allclose(exact, [41.98042, 170.5631, 517.4997], rtol=1e-6)


def test_the_fixed_free_bar_is_2n_minus_1_pi_over_2_with_the_linear_elements_error():
    """(2n − 1)π/2·√(E/ρ)/L, each high by (kh)²/24 + O(h⁴) (consistent mass of linear elements)."""
    n = 40
    w = omega(beam_file(n, "  A: clamped\n  B: [y]", member="bars"))
    assert len(w) == n                                 # the interior nodes move along the bar only
    for mode in (1, 2, 3):
        k = (2 * mode - 1) * math.pi / 2 / LENGTH
        error = w[mode - 1] / (k * math.sqrt(E / RHO)) - 1
        assert error == pytest.approx((k * LENGTH / n) ** 2 / 24, rel=0.01)


def test_a_shaft_carrying_a_disc_is_the_continuous_shafts():
    d, disc = 0.02, 0.004
    text = beam_file(200, "  A: clamped", f"bodies:\n  disc: {{mass: 3, inertia: {disc}, at: B}}",
                     section=f"{{shape: circle, d: {d}}}", member="shafts")
    polar = math.pi * d**4 / 32
    shaft = TorsionShaft(G=E / (2 * (1 + NU)), rho=RHO, J=polar, L=LENGTH)
    exact = continuous_modes(shaft, "fixed", End("free", rotary_inertia=disc), count=3).omega_n
    w = omega(text)[:3]
    assert np.all(w >= exact)
    np.testing.assert_allclose(w, exact, rtol=5e-5)    # 200 linear elements: the third high by 4.1e-5
    # the first: a disc on a light shaft is nearly √(GJ/L / J_disc), less the shaft's inertia
    assert w[0] < math.sqrt(shaft.G * polar / LENGTH / disc)


def test_a_timoshenko_beam_converges_to_the_exact_simply_supported_timoshenko_frequencies():
    """Friedman and Kosmatka's element: its Φ = 12EI/(κGAh²) grows as the mesh is refined and its
    shape functions tend to linear ones, so ω's error falls as h² here (not as h⁴: measured 6.3e-6,
    9.0e-5, 4.0e-4 at 40 elements, a quarter of that at 80)."""
    depth, length = 0.1, 1.0                            # L/h = 10: shear and rotary inertia matter
    exact = timoshenko_simply_supported(TimoshenkoBeam(
        E=E, G=E / (2 * (1 + NU)), I=B * depth**3 / 12, A=B * depth, rho=RHO,
        kappa=sections.cowper("rectangle", NU), L=length), count=3)
    assert list(exact.spectrum) == [1, 1, 1]
    errors = []
    for n in (40, 80):
        text = beam_file(n, "  A: [x, y]\n  B: [x, y]", section=f"{{shape: rectangle, b: {B}, h: {depth}}}",
                         length=length, more=", theory: timoshenko")
        w = omega(text)[:3]
        errors.append(w / exact.omega_n - 1)
    errors = np.array(errors)
    assert np.all(errors > 0) and np.abs(errors[-1]).max() < 1.2e-4
    rate = np.log2(errors[0] / errors[1])
    assert np.all((rate > 1.9) & (rate < 2.1)), rate
    euler = np.arange(1, 4) ** 2 * math.pi**2 * math.sqrt(E * depth**2 / 12 / RHO) / length**2
    assert np.all(w < 0.99 * euler)                     # shear and rotary inertia lower every mode


PORTAL = """materials:
  steel: {{E: 200 GPa, density: 7850 kg/m^3}}
sections:
  s: {{shape: rectangle, b: 50 mm, h: 30 mm}}
nodes:
  A: [{a[0]!r}, {a[1]!r}]
  B: [{b[0]!r}, {b[1]!r}]
  C: [{c[0]!r}, {c[1]!r}]
  D: [{d[0]!r}, {d[1]!r}]
beams:
  left: {{from: A, to: B, material: steel, section: s, elements: 4}}
  top: {{from: B, to: C, material: steel, section: s, elements: 6}}
  right: {{from: D, to: C, material: steel, section: s, elements: 4}}
bodies:
  roof: {{mass: 20, at: B}}
supports:
  A: clamped
  D: clamped
"""


def portal(angle: float) -> str:
    c, s = math.cos(angle), math.sin(angle)
    points = {k: (c * x - s * y, s * x + c * y) for k, (x, y) in
              {"a": (0.0, 0.0), "b": (0.0, 3.0), "c": (4.0, 3.0), "d": (4.0, 0.0)}.items()}
    return PORTAL.format(**points)


def test_the_same_portal_frame_turned_in_its_plane_has_the_same_frequencies():
    upright = omega(portal(0.0))
    for angle in (0.7, 2.5):
        np.testing.assert_allclose(omega(portal(angle)), upright, rtol=1e-9)
    assert upright[0] > 0                               # clamped at both feet: no rigid mode


def test_three_masses_on_a_simply_supported_beam_are_the_flexibility_matrixs():
    """A light beam: ω² are the eigenvalues of (A·M)⁻¹, a_ij = b x (L² − b² − x²)/(6EIL) for x ≤ a
    (the deflection at x of a unit load at a, b = L − a)."""
    masses, at = np.array([10.0, 20.0, 15.0]), np.array([0.25, 0.5, 0.75]) * LENGTH
    text = (f"materials:\n  steel: {{E: {E}, density: 1e-3}}\nsections:\n  s: {FLAT}\nnodes:\n  A: [0, 0]\n"
            + "".join(f"  P{i}: [{float(x)!r}, 0]\n" for i, x in enumerate(at, 1))
            + f"  B: [{LENGTH}, 0]\nbeams:\n"
            + "".join(f"  b{i}: {{from: {p}, to: {q}, material: steel, section: s, elements: 2}}\n"
                      for i, (p, q) in enumerate(zip(["A", "P1", "P2", "P3"], ["P1", "P2", "P3", "B"]), 1))
            + "supports:\n  A: [x, y]\n  B: [y]\nbodies:\n"
            + "".join(f"  m{i}: {{mass: {m}, at: P{i}}}\n" for i, m in enumerate(masses, 1)))
    flexibility = np.empty((3, 3))
    for i, x in enumerate(at):
        for j, a in enumerate(at):
            lo, hi = min(x, a), max(x, a)
            b = LENGTH - hi
            flexibility[i, j] = b * lo * (LENGTH**2 - b**2 - lo**2) / (6 * E * IZ * LENGTH)
    exact = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.inv(flexibility @ np.diag(masses))).real))
    np.testing.assert_allclose(omega(text, count=3), exact, rtol=1e-6)


def test_a_beam_in_space_bends_about_both_section_axes_and_its_orientation_turns_the_section():
    def space(orientation: str = "") -> str:
        return (f"materials:\n  steel: {{E: {E}, density: {RHO}, poisson: {NU}}}\nsections:\n  s: {{shape: "
                f"rectangle, b: {B}, h: {H}}}\nnodes:\n  A: [0, 0, 0]\n  B: [{LENGTH}, 0, 0]\nbeams:\n  arm: "
                f"{{from: A, to: B, material: steel, section: s, elements: 24{orientation}}}\nsupports:\n"
                "  A: clamped\n")

    iy = H * B**3 / 12
    for orientation, weak in (("", "y"), (", orientation: z", "z")):
        s = vibcli.loads(space(orientation))
        result = vibcli.modes(s, count=6)
        order = np.argsort(result.omega_n)
        w, shapes = result.omega_n[order], result.mode_shapes[:, order]
        first = shapes[:, 0]
        moving = s.dofs[int(np.argmax(np.abs(first)))]
        assert moving.endswith(f".{weak}") or moving.endswith(".r" + ("z" if weak == "y" else "y")), moving
        weak_axis = CANTILEVER[0] ** 2 * math.sqrt(E * IZ / (RHO * AREA)) / LENGTH**2
        strong_axis = CANTILEVER[0] ** 2 * math.sqrt(E * iy / (RHO * AREA)) / LENGTH**2
        assert w[0] == pytest.approx(weak_axis, rel=1e-6)
        assert np.min(np.abs(w / strong_axis - 1)) < 1e-6


def test_a_large_mesh_takes_the_sparse_path_and_keeps_the_exact_frequencies():
    s = vibcli.loads(beam_file(250, "  A: clamped"))      # 750 DOF > structure.DENSE_MAX
    assert type(s.stiffness).__name__ == "Sparse"
    result = vibcli.modes(s, count=3)
    assert result.method == "sparse"
    np.testing.assert_allclose(beta_l(result.omega_n), CANTILEVER, rtol=1e-6)


def _space_cantilever(direction: tuple[float, float, float], orientation: str = "") -> str:
    """A flat-bar cantilever in space along ``direction`` (its length LENGTH), 12 elements."""
    d = np.asarray(direction, float)
    end = [float(c) for c in LENGTH * d / np.linalg.norm(d)]
    return (f"materials:\n  steel: {{E: {E}, density: {RHO}, poisson: {NU}}}\nsections:\n  s: {FLAT}\n"
            f"nodes:\n  A: [0, 0, 0]\n  B: [{end[0]!r}, {end[1]!r}, {end[2]!r}]\nbeams:\n"
            f"  arm: {{from: A, to: B, material: steel, section: s, elements: 12{orientation}}}\n"
            "supports:\n  A: clamped\n")


def test_a_beam_in_space_turned_anywhere_has_the_same_frequencies():
    """Along x, and along a skew axis with its section turned alike (the local y axis the image of
    global y under the same rotation): the element's matrices turned to global axes and back give
    the same 12 lowest frequencies — bending both ways, torsion and the axial mode."""
    along_x = omega(_space_cantilever((1.0, 0.0, 0.0)), count=12)
    axis = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
    helper = np.array([0.0, 0.0, 1.0])
    second = np.cross(helper, axis)
    second = [float(c) for c in second / np.linalg.norm(second)]  # any local y ⟂ the axis
    text = _space_cantilever(tuple(axis), f", orientation: [{second[0]!r}, {second[1]!r}, {second[2]!r}]")
    np.testing.assert_allclose(omega(text, count=12), along_x, rtol=1e-9)
    np.testing.assert_allclose(beta_l(along_x[:1]), CANTILEVER[:1], rtol=1e-6)


def _tube_portal(points: dict[str, tuple[float, ...]]) -> str:
    nodes = "".join(f"  {k}: [{', '.join(repr(float(c)) for c in p)}]\n" for k, p in points.items())
    return (f"materials:\n  steel: {{E: {E}, density: {RHO}, poisson: {NU}}}\n"
            "sections:\n  s: {shape: tube, d: 0.1, t: 0.005}\n"
            f"nodes:\n{nodes}beams:\n"
            "  left: {from: a, to: b, material: steel, section: s, elements: 4}\n"
            "  top: {from: b, to: c, material: steel, section: s, elements: 6}\n"
            "  right: {from: d, to: c, material: steel, section: s, elements: 4}\n"
            "bodies:\n  roof: {mass: 20, at: b}\nsupports:\n  a: clamped\n  d: clamped\n")


def test_a_portal_frame_in_space_has_the_planar_frames_frequencies_in_any_orientation():
    """A tube portal frame (columns along y, beam along x) modelled in space has, among its
    frequencies, every in-plane one of the planar model (whose elements turn by the planar
    rotation, a separate code path); turned by a rotation in space, the same set."""
    plane = {"a": (0.0, 0.0), "b": (0.0, 3.0), "c": (4.0, 3.0), "d": (4.0, 0.0)}
    planar = omega(_tube_portal(plane), count=6)
    space = omega(_tube_portal({k: (*p, 0.0) for k, p in plane.items()}), count=16)
    for w in planar:
        assert np.min(np.abs(space / w - 1)) < 1e-9, w
    c, s_ = math.cos(0.6), math.sin(0.6)
    turn = np.array([[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]]) @ np.array(
        [[1.0, 0.0, 0.0], [0.0, math.cos(1.1), -math.sin(1.1)], [0.0, math.sin(1.1), math.cos(1.1)]])
    turned = omega(_tube_portal({k: tuple(turn @ np.array([*p, 0.0])) for k, p in plane.items()}), count=16)
    np.testing.assert_allclose(turned, space, rtol=1e-9)


def test_a_frame_in_space_on_the_sparse_path_has_the_dense_eigenvalues_of_its_matrices():
    """A 3 × 3 grid of columns, two storeys, beams both ways, 4 elements a member (864 DOF, sparse):
    the lowest 10 from shift-invert Lanczos against LAPACK's dense eigenvalues of the same K and M."""
    import scipy.linalg

    lines = ["materials: {steel: {E: 210e9, density: 7850, poisson: 0.3}}",
             "sections: {col: {shape: tube, d: 0.3, t: 0.01}, beam: {shape: rectangle, b: 0.2, h: 0.4}}",
             "nodes:"]
    grid = [(i, j) for i in range(3) for j in range(3)]
    lines += [f"  n{i}{j}{k}: [{5.0 * i}, {5.0 * j}, {3.5 * k}]" for k in range(3) for i, j in grid]
    lines.append("beams:")
    member = "  {}: {{from: {}, to: {}, material: steel, section: {}, elements: 4}}"
    lines += [member.format(f"c{i}{j}{k}", f"n{i}{j}{k}", f"n{i}{j}{k + 1}", "col") for k in range(2)
              for i, j in grid]
    lines += [member.format(f"x{i}{j}{k}", f"n{i}{j}{k}", f"n{i + 1}{j}{k}", "beam") for k in (1, 2)
              for i, j in grid if i < 2]
    lines += [member.format(f"y{i}{j}{k}", f"n{i}{j}{k}", f"n{i}{j + 1}{k}", "beam") for k in (1, 2)
              for i, j in grid if j < 2]
    lines += ["supports:", *(f"  n{i}{j}0: clamped" for i, j in grid)]
    s = vibcli.loads("\n".join(lines) + "\n")
    assert s.n == 864 and type(s.stiffness).__name__ == "Sparse"
    result = vibcli.modes(s, count=10)
    assert result.method == "sparse"
    K, M = s.stiffness.dense(), s.mass.dense()
    dense = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True, subset_by_index=[0, 9]))
    np.testing.assert_allclose(np.sort(result.omega_n), dense, rtol=1e-9)
    # the printed estimate of ω²'s error bounds the error against a tighter dense reference: the
    # Rayleigh quotients of LAPACK's eigenvectors in long double (its eigenvalues themselves are
    # 2.4e-10 from them here: eps·‖K‖/ω²; vib's are within 2e-16, its estimate 2e-15 to 6e-15)
    if np.finfo(np.longdouble).eps < np.finfo(float).eps:
        _, vectors = scipy.linalg.eigh(K, M, subset_by_index=[0, 9])
        wide = vectors.astype(np.longdouble)
        quotients = (np.einsum("ij,ij->j", wide, K.astype(np.longdouble) @ wide)
                     / np.einsum("ij,ij->j", wide, M.astype(np.longdouble) @ wide)).astype(float)
        seen = np.abs(np.sort(result.omega_n) ** 2 / quotients - 1)
        assert np.all(seen <= result.accuracy), (seen, result.accuracy)


def test_a_fine_mesh_is_of_equal_elements_not_of_its_nodes_rounded_distances():
    """2000 elements on the cantilever (6000 DOF): each element is the member's length over 2000,
    not the distance between its nodes' rounded coordinates (which differ by some 1e-13 relative;
    ω₁ was 5.1e-4 from the exact beam's then). With the Rayleigh quotients and residuals in long
    double (x86-64), ω₁² is within 1e-6 of the exact (2e-8 measured; 3.4e-5 in double), and the
    printed accuracy estimate bounds that error without a warning: 5.9e-7 (its residual in the
    K⁻¹-norm and the Rayleigh quotient's rounding as it adds at random; 1e-3 from Kato–Temple's
    M⁻¹-norm bound, which warned, and 2e-1 from double residuals)."""
    result = vibcli.modes(vibcli.loads(beam_file(2000, "  A: clamped")), count=3)
    exact = (CANTILEVER[0] / LENGTH) ** 2 * math.sqrt(E * IZ / (RHO * AREA))
    error = abs((result.omega_n[0] / exact) ** 2 - 1)
    assert error <= result.accuracy[0]
    if np.finfo(np.longdouble).eps < np.finfo(float).eps:
        assert error < 1e-6 and result.accuracy[0] < 1e-6 and not result.warnings
    else:  # long double is double here
        assert error < 1e-4
