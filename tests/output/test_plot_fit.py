"""The figures of vib fit: the stability chart marks each pole as the chart's flags say (every pole drawn
once, in the class of its flags), the chosen modes drawn as lines; the rebuilt FRF is drawn over the
measured one."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from vibcli.analysis.lscf import lscf_fit  # noqa: E402
from vibcli.analysis.modal_fit import reconstruct  # noqa: E402
from vibcli.output.artifacts import draw  # noqa: E402


def _frf():
    f = np.linspace(0.5, 40.0, 2001)
    w = 2 * np.pi * f
    H = np.zeros((len(f), 2), complex)
    for fn, z, phi in ((5.0, 0.01, (1.0, 0.5)), (12.0, 0.02, (0.7, -1.0))):
        wn = 2 * np.pi * fn
        H += np.outer(1 / (wn**2 - w**2 + 2j * z * wn * w), np.array(phi) * wn**2)
    rng = np.random.default_rng(3)
    return f, H * (1 + 0.01 * (rng.standard_normal(H.shape) + 1j * rng.standard_normal(H.shape)))


def test_the_stability_chart_draws_every_pole_in_its_class():
    f, H = _frf()
    result = lscf_fit(f, H, order=12)
    chart = result.chart
    fig = draw("stability", chart, result.f_hz, result.frf, result.modes.f_hz.tolist(), title="t")
    ax = fig.axes[0] if fig.axes[0].collections else fig.axes[1]
    counts = [len(c.get_offsets()) for c in ax.collections]
    new = int((~chart.stable_f).sum())
    only_f = int((chart.stable_f & ~chart.stable_damping).sum())
    f_and_d = int((chart.stable_damping & ~chart.stable_shape).sum())
    assert counts == [new, only_f, f_and_d, int(chart.stable_shape.sum())]
    assert sum(counts) == len(chart.order)
    # a stable pole's (f, order) is where the chart says
    offsets = ax.collections[3].get_offsets()
    np.testing.assert_allclose(offsets[:, 0], chart.f_hz[chart.stable_shape])
    np.testing.assert_allclose(offsets[:, 1], chart.order[chart.stable_shape])
    vertical = [line for line in ax.get_lines() if len(set(line.get_xdata())) == 1]
    assert sorted(float(line.get_xdata()[0]) for line in vertical) == pytest.approx(result.modes.f_hz)


def test_the_fitted_frf_figure_draws_both():
    f, H = _frf()
    result = lscf_fit(f, H, order=12)
    rebuilt = reconstruct(result.modes, result.f_hz)
    fig = draw("fitted_frf", result.f_hz, result.frf, rebuilt, ["a", "b"], title="t")
    magnitude = fig.axes[0].get_lines()
    np.testing.assert_allclose(magnitude[0].get_ydata(), np.abs(result.frf[:, 0]))
    np.testing.assert_allclose(magnitude[1].get_ydata(), np.abs(rebuilt[:, 0]))
