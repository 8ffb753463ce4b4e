"""Extreme numbers in the system file and the options: a correct answer, or one line naming the key
(exit 1, or 2 for an option), never an internal error (exit 70) nor inf or nan printed.

The cases came from substituting ±1e308, 1e300, 1e200, 1e155, 1e-154, 1e-200, 1e-300, 1e-310 and
5e-324 into every numeric key of a few systems and running every command on them.
"""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

NOT_FINITE = re.compile(r"\b(inf|nan|Infinity|NaN)\b")


def ok(result) -> str:
    assert result.exit_code == 0, result.stderr
    assert not NOT_FINITE.search(result.stdout), result.stdout[:500]
    return result.stdout


def check_json(vib, text: str) -> dict:
    data = json.loads(ok(vib("check", "-", "--format", "json", input=text)))
    for key in ("name", "source"):
        data.pop(key)
    return data


# -- directions of any length ------------------------------------------------------------------

BODY = "bodies: {b: {mass: 2, position: [0, 0]}}\n"
SPRINGS = ("springs: {s: {between: [ground, b], k: 3, at: [0.5, 0], direction: DIRECTION},\n"
           "          t: {between: [ground, b], k: 1, at: [0, 0], direction: x}}\n")


@pytest.mark.parametrize("direction", ["[0, 1e200]", "[0, 1e-320]", "[0, 5e-324]", "[0, 1.7e308]",
                                       "[1e-310, 1e-310]", "[1e300, 1e300]"])
def test_spring_direction_is_scaled_before_its_length(vib, direction):
    """|d|² of [0, 1e200] overflowed (exit 70) and of [0, 1e-320] was 0 (a division by zero): a
    direction is scaled by its largest component first, so any non-zero one is valid."""
    unit = "[0, 1]" if direction.startswith("[0") else "[1, 1]"
    assert check_json(vib, BODY + SPRINGS.replace("DIRECTION", direction)) == \
        check_json(vib, BODY + SPRINGS.replace("DIRECTION", unit))


def test_spring_from_to_1e300_apart_is_the_spring_along_them(vib):
    """The line from [0, -1e300] to [0, 1e300] is y: |to − from|² = 4e600 overflowed (exit 70)."""
    far = BODY + ("springs: {s: {between: [ground, b], k: 3, from: [0, -1e300], to: [0, 1e300]},\n"
                  "          t: {between: [ground, b], k: 1, at: [0, 0], direction: x}}\n")
    modes = json.loads(ok(vib("modes", "-", "--format", "json", input=far)))
    assert [m["omega_rad_s"] for m in modes["modes"]] == pytest.approx([math.sqrt(1 / 2), math.sqrt(3 / 2)],
                                                                       rel=1e-15)


FORCE = ("springs: {s: {between: [ground, b], k: 3, at: [0, 0], direction: y},\n"
         "          t: {between: [ground, b], k: 1, at: [0, 0], direction: x}}\n"
         "forces: {f: {on: b, direction: DIRECTION, step: 6}}\n")


@pytest.mark.parametrize("direction", ["[0, 1e200]", "[0, 1e-200]", "[0, 1e-320]"])
def test_force_direction_is_scaled_before_its_length(vib, direction):
    """A force along [0, 1e200] overflowed (exit 70) and along [0, 1e-200] divided by zero."""
    text = BODY + FORCE.replace("DIRECTION", direction)
    static = json.loads(ok(vib("static", "-", "--format", "json", input=text)))
    assert static["displacement"] == [0.0, 2.0]  # 6 N along y on 3 N/m, exactly
