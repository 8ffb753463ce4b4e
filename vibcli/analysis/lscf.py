"""Modal parameters from an FRF by LSCF poles, a stability chart and LSFD modal constants.

**LSCF** (the least-squares complex-frequency estimator, Guillaume, Verboven et al. 2003; Peeters
et al. 2004; sdypy-EMA's ``lscf``), one input, c outputs: every channel's FRF in the band is the
ratio of polynomials in the z-domain with a common denominator,

  H_o(ω) ≈ B_o(Ω)/A(Ω),  Ω = e^(−iωΔt),  Δt = 1/(2·f_max),  A(Ω) = Σ_{j=0}^{d} α_j Ω^j,

with real coefficients; the linearised error Σ_f |B_o(Ω) − H_o A(Ω)|² (unit weights) is minimised
over the numerators in closed form, leaving the reduced normal equations
(Σ_o T_o − S_oᵀR⁻¹S_o) α = 0 with α_d = 1, whose Toeplitz blocks are R = Re XᴴX, S_o = −Re XᴴH_oX,
T_o = Re Xᴴ|H_o|²X (X_{fj} = Ω_f^j).  The roots Ω_r of A give the poles s_r = −ln(Ω_r)/Δt, and
ωₙ = |s_r|, ζ = −Re s_r/|s_r|.  Model order n (1 … N) is a denominator of degree d = 2n (n pole
pairs), as sdypy-EMA's ``pol_order_high``.  Each pole's shape at its order is the numerators'
values B_o(Ω_r) across the channels (the residues up to a factor common to every channel).

**The stability chart**: a pole at order n is stable in frequency when the nearest pole of order
n − 1 is within 1 % of its frequency, in damping within 5 % of its ζ, in shape when the MAC of their
shapes is at least 0.98.  The poles chosen are at the highest order N: those stable in all three
through the last :data:`STABLE_RUN` orders, or (``count``) the K with the longest such run, or
(``near``) the stable pole nearest to each frequency given.

**LSFD** (least-squares frequency domain): with the chosen poles s_r fixed, each channel's FRF
(of its ``kind``: receptance, mobility (iω)¹ or accelerance (iω)² times the receptance) is fitted
by linear least squares as

  H(ω) = (iω)^p [ Σ_r (A_r/(iω − s_r) + Ā_r/(iω − s̄_r)) + U − L/ω² ],

A_r the residues, U the upper residual (the modes above the band, a constant receptance), L the
lower one (the modes below it, a mass line).  The modal constant is C_r = 2iω_d·A_r (ω_d = Im s_r),
real for a real mode: the receptance of one mode is C_r/(ωₙ² − ω² + 2iζωₙω).  Each mode's shape is
its constants across the channels, divided by the largest (so real for a real mode, the largest 1).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import numpy as np

from ..errors import InputError, ParameterError
from .mac import mac
from .modal_fit import KINDS, FittedModes, curve_fit_band, normalised_shapes

__all__ = ["LscfPoles", "lscf_poles", "stability", "lsfd", "StabilityChart", "lscf_fit", "LscfFit",
           "FREQUENCY_TOL", "DAMPING_TOL", "MAC_TOL", "STABLE_RUN", "DEFAULT_ORDER", "MAX_ORDER", "CHUNK",
           "kind_power"]

#: Stable in frequency: within this fraction of the frequency of the nearest pole of the order below.
FREQUENCY_TOL = 0.01
#: Stable in damping: within this fraction of its damping ratio.
DAMPING_TOL = 0.05
#: Stable in shape: a MAC of at least this with that pole's shape.
MAC_TOL = 0.98
#: A pole is chosen by default when stable in all three through this many orders below the highest.
STABLE_RUN = 5
#: The highest model order by default (pole pairs).
DEFAULT_ORDER = 30
#: The highest model order accepted (a denominator of degree 400: sdypy-EMA's examples stop at 100-odd).
MAX_ORDER = 200


def kind_power(kind: str) -> int:
    """The power p of iω that makes an FRF of type ``kind`` from the receptance: 0, 1 or 2."""
    return {"receptance": 0, "mobility": 1, "accelerance": 2}[kind]


@dataclass(frozen=True, eq=False)
class LscfPoles:
    """The poles of every model order.

    Attributes
    ----------
    orders : ndarray of int, shape (N,)
        Model orders 1 … N (pole pairs; the denominator's degree is twice it).
    poles : list of ndarray of complex, length N
        Order n's physical poles s (rad/s): Im s > 0, Re s < 0, frequency in the band, ascending.
    shapes : list of ndarray of complex, length N
        Order n's pole shapes, shape (c, m_n): the numerators at each pole (any scale).
    dt : float
        The z-domain's time step Δt = 1/(2 f_max) (s).
    """

    orders: np.ndarray
    poles: list[np.ndarray]
    shapes: list[np.ndarray]
    dt: float


#: Frequencies handled at once (the exponentials of the lags, LSFD's rows): memory is O(CHUNK × order),
#: never O(lines × order).
CHUNK = 8192


def _lags(omega: np.ndarray, H: np.ndarray, dt: float, degree: int) -> tuple[np.ndarray, ...]:
    """The Toeplitz generators: r[k] = Re Σ e^{iωkΔt}, s_o[k] = −Re Σ H_o e^{iωkΔt} (k = −d … d) and
    t[k] = Re Σ_o Σ |H_o|² e^{iωkΔt} (k = 0 … d), summed CHUNK frequencies at a time."""
    k = np.arange(degree + 1)
    r = np.zeros(degree + 1, complex)
    t = np.zeros(degree + 1, complex)
    sp = np.zeros((H.shape[1], degree + 1), complex)
    sm = np.zeros((H.shape[1], degree + 1), complex)
    for a in range(0, len(omega), CHUNK):
        E = np.exp(1j * np.outer(omega[a:a + CHUNK] * dt, k))  # (chunk, d + 1)
        h = H[a:a + CHUNK]
        r += E.sum(axis=0)
        t += np.sum(np.abs(h) ** 2, axis=1) @ E
        sp += h.T @ E  # Σ H e^{iωkΔt}
        sm += h.T @ E.conj()  # Σ H e^{−iωkΔt}
    return r.real, -sp.real, -sm.real, t.real


def _toeplitz(first_col: np.ndarray, first_row: np.ndarray) -> np.ndarray:
    n = len(first_col)
    i = np.arange(n)
    d = i[:, None] - i[None, :]
    return np.where(d >= 0, first_col[np.abs(d)], first_row[np.abs(d)])


def lscf_poles(f_hz, frf, order: int) -> LscfPoles:
    """LSCF poles of every model order 1 … ``order`` (see the module docstring).

    Parameters
    ----------
    f_hz : array_like, shape (N_f,)
        Frequencies of the band (Hz), strictly increasing.
    frf : array_like of complex, shape (N_f, c)
    order : int
        The highest model order (pole pairs), at least 2.

    Returns
    -------
    LscfPoles
    """
    f = np.asarray(f_hz, dtype=float)
    H = np.asarray(frf, dtype=complex)
    if H.ndim == 1:
        H = H[:, None]
    if not 2 <= order <= MAX_ORDER:
        raise ParameterError("order", f"must be from 2 to {MAX_ORDER}, got {order}")
    degree = 2 * order
    if len(f) <= degree:
        raise InputError(f"{len(f)} frequencies in the band: LSCF of order {order} (a denominator of degree "
                         f"{degree}) needs more than {degree}; lower --order or widen the band")
    dt = 1.0 / (2.0 * f[-1])
    omega = 2 * np.pi * f
    r, sp, sm, t = _lags(omega, H, dt, degree)
    # (X^H X)_{jk} = Σ e^{iω(j−k)Δt}: column lag j − k ≥ 0 reads r[j − k]; S_{jk} = −Re Σ H e^{iω(j−k)Δt}
    R = _toeplitz(r, r)
    S = [_toeplitz(sp[o], sm[o]) for o in range(H.shape[1])]
    T = _toeplitz(t, t)
    poles, shapes = [], []
    top = 2 * np.pi * f[-1]
    low = 2 * np.pi * f[0]
    for n in range(1, order + 1):
        d = 2 * n
        Rn = R[:d + 1, :d + 1]
        Sn = np.stack([s[:d + 1, :d + 1] for s in S])  # (c, d+1, d+1)
        RinvS = np.linalg.solve(Rn, Sn)  # (c, d+1, d+1)
        M = T[:d + 1, :d + 1] - np.tensordot(Sn, RinvS, axes=([0, 1], [0, 1]))  # Σ_o S_oᵀ R⁻¹ S_o
        alpha = np.append(np.linalg.solve(M[:d, :d], -M[:d, d]), 1.0)
        beta = -RinvS @ alpha  # (c, d+1): numerator coefficients
        roots = np.roots(alpha[::-1])
        with np.errstate(all="ignore"):
            s = -np.log(roots.astype(complex)) / dt
        wn = np.abs(s)
        keep = np.isfinite(s) & (s.imag > 0) & (s.real < 0) & (wn >= low) & (wn <= top)
        s, z = s[keep], roots[keep]
        order_of = np.argsort(np.abs(s))
        s, z = s[order_of], z[order_of]
        powers = z[None, :] ** np.arange(d + 1)[:, None]  # (d+1, m)
        poles.append(s)
        shapes.append(beta @ powers)
    return LscfPoles(np.arange(1, order + 1), poles, shapes, dt)


@dataclass(frozen=True, eq=False)
class StabilityChart:
    """Each pole's stability against the order below.

    Attributes
    ----------
    order, f_hz, damping_ratio : ndarray, shape (P,)
        Every physical pole of every order: its order, frequency (Hz) and damping ratio.
    stable_f, stable_damping, stable_shape : ndarray of bool, shape (P,)
        Stable in frequency (within FREQUENCY_TOL), in damping (DAMPING_TOL, and stable in frequency)
        and in shape (MAC ≥ MAC_TOL, and stable in both).
    run : ndarray of int, shape (P,)
        How many orders below this one the pole is stable in all three without a break.
    """

    order: np.ndarray
    f_hz: np.ndarray
    damping_ratio: np.ndarray
    stable_f: np.ndarray
    stable_damping: np.ndarray
    stable_shape: np.ndarray
    run: np.ndarray


def stability(result: LscfPoles) -> StabilityChart:
    """The stability of every pole against the poles of the order below (see the module docstring)."""
    orders, freqs, zetas, all_flags, all_runs = [], [], [], [], []
    previous: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None
    for n, s, shape in zip(result.orders, result.poles, result.shapes):
        wn = np.abs(s)
        zeta = -s.real / wn
        runs = np.zeros(len(s), dtype=int)
        flags = np.zeros((len(s), 3), dtype=bool)
        if previous is not None and len(previous[0]):
            pw, pz, pshape, pruns = previous
            for i in range(len(s)):
                j = int(np.argmin(np.abs(pw - wn[i])))
                sf = abs(pw[j] - wn[i]) <= FREQUENCY_TOL * wn[i]
                sd = sf and abs(pz[j] - zeta[i]) <= DAMPING_TOL * zeta[i]
                ss = sd and float(mac(shape[:, i], pshape[:, j])[0, 0]) >= MAC_TOL
                flags[i] = sf, sd, ss
                runs[i] = pruns[j] + 1 if ss else 0
        orders.append(np.full(len(s), int(n)))
        freqs.append(wn / (2 * np.pi))
        zetas.append(zeta)
        all_flags.append(flags)
        all_runs.append(runs)
        previous = (wn, zeta, shape, runs)
    flag = np.concatenate(all_flags) if all_flags else np.zeros((0, 3), dtype=bool)
    return StabilityChart(np.concatenate(orders).astype(int), np.concatenate(freqs), np.concatenate(zetas),
                          flag[:, 0], flag[:, 1], flag[:, 2], np.concatenate(all_runs).astype(int))


def lsfd(f_hz, frf, poles, kind: str = "receptance") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """LSFD: the residues of each channel at fixed poles, with upper and lower residuals.

    Parameters
    ----------
    f_hz : array_like, shape (N_f,)
    frf : array_like of complex, shape (N_f, c)
    poles : array_like of complex, shape (K,)
        s_r (rad/s), Im s_r > 0; their conjugates are added.
    kind : {"receptance", "mobility", "accelerance"}

    Returns
    -------
    modal_constants : ndarray of complex, shape (c, K)
        C_r = 2iω_d·A_r: the receptance of mode r is C_r/(ωₙ² − ω² + 2iζωₙω) for a real mode.
    upper, lower : ndarray of complex, shape (c,)
        The residuals U and L (receptance U − L/ω²).
    """
    f = np.asarray(f_hz, dtype=float)
    H = np.asarray(frf, dtype=complex)
    if H.ndim == 1:
        H = H[:, None]
    s = np.asarray(poles, dtype=complex)
    K = len(s)
    power = kind_power(kind)

    def rows(a: int) -> tuple[np.ndarray, np.ndarray]:
        """LSFD's real rows (real parts, then imaginary) for frequencies a … a + CHUNK: (X, Y)."""
        jw = 2j * np.pi * f[a:a + CHUNK]
        # real unknowns per channel: Re A_r, Im A_r, Re U, Im U, Re L, Im L
        below, above = 1 / (jw[:, None] - s[None, :]), 1 / (jw[:, None] - s.conj()[None, :])
        ones = np.ones_like(jw)
        basis = np.column_stack([below + above, 1j * (below - above), ones, 1j * ones, -1 / jw.imag**2,
                                 -1j / jw.imag**2]) * (jw**power)[:, None]
        h = H[a:a + CHUNK]
        return np.vstack([basis.real, basis.imag]), np.vstack([h.real, h.imag])

    # column scales (their norms), then the QR of [X/scale | Y] a chunk at a time (R stacked on each new
    # block: the triangle of the whole matrix, whose least squares are the whole matrix's)
    scale = np.sqrt(sum(np.sum(rows(a)[0] ** 2, axis=0) for a in range(0, len(f), CHUNK)))
    scale[scale == 0] = 1.0
    R = np.zeros((0, 2 * K + 4 + H.shape[1]))
    for a in range(0, len(f), CHUNK):
        X, Y = rows(a)
        R = cast(np.ndarray, np.linalg.qr(np.vstack([R, np.column_stack([X / scale, Y])]), mode="r"))
    n = 2 * K + 4
    coef = np.linalg.lstsq(R[:n, :n], R[:n, n:], rcond=None)[0] / scale[:, None]  # (2K + 4, c)
    A = coef[:K] + 1j * coef[K:2 * K]
    upper = coef[2 * K] + 1j * coef[2 * K + 1]
    lower = coef[2 * K + 2] + 1j * coef[2 * K + 3]
    constants = 2j * s.imag[:, None] * A
    return constants.T, upper, lower


@dataclass(frozen=True, eq=False)
class LscfFit:
    """An LSCF fit: the modes chosen, every order's poles and their stability.

    Attributes
    ----------
    modes : FittedModes
        ``method`` ``"lscf"``, with modal constants, residuals and poles.
    poles : LscfPoles
    chart : StabilityChart
    f_hz : ndarray, shape (N_f,)
        The band's frequencies.
    frf : ndarray of complex, shape (N_f, c)
        The band's FRF.
    """

    modes: FittedModes
    poles: LscfPoles
    chart: StabilityChart
    f_hz: np.ndarray
    frf: np.ndarray


def _peak_terms(constants: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Each mode's size: ‖C_r‖ over its channels / (2ζωₙ²) (its receptance's peak), shape (K,)."""
    return np.linalg.norm(constants, axis=0) / (2 * np.abs(s.real) * np.abs(s))


def _choose(f: np.ndarray, H: np.ndarray, top: np.ndarray, runs: np.ndarray, order: int, count: int | None,
            wanted: np.ndarray | None, kind: str) -> np.ndarray:
    """The indices of the poles of the highest order chosen (see :func:`lscf_fit`)."""
    stable = np.flatnonzero(runs >= min(STABLE_RUN, order - 1))
    if wanted is not None:
        pool = stable if len(stable) else np.arange(len(top))
        f_top = np.abs(top) / (2 * np.pi)
        chosen = np.array([pool[int(np.argmin(np.abs(f_top[pool] - x)))] for x in wanted], dtype=int)
        if len(set(chosen.tolist())) < len(chosen):
            twice = next(int(i) for i in chosen if list(chosen).count(i) > 1)
            raise InputError(f"two --near frequencies pick the same pole, at {f_top[twice]:.6g} Hz: give "
                             "one frequency per mode")
        return chosen
    if count is None:
        return stable
    if count > len(top):
        plural = "s" if len(top) != 1 else ""
        raise InputError(f"--modes {count}: order {order} has only {len(top)} pole{plural} in the band; "
                         "raise --order or widen the band")
    size = _peak_terms(lsfd(f, H, top, kind)[0], top)
    ranked = sorted(range(len(top)), key=lambda i: (-runs[i], -size[i]))
    return np.array(ranked[:count], dtype=int)


def lscf_fit(f_hz, frf, order: int = DEFAULT_ORDER, f_min: float | None = None, f_max: float | None = None,
             count: int | None = None, near=None, kind: str = "receptance") -> LscfFit:
    """Modes of an FRF by LSCF poles and LSFD constants (see the module docstring).

    Parameters
    ----------
    f_hz : array_like, shape (N_f,)
        Frequencies (Hz), strictly increasing.
    frf : array_like of complex, shape (N_f,) or (N_f, c)
    order : int
        The highest model order N (pole pairs; the denominator's degree is 2N), at least 2.
    f_min, f_max : float, optional
        The band fitted (Hz).
    count : int, optional
        The K poles of order N stable through the most orders (ties: the largest peak).
    near : sequence of float, optional
        For each frequency (Hz, inside the band), the stable pole of order N nearest to it (any pole
        of that order when none is stable).
    kind : {"receptance", "mobility", "accelerance"}

    Returns
    -------
    LscfFit

    Examples
    --------
    >>> import numpy as np
    >>> f = np.linspace(1, 20, 2000)
    >>> w, wn, z = 2 * np.pi * f, 2 * np.pi * 10, 0.02
    >>> fit = lscf_fit(f, 1 / (wn**2 - w**2 + 2j * z * wn * w), order=10).modes
    >>> bool(abs(fit.f_hz[0] / 10 - 1) < 1e-8 and abs(fit.damping_ratio[0] / 0.02 - 1) < 1e-6)
    True
    """
    f = np.asarray(f_hz, dtype=float)
    H = np.asarray(frf, dtype=complex)
    if H.ndim == 1:
        H = H[:, None]
    if f.ndim != 1 or H.ndim != 2 or H.shape[0] != len(f):
        raise ParameterError("frf", f"needs one value per frequency per channel, got {len(f)} frequencies "
                             f"and shape {H.shape}")
    if kind not in KINDS:
        raise ParameterError("kind", f"must be one of {', '.join(KINDS)}, got {kind!r}")
    if count is not None and count < 1:
        raise ParameterError("count", f"must be at least 1, got {count}")
    if count is not None and near is not None:
        raise ParameterError("near", "give either {count} or {near}, not both")
    f, H = curve_fit_band(f, H, f_min, f_max)
    wanted = None if near is None else np.asarray(near, dtype=float)
    if wanted is not None:
        outside = [x for x in wanted if not f[0] <= x <= f[-1]]
        if outside:
            raise ParameterError("near", f"{outside[0]:g} Hz is outside the band fitted, {f[0]:g} to "
                                 f"{f[-1]:g} Hz")
    result = lscf_poles(f, H, order)
    chart = stability(result)
    top = result.poles[-1]
    runs = chart.run[chart.order == order]
    chosen = _choose(f, H, top, runs, order, count, wanted, kind) if len(top) else np.zeros(0, dtype=int)
    chosen = np.sort(chosen)
    s = top[chosen]
    constants, upper, lower = lsfd(f, H, s, kind) if len(s) else (np.zeros((H.shape[1], 0), complex),
                                                                  np.zeros(H.shape[1], complex),
                                                                  np.zeros(H.shape[1], complex))
    wn = np.abs(s)
    peak = np.abs(constants) / (2 * np.abs(s.real) * wn)[None, :] * (wn ** kind_power(kind))[None, :]
    modes = FittedModes(wn / (2 * np.pi), -s.real / np.where(wn > 0, wn, 1.0), normalised_shapes(constants),
                        peak, "lscf", constants, upper, lower, s)
    return LscfFit(modes, result, chart, f, H)
