"""The defects a new user hit (issue 10), each against what the lecture notes or a hand
calculation say."""

from __future__ import annotations

import json
import math
from fractions import Fraction
from pathlib import Path

import pytest

import vibcli

ROOT = Path(__file__).resolve().parents[2]
ONE = "springs: {s: {between: [ground, a], k: 1}}\n"


@pytest.mark.parametrize("value, mass", [
    ("1/3", Fraction(1, 3)), ("m/3", Fraction(1, 3)), ("m*3", Fraction(3)), ("3*m", Fraction(3)),
    ("2m", Fraction(2)), ("0.5 m", Fraction(1, 2)), ("1.5e3/3", Fraction(500)), ("2/4*m", Fraction(1, 2))])
def test_one_number_grammar_in_either_order(value, mass):
    s = vibcli.loads(f"masses: {{a: {value}}}\n{ONE}")
    assert s.mass_matrix[0, 0] == float(mass)
    if "m" in value:  # M/m exactly, with m = 1 kg
        assert s.exact_mass_ratio[0][0] == mass


@pytest.mark.parametrize("value, fragment", [("k*0.1", "('k' is the stiffness symbol)"),
                                             ("2/m", "divides by the symbol m"),
                                             ("m*m", "uses two symbols"), ("2 3", "got '2 3'")])
def test_values_that_are_not_one_grammar_say_why(vib, assert_one_line_error, value, fragment):
    result = vib("modes", "-", input=f"masses: {{a: {value}}}\n{ONE}")
    assert_one_line_error(result, 1, "masses.a", fragment)


def test_stiffness_written_either_way_round():
    a = vibcli.loads("masses: {a: 1}\nsprings: {s: {between: [ground, a], k: 0.1*k}}\n")
    b = vibcli.loads("masses: {a: 1}\nsprings: {s: {between: [ground, a], k: k*0.1}}\n")
    assert a.stiffness_matrix[0, 0] == b.stiffness_matrix[0, 0] == 0.1


@pytest.mark.parametrize("name", ["θ1", "m₁", "Masse_A", "ω-2"])
def test_names_in_any_script(vib, name):
    text = f"masses: {{{name}: 1}}\nsprings: {{s: {{between: [ground, {name}], k: 4}}}}\n"
    data = json.loads(vib("modes", "-", "--format", "json", input=text).stdout)
    assert data["dofs"] == [name] and data["modes"][0]["omega_rad_s"] == 2.0  # √(4/1)


def test_symbols_without_a_reference_say_what_was_assumed(vib):
    text = "masses: {a: m}\nsprings: {s: {between: [ground, a], k: 18k}}\n"
    result = vib("modes", "-", "--format", "csv", input=text)
    assert result.exit_code == 0
    assert result.stderr == ("Warning: the file uses the symbols m and k without a 'reference' block: "
                             "m = 1 kg and k = 1 N/m were assumed\n")
    assert result.stdout.splitlines()[1].startswith(f"1,{math.sqrt(18)},")  # √(18 N/m / 1 kg)
    quiet = vib("modes", "-", "--format", "csv", input=text + "reference: {m: 1, k: 1000}\n")
    assert quiet.stderr == ""


@pytest.mark.parametrize("text, line, fragment", [
    ("masses:\n  m1:10\n  m2: 1\nsprings:\n  k1: {between: [ground, m1], k: 1}\n", 2,
     "missing space after ':' in 'm1:10' (write 'm1: 10')"),
    ("masses:\n  m1: 10\n   m2: 1\nsprings:\n  k1: {between: [ground, m1], k: 1}\n", 3,
     "'m2' is indented 3 spaces, more than 'm1' on the line before (2)"),
    ("masses:\n  m1: 10\n m2: 1\nsprings:\n  k1: {between: [ground, m1], k: 1}\n", 3,
     "'m2' is indented 1 space, which matches no enclosing level (0 or 2)"),
])
def test_yaml_layout_mistakes_are_named_at_their_line(vib, assert_one_line_error, text, line, fragment):
    assert_one_line_error(vib("modes", "-", input=text), 1, f"<stdin>:{line}: YAML syntax error: {fragment}")


def test_forced_plot_is_titled_forced(vib, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    import vibcli.output.plot as vplot

    titles = []
    real = vplot.response_figure
    monkeypatch.setattr(vplot, "response_figure", lambda *a, **k: titles.append(k["title"]) or real(*a, **k))
    result = vib("response", str(ROOT / "examples" / "tuned_absorber.yaml"),
                 "--plot", str(tmp_path / "f.png"), "-o", str(tmp_path / "f.csv"))
    assert result.exit_code == 0 and titles == ["Tuned vibration absorber: forced vibration"]


def test_aliasing_is_warned_about(vib):
    # the notes' chain sampled every 2 s: Nyquist π/2 = 1.571 rad/s, below ω₂ = 1.618 rad/s
    result = vib("spectrum", "--x1", "0", "--dt", "2", "--t-end", "400")
    assert result.exit_code == 0
    assert "above the Nyquist frequency π/dt = 1.571 rad/s" in result.stderr


def test_no_aliasing_warning_when_sampled_fast_enough(vib):
    assert vib("spectrum", "--x1", "0").stderr == ""


def test_round_off_is_not_printed_as_exact(vib):
    # a free pair released from rest at x = (1, 1): the elastic mode is not excited at all, and its
    # amplitudes are rounding (~1e-17) that the table and the formulas print as 0
    text = "masses: {a: 1, b: 3}\nsprings: {s: {between: [a, b], k: 7}}\n"
    table = vib("response", "-", "--solution", input=text).stdout
    assert "e-1" not in table and "x1(t) = 1" in table
    data = json.loads(vib("response", "-", "--solution", "--format", "json", input=text).stdout)
    assert data["modes"][0]["offset"] == [1.0, 1.0]  # JSON keeps every digit


def test_readme_says_how_to_install_where_pip_needs_a_virtual_environment():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "externally-managed-environment" in text
    assert "python3 -m venv .venv && . .venv/bin/activate" in text
