"""The state of one read of a system file (vibcli.io.literals.Reading): the system's kind, which says
how a key's values with units are read, the notes on how values were read and the tables read; each
build has its own, passed down its readers as an argument."""

from __future__ import annotations

import threading

import pytest

import vibcli
from vibcli.io import tables
from vibcli.io.values import Reading, SchemaError, quantity

LB = 0.45359237  # kg, exact (the international pound); a pound-force over standard gravity is a pound

#: Three systems of three kinds, each with a load read from a table and values with units read after
#: the table (the table's scale, a later step), and a mass given as a weight over g (a note).
DOCUMENTS = {
    "bodies": ("bodies:\n  car: {mass: 200 lbf/g, inertia: 2500 kg*m^2}\n"
               "springs:\n  s: {between: [car, ground], k: 30 kN/m, kr: 1000 N*m/rad, at: [1.2 m, 0], "
               "direction: y}\n"
               "forces:\n  pitch: {on: car.rz, table: bodies.csv, scale: 3 N*m}\n"
               "  lift: {on: car.y, step: 2 kN}\n"),
    "torsional": ("inertias: {d1: 2 kg*m^2}\nshafts: {s1: {between: [ground, d1], k: 100 N*m/rad}}\n"
                  "forces:\n  t: {on: d1, table: torsional.csv, scale: 5 N*m}\n  u: {on: d1, step: 7 N*m}\n"),
    "translational": ("masses: {m1: 100 lbf/g}\nsprings: {k1: {between: [ground, m1], k: 1 kN/m}}\n"
                      "forces:\n  f: {on: m1, table: translational.csv, scale: 11 kN}\n"
                      "  g: {on: m1, step: 13 kN}\n"),
}
#: What each reads from its table's one value 1 (the scale, SI), and its step (SI).
SCALES = {"bodies": (3.0, 2000.0), "torsional": (5.0, 7.0), "translational": (11000.0, 13000.0)}
NOTED = {"bodies": ("bodies.car.mass", "200 lbf/g"), "translational": ("masses.m1", "100 lbf/g")}


def _write(tmp_path):
    paths = {}
    for kind, text in DOCUMENTS.items():
        (tmp_path / f"{kind}.csv").write_text("t,F\n0,0\n1,1\n2,0\n")
        paths[kind] = tmp_path / f"{kind}.yaml"
        paths[kind].write_text(text)
    return paths


def _check(kind, system, path):
    """The system read from ``path`` has its own kind's values, notes and sources."""
    table, step = system.loads
    scale, expected_step = SCALES[kind]
    assert float(table.signal.values.max()) == pytest.approx(scale, rel=1e-15)
    assert step.signal.amplitude == pytest.approx(expected_step, rel=1e-15)
    assert system.sources == (str(path), str(path.with_suffix(".csv")))
    if kind in NOTED:
        key, given = NOTED[kind]
        assert len(system.warnings) == 1 and system.warnings[0].split(": ", 1)[1].startswith(
            f"{key}: g in '{given}' is standard gravity"), system.warnings
        masses = {"bodies": 200 * LB, "translational": 100 * LB}
        assert float(system.mass.dense()[0, 0]) == pytest.approx(masses[kind], rel=1e-15)
    else:
        assert system.warnings == ()


def test_each_system_read_alone_has_its_kind_notes_and_sources(tmp_path):
    for kind, path in _write(tmp_path).items():
        _check(kind, vibcli.load(path), path)


def test_systems_read_at_once_in_threads_keep_their_own_kind_notes_and_sources(tmp_path, monkeypatch):
    """Three builds held together mid-read (each waits in its table's reader until all three are
    there), then each reads values with units of its own kind: nothing one build records or sets is
    seen by another."""
    paths = _write(tmp_path)
    together = threading.Barrier(len(paths), timeout=30)
    read_table = tables.read_table

    def held(*args, **kwargs):
        together.wait()
        return read_table(*args, **kwargs)

    monkeypatch.setattr(tables, "read_table", held)
    results: dict[str, object] = {}

    def build(kind):
        try:
            results[kind] = vibcli.load(paths[kind])
        except BaseException as e:  # noqa: BLE001 - reported by the main thread
            results[kind] = e
            together.abort()

    threads = [threading.Thread(target=build, args=(kind,)) for kind in paths]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert set(results) == set(paths)
    for kind, system in results.items():
        assert not isinstance(system, BaseException), f"{kind}: {system!r}"
        _check(kind, system, paths[kind])


def test_the_kind_of_a_reading_says_what_a_key_with_a_unit_is():
    path = ("forces", "f", "step")
    assert quantity("3 N", path, None) == (3, False)  # no reading: a translational system
    assert quantity("3 N*m", path, None, Reading("torsional")) == (3, False)
    with pytest.raises(SchemaError, match=r"expected a force \(N\), got '3 N\*m' \(a torque\)"):
        quantity("3 N*m", path, None, Reading("translational"))
    with pytest.raises(SchemaError, match=r"expected a torque \(N·m\), got '3 N'"):
        quantity("3 N", path, None, Reading("torsional"))
    # the initial angle of a body's rotation is an angle, its translation a length
    assert float(quantity("90 deg", ("initial", "displacement", "car.rz"), None, Reading("bodies"))[0]) == \
        pytest.approx(1.5707963267948966, rel=1e-15)
    assert quantity("2 cm", ("initial", "displacement", "car.y"), None, Reading("bodies"))[0] * 50 == 1
    # the matrix form's coordinates have no known unit: only times and frequencies take units
    with pytest.raises(SchemaError, match="takes no unit"):
        quantity("3 N", path, None, Reading("matrix"))
    assert quantity("2 ms", ("forces", "f", "start"), None, Reading("matrix"))[0] * 500 == 1


def test_a_reading_records_each_note_and_file_once_in_order_and_its_other_kinds_share_them():
    reading = Reading.recording("bodies")
    other = reading.of_kind("translational")
    assert (other.kind, reading.kind) == ("translational", "bodies")
    value, _ = quantity("50 lbf/g", ("bodies", "b", "mass"), "m", other)
    assert float(value) == pytest.approx(50 * LB, rel=1e-15)
    quantity("50 lbf/g", ("bodies", "b", "mass"), "m", reading)  # the same note: recorded once
    quantity("1 kip/g", ("masses", "c"), "m", reading)
    reading.read_from("a.csv")
    other.read_from("b.csv")
    reading.read_from("a.csv")
    assert [path for path, _ in reading.notes] == [("bodies", "b", "mass"), ("masses", "c")]
    assert reading.notes is other.notes and reading.sources is other.sources
    assert reading.sources == ["a.csv", "b.csv"]
    # a torque on a body's rotation is read by the reading of a torsional system
    assert quantity("2 N*m", ("forces", "f", "step"), None, reading.of_kind("torsional"))[0] == 2


def test_a_reading_made_without_lists_drops_its_notes_and_files():
    reading = Reading("translational")
    value, _ = quantity("100 lbf/g", ("masses", "m1"), "m", reading)
    assert float(value) == pytest.approx(100 * LB, rel=1e-15)
    reading.read_from("a.csv")
    assert (reading.notes, reading.sources) == (None, None)


def test_a_swept_value_with_a_unit_is_read_as_the_file_reads_it(tmp_path):
    """--vary on a torsional chain: k in N·m/rad (read as the file's own k is), N/m refused; the
    value in SI whatever the unit (20 lbf·in/rad = 20 × 4.4482216152605 × 0.0254 N·m/rad)."""
    path = tmp_path / "shaft.yaml"
    path.write_text("name: torsional chain\nchain: {kind: torsional, n: 3, J: 0.2, k: 1000}\n")
    fam = vibcli.family(str(path))
    assert fam.value(("chain", "k"), "20 N*m/rad") == pytest.approx(20.0, rel=1e-15)
    lbf_in = 4.4482216152605 * 0.0254  # N·m
    assert fam.value(("chain", "k"), "20 lbf*in/rad") == pytest.approx(20 * lbf_in, rel=1e-12)
    with pytest.raises(vibcli.ParameterError, match=r"rotational stiffness \(N·m/rad\), got '20 N/m'"):
        fam.value(("chain", "k"), "20 N/m")
