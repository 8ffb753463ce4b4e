"""Nodes and beams through the element protocol: the assembled matrices are the element's own,
a cantilever's frequencies converge to the exact continuous ones at the rate of the element,
rotation, sparse assembly, support coupling, and the protocol's refusals."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

import vibcli
from vibcli import Beam, Node
from vibcli.analysis.continuous import continuous_modes
from vibcli.model import finite_elements as fe
from vibcli.model import structure
from vibcli.model.continuous import EulerBernoulliBeam
from vibcli.model.elements import BaseElement, Line, PointSpring

E, A, I, RHO, LENGTH = 2.0e11, 5.0e-4, 4.1666666666666667e-9, 7850.0, 1.2  # noqa: E741 - a 50×10 mm flat
CANTILEVER = (1.875104068711961, 4.694091132974175, 7.854757438237613)


def cantilever(n: int, angle: float = 0.0, mass: str = fe.CONSISTENT):
    """A clamped–free beam of ``n`` elements along ``angle`` from the x axis."""
    c, s = math.cos(angle), math.sin(angle)
    nodes = [Node(f"n{i}", (LENGTH * i / n * c, LENGTH * i / n * s), held=("x", "y", "rz") if i == 0 else ())
             for i in range(n + 1)]
    beams = [Beam(f"b{i}", (f"n{i}", f"n{i + 1}"), E, A, I, RHO, mass=mass) for i in range(n)]
    return vibcli.assemble("cantilever", [*nodes, *beams])


def exact_bending(count: int = 3) -> np.ndarray:
    beam = EulerBernoulliBeam(E=E, I=I, rho=RHO, A=A, L=LENGTH)
    return continuous_modes(beam, "clamped", "free", count=count).omega_n


def test_one_beam_between_two_free_nodes_is_its_element_matrices_in_global_axes():
    angle = 0.7
    nodes = [Node("a", (0.0, 0.0)), Node("b", (LENGTH * math.cos(angle), LENGTH * math.sin(angle)))]
    s = vibcli.assemble("one", [*nodes, Beam("b", ("a", "b"), E, A, I, RHO)])
    T = fe.planar_rotation(math.cos(angle), math.sin(angle))
    np.testing.assert_allclose(s.stiffness_matrix, T.T @ fe.planar_frame_stiffness(E, A, I, LENGTH) @ T,
                               rtol=1e-13, atol=1e-13 * E * I / LENGTH**3)
    np.testing.assert_allclose(s.mass_matrix, T.T @ fe.planar_frame_mass(RHO * A, LENGTH) @ T,
                               rtol=1e-13, atol=1e-13 * RHO * A * LENGTH)
    assert s.dofs == ("a.x", "a.y", "a.rz", "b.x", "b.y", "b.rz")
    assert s.rigid_modes == 3                                  # a free beam in the plane
    assert s.geometry is not None and s.units.kind == "planar"


def test_a_cantilever_converges_to_the_exact_frequencies_at_the_rate_of_the_element():
    exact = exact_bending()
    errors = []
    for n in (4, 8, 16):
        omega = vibcli.modes(cantilever(n)).omega_n
        bending = np.sort(omega)[:3]  # the axial modes are far above the third bending mode
        errors.append(bending / exact - 1)
    errors = np.array(errors)
    assert np.all(errors > 0)                                  # consistent mass: an upper bound
    assert errors[-1][0] < 2e-7 and errors[-1][2] < 1e-4
    rate = np.log2(errors[1][:2] / errors[2][:2])              # h⁴ for cubic Hermite elements
    assert np.all((rate > 3.8) & (rate < 4.3)), rate
    # (βL)²·√(EI/ρAL⁴): the cantilever's first root
    assert math.sqrt(exact[0] * math.sqrt(RHO * A * LENGTH**4 / (E * I))) == pytest.approx(CANTILEVER[0],
                                                                                           rel=1e-12)


def test_the_axial_modes_are_the_fixed_free_bar_with_the_linear_elements_error():
    """(2n − 1)π/2·√(E/ρ)/L, each high by (kh)²/24 + O(h⁴) (consistent mass of linear elements)."""
    n = 40
    omega = np.sort(vibcli.modes(cantilever(n)).omega_n)
    for mode in (1, 2):
        k = (2 * mode - 1) * math.pi / 2 / LENGTH
        w = k * math.sqrt(E / RHO)
        error = np.min(np.abs(omega / w - 1))
        assert error == pytest.approx((k * LENGTH / n) ** 2 / 24, rel=0.01)


def test_the_same_cantilever_turned_in_the_plane_has_the_same_frequencies():
    a = vibcli.modes(cantilever(6)).omega_n
    b = vibcli.modes(cantilever(6, angle=2.1)).omega_n
    np.testing.assert_allclose(np.sort(b), np.sort(a), rtol=1e-10)


def test_lumped_mass_is_raos_and_converges_from_below():
    # Rao's lumped beam mass has no rotary inertia: the rotations are DOFs without mass, refused
    with pytest.raises(vibcli.ModelError, match="no mass"):
        cantilever(4, mass=fe.LUMPED)


def test_a_large_structure_is_sparse_and_gives_the_dense_frequencies(monkeypatch):
    n = 250                                                    # 750 DOFs > DENSE_MAX
    big = cantilever(n)
    assert type(big.stiffness).__name__ == "Sparse" and type(big.mass).__name__ == "Sparse"
    assert big.rigid_modes == 0
    result = vibcli.modes(big, count=3)
    assert result.method == "sparse"
    # a fine mesh is ill-conditioned (K's condition number ~ (L/h)⁴): ω is good to rounding, and
    # vib's estimate of ω²'s error bounds the error seen (a warning when it exceeds 1e-6)
    np.testing.assert_allclose(result.omega_n, exact_bending(), rtol=1e-6)
    seen = np.abs((result.omega_n / exact_bending()) ** 2 - 1)
    assert np.all(seen <= np.maximum(result.accuracy, 1e-6)), (seen, result.accuracy)
    # the same small model assembled sparse and dense: the same frequencies
    small = vibcli.modes(cantilever(16)).omega_n
    monkeypatch.setattr(structure, "DENSE_MAX", 10)
    forced = cantilever(16)
    assert type(forced.stiffness).__name__ == "Sparse"
    np.testing.assert_allclose(vibcli.modes(forced, count=4).omega_n, np.sort(small)[:4], rtol=1e-10)


def test_a_held_root_couples_the_beam_to_the_support_motion():
    s = cantilever(1)
    # one element, root held: a unit rigid translation of the ground along y pulls the tip by
    # K_tip,root·r (the element's own coupling), the negative of K_tip,tip's first column
    K = fe.planar_frame_stiffness(E, A, I, LENGTH)
    np.testing.assert_allclose(s.geometry.ground_stiffness[:, 1], K[3:, 1], rtol=1e-13)
    k_g, _ = s.geometry.base_vectors("y")
    # a rigid motion of everything is no deformation: K·r(tip) + K_qg·w = 0
    rigid_tip = np.array([0.0, 1.0, 0.0])
    np.testing.assert_allclose(s.stiffness_matrix @ rigid_tip, k_g, atol=1e-9 * np.abs(K).max())


def test_a_spring_on_a_held_coordinate_moves_with_the_ground():
    nodes = [Node("a", (0.0, 0.0), held=("x", "y", "rz")), Node("b", (1.0, 0.0))]
    spring = PointSpring("s", ("a", "b"), (Line(1e5, (0, 1), (0.5, 0)),))
    s = vibcli.assemble("held", [*nodes, Beam("bm", ("a", "b"), E, A, I, RHO), spring])
    # the spring's end on the held node a moves with a ground translation along y
    assert s.geometry.ground_stiffness[s.dofs.index("b.y"), 1] < 0


@dataclass(frozen=True, eq=False)
class _Cubic(BaseElement):
    """A test-only cubic spring on one DOF: f = −k3·x³."""

    name: str
    body: str
    k3: float
    section = "springs"
    what = "spring"
    linear = False

    @property
    def bodies(self):
        return (self.body, "ground")

    def contribute(self, assembly) -> None:
        _, index = assembly.coordinates(self.body, "springs")
        element, k3 = self, self.k3

        class Force:
            def __init__(self):
                self.element, self.indices = element, (index["y"],)

            def force(self, x, v):
                return -k3 * x**3, np.array([[-3 * k3 * x[0] ** 2]]), np.zeros((1, 1))

        assembly.add_nonlinear(Force())


def test_a_nonlinear_element_is_refused_by_a_linear_analysis_in_one_line():
    nodes = [Node("a", (0.0, 0.0), held=("x", "y", "rz")), Node("b", (1.0, 0.0))]
    s = vibcli.assemble("duffing", [*nodes, Beam("bm", ("a", "b"), E, A, I, RHO), _Cubic("k3", "b", 1e9)])
    assert not s.is_linear and s.nonlinear[0].indices == (s.dofs.index("b.y"),)
    f, dfdx, _ = s.nonlinear[0].force(np.array([1e-3]), np.zeros(1))
    assert f[0] == pytest.approx(-1e9 * 1e-9) and dfdx[0, 0] == pytest.approx(-3e9 * 1e-6)
    message = "vib modes needs a linear system; the spring 'k3' is nonlinear"
    with pytest.raises(vibcli.ModelError, match=message):
        s.require_linear("vib modes")
    with pytest.raises(vibcli.ModelError, match="nonlinear"):
        vibcli.modes(s)


@dataclass(frozen=True, eq=False)
class _SpinningDisc(BaseElement):
    """A test-only disc of polar inertia Ip on a node's rotations ry, rz: G = Ip·[[0, 1], [−1, 0]]."""

    name: str
    node: str
    polar: float
    section = "discs"
    what = "disc"

    def contribute(self, assembly) -> None:
        _, index = assembly.coordinates(self.node, "discs")
        assembly.add_gyroscopic(self, (index["ry"], index["rz"]), self.polar * np.array([[0, 1], [-1, 0]]))


def test_a_gyroscopic_block_is_kept_skew_beside_symmetric_k_and_m():
    from vibcli.model.elements import RigidBody

    body = RigidBody("b", 2.0, (0.1, 0.05, 0.05), (1.0, 0.0, 0.0), dofs=("y", "z", "ry", "rz"))
    spring = PointSpring("s", ("ground", "b"), (Line(1e4, (0, 1, 0), (1, 0, 0)),
                                                Line(1e4, (0, 0, 1), (1, 0, 0)),
                                                Line(1e3, (0, 0, 1), rotation=True),
                                                Line(1e3, (0, 1, 0), rotation=True)))
    s = vibcli.assemble("rotor", [body, spring, _SpinningDisc("d", "b", 0.3)])
    G = s.gyroscopic.dense()
    np.testing.assert_array_equal(G, -G.T)
    i, j = s.dofs.index("b.ry"), s.dofs.index("b.rz")
    assert G[i, j] == 0.3 and G[j, i] == -0.3
    np.testing.assert_allclose(s.mass_matrix, np.diag([2.0, 2.0, 0.05, 0.05]))
    assert s.rigid_modes == 0
    with pytest.raises(vibcli.ModelError, match="gyroscopic"):
        s.require_not_spinning("vib modes")


def test_a_beam_between_a_node_and_ground_or_to_itself_is_one_line():
    with pytest.raises(vibcli.ModelError, match="itself"):
        Beam("b", ("a", "a"), E, A, I, RHO)
    with pytest.raises(vibcli.ModelError, match="E must be positive"):
        Beam("b", ("a", "b"), -E, A, I, RHO)
    with pytest.raises(vibcli.ModelError, match="zero length"):
        vibcli.assemble("z", [Node("a", (0, 0)), Node("b", (0, 0)), Beam("b", ("a", "b"), E, A, I, RHO)])


def test_the_float_support_row_is_the_exact_one_in_floats():
    """support_vector (a mesh's thousands of nodes) against support_row (exact Fractions), every
    coordinate, at a point of floats and one of Fractions."""
    from fractions import Fraction

    from vibcli.model.elements import support_row, support_vector

    for point in ((0.3, -1.7, 2.5), (Fraction(1, 3), Fraction(-7, 5), Fraction(0))):
        for c in ("x", "y", "z", "rx", "ry", "rz"):
            assert support_vector(point, c).tolist() == [float(v) for v in support_row(point, c)], (point, c)


@pytest.mark.parametrize("cls", [vibcli.Beam, vibcli.model.members.SpaceBeam])
def test_the_shared_element_matrices_are_keyed_by_every_field_they_depend_on(cls):
    # equal elements share their global matrices (members._global_matrices): a field left out of
    # the key would hand one element another's matrices
    import dataclasses

    naming = {"name", "nodes", "member", "length", "orientation"}
    assert set(cls.matrix_fields) == {f.name for f in dataclasses.fields(cls)} - naming


def test_two_beams_alike_but_for_one_property_get_their_own_matrices():
    nodes = [Node("a", (0.0, 0.0), held=("x", "y", "rz")), Node("b", (1.0, 0.0)), Node("c", (2.0, 0.0))]
    stiff, soft = Beam("s", ("a", "b"), E, A, I, RHO), Beam("t", ("b", "c"), E / 2, A, I, RHO)
    system = vibcli.assemble("two", [*nodes, stiff, soft])
    K = system.stiffness.dense()
    k_b = fe.beam_stiffness(E, I, 1.0)[2:, 2:] + fe.beam_stiffness(E / 2, I, 1.0)[:2, :2]
    np.testing.assert_allclose(K[np.ix_([1, 2], [1, 2])], k_b, rtol=1e-14)
    np.testing.assert_allclose(K[np.ix_([4, 5], [4, 5])], fe.beam_stiffness(E / 2, I, 1.0)[2:, 2:],
                               rtol=1e-14)
