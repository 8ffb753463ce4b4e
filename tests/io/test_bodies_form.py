"""The ``bodies`` form of the file: what each key means, checked on the assembled matrices against
values derived here by hand."""

from __future__ import annotations

import math
from fractions import Fraction as F

import numpy as np
import pytest

import vibcli


def test_the_seed_car_reads_as_the_hand_derived_system():
    s = vibcli.loads("""
name: Car bounce and pitch (Rao)
bodies:
  car: {mass: 1000, inertia: 810, position: [0, 0], dofs: [y, rz]}
springs:
  front: {between: [ground, car], k: 18000, at: [1.0, 0], direction: y}
  rear:  {between: [ground, car], k: 22000, at: [-1.5, 0], direction: y}
""")
    assert s.dofs == ("car.y", "car.rz") and s.units.kind == "planar"
    np.testing.assert_array_equal(s.stiffness_matrix, [[40000, -15000], [-15000, 67500]])
    assert s.exact_stiffness_ratio is not None  # every input an exact decimal: an exact polynomial


def test_default_coordinates_follow_the_space_of_the_file():
    planar = vibcli.loads("bodies: {p: {mass: 1}, b: {mass: 2, inertia: 3}}\n"
                          "springs: {s: {between: [p, b], k: [1, 2], at: [0, 0]},"
                          " t: {between: [ground, p], k: [1, 1], at: [0, 0]}}\n")
    assert planar.dofs == ("p.x", "p.y", "b.x", "b.y", "b.rz")
    space = vibcli.loads("""
bodies: {p: {mass: 1, position: [0, 0, 1]}, b: {mass: 2, inertia: [1, 2, 3]}}
springs:
  s: {between: [p, b], k: [1, 2, 3], at: [0, 0, 0]}
  t: {between: [ground, p], k: [1, 1, 1], at: [0, 0, 0]}
""")
    assert space.dofs == ("p.x", "p.y", "p.z", "b.x", "b.y", "b.z", "b.rx", "b.ry", "b.rz")
    assert space.units.kind == "spatial"


@pytest.mark.parametrize("angle, n", [(0, (1, 0)), (90, (0, 1)), (180, (-1, 0)), (-90, (0, -1)),
                                      (450, (0, 1))])
def test_angles_on_the_axes_are_exact(angle, n):
    s = vibcli.loads(f"""
bodies: {{m: {{mass: 2}}}}
springs:
  s: {{between: [ground, m], k: 3, at: [0, 0], angle_deg: {angle}}}
  t: {{between: [ground, m], k: 5, at: [0, 0], angle_deg: {angle + 90}}}
""")
    K = 3 * np.outer(n, n) + 5 * np.outer((-n[1], n[0]), (-n[1], n[0]))
    np.testing.assert_array_equal(s.stiffness_matrix, K)
    assert s.exact_stiffness_ratio is not None


def test_angle_deg_is_measured_from_x_towards_y():
    s = vibcli.loads("""
bodies: {m: {mass: 2}}
springs:
  s: {between: [ground, m], k: 4, at: [0, 0], angle_deg: 30}
  t: {between: [ground, m], k: 1, at: [0, 0], angle_deg: 120}
""")
    n, t = np.array([math.cos(math.pi / 6), 0.5]), np.array([-0.5, math.cos(math.pi / 6)])
    np.testing.assert_allclose(s.stiffness_matrix, 4 * np.outer(n, n) + np.outer(t, t), rtol=1e-15,
                               atol=1e-15)


def test_from_and_to_give_the_line_of_action_and_its_points():
    # a spring from ground at (0, 0) to the body's point (3, 4): n = (0.6, 0.8), exactly
    s = vibcli.loads("bodies: {b: {mass: 1, inertia: 2, position: [3, 0]}}\n"
                     "springs: {s: {between: [ground, b], k: 25, from: [0, 0], to: [3, 4]},"
                     " t: {between: [ground, b], k: [1, 1], at: [3, 0]}}\n")
    n = np.array([0.6, 0.8])
    g = np.array([n[0], n[1], (0.0 * n[1] - 4.0 * n[0])])  # (n, (r − p) × n), r − p = (0, 4)
    K = 25 * np.outer(g, g) + np.diag([1.0, 1.0, 0.0])
    np.testing.assert_allclose(s.stiffness_matrix, K, rtol=1e-15)
    assert s.exact_stiffness_ratio is not None  # (3, 4) has length 5: the direction is rational
    (c,) = [c for c in s.geometry.contributions if c.element == "s"]
    np.testing.assert_allclose(c.g, g, rtol=1e-15)
    assert c.points == ((0.0, 0.0, 0.0), (3.0, 4.0, 0.0)) and c.rate == 25.0


def test_direction_vector_is_normalized():
    s = vibcli.loads("bodies: {m: {mass: 1}}\nsprings: {s: {between: [ground, m], k: 10, at: [0, 0], "
                     "direction: [1, 1]}, t: {between: [ground, m], k: 1, at: [0, 0], direction: [1, -1]}}\n")
    np.testing.assert_allclose(s.stiffness_matrix, [[5.5, 4.5], [4.5, 5.5]], rtol=1e-15)


def test_rotational_springs_take_an_axis_or_three_rates():
    s = vibcli.loads("""
bodies: {b: {mass: 1, inertia: [1, 2, 3], dofs: [rx, ry, rz]}}
springs:
  r: {between: [ground, b], kr: 7, axis: y}
  q: {between: [ground, b], kr: [1, 2, 3]}
""")
    np.testing.assert_array_equal(s.stiffness_matrix, np.diag([1.0, 9.0, 3.0]))
    planar = vibcli.loads("bodies: {b: {mass: 1, inertia: 2}}\nsprings: {r: {between: [ground, b], kr: 7},"
                          " t: {between: [ground, b], k: [1, 1], at: [0, 0]}}\n")
    np.testing.assert_array_equal(planar.stiffness_matrix, np.diag([1.0, 1.0, 7.0]))


def test_dampers_at_points_are_read_like_springs():
    s = vibcli.loads("""
bodies: {b: {mass: 1, inertia: 2}}
springs:
  t: {between: [ground, b], k: [1, 1], at: [0, 0]}
  r: {between: [ground, b], kr: 3}
dampers:
  d: {between: [ground, b], c: 0.5, at: [2, 0], direction: y}
""")
    np.testing.assert_allclose(vibcli.damping_matrix(s), 0.5 * np.outer([0, 1, 2], [0, 1, 2]), rtol=1e-15)


def test_full_inertia_tensor_and_symbols():
    s = vibcli.loads("""
reference: {m: 2, k: 10}
bodies:
  b: {mass: 3m, inertia: [[2, 0, 0.5], [0, 3, 0], [0.5, 0, 4]], dofs: [x, rx, rz]}
springs:
  s: {between: [ground, b], k: 2k, at: [0, 1, 0], direction: x}
  r: {between: [ground, b], kr: [1, 1, 1]}
""")
    np.testing.assert_array_equal(s.mass_matrix, [[6, 0, 0], [0, 2, 0.5], [0, 0.5, 4]])
    # the spring along x at (0, 1, 0): δ = x + rz·(−1)·... (r × n) = (0, 1, 0) × (1, 0, 0) = (0, 0, −1)
    np.testing.assert_array_equal(s.stiffness_matrix, [[20, 0, -20], [0, 1, 0], [-20, 0, 21]])
    assert s.reference.mass == 2 and s.reference.stiffness == 10


def test_a_spring_acting_on_no_dof_is_a_warning_with_file_and_line():
    s = vibcli.loads("""bodies:
  m: {mass: 1, dofs: [y]}
springs:
  a: {between: [ground, m], k: 1, at: [0, 0], direction: y}
  b: {between: [ground, m], k: 1, at: [0, 0], direction: x}
""", "f.yaml")
    assert s.warnings == ("f.yaml:5: springs.b: acts on no DOF: its line moves none of the coordinates of m "
                          "(m.y); it adds nothing to K",)


def test_forces_at_points_and_on_dofs():
    s = vibcli.loads("""
bodies: {car: {mass: 1000, inertia: 810, dofs: [y, rz]}}
springs:
  front: {between: [ground, car], k: 18000, at: [1.0, 0], direction: y}
  rear:  {between: [ground, car], k: 22000, at: [-1.5, 0], direction: y}
forces:
  bump: {on: car, at: [1.0, 0], direction: y, amplitude: 100, frequency_hz: 1}
  torque: {on: car.rz, amplitude: 5, omega_rad_s: 2, phase_deg: 90}
""")
    from vibcli.model.loads import harmonic_terms

    terms = dict((round(w, 12), vec) for vec, w in harmonic_terms(s))
    np.testing.assert_allclose(terms[round(2 * math.pi, 12)], [100, 100])  # F and F·1 m about z
    np.testing.assert_allclose(terms[2.0], [0, 5j], atol=1e-15)


def test_exactness_follows_the_inputs():
    exact = vibcli.loads("bodies: {m: {mass: 1}}\nsprings: {s: {between: [ground, m], k: [1, 2], "
                         "at: [0.1, 0]}}\n")
    assert exact.exact_stiffness_ratio == ((F(1, 2), F(0)), (F(0), F(1)))  # K/k, k the largest rate 2
    angled = vibcli.loads("""
bodies: {m: {mass: 1}}
springs:
  s: {between: [ground, m], k: 1, at: [0, 0], angle_deg: 30}
  t: {between: [ground, m], k: 1, at: [0, 0], angle_deg: 100}
""")
    assert angled.exact_stiffness_ratio is None  # cos 30° is irrational: a float polynomial
    assert vibcli.modes(angled).characteristic_polynomial is not None


def _k_of_lines(n: int, terms) -> np.ndarray:
    """K = Σ k·g gᵀ with g = e_b − e_a over (x, y) of each end (ground: no row), n̂ unit; by hand."""
    K = np.zeros((n, n))
    for k, a, b, direction in terms:
        d = np.array(direction, dtype=float) / np.linalg.norm(direction)
        g = np.zeros(n)
        for end, sign in ((a, -1), (b, 1)):
            if end is not None:
                g[2 * end:2 * end + 2] += sign * d
        K += k * np.outer(g, g)
    return K


def test_a_spring_on_point_masses_needs_no_attachment_point():
    """Point masses without rotations: the point of a spring does not matter, only its direction
    (no 'at', no 'from'/'to'); the frequencies are those of the hand-built K and M."""
    import scipy.linalg

    s = vibcli.loads("""
bodies:
  a: {mass: 2, position: [0, 0], dofs: [x, y]}
  b: {mass: 3, position: [1, 2]}
springs:
  sx: {between: [ground, a], k: 100, direction: x}
  sy: {between: [a, ground], k: 50, direction: y}
  ab: {between: [a, b], k: 80, direction: [1, 1]}
  by: {between: [ground, b], k: 60, angle_deg: 90}
  bxy: {between: [b, ground], k: [40, 30]}
dampers:
  c: {between: [a, b], c: 7, direction: [3, 4]}
""")
    assert s.dofs == ("a.x", "a.y", "b.x", "b.y")
    K = _k_of_lines(4, [(100, None, 0, (1, 0)), (50, 0, None, (0, 1)), (80, 0, 1, (1, 1)),
                        (60, None, 1, (0, 1)), (40, 1, None, (1, 0)), (30, 1, None, (0, 1))])
    M = np.diag([2.0, 2, 3, 3])
    np.testing.assert_allclose(s.stiffness_matrix, K, rtol=1e-14, atol=1e-12)
    np.testing.assert_allclose(s.mass_matrix, M, rtol=0)
    np.testing.assert_allclose(vibcli.damping_matrix(s), _k_of_lines(4, [(7, 0, 1, (3, 4))]), rtol=1e-14,
                               atol=1e-14)
    expected = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True))
    np.testing.assert_allclose(vibcli.modes(s).omega_n, expected, rtol=1e-12)
    # the same springs at explicit points give the same system: the point does not matter
    text = """
bodies:
  a: {mass: 2, position: [0, 0], dofs: [x, y]}
  b: {mass: 3, position: [1, 2]}
springs:
  sx: {between: [ground, a], k: 100, direction: x, at: [5, 7]}
  ab: {between: [a, b], k: 80, direction: [1, 1], from: [-1, 0], to: [9, 9]}
"""
    placed = vibcli.loads(text)
    bare = vibcli.loads(text.replace(", at: [5, 7]", "").replace(", from: [-1, 0], to: [9, 9]", ""))
    np.testing.assert_array_equal(bare.stiffness_matrix, placed.stiffness_matrix)
    [sx, ab] = [c for c in bare.geometry.contributions if c.element in ("sx", "ab")]
    assert sx.points == ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))   # the mass's own position (ground end too)
    assert ab.points == ((0.0, 0.0, 0.0), (1.0, 2.0, 0.0))   # each end at its mass


def test_a_spring_on_a_body_that_rotates_still_needs_its_point():
    with pytest.raises(vibcli.InputError, match=r"sys.yaml:4: springs.s: spring 's' needs 'at' .*'car' "
                                                r"rotates \(rz\)"):
        vibcli.loads("bodies:\n  car: {mass: 1000, inertia: 810, dofs: [y, rz]}\nsprings:\n"
                     "  s: {between: [ground, car], k: 1, direction: y}\n", "sys.yaml")
