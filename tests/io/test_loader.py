"""The YAML format: symbols, numbers, forms, and errors that name file, line and key."""

from __future__ import annotations

import math
import textwrap
from fractions import Fraction

import numpy as np
import pytest

import vibcli
from vibcli import InputError

CHAIN = """\
name: Two-mass chain
masses:
  m1: m
  m2: m
springs:
  k1: {between: [ground, m1], k: k}
  k2: {between: [m1, m2], k: k}
"""


def load(text: str):
    return vibcli.loads(textwrap.dedent(text), "sys.yaml")


def error(text: str) -> str:
    with pytest.raises(InputError) as e:
        load(text)
    return str(e.value)


def test_chain_matrices_and_default_reference():
    s = load(CHAIN)
    np.testing.assert_array_equal(s.mass_matrix, np.eye(2))
    np.testing.assert_array_equal(s.stiffness_matrix, [[2, -1], [-1, 1]])
    assert s.omega0 == 1.0 and s.reference.source == "default reference"
    assert s.dofs == ("m1", "m2") and s.name == "Two-mass chain"


@pytest.mark.parametrize("text, value", [
    ("2m", 6.0), ("0.5 m", 1.5), ("3*m", 9.0), ("m/2", 1.5), ("1.5e1", 15.0),
    ("1e3", 1000.0), ("1.0e-6", 1e-6), ("m", 3.0), ("2.5", 2.5), (" 4 ", 4.0),
])
def test_mass_values(text, value):
    s = load(f"""\
        masses: {{a: "{text}"}}
        springs: {{s: {{between: [ground, a], k: 1}}}}
        reference: {{m: 3}}
        """)
    assert s.mass_matrix[0, 0] == pytest.approx(value, rel=1e-15)


def test_pyyaml_exponent_strings_are_numbers():
    # PyYAML (YAML 1.1) reads 1e3 and 1.0e-6 unquoted as strings.
    s = load("""\
        masses: {a: 1e3, b: 1.0e-6}
        springs: {s: {between: [a, b], k: 2e4}, t: {between: [ground, a], k: 5E+2}}
        """)
    np.testing.assert_array_equal(np.diag(s.mass_matrix), [1000.0, 1e-6])
    assert s.stiffness_matrix[0, 0] == 2e4 + 500


def test_parallel_springs_add_and_any_topology():
    s = load("""\
        masses: {a: 1, b: 2, c: 3}
        springs:
          s1: {between: [ground, a], k: 10}
          s2: {between: [a, b], k: 20}
          s3: {between: [b, a], k: 5}
          s4: {between: [a, c], k: 7}
          s5: {between: [c, ground], k: 1}
        """)
    np.testing.assert_array_equal(s.stiffness_matrix,
                                  [[42, -25, -7], [-25, 25, 0], [-7, 0, 8]])


def test_all_numeric_reference_is_first_mass_and_first_spring():
    s = load("""\
        masses: {a: 2, b: 8}
        springs: {s1: {between: [ground, a], k: 50}, s2: {between: [a, b], k: 1}}
        """)
    assert s.omega0 == 5.0
    assert s.reference.source == "first mass a and first spring s1"
    assert s.exact_stiffness_ratio == ((Fraction(51, 50), Fraction(-1, 50)),
                                       (Fraction(-1, 50), Fraction(1, 50)))


def test_reference_block_and_exact_ratios():
    s = load(CHAIN + "reference: {m: 0.25, k: 100}\n")
    assert s.omega0 == 20.0 and s.reference.source == "reference"
    assert s.exact_mass_ratio == ((1, 0), (0, 1))
    np.testing.assert_array_equal(s.stiffness_matrix, [[200, -100], [-100, 100]])


def test_torsional_form():
    s = load("""\
        inertias: {J1: 2J, J2: J}
        shafts: {s1: {between: [ground, J1], k: k}, s2: {between: [J1, J2], k: 3k}}
        reference: {J: 0.5, k: 10}
        """)
    assert s.units.kind == "torsional" and s.units.stiffness == "N·m/rad"
    np.testing.assert_array_equal(np.diag(s.mass_matrix), [1.0, 0.5])
    np.testing.assert_array_equal(s.stiffness_matrix, [[40, -30], [-30, 30]])
    assert s.omega0 == math.sqrt(20)


def test_matrix_form_with_symbols():
    s = load("""\
        dofs: [x, theta]
        mass_matrix: [[2m, 0], [0, m]]
        stiffness_matrix: [[3k, -k], [-k, k]]
        reference: {m: 4, k: 16}
        """)
    np.testing.assert_array_equal(s.mass_matrix, [[8, 0], [0, 4]])
    np.testing.assert_array_equal(s.stiffness_matrix, [[48, -16], [-16, 16]])
    assert s.omega0 == 2.0 and s.rigid_body_shapes.shape == (2, 0)


def test_initial_conditions():
    s = load(CHAIN + "initial: {displacement: {m2: 1.0}, velocity: {m1: -0.5}}\n")
    assert s.initial.displacement == {"m2": 1.0}
    assert s.initial.velocity == {"m1": -0.5}


def test_large_system_keeps_floats_not_fractions():
    lines = ["masses:"] + [f"  m{i}: 1" for i in range(20)] + ["springs:"]
    lines += [f"  k{i}: {{between: [{'ground' if i == 0 else f'm{i - 1}'}, m{i}], k: 1}}"
              for i in range(20)]
    s = vibcli.loads("\n".join(lines), "big.yaml")
    assert s.n == 20 and s.exact_mass_ratio is None


def test_stdin_and_file(tmp_path, monkeypatch):
    path = tmp_path / "s.yaml"
    path.write_text(CHAIN)
    before = path.read_bytes()
    assert vibcli.load(str(path)).n == 2
    assert path.read_bytes() == before  # input never modified
    assert vibcli.load(None).name.startswith("Two-mass chain")


# -- errors: exact messages ------------------------------------------------------------

@pytest.mark.parametrize("text, message", [
    ("", "sys.yaml: the file is empty; expected a mapping with 'masses' and 'springs'"),
    ("- 1\n- 2\n", "sys.yaml:1: the top level must be a mapping (name, masses, springs, ...), "
                   "got a list"),
    ("42\n", "sys.yaml:1: the top level must be a mapping (name, masses, springs, ...), "
             "got a single value"),
    # libyaml and pure-Python PyYAML word syntax errors differently: compare the prefix.
    ("masses: {a: 1\n", "sys.yaml:2: YAML syntax error: ..."),
    ("masses:\n\ta: 1\n", "sys.yaml:2: YAML syntax error: tab character; YAML indents with spaces"
                          " (column 1)"),
    ("masss: {a: 1}\n", "sys.yaml:1: masss: unknown key 'masss'; did you mean 'masses'?"),
    ("masses: {a: 1}\nmasses: {b: 1}\n", "sys.yaml:2: duplicate key 'masses' (first at line 1)"),
    ("masses: {a: 1, a: 2}\n", "sys.yaml:1: duplicate key 'masses.a' (first at line 1)"),
    ("masses: {}\n", "sys.yaml:1: masses: the system has no masses"),
    ("masses: {a: 1}\n", "sys.yaml:1: the system has no springs"),
    ("masses:\n  a: -1\nsprings: {s: {between: [ground, a], k: 1}}\n",
     "sys.yaml:2: masses.a: mass must be positive, got -1"),
    ("masses:\n  a: 0\nsprings: {s: {between: [ground, a], k: 1}}\n",
     "sys.yaml:2: masses.a: mass must be positive, got 0"),
    ("masses:\n  a: .nan\nsprings: {s: {between: [ground, a], k: 1}}\n",
     "sys.yaml:2: masses.a: nan is not a finite number"),
    ("masses:\n  a: 1e400\nsprings: {s: {between: [ground, a], k: 1}}\n",
     "sys.yaml:2: masses.a: 1e400 is not a finite number"),
    ("masses:\n  a: 2N\nsprings: {s: {between: [ground, a], k: 1}}\n",
     "sys.yaml:2: masses.a: expected a mass (kg), got '2N' (a force)"),
    ("masses:\n  a: 1\nsprings:\n  s: {between: [ground, a], k: -3}\n",
     "sys.yaml:4: springs.s.k: stiffness must be positive, got -3"),
    ("masses:\n  a: 1\nsprings:\n  s: {between: [ground, b], k: 1}\n",
     "sys.yaml:4: springs.s.between: unknown body 'b' (valid: ground, a)"),
    ("masses:\n  a: 1\nsprings:\n  s: {between: [a, a], k: 1}\n",
     "sys.yaml:4: springs.s.between: a spring cannot join 'a' to itself"),
    ("masses:\n  a: 1\nsprings:\n  s: {betwen: [ground, a], k: 1}\n",
     "sys.yaml:4: springs.s.betwen: unknown key 'betwen'; did you mean 'between'?"),
    ("masses:\n  a: 1\nsprings:\n  s: {between: [ground, a]}\n",
     "sys.yaml:4: springs.s: spring 's' needs 'k'"),
    ("masses: {a: 1}\nsprings: {s: {between: [ground, a], k: 1}}\ndamping: {zeta: 0.05}\n",
     "sys.yaml:3: damping.zeta: unknown key 'zeta'; did you mean 'ratio' (the damping ratio ζ)?"),
    ("masses: {a: 1}\nsprings: {s: {between: [ground, a], k: 1}}\ndamping: {damping_ratio: 0.05}\n",
     "sys.yaml:3: damping.damping_ratio: unknown key 'damping_ratio'; did you mean 'ratio' (the damping "
     "ratio ζ)?"),
    ("masses: {a: 1}\nsprings: {s: {between: [ground, a], k: 1}}\ndamping: {betta: 0.05}\n",
     "sys.yaml:3: damping.betta: unknown key 'betta'; did you mean 'beta'?"),
    ("masses:\n  a: 1\n  b: 1\nsprings:\n  s: {between: [ground, a], k: 1}\n",
     "sys.yaml:3: masses.b: 'b' is attached to no spring"),
    ("masses:\n  ground: 1\nsprings: {s: {between: [ground, ground], k: 1}}\n",
     "sys.yaml:2: masses.ground: 'ground' is reserved for the fixed support; rename this body"),
    ("dofs: [x, y]\nmass_matrix: [[1, 0], [0, 1]]\nstiffness_matrix: [[2, 1], [0, 2]]\n",
     "sys.yaml:3: stiffness_matrix: must be symmetric: entry [0][1] = 1 but [1][0] = 0"),
    ("dofs: [x, y]\nmass_matrix: [[1, 0], [0, 1]]\nstiffness_matrix: [[1, 2], [2, 1]]\n",
     "sys.yaml:3: stiffness_matrix: must be positive semi-definite (has eigenvalue -1)"),
    ("dofs: [x, y]\nmass_matrix: [[1, 0], [0, -1]]\nstiffness_matrix: [[1, 0], [0, 1]]\n",
     "sys.yaml:2: mass_matrix: must be positive definite"),
    ("dofs: [x]\nmass_matrix: [[1, 0], [0, 1]]\nstiffness_matrix: [[1]]\n",
     "sys.yaml:2: mass_matrix: must be 1×1 to match dofs, got 2 rows of lengths [2]"),
    ("masses:\n  a: 1\nsprings: {s: {between: [ground, a], k: 1}}\n"
     "initial: {displacement: {b: 1}}\n",
     "sys.yaml:4: initial.displacement.b: unknown DOF 'b' (valid: a)"),
])
def test_error_messages(text, message):
    if message.endswith("..."):
        assert error(text).startswith(message[:-3])
    else:
        assert error(text) == message


def test_alias_bomb_is_refused_quickly():
    lol = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    for i, name in enumerate("bcdefghi"):
        prev = "abcdefghi"[i]
        lol.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 10) + "]")
    msg = error("\n".join(lol) + "\n")
    assert "refusing an alias bomb" in msg


def test_missing_file_directory_binary_and_non_utf8(tmp_path):
    with pytest.raises(InputError, match=r"^nope\.yaml: no such file$"):
        vibcli.load("nope.yaml")
    with pytest.raises(InputError, match="is a directory"):
        vibcli.load(str(tmp_path))
    (tmp_path / "b.yaml").write_bytes(b"\x00\x01\x02")
    with pytest.raises(InputError, match="binary file"):
        vibcli.load(str(tmp_path / "b.yaml"))
    (tmp_path / "l.yaml").write_bytes(b"name: ok\nmasses: {a: caf\xe9}\n")
    with pytest.raises(InputError, match=r"l\.yaml:2: not UTF-8 text \(byte 0xe9\)"):
        vibcli.load(str(tmp_path / "l.yaml"))


def test_a_system_knows_the_files_it_was_read_from(tmp_path, monkeypatch):
    """``System.sources``: the system file and each table it reads, as opened; none for text."""
    import io

    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "f.csv").write_text("t,F\n0,0\n1,1\n")
    (tmp_path / "b.csv").write_text("t,a\n0,0\n1,1\n")
    text = ("masses: {m1: 1, m2: 1}\nsprings: {k1: {between: [ground, m1], k: 1}, k2: {between: [m1, m2], "
            "k: 1}}\nforces: {f: {on: m2, table: data/f.csv}, g: {on: m1, table: data/f.csv}}\n")
    path = tmp_path / "s.yaml"
    path.write_text(text)
    assert vibcli.load(path).sources == (str(path), str(tmp_path / "data" / "f.csv"))  # each file once
    assert vibcli.load().sources == ()
    assert vibcli.loads(text, directory=str(tmp_path)).sources == (str(tmp_path / "data" / "f.csv"),)
    base = tmp_path / "base.yaml"
    base.write_text("masses: {m1: 1}\nsprings: {k1: {between: [ground, m1], k: 1}}\n"
                    "base: {acceleration: {table: b.csv}}\n")
    assert vibcli.load(base).sources == (str(base), str(tmp_path / "b.csv"))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(text.encode())))
    assert vibcli.load("-").sources == ("data/f.csv",)  # relative to the current directory
    family = vibcli.family(str(path))
    assert family.system({("springs", "k1", "k"): 2.0}).sources == vibcli.load(path).sources
