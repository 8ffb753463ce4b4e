"""A drawn pendulum moves about its pin: the point of a lower pendulum follows both angles."""

from __future__ import annotations

import numpy as np

import vibcli
from vibcli.output.drawing import BodyDrawing

DOUBLE = """bodies:
  upper: {mass: 1, position: [0, -1], pivot: [0, 0]}
  lower: {mass: 1, position: [0, -2], pivot: {on: upper, at: [0, -1]}}
gravity: true
"""


def test_the_lower_bob_of_a_double_pendulum_is_drawn_moved_by_both_angles():
    """θ = (a, b): the upper bob moves by (a·1, 0), the lower by (a + b, 0) (both arms of length 1
    below their pins); the pins are among the drawn points (the rods)."""
    drawing = BodyDrawing(vibcli.loads(DOUBLE))
    phi = np.array([0.3, -0.7])
    for body, y, moved in (("upper", -1.0, 0.3), ("lower", -2.0, -0.4), ("lower", -1.0, 0.3)):
        point = np.array([0.0, y, 0.0])
        np.testing.assert_allclose(drawing.move(body, point, phi), [moved, 0, 0], atol=1e-15)
    assert any(np.array_equal(p, [0.0, -1.0, 0.0]) for p in drawing.points["lower"])
