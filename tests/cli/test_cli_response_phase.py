"""``vib response --phase-plot`` and ``--poincare``: the phase plane's samples are the response's, and the
stroboscopic points converge to the steady state (a linear oscillator's closed form; a Duffing
oscillator's harmonic balance); the figures are written; refusals in one line."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vibcli
from vibcli.analysis.harmonic_balance import nonlinear_frf

M_, K_, C_, F_, F_HZ = 1.0, 100.0, 1.0, 2.0, 2.2
LINEAR = (f"masses: {{m: {M_}}}\nsprings: {{k: {{between: [ground, m], k: {K_}}}}}\n"
          f"dampers: {{c: {{between: [ground, m], c: {C_}}}}}\n"
          f"forces: {{f: {{on: m, amplitude: {F_}, frequency_hz: {F_HZ}}}}}\n")
DUFFING = LINEAR.replace(f"k: {K_}}}", f"k: {K_}, cubic: 1e4}}")


@pytest.fixture
def drawn(monkeypatch):
    """The figures the command draws, by name: their arguments (nothing is written)."""
    import vibcli.cli.response as response

    figures: list[tuple[str, tuple, dict]] = []
    monkeypatch.setattr(response, "draw", lambda name, *a, **k: figures.append((name, a, k)) or name)
    monkeypatch.setattr(response, "write", lambda outputs, kind, path, artifact: None)
    return figures


def test_a_linear_oscillators_poincare_points_converge_to_its_steady_state(run, tmp_path, drawn):
    path = tmp_path / "sdof.yaml"
    path.write_text(LINEAR)
    r = run("response", str(path), "--t-end", "40", "--dt", "0.01", "--phase-plot", "a.png", "--poincare",
            "b.png", "-o", str(tmp_path / "r.csv"))
    assert r.exit_code == 0, r.stderr
    (name1, (x, v, dof, unit), _), (name2, (xs, vs, *_), kw) = drawn
    assert (name1, name2, dof, unit) == ("phase", "phase", "m", "m")
    exact = vibcli.response(vibcli.loads(LINEAR), np.arange(4001) * 0.01)
    np.testing.assert_allclose(x, exact.displacement[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(v, exact.velocity[:, 0], rtol=0, atol=1e-11)
    px, pv = kw["section"]
    W = 2 * math.pi * F_HZ
    T = 1 / F_HZ
    assert len(px) == math.floor(40 / T) + 1
    X = F_ / math.hypot(K_ - M_ * W**2, C_ * W)
    theta = math.atan2(C_ * W, K_ - M_ * W**2)
    # F sin Ωt: x = X sin(Ωt − θ); at t = kT: (−X sin θ, XΩ cos θ); the transient is e^{−t/2} ≈ 2e-9 at 40 s
    np.testing.assert_allclose([px[-1], pv[-1]], [-X * math.sin(theta), X * W * math.cos(theta)], rtol=1e-7)


def test_a_duffing_oscillators_section_converges_to_the_harmonic_balance(run, tmp_path, drawn):
    path = tmp_path / "duffing.yaml"
    path.write_text(DUFFING)
    r = run("response", str(path), "--t-end", "40", "--dt", "0.01", "--poincare", "p.svg", "--rtol", "1e-10",
            "-o", str(tmp_path / "r.csv"))
    assert r.exit_code == 0, r.stderr
    ((_, _, kw),) = drawn
    px, pv = kw["section"]
    W = 2 * math.pi * F_HZ
    hb = nonlinear_frf(vibcli.loads(DUFFING), 0, F_, W * 0.999, W, points=5, harmonics=9, backbone=False)
    c = hb.coefficients[-1, :, 0]
    assert hb.omega[-1] == W and hb.stable[-1]
    # HB is for F cos Ωt; the file's F sin Ωt = F cos(Ω(t − T/4)): at t = kT the series at τ = −π/2
    h = np.arange(1, 10)
    tau = -math.pi / 2
    x0 = c[0] + c[1::2] @ np.cos(h * tau) + c[2::2] @ np.sin(h * tau)
    v0 = W * (c[2::2] * h @ np.cos(h * tau) - c[1::2] * h @ np.sin(h * tau))
    np.testing.assert_allclose([px[-1], pv[-1]], [x0, v0], rtol=1e-6, atol=1e-9)


def test_the_figures_are_written(run, tmp_path):
    pytest.importorskip("matplotlib")
    path = tmp_path / "sdof.yaml"
    path.write_text(LINEAR)
    r = run("response", str(path), "--t-end", "5", "--dt", "0.01", "--phase-plot", str(tmp_path / "a.png"),
            "--poincare", str(tmp_path / "b.svg"), "--dof", "1", "-o", str(tmp_path / "r.csv"))
    assert r.exit_code == 0, r.stderr
    assert (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"
    assert b"<svg" in (tmp_path / "b.svg").read_bytes()[:400]


@pytest.mark.parametrize(("extra", "text", "fragment"), [
    (("--poincare", "p.png"), LINEAR.replace("amplitude: 2.0, frequency_hz: 2.2", "step: 1"),
     "no harmonic load"),
    (("--phase-plot", "p.png", "--method", "newmark"), LINEAR, "not with --method"),
    (("--phase-plot", "p.png", "--dof", "nowhere"), LINEAR, "unknown DOF 'nowhere'"),
    (("--phase-plot", "p.txt"), LINEAR, "'--phase-plot'"),
])
def test_refusals_are_one_line(run, tmp_path, assert_one_line_error, extra, text, fragment):
    path = tmp_path / "m.yaml"
    path.write_text(text)
    assert_one_line_error(run("response", str(path), "--t-end", "1", "--dt", "0.01", *extra), 2, fragment)
