"""YAML templates: every kind loads and runs as is, matches the closed form, and says true things.

``vib init`` and ``vib modes`` on a template: tests/cli/test_cli_tools.py.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import yaml

import vibcli
from vibcli import VibError
from vibcli.io.templates import KINDS, MAX_DOF, MAX_MATRIX_DOF, template

DOFS = (1, 2, 3, 7, 13)  # 13: past the exact-arithmetic limit of 12


def fixed_free_chain(n: int, omega0: float) -> np.ndarray:
    """ωⱼ = 2ω₀·sin((2j − 1)π / (2(2n + 1))), j = 1 … n."""
    j = np.arange(1, n + 1)
    return 2 * omega0 * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("n", DOFS)
def test_template_loads_and_runs_with_the_closed_form_frequencies(kind, n):
    system = vibcli.loads(template(kind, n), f"{kind}.yaml")
    result = vibcli.modes(system)
    assert system.n == n
    assert system.units.kind == {"chain": "translational"}.get(kind, kind)
    assert result.rigid_body_modes == 0 and not result.warnings
    # the reference block's values are the ones used (not a default)
    expected_ref = (0.01, 1000.0) if kind == "torsional" else (1.0, 100.0)
    assert (system.reference.mass, system.reference.stiffness) == expected_ref
    np.testing.assert_allclose(result.omega_n, fixed_free_chain(n, system.omega0), rtol=1e-10)


def test_default_is_the_two_mass_chain_of_the_notes():
    assert template() == template("chain", 2)
    result = vibcli.modes(vibcli.loads(template()))
    golden = (math.sqrt(5) - 1) / 2
    np.testing.assert_allclose(result.ratio, [golden, 1 / golden], rtol=1e-12)
    np.testing.assert_allclose(result.mode_shapes[0], [golden, -1 / golden], rtol=1e-12)
    assert result.system.omega0 == pytest.approx(10.0)


@pytest.mark.parametrize("kind", KINDS)
def test_initial_block_displaces_the_last_dof_and_starts_at_rest(kind):
    system = vibcli.loads(template(kind, 3))
    last = system.dofs[-1]
    assert system.initial.given
    assert system.initial.displacement == {d: 1.0 if d == last else 0.0 for d in system.dofs}
    assert system.initial.velocity == dict.fromkeys(system.dofs, 0.0)
    x0, v0 = vibcli.initial_state(system)
    np.testing.assert_array_equal(x0, [0.0, 0.0, 1.0])
    np.testing.assert_array_equal(v0, 0.0)


@pytest.mark.parametrize("kind, n", [("chain", MAX_DOF), ("torsional", MAX_DOF), ("matrix", MAX_MATRIX_DOF)])
def test_largest_templates_load(kind, n):
    assert vibcli.loads(template(kind, n)).n == n


@pytest.mark.parametrize("kind", KINDS)
def test_every_key_has_a_comment(kind):
    text = template(kind, 3)
    data = yaml.safe_load(text)
    lines = text.splitlines()
    for key in data:
        (line,) = [ln for ln in lines if ln.startswith(f"{key}:")]
        assert "#" in line, f"top-level key {key!r} has no comment"
    for key in data["initial"]:
        (line,) = [ln for ln in lines if ln.startswith(f"  {key}:")]
        assert "#" in line, f"initial.{key} has no comment"
    for key in data["reference"]:
        (line,) = [ln for ln in lines if ln.startswith(f"  {key}:")]
        assert "#" in line and re.search(r"#\s*(kg|N)", line), f"reference.{key} states no unit"
    comments = " ".join(ln.split("#", 1)[1] for ln in lines if "#" in ln)
    if kind != "matrix":
        assert "between" in comments and "ground" in comments
    assert "optional" in comments and "ω₀ = √(k/" in comments
    assert text.endswith("\n") and not text.endswith("\n\n")


@pytest.mark.parametrize("kind, section, symbol", [("chain", "masses", "m"), ("torsional", "inertias", "J")])
def test_the_value_forms_the_comments_promise_are_accepted(kind, section, symbol):
    text = template(kind, 2)
    lines = text.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith(f"{section}:"))
    comment = [lines[start]]
    for ln in lines[start + 1:]:
        if not ln.lstrip().startswith("#"):
            break
        comment.append(ln)
    forms = re.findall(r'"([^"]+)"', "\n".join(comment))  # the quoted examples of values
    assert len(forms) >= 3 and forms[0] == symbol
    first = lines[start + len(comment)]
    assert first.endswith(f": {symbol}")
    for form in forms:
        if form == "ground":
            continue
        edited = text.replace(first, first[: -len(symbol)] + form, 1)
        system = vibcli.loads(edited)
        assert system.mass_matrix[0, 0] > 0, form
    for number in ("1e3", "2.5e-1", "3"):
        edited = text.replace("k: k}", f"k: {number}}}", 1)
        assert vibcli.loads(edited).stiffness_matrix[0, 0] > 0


def test_matrix_template_entries_use_the_documented_symbols():
    text = template("matrix", 3)
    data = yaml.safe_load(text)
    assert data["mass_matrix"] == [["m", 0, 0], [0, "m", 0], [0, 0, "m"]]
    assert data["stiffness_matrix"] == [["2k", "-k", 0], ["-k", "2k", "-k"], [0, "-k", "k"]]
    system = vibcli.loads(text)
    np.testing.assert_array_equal(system.stiffness_matrix,
                                  100.0 * np.array([[2, -1, 0], [-1, 2, -1], [0, -1, 1]]))


@pytest.mark.parametrize("kind", ["Chain", "spring", "", "matrices"])
def test_unknown_kind_is_an_error_naming_the_valid_ones(kind):
    with pytest.raises(VibError, match=r"unknown template kind .*\(valid: chain, torsional, matrix\)"):
        template(kind, 2)


@pytest.mark.parametrize("kind, dof", [
    ("chain", 0), ("chain", -1), ("chain", MAX_DOF + 1), ("torsional", 10**9),
    ("matrix", MAX_MATRIX_DOF + 1), ("chain", 2.5), ("chain", 2.0), ("chain", "3"), ("chain", True),
])
def test_bad_dof_count_is_an_error(kind, dof):
    with pytest.raises(VibError) as info:
        template(kind, dof)
    assert "DOF" in str(info.value) and "\n" not in str(info.value)


_LEFT_OUT = re.compile(r"#.*\b(?:a|an) \w+ left out starts (displaced by ([0-9.]+) \S+|at 0|at rest)")


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("block", ["displacement", "velocity"])
def test_what_the_initial_block_says_of_a_dof_left_out_is_what_happens(kind, block):
    text = template(kind, 3)
    lines = text.splitlines()
    header = next(i for i, line in enumerate(lines) if line.startswith(f"  {block}:"))
    said = _LEFT_OUT.search(lines[header])
    assert said, lines[header]
    promised = float(said.group(2)) if said.group(2) else 0.0
    last = header + 3  # the block's last DOF (displaced by 1 in the displacement block)
    left_out = lines[last].split(":")[0].strip()
    del lines[last]
    system = vibcli.loads("\n".join(lines) + "\n")
    x0, v0 = vibcli.initial_state(system)
    value = (x0 if block == "displacement" else v0)[system.dofs.index(left_out)]
    assert value == promised, (lines[header], value)
