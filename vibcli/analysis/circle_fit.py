"""Modal parameters by the circle fit (Ewins, *Modal Testing*, §4.3): each mode's mobility traces a
circle in the Nyquist plane near its resonance.

One mode of viscous damping, Y(ω) = iω·C/(ωₙ² − ω² + 2iζωₙω) (the mobility; a receptance is turned
into one by iω, an accelerance by 1/(iω)), is exactly

  Y = D (1 + iu)/(1 + u²),  u = (ωₙ² − ω²)/(2ζωₙω),  D = C/(2ζωₙ),

a circle of diameter D through the origin: about its centre the point at ω has the angle
ψ + 2·atan(u), ψ = arg C (the resonance point, u = 0, where the angle sweeps fastest with ω²).
The other modes move the circle but hardly bend it near the peak.  For each mode, from the peak
picking's ωₙ and ζ (:func:`~vibcli.analysis.modal_fit.peak_pick`):

1. the points within 2ζωₙ of the peak (at least :data:`MIN_POINTS`), each channel's circle by
   algebraic least squares (Kåsa: x² + y² + ax + by + c = 0);
2. ωₙ of the channel with the largest circle: where its angle sweeps fastest — the angle law above
   fitted to its points' angles by least squares (in ωₙ, ζ and ψ: noise makes the sweep rate of
   neighbouring points useless), its ωₙ and ψ kept;
3. ζ from the angle spacing: Ewins' ζ = (ω_a² − ω_b²)/(2ωₙ(ω_b tan(θ_b/2) + ω_a tan(θ_a/2))),
   averaged over every pair of a point b below ωₙ and a above, θ their angles from the resonance
   point (each taken positive);
4. each channel's modal constant from its diameter: C = 2ζωₙ·2R·e^{iψ_j}, ψ_j its resonance point's
   angle (the mean of its points' angles less 2·atan(u)).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .modal_fit import FittedModes, curve_fit_band, normalised_shapes, peak_pick

__all__ = ["circle_fit", "fit_circle", "pair_damping", "MIN_POINTS", "BAND"]

#: The fewest points a circle is fitted to.
MIN_POINTS = 7
#: Points within BAND·ζωₙ of the peak (either side) are fitted.
BAND = 2.0


def fit_circle(z: np.ndarray) -> tuple[complex, float]:
    """The circle through the complex points ``z`` (shape (n,), n ≥ 3) by algebraic least squares
    (Kåsa): (centre, radius).

    >>> c, r = fit_circle(1 + 2j + 3 * np.exp(1j * np.linspace(0, 2, 9)))
    >>> bool(abs(c - (1 + 2j)) < 1e-12 and abs(r - 3) < 1e-12)
    True
    """
    x, y = z.real, z.imag
    scale = float(np.max(np.abs(z - z.mean()))) or 1.0
    xs, ys = (x - x.mean()) / scale, (y - y.mean()) / scale
    A = np.column_stack([xs, ys, np.ones_like(xs)])
    a, b, c = np.linalg.lstsq(A, -(xs**2 + ys**2), rcond=None)[0]
    centre = complex(-a / 2, -b / 2)
    radius = float(np.sqrt(max(abs(centre) ** 2 - c, 0.0)))
    return complex(x.mean(), y.mean()) + scale * centre, scale * radius


def _angle_law(w: np.ndarray, wn: float, zeta: float) -> np.ndarray:
    return 2 * np.arctan((wn**2 - w**2) / (2 * zeta * wn * w))


def _fit_angles(w: np.ndarray, phi: np.ndarray, wn0: float, zeta0: float) -> tuple[float, float, float]:
    """(ωₙ, ζ, ψ): the angle law ψ + 2·atan(u) fitted to the angles ``phi`` at ``w`` by least squares
    on the unit circle (|e^{iφ} − e^{i(ψ + 2atan u)}|)."""
    from scipy.optimize import least_squares

    target = np.exp(1j * phi)

    def psi_of(wn: float, zeta: float) -> float:
        return float(np.angle(np.sum(target * np.exp(-1j * _angle_law(w, wn, zeta)))))

    def residual(p: np.ndarray) -> np.ndarray:
        wn, zeta = wn0 * p[0], zeta0 * p[1]
        d = target * np.exp(-1j * (psi_of(wn, zeta) + _angle_law(w, wn, zeta)))
        return np.concatenate([d.real - 1, d.imag])

    fit = least_squares(residual, np.array([1.0, 1.0]), bounds=([0.5, 0.05], [2.0, 20.0]),
                        x_scale=[1e-3, 0.1], xtol=1e-14, ftol=1e-14, gtol=1e-14)
    wn, zeta = wn0 * float(fit.x[0]), zeta0 * float(fit.x[1])
    return wn, zeta, psi_of(wn, zeta)


def pair_damping(w: np.ndarray, theta: np.ndarray, wn: float) -> float:
    """Ewins' ζ from the angle spacing: the mean over every pair of a point below ωₙ and one above of
    (ω_a² − ω_b²)/(2ωₙ(ω_a tan(θ_a/2) + ω_b tan(θ_b/2))), θ each point's angle from the resonance
    point (positive below ωₙ, negative above); NaN without such a pair."""
    below, above = w < wn, w > wn
    if not below.any() or not above.any():
        return float("nan")
    wb, tb = w[below][:, None], theta[below][:, None]
    wa, ta = w[above][None, :], theta[above][None, :]
    # below: u > 0, tan(θ/2) = u = (ωₙ² − ω²)/(2ζωₙω); above: u < 0 — the textbook's ω_a above, θ_a its
    # angle on the other side taken positive
    z = (wa**2 - wb**2) / (2 * wn * (wb * np.tan(tb / 2) + wa * np.tan(-ta / 2)))
    return float(np.mean(z))


def circle_fit(f_hz, frf, f_min: float | None = None, f_max: float | None = None, count: int | None = None,
               kind: str = "receptance") -> FittedModes:
    """Modes of an FRF by circle fits, one per peak that peak picking finds (see the module docstring).

    Parameters
    ----------
    f_hz : array_like, shape (N,)
    frf : array_like of complex, shape (N,) or (N, c)
    f_min, f_max : float, optional
    count : int, optional
        The ``count`` highest peaks only.
    kind : {"receptance", "mobility", "accelerance"}

    Returns
    -------
    FittedModes
        ``method`` ``"circle"``, with modal constants and poles (no residuals).

    Examples
    --------
    >>> import numpy as np
    >>> f = np.linspace(5, 15, 2001)
    >>> w, wn, z = 2 * np.pi * f, 2 * np.pi * 10, 0.02
    >>> fit = circle_fit(f, 3 * wn**2 / (wn**2 - w**2 + 2j * z * wn * w))
    >>> bool(abs(fit.f_hz[0] / 10 - 1) < 1e-9 and abs(fit.damping_ratio[0] / 0.02 - 1) < 1e-7)
    True
    """
    f = np.asarray(f_hz, dtype=float)
    H = np.asarray(frf, dtype=complex)
    if H.ndim == 1:
        H = H[:, None]
    peaks = peak_pick(f, H, f_min, f_max, count, kind)
    f, H = curve_fit_band(f, H, f_min, f_max)
    w = 2 * np.pi * f
    Y = H * (1j * w[:, None]) ** (1 - ("receptance", "mobility", "accelerance").index(kind))
    wns, zetas, constants = [], [], []
    for f0, z0 in zip(peaks.f_hz, peaks.damping_ratio):
        wn0 = 2 * np.pi * f0
        near = np.flatnonzero(np.abs(w - wn0) <= BAND * z0 * wn0)
        if len(near) < MIN_POINTS:
            near = np.sort(np.argsort(np.abs(w - wn0))[:MIN_POINTS])
        if len(near) < MIN_POINTS:
            raise InputError(f"the mode at {f0:.6g} Hz has {len(near)} points near its peak: a circle fit "
                             f"needs {MIN_POINTS}; give more frequencies")
        circles = [fit_circle(Y[near, j]) for j in range(Y.shape[1])]
        ref = int(np.argmax([r for _, r in circles]))
        centre, _ = circles[ref]
        phi = np.angle(Y[near, ref] - centre)
        wn, zeta_law, psi = _fit_angles(w[near], phi, wn0, z0)
        zeta = pair_damping(w[near], np.angle(np.exp(1j * (phi - psi))), wn)
        zeta = zeta if np.isfinite(zeta) and zeta > 0 else zeta_law
        law = _angle_law(w[near], wn, zeta)
        C = []
        for j, (c_j, r_j) in enumerate(circles):
            psi_j = np.angle(np.sum(np.exp(1j * (np.angle(Y[near, j] - c_j) - law))))
            C.append(2 * zeta * wn * 2 * r_j * np.exp(1j * psi_j))
        wns.append(wn)
        zetas.append(zeta)
        constants.append(C)
    wn_a, zeta_a = np.array(wns), np.array(zetas)
    C_a = np.array(constants, dtype=complex).T.reshape(H.shape[1], len(wns))
    poles = wn_a * (-zeta_a + 1j * np.sqrt(np.clip(1 - zeta_a**2, 0, None)))
    power = ("receptance", "mobility", "accelerance").index(kind)
    peak = np.abs(C_a) / (2 * zeta_a * wn_a**2)[None, :] * (wn_a**power)[None, :]
    return FittedModes(wn_a / (2 * np.pi), zeta_a, normalised_shapes(C_a), peak, "circle", C_a, None, None,
                       poles)
