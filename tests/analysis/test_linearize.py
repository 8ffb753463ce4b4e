"""A nonlinear model linearized about its static equilibrium (analysis/linearize.linearized, vib modes and
vib frf --linearize) against closed forms: a Duffing spring under a step load (the cubic's root and
k + 3k₃x²), a gap closed by gravity (x = (mg + kc)/(k0 + k), tangent k0 + k), an open gap (0); refused
in one line: without --linearize, friction, an equilibrium on a kink, a linear model."""

from __future__ import annotations

import csv
import io
import math

import numpy as np
import pytest

import vibcli
from vibcli.analysis.linearize import linearized

DUFFING = ("masses: {m: 2}\nsprings: {k: {between: [ground, m], k: 100, cubic: 1e4}}\n"
           "forces: {f: {on: m, step: 10}}\n")


def cubic_root(k: float, k3: float, f: float) -> float:
    roots = np.roots([k3, 0.0, k, -f])
    return float(next(r.real for r in roots if abs(r.imag) < 1e-12))


def csv_rows(text: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(text)))


def test_a_duffing_spring_under_a_step_load_linearizes_to_k_plus_3k3x2(run, tmp_path):
    x = cubic_root(100.0, 1e4, 10.0)
    tangent = 100.0 + 3e4 * x * x
    lin = linearized(vibcli.loads(DUFFING))
    assert lin.equilibrium[0] == pytest.approx(x, rel=1e-12)
    assert lin.tangent[0, 0] == pytest.approx(tangent, rel=1e-12)
    path = tmp_path / "duffing.yaml"
    path.write_text(DUFFING)
    result = run("modes", str(path), "--linearize", "--format", "csv")
    assert result.exit_code == 0, result.stderr
    omega = float(csv_rows(result.stdout)[0]["omega_rad_s"])
    assert omega == pytest.approx(math.sqrt(tangent / 2), rel=1e-12)
    assert f"linearized about the static equilibrium (m = {x:.6g} m)" in result.stderr
    assert f"springs.k: tangent stiffness {tangent:.6g} N/m" in result.stderr
    frf = run("frf", str(path), "--linearize", "--f-min", "1", "--f-max", "2", "--points", "2",
              "--format", "csv")
    assert frf.exit_code == 0, frf.stderr
    for row in csv_rows(frf.stdout):
        w = float(row["omega_rad_s"])
        assert float(row["m_mag"]) == pytest.approx(1 / abs(tangent - 2 * w * w), rel=1e-12)


def test_a_gap_closed_by_gravity_linearizes_to_the_contacts_stiffness():
    """m g = 9.80665 N on k0 = 100 N/m would sink 98 mm; a two-sided gap of k = 1e4 N/m and c = 10 mm
    closes: k0 x + k(x − c) = mg, x = (mg + kc)/(k0 + k), the tangent k0 + k."""
    s = vibcli.loads("masses: {m: 1}\ngravity: true\nsprings: {s: {between: [ground, m], k: 100}, "
                     "g: {between: [ground, m], k: 1e4, gap: {clearance: 10 mm}}}\n")
    lin = linearized(s)
    g = 9.80665
    assert lin.equilibrium[0] == pytest.approx((g + 1e4 * 0.01) / (100 + 1e4), rel=1e-12)
    assert lin.tangent[0, 0] == pytest.approx(100 + 1e4, rel=1e-12)
    assert vibcli.modes(lin.system).omega_n[0] == pytest.approx(math.sqrt(10100.0), rel=1e-12)


def test_an_open_gap_and_quadratic_damping_add_nothing():
    s = vibcli.loads("masses: {m: 1}\nsprings: {s: {between: [ground, m], k: 100}, "
                     "g: {between: [ground, m], k: 1e4, gap: {clearance: 1 mm}}}\n"
                     "dampers: {q: {between: [ground, m], quadratic: 3}}\n")
    lin = linearized(s)
    assert lin.tangent[0, 0] == pytest.approx(100.0, rel=1e-14)
    assert not lin.system.is_damped
    assert [key for key, _, _ in lin.elements] == ["springs.g", "dampers.q"]


@pytest.mark.parametrize(("text", "args", "code", "message"), [
    (DUFFING, ("modes",), 1, "springs.k: the modal analysis needs a linear system; the spring 'k' is "
                             "nonlinear (give --linearize"),
    (DUFFING, ("frf",), 1, "springs.k: the frequency response needs a linear system"),
    ("masses: {m: 1}\nsprings: {s: {between: [ground, m], k: 100}}\n"
     "dampers: {f: {between: [ground, m], friction: 2}}\n", ("modes", "--linearize"), 1,
     "dampers.f: Coulomb friction has no tangent at rest"),
    ("masses: {m: 1}\nsprings: {s: {between: [ground, m], k: 100}, "
     "g: {between: [ground, m], k: 1e4, gap: {clearance: 0, sides: 1}}}\n", ("modes", "--linearize"), 1,
     "springs.g: the static equilibrium is at a kink of its law"),
    ("masses: {m: 1}\nsprings: {s: {between: [ground, m], k: 100}}\n", ("modes", "--linearize"), 2,
     "the model is linear: there is nothing to linearize"),
])
def test_what_cannot_be_linearized_is_one_line(run, tmp_path, assert_one_line_error, text, args, code,
                                                message):
    path = tmp_path / "model.yaml"
    path.write_text(text)
    assert_one_line_error(run(args[0], str(path), *args[1:]), code, message)
