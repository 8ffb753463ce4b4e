"""vib tune --match on the command line: a model updated to modes written as vib fit writes them —
the closed form's values recovered, the report's JSON keys, the one-line refusals."""

from __future__ import annotations

import json
import math

import numpy as np

CHAIN = """\
name: Two masses
masses: {m1: 2.0, m2: 1.0}
springs:
  k1: {between: [ground, m1], k: 800}
  k2: {between: [m1, m2], k: 700}
"""


def fitted_json(tmp_path, k1=1000.0, k2=300.0, m1=2.0, m2=1.0):
    """The two modes of the chain in closed form, as vib fit --format json writes them."""
    a = (k1 + k2) / m1 + k2 / m2
    d = math.sqrt(a * a - 4 * k1 * k2 / (m1 * m2))
    lam = [(a - d) / 2, (a + d) / 2]
    modes = [{"mode": j + 1, "f_hz": math.sqrt(v) / (2 * math.pi), "damping_ratio": 0.01,
              "shape": [k2 / (k1 + k2 - m1 * v), 1.0]} for j, v in enumerate(lam)]
    path = tmp_path / "fitted.json"
    path.write_text(json.dumps({"method": "peak", "channels": ["a", "b"], "modes": modes}))
    return path


def test_two_springs_fitted_to_measured_modes(run, tmp_path):
    system = tmp_path / "chain.yaml"
    system.write_text(CHAIN)
    r = run("tune", str(system), "--vary", "springs.k1.k=100..5000", "--vary", "springs.k2.k=100..5000",
            "--match", str(fitted_json(tmp_path)), "--points", "a=m1,b=m2", "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    values = {p["path"]: p["value"] for p in data["parameters"]}
    np.testing.assert_allclose([values["springs.k1.k"], values["springs.k2.k"]], [1000.0, 300.0], rtol=1e-9)
    assert [m["model_mode"] for m in data["modes"]] == [1, 2]
    np.testing.assert_allclose([m["mac"] for m in data["modes"]], 1.0, rtol=1e-12)
    assert data["residual"] < 1e-12 and np.shape(data["sensitivity"]) == (2, 2)
    table = run("tune", str(system), "--vary", "springs.k1.k=100..5000", "--vary", "springs.k2.k=100..5000",
                "--match", str(fitted_json(tmp_path)), "--points", "a=m1,b=m2")
    assert table.exit_code == 0 and "springs.k1.k" in table.stdout and "MAC" in table.stdout


def test_bad_requests_are_one_line(run, tmp_path, assert_one_line_error):
    system = tmp_path / "chain.yaml"
    system.write_text(CHAIN)
    fitted = str(fitted_json(tmp_path))
    both = ["--vary", "springs.k1.k=100..5000", "--vary", "springs.k2.k=100..5000"]
    assert_one_line_error(run("tune", str(system), *both, "--match", fitted, "--target", "omega_1=3"), 2,
                          "give one goal")
    assert_one_line_error(run("tune", str(system), *both, "--target", "omega_1=3"), 2, "give one --vary")
    assert_one_line_error(run("tune", str(system), *both, "--match", fitted, "--points", "a=m1,b"), 2,
                          "'b' is not NAME=DOF")
    line = assert_one_line_error(run("tune", str(system), *both, "--match", fitted, "--points", "a=m1,c=m2"),
                                 1, f"{fitted}: channels: no channel 'c'")
    assert "chain.yaml" not in line  # the error is the fitted file's, not the system's
    assert_one_line_error(run("tune", str(system), *both, "--match", fitted, "--points", "a=m1,b=m7"), 2,
                          "m7")
    broken = tmp_path / "broken.json"
    broken.write_text('{"modes": [{"f_hz": -1}]}')
    assert_one_line_error(run("tune", str(system), *both, "--match", str(broken)), 1, "modes[0].f_hz")
    broken.write_text("{not json")
    assert_one_line_error(run("tune", str(system), *both, "--match", str(broken)), 1, "line 1: not JSON")


def test_the_example_fitted_modes_are_what_vib_fit_writes(run, examples):
    # examples/absorber_fitted.json feeds docs/signals.md's session: it must not go stale
    r = run("fit", str(examples / "absorber_frf.csv"), "--format", "json")
    assert r.exit_code == 0, r.stderr
    written = json.loads((examples / "absorber_fitted.json").read_text())
    fresh = json.loads(r.stdout)
    assert written["channels"] == fresh["channels"]
    for a, b in zip(written["modes"], fresh["modes"], strict=True):
        np.testing.assert_allclose([a["f_hz"], *a["shape"]], [b["f_hz"], *b["shape"]], rtol=1e-9, atol=1e-12)
