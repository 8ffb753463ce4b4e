"""Model updating: values fitted to measured modes against the closed form of two masses on
springs — the values recovered, the inverse problem's second solution named, the shapes telling
the two apart, the sensitivities against their closed form, and the refusals."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vibcli
from vibcli.analysis.updating import update_model
from vibcli.errors import ParameterError
from vibcli.model.measured import MeasuredModes

M1, M2 = 2.0, 1.0  # kg


def chain(k1: float, k2: float) -> dict:
    return {"masses": {"m1": M1, "m2": M2},
            "springs": {"k1": {"between": ["ground", "m1"], "k": k1},
                        "k2": {"between": ["m1", "m2"], "k": k2}}}


def closed_form(k1: float, k2: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(λ = ω² ascending, shapes (2, 2) with columns (k2, k1 + k2 − m1λ), mass-normalised shapes)."""
    a = (k1 + k2) / M1 + k2 / M2
    det = k1 * k2 / (M1 * M2)
    d = math.sqrt(a * a - 4 * det)
    lam = np.array([(a - d) / 2, (a + d) / 2])
    shapes = np.array([[k2, k2], [k1 + k2 - M1 * lam[0], k1 + k2 - M1 * lam[1]]])
    normal = shapes / np.sqrt(M1 * shapes[0] ** 2 + M2 * shapes[1] ** 2)
    return lam, shapes, normal


VARY = [("springs.k1.k", "100..5000"), ("springs.k2.k", "100..5000")]


def test_two_stiffnesses_are_recovered_from_two_frequencies_and_the_shapes():
    lam, shapes, _ = closed_form(1000.0, 300.0)
    measured = MeasuredModes(np.sqrt(lam) / (2 * math.pi), shapes, ("m1", "m2"))
    r = update_model(vibcli.family(chain(800.0, 700.0)), VARY, measured)
    np.testing.assert_allclose(r.values, [1000.0, 300.0], rtol=1e-9)
    np.testing.assert_allclose(r.mac, 1.0, rtol=1e-12)
    assert r.residual < 1e-12 and not r.notes


def test_frequencies_alone_name_the_other_solution_of_the_inverse_problem():
    # equal masses: k1 + 2k2 and k1·k2 fix the spectrum, so (1000, 300) and (600, 500) share it
    doc = chain(800.0, 700.0)
    doc["masses"] = {"m1": 1.0, "m2": 1.0}
    f = np.sqrt([(1600 - math.sqrt(1600**2 - 4 * 300000)) / 2, (1600 + math.sqrt(1600**2 - 4 * 300000)) / 2])
    r = update_model(vibcli.family(doc), VARY, MeasuredModes(f / (2 * math.pi)))
    found = sorted([tuple(np.round(r.values, 6))])
    assert found[0] in ((1000.0, 300.0), (600.0, 500.0))
    other = "springs.k1.k = 600" if found[0][0] == 1000.0 else "springs.k1.k = 1000"
    assert any("several solutions" in n and other in n for n in r.notes), r.notes


def test_the_sensitivities_are_the_closed_form_derivatives():
    k1, k2 = 1000.0, 300.0
    lam, shapes, phi = closed_form(k1, k2)
    measured = MeasuredModes(np.sqrt(lam) / (2 * math.pi), shapes, ("m1", "m2"))
    r = update_model(vibcli.family(chain(k1, k2)), VARY, measured)
    # ∂λ/∂k1 = φ₁², ∂λ/∂k2 = (φ₂ − φ₁)² (mass-normalised φ); ∂ln f/∂ln k = (k/λ)·∂λ/∂k / 2
    expected = np.stack([k1 * phi[0] ** 2 / lam / 2, k2 * (phi[1] - phi[0]) ** 2 / lam / 2], axis=1)
    np.testing.assert_allclose(r.sensitivity, expected, rtol=1e-6)


def test_a_value_the_frequencies_do_not_depend_on_is_named():
    doc = chain(1000.0, 300.0)
    doc["masses"]["m3"] = 1.0
    doc["springs"]["k3"] = {"between": ["ground", "m3"], "k": 1e6}   # a third mode far above, alone
    lam, _, _ = closed_form(1000.0, 300.0)
    r = update_model(vibcli.family(doc), [("springs.k1.k", "100..5000"), ("springs.k3.k", "1e5..1e7")],
                     MeasuredModes(np.sqrt(lam) / (2 * math.pi)))
    assert any("do not depend on springs.k3.k" in n for n in r.notes), r.notes


@pytest.mark.parametrize("vary, measured, fragment", [
    ([], MeasuredModes(np.array([1.0])), "give the values"),
    ([("springs.k1.k", "500..100")], MeasuredModes(np.array([1.0])), "must be increasing"),
    (VARY, MeasuredModes(np.array([1.0])), "cannot determine 2 values"),
    (VARY, MeasuredModes(np.array([1.0, 2.0, 3.0])), "the model has 2"),
    (VARY, MeasuredModes(np.array([-1.0, 2.0])), "positive and finite"),
    (VARY, MeasuredModes(np.array([1.0, 2.0]), np.ones((1, 2)), ("m9",)), "m9"),
])
def test_bad_requests_are_one_parameter_error(vary, measured, fragment):
    with pytest.raises(ParameterError, match=fragment):
        update_model(vibcli.family(chain(800.0, 700.0)), vary, measured)
