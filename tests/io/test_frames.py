"""The structural form of the system file: nodes, materials, sections, members, supports, bodies and
springs at nodes, read into finite elements; the section properties against their closed forms; the
values with units; the refusals, one line each at their key."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vibcli
from vibcli.io import frames
from vibcli.model import finite_elements as fe
from vibcli.model import sections
from vibcli.model.members import Bar, Beam, Node, NodeBody, ShaftMember, SpaceBeam

STEEL = "steel: {E: 200 GPa, density: 7850 kg/m^3, poisson: 0.3}"
FLAT = "flat: {shape: rectangle, b: 50 mm, h: 10 mm}"


def text(nodes: str, members: str, extra: str = "", material: str = STEEL, section: str = FLAT) -> str:
    return (f"materials:\n  {material}\nsections:\n  {section}\nnodes:\n{nodes}\n{members}\n{extra}")


CANTILEVER = text("  A: [0, 0]\n  B: [1.2, 0]",
                  "beams:\n  arm: {from: A, to: B, material: steel, section: flat, elements: 4}",
                  "supports:\n  A: clamped")


def elements(system, kind):
    return [e for e in system.elements if isinstance(e, kind)]


def test_a_cantilever_reads_into_nodes_and_beam_elements_with_the_section_closed_forms():
    s = vibcli.loads(CANTILEVER)
    # A is clamped (no DOF); 3 interior nodes arm.1..arm.3 and B, 3 coordinates each, in mesh order
    assert s.dofs == tuple(f"{n}.{c}" for n in ("arm.1", "arm.2", "arm.3", "B") for c in ("x", "y", "rz"))
    beams = elements(s, Beam)
    assert [b.name for b in beams] == ["arm.1", "arm.2", "arm.3", "arm.4"]
    assert [b.nodes for b in beams] == [("A", "arm.1"), ("arm.1", "arm.2"), ("arm.2", "arm.3"),
                                        ("arm.3", "B")]
    b = beams[0]
    assert b.E == 200e9 and b.rho == 7850.0
    assert b.A == pytest.approx(0.05 * 0.01, rel=1e-15)
    assert b.I == pytest.approx(0.05 * 0.01**3 / 12, rel=1e-15)      # bh³/12: h along local y
    nodes = {n.name: n for n in elements(s, Node)}
    assert nodes["arm.2"].position == pytest.approx((0.6, 0.0, 0.0), abs=1e-15)
    assert nodes["A"].held == ("x", "y", "rz") and nodes["A"].dofs == ()


def test_units_in_every_key_give_the_si_file():
    si = text("  A: [0, 0]\n  B: [1.2, 0]",
              "beams:\n  arm: {from: A, to: B, material: steel, section: flat, elements: 3}",
              "supports:\n  A: clamped\nbodies:\n  tip: {mass: 2.5, inertia: 0.001, at: B}\n"
              "springs:\n  k1: {between: [ground, B], k: 5000, direction: y}",
              material="steel: {E: 2.0e11, density: 7850, poisson: 0.3}",
              section="flat: {shape: rectangle, b: 0.05, h: 0.01}")
    units = text("  A: [0 mm, 0 mm]\n  B: [1200 mm, 0 m]",
                 "beams:\n  arm: {from: A, to: B, material: steel, section: flat, elements: 3}",
                 "supports:\n  A: clamped\nbodies:\n  tip: {mass: 2500 g, inertia: 10 kg*cm^2, at: B}\n"
                 "springs:\n  k1: {between: [ground, B], k: 5 N/mm, direction: y}",
                 material="steel: {E: 200000 MPa, density: 7.85 g/cm^3, poisson: 0.3}",
                 section="flat: {shape: rectangle, b: 5 cm, h: 10 mm}")
    a, b = vibcli.loads(si), vibcli.loads(units)
    np.testing.assert_allclose(b.stiffness_matrix, a.stiffness_matrix, rtol=1e-14, atol=1e-6)
    np.testing.assert_allclose(b.mass_matrix, a.mass_matrix, rtol=1e-14, atol=1e-18)


@pytest.mark.parametrize("section, area, iy, iz, j", [
    ("{shape: circle, d: 40 mm}", math.pi * 0.04**2 / 4, math.pi * 0.04**4 / 64, math.pi * 0.04**4 / 64,
     math.pi * 0.04**4 / 32),
    ("{shape: tube, d: 60 mm, t: 5 mm}", math.pi * (0.06**2 - 0.05**2) / 4,
     math.pi * (0.06**4 - 0.05**4) / 64, math.pi * (0.06**4 - 0.05**4) / 64,
     math.pi * (0.06**4 - 0.05**4) / 32),
    ("{A: 1e-3, Iy: 2e-7, Iz: 3e-7, J: 4e-7}", 1e-3, 2e-7, 3e-7, 4e-7),
])
def test_the_sections_of_a_beam_in_space(section, area, iy, iz, j):
    s = vibcli.loads(text("  A: [0, 0, 0]\n  B: [1, 0, 0]",
                          "beams:\n  arm: {from: A, to: B, material: steel, section: s, elements: 2}",
                          "supports:\n  A: clamped", section=f"s: {section}"))
    beam = elements(s, SpaceBeam)[0]
    assert (beam.A, beam.Iy, beam.Iz, beam.J) == pytest.approx((area, iy, iz, j), rel=1e-14)
    assert beam.G == pytest.approx(200e9 / 2.6, rel=1e-15)             # E/2(1 + ν)
    assert s.dofs[:6] == tuple(f"arm.1.{c}" for c in ("x", "y", "z", "rx", "ry", "rz"))


def _rectangle_torsion_series(a: float, c: float, terms: int = 200) -> float:
    """The exact torsion constant of an a × c rectangle (a ≥ c), Timoshenko & Goodier's series."""
    n = np.arange(1, 2 * terms, 2)
    return a * c**3 / 3 * (1 - 192 / math.pi**5 * c / a * np.sum(np.tanh(n * math.pi * a / (2 * c)) / n**5))


@pytest.mark.parametrize("ratio", [1.0, 2.0, 5.0, 10.0])
def test_the_rectangles_torsion_constant_is_roarks_within_its_stated_accuracy(ratio):
    c = 0.01
    _, iy, iz, j, _ = sections.section_properties("rectangle", b=c, h=ratio * c)
    assert iz == pytest.approx(c * (ratio * c) ** 3 / 12, rel=1e-15) and iy == pytest.approx(
        ratio * c * c**3 / 12, rel=1e-15)
    assert j == pytest.approx(_rectangle_torsion_series(ratio * c, c), rel=4e-3)


def test_cowpers_shear_coefficients():
    nu = 0.3
    assert sections.cowper("rectangle", nu) == pytest.approx(10 * 1.3 / (12 + 3.3), rel=1e-15)
    assert sections.cowper("circle", nu) == pytest.approx(6 * 1.3 / (7 + 1.8), rel=1e-15)
    # the tube's formula is the circle's at m = 0 and the thin-walled tube's 2(1 + ν)/(4 + 3ν) at m = 1
    assert sections.cowper("tube", nu, 0.0) == pytest.approx(sections.cowper("circle", nu), rel=1e-15)
    assert sections.cowper("tube", nu, 1.0) == pytest.approx(2 * 1.3 / (4 + 0.9), rel=1e-15)


def test_timoshenko_at_the_top_level_takes_cowpers_coefficient_and_g_from_poisson():
    s = vibcli.loads("theory: timoshenko\n" + CANTILEVER)
    beam = elements(s, Beam)[0]
    assert beam.theory == "timoshenko"
    assert beam.kappa == pytest.approx(sections.cowper("rectangle", 0.3), rel=1e-15)
    assert beam.G == pytest.approx(200e9 / 2.6, rel=1e-15)
    given = vibcli.loads(CANTILEVER.replace("elements: 4}", "elements: 4, theory: timoshenko}").replace(
        "h: 10 mm}", "h: 10 mm, shear_coefficient: 0.8}"))
    assert elements(given, Beam)[0].kappa == 0.8


def test_the_default_mesh_is_ten_elements_per_beam_and_one_per_bar():
    s = vibcli.loads(text("  A: [0, 0]\n  B: [1, 0]\n  C: [1, 1]",
                          "beams:\n  arm: {from: A, to: B, material: steel, section: flat}\n"
                          "bars:\n  tie: {from: C, to: B, material: steel, section: flat}",
                          "supports:\n  A: clamped\n  C: pinned"))
    assert len(elements(s, Beam)) == frames.DEFAULT_ELEMENTS == 10
    assert len(elements(s, Bar)) == 1
    assert "C.x" not in s.dofs and "C.rz" not in s.dofs             # C is on a bar only: no rotation


def test_a_bar_of_several_elements_moves_its_interior_nodes_along_it_only():
    s = vibcli.loads(text("  A: [0, 0]\n  B: [2, 0]",
                          "bars:\n  rod: {from: A, to: B, material: steel, section: flat, elements: 4}",
                          "supports:\n  A: clamped\n  B: [y]"))
    assert s.dofs == ("rod.1.x", "rod.2.x", "rod.3.x", "B.x")


def test_a_shaft_along_x_twists_its_nodes_about_x_and_a_body_there_is_a_disc():
    s = vibcli.loads(text("  A: [0, 0]\n  B: [1, 0]",
                          "shafts:\n  s: {from: A, to: B, material: steel, section: c, elements: 2}",
                          "supports:\n  A: clamped\nbodies:\n  disc: {mass: 3, inertia: 0.05, at: B}",
                          section="c: {shape: circle, d: 20 mm}"))
    assert s.dofs == ("s.1.rx", "B.rx")
    assert [type(e) for e in s.elements].count(ShaftMember) == 2
    body = elements(s, NodeBody)[0]
    assert s.mass_matrix[1, 1] > 0.05 and body.node == "B"


def test_a_space_beam_takes_its_orientation_and_a_member_along_y_defaults_to_z():
    s = vibcli.loads(text("  A: [0, 0, 0]\n  B: [0, 1, 0]",
                          "beams:\n  post: {from: A, to: B, material: steel, section: flat, elements: 1,"
                          " orientation: [1, 0, 0]}", "supports:\n  A: clamped"))
    assert elements(s, SpaceBeam)[0].orientation == (1.0, 0.0, 0.0)
    # the default for a member along y is the global z axis (finite_elements.space_rotation)
    np.testing.assert_array_equal(fe.space_rotation([0, 1, 0])[1], [0.0, 0.0, 1.0])


def test_a_spring_between_two_nodes_acts_along_the_line_between_them():
    frame = ("  A: [0, 0]\n  B: [1, 0]\n  C: [1, 1]",
             "beams:\n  arm: {from: A, to: B, material: steel, section: flat, elements: 1}\n"
             "  post: {from: B, to: C, material: steel, section: flat, elements: 1}")
    s = vibcli.loads(text(*frame, "supports:\n  A: clamped\nsprings:\n  diag: {between: [A, C], k: 1000}"))
    K = s.stiffness_matrix
    without = vibcli.loads(text(*frame, "supports:\n  A: clamped")).stiffness_matrix
    i = [s.dofs.index("C.x"), s.dofs.index("C.y")]
    np.testing.assert_allclose((K - without)[np.ix_(i, i)], 500.0 * np.ones((2, 2)), rtol=1e-9)


@pytest.mark.parametrize("change, key, message", [
    (("elements: 4}", "elements: 0}"), "beams.arm.elements", "must be a whole number from 1"),
    (("section: flat,", "section: round,"), "beams.arm.section", "unknown section 'round' (valid: flat)"),
    (("material: steel,", "material: wood,"), "beams.arm.material", "unknown material 'wood'"),
    (("to: B,", "to: A,"), "beams.arm", "a beam cannot join 'A' to itself"),
    (("A: clamped", "A: welded"), "supports.A", "must be clamped, pinned or a list of coordinates"),
    (("A: clamped", "A: [x, z]"), "supports.A.1", "must be one of x, y, rz, got z"),
    (("B: [1.2, 0]", "B: [1.2, 0, 0]"), "nodes.B", "has 3 numbers but node 'A' 2"),
    (("B: [1.2, 0]", "B: [1.2, false]"), "nodes.B.1", "expected a number, got a boolean (false)"),
    (("elements: 4}", "elements: 4, orientation: [0, 0, 1]}"), "beams.arm.orientation",
     "'orientation' is for a model in space"),
    (("poisson: 0.3", "poisson: 0.7"), "materials.steel.poisson", "Poisson's ratio must lie in"),
    (("h: 10 mm}", "h: 10 mm, d: 3 mm}"), "sections.flat.d", "a rectangle takes b and h, not 'd'"),
    (("E: 200 GPa", "E: 200 N/m"), "materials.steel.E", "expected a pressure (Pa)"),
])
def test_bad_structures_are_one_line_at_their_key(change, key, message):
    with pytest.raises(vibcli.InputError) as e:
        vibcli.loads(CANTILEVER.replace(*change), "frame.yaml")
    assert str(e.value).startswith("frame.yaml:") and f" {key}: " in str(e.value), str(e.value)
    assert message in str(e.value) and "\n" not in str(e.value)


def test_a_space_beam_needs_g_and_a_timoshenko_beam_in_a_given_section_its_shear_coefficient():
    no_g = CANTILEVER.replace(", poisson: 0.3", "").replace("B: [1.2, 0]", "B: [1.2, 0, 0]").replace(
        "A: [0, 0]", "A: [0, 0, 0]")
    with pytest.raises(vibcli.InputError, match="beams.arm.material: material 'steel' needs G or poisson"):
        vibcli.loads(no_g)
    given = CANTILEVER.replace(FLAT, "flat: {A: 5e-4, Iz: 4e-9}").replace("elements: 4}",
                                                                           "elements: 4, theory: timoshenko}")
    with pytest.raises(vibcli.InputError, match="needs the shear coefficient of section 'flat'"):
        vibcli.loads(given)


def test_a_supported_beam_that_is_a_mechanism_names_the_coordinates_that_move():
    roller = CANTILEVER.replace("A: clamped", "A: [x, y]")             # a pin: it turns about A
    with pytest.raises(vibcli.InputError, match=r"supports: the structure is a mechanism: it moves freely, "
                       r"with no stiffness, in A\.rz, arm\.1\.y, arm\.1\.rz, arm\.2\.y, arm\.2\.rz, "
                       r"arm\.3\.y, arm\.3\.rz, B\.y … \(9 in all\)"):
        vibcli.loads(roller)
    free = vibcli.loads(CANTILEVER.replace("supports:\n  A: clamped", ""))  # no supports: free, 3 rigid modes
    assert free.rigid_modes == 3


@pytest.mark.parametrize("key, hint", [("mass", "; did you mean 'masses'?"), ("supports", ""),
                                       ("theory", ""), ("beams", "")])
def test_a_structures_key_in_a_network_file_is_refused_not_ignored(key, hint):
    network = "masses: {m1: 1}\nsprings: {k1: {between: [ground, m1], k: 4}}\n"
    with pytest.raises(vibcli.InputError) as e:
        vibcli.loads(f"{network}{key}: x\n", "n.yaml")
    assert str(e.value) == f"n.yaml:3: {key}: '{key}' is a key of a structure, whose 'nodes' this file has " \
                           f"not{hint}"


@pytest.mark.parametrize(("b", "message"), [
    ("1e120", "sections.flat: its second moments are beyond double precision for b = 1e120, h = 10 mm"),
    ("1e-120", "sections.flat: its Iy (0) is beyond double precision for b = 1e-120, h = 10 mm"),
])
def test_a_section_beyond_double_range_is_one_line(vib, assert_one_line_error, b, message):
    """A rectangle 1e120 m wide: b³ overflows (it was exit 70, OverflowError, found by the fuzzer); 1e-120 m:
    h·b³/12 underflows to 0."""
    text = ("materials: {steel: {E: 200 GPa, density: 7850 kg/m^3, poisson: 0.3}}\n"
            f"sections: {{flat: {{shape: rectangle, b: {b}, h: 10 mm}}}}\n"
            "nodes: {A: [0, 0], B: [1.2, 0]}\n"
            "beams: {arm: {from: A, to: B, material: steel, section: flat}}\n"
            "supports: {A: clamped}\n")
    assert_one_line_error(vib("modes", "-", input=text), 1, message)
