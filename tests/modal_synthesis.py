"""FRFs synthesised from the closed-form sum of modes, the independent truth of the modal fits' tests
(tests/analysis/test_lscf.py, test_circle_fit.py, tests/cli/test_cli_fit.py): three modes at 5, 12
and 27 Hz (ζ 1 %, 2 %, 1.5 %) seen by four channels, and seeded complex noise."""

from __future__ import annotations

import numpy as np

FN = np.array([5.0, 12.0, 27.0])
ZETA = np.array([0.01, 0.02, 0.015])
# (channels, modes): each channel's modal constant C_r = φ_ir φ_jr of mode r, times ω_r² (a receptance
# of order 1/ω_r² at each mode's static limit)
SHAPES = np.array([[1.0, 0.8, 0.3], [0.6, -1.0, 0.9], [0.2, 0.5, -1.0], [0.9, 0.1, 0.6]])
POWER = {"receptance": 0, "mobility": 1, "accelerance": 2}


def synthesised(f, fn=FN, zeta=ZETA, shapes=SHAPES, kind="receptance"):
    """H(ω) = (iω)^p Σ_r C_r/(ω_r² − ω² + 2iζ_rω_rω), shape (N, c); and the constants C (c, K)."""
    w = 2 * np.pi * np.asarray(f, dtype=float)
    wn = 2 * np.pi * np.asarray(fn)
    C = shapes * wn**2
    H = sum(np.outer(1 / (wn[r] ** 2 - w**2 + 2j * zeta[r] * wn[r] * w), C[:, r]) for r in range(len(fn)))
    return H * ((1j * w) ** POWER[kind])[:, None], C


def true_poles(fn=FN, zeta=ZETA):
    """s_r = ω_r(−ζ_r + i√(1 − ζ_r²)), rad/s."""
    wn = 2 * np.pi * np.asarray(fn)
    return wn * (-np.asarray(zeta) + 1j * np.sqrt(1 - np.asarray(zeta) ** 2))


def noisy(H, level=0.01, seed=7):
    """Each value times (1 + level·n), n complex Gaussian of unit variance (seeded)."""
    rng = np.random.default_rng(seed)
    noise = rng.standard_normal(H.shape) + 1j * rng.standard_normal(H.shape)
    return H * (1 + level * noise / np.sqrt(2))


def unit_shapes(shapes=SHAPES):
    """Each column over its largest component (the fits' normalisation)."""
    return shapes / shapes[np.argmax(np.abs(shapes), axis=0), range(shapes.shape[1])]
