"""Frequency response functions of a system: the grid, H(ω), and its features.

:func:`frf` is the receptance X/F of every DOF for a unit force on one (or the transmissibility X/Y
under support motion); :func:`frf_features` names its resonances, antiresonances and other minima:
for an undamped system exactly (the natural frequencies, where |H| = ∞, and the zeros of H, the
roots of Cramer's numerator det(K − ω²M with column i replaced by the load)), for a damped one
refined between grid points, a minimum being an antiresonance when an undamped zero lies within
its half-power band.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, VibError
from ..model import checks
from ..model.support import ground_connections, influence
from ..model.system import System
from .damped import damped_modes, damping_matrix
from .forced import load_response, receptance
from .hysteretic import complex_stiffness_response, hysteretic_modes, is_hysteretic, structural_damping
from .modal import modal_analysis
from .numerics import solver_errors
from .participation import influence_vector
from .rotor import rotor_receptance, spinning

__all__ = ["frf", "frequency_grid", "FrfExtrema", "frf_extrema", "FrfFeature", "frf_features",
           "undamped_zeros", "base_axis", "base_vectors", "FRF_TYPES", "frf_of_type", "MAX_POINTS",
           "MAX_VALUES", "MAX_F_HZ"]

#: The types of a force FRF, by name: the power p of iω in (iω)ᵖ·H, H the receptance X/F (m/N) —
#: mobility V/F = iωH (m/(N·s)), accelerance A/F = −ω²H (m/(N·s²)).
FRF_TYPES: dict[str, int] = {"receptance": 0, "mobility": 1, "accelerance": 2}


def frf_of_type(H: object, f_hz: object, type: str = "receptance") -> np.ndarray:
    """A receptance as the FRF of another type: (iω)ᵖ·H, p = :data:`FRF_TYPES` [``type``].

    Parameters
    ----------
    H : array_like of complex, shape (N,) or (N, k)
        The receptance X/F (m/N, rad/(N·m)) on the grid ``f_hz``, one row per frequency.
    f_hz : array_like, shape (N,)
        The frequencies (Hz).
    type : str
        ``"receptance"`` (H itself), ``"mobility"`` (iωH, velocity over force, m/(N·s)) or
        ``"accelerance"`` (−ω²H, acceleration over force, m/(N·s²)).

    Returns
    -------
    ndarray of complex, the shape of ``H``

    Raises
    ------
    ParameterError
        Naming ``type``: none of the three.

    Examples
    --------
    >>> frf_of_type([[2.0 + 0j]], [1 / (2 * math.pi)], "accelerance").tolist()  # ω = 1 rad/s
    [[(-2+0j)]]
    """
    if type not in FRF_TYPES:
        raise ParameterError("type", f"must be one of {', '.join(FRF_TYPES)}, got {type!r}")
    H = np.asarray(H)
    if FRF_TYPES[type] == 0:
        return H.astype(complex)
    iw = 2j * math.pi * np.asarray(f_hz, dtype=float)
    iw = iw.reshape((-1,) + (1,) * (H.ndim - 1))
    return H * iw ** FRF_TYPES[type]


@dataclass(frozen=True, eq=False)
class FrfExtrema:
    """Local extrema of |H(ω)|.

    Attributes
    ----------
    index : ndarray of int, shape (p,)
        Grid indices of the local extrema (interior points only).
    omega : ndarray, shape (p,)
        Refined frequencies (rad/s): the vertex of the parabola through log|H| at the extremum
        and its two neighbours (the grid frequency where |H| is exactly 0).
    magnitude : ndarray, shape (p,)
        |H| at the vertex, exp of the parabola's value there (same unit as the input).
    """

    index: np.ndarray
    omega: np.ndarray
    magnitude: np.ndarray


def _refine(omega: np.ndarray, logm: np.ndarray, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x0, x1, x2 = omega[idx - 1], omega[idx], omega[idx + 1]
    y0, y1, y2 = logm[idx - 1], logm[idx], logm[idx + 1]
    with np.errstate(invalid="ignore", divide="ignore"):
        f01 = (y1 - y0) / (x1 - x0)
        f12 = (y2 - y1) / (x2 - x1)
        a = (f12 - f01) / (x2 - x0)
        xv = np.where(a != 0, (x0 + x1) / 2 - f01 / (2 * a), x1)
        yv = y0 + f01 * (xv - x0) + a * (xv - x0) * (xv - x1)
    ok = np.isfinite(xv) & np.isfinite(yv)
    xv = np.clip(np.where(ok, xv, x1), x0, x2)
    yv = np.where(ok, yv, y1)
    return xv, np.exp(yv)


def frf_extrema(omega: object, magnitude: object) -> tuple[FrfExtrema, FrfExtrema]:
    """Resonance peaks and anti-resonances of one FRF magnitude curve.

    Parameters
    ----------
    omega : array_like, shape (N,)
        Strictly increasing frequencies (rad/s).
    magnitude : array_like, shape (N,)
        |H| on that grid (complex values are replaced by their modulus).

    Returns
    -------
    peaks, antiresonances : FrfExtrema
        Interior local maxima (m[i−1] < m[i] ≥ m[i+1]) and minima (m[i−1] > m[i] ≤ m[i+1]),
        refined by a parabola through log|H| at three points.
    """
    try:
        w = np.asarray(omega, dtype=float)
        m = np.abs(np.asarray(magnitude))
        m = m.astype(float)
    except (TypeError, ValueError):
        raise VibError("omega and magnitude must be arrays of numbers") from None
    if w.ndim != 1 or m.shape != w.shape:
        raise VibError(f"omega and magnitude must be 1-D of equal length, got {w.shape} and {m.shape}")
    if not (np.isfinite(w).all() and np.isfinite(m).all()):
        raise VibError("omega and magnitude must be finite")
    if w.size > 1 and not (np.diff(w) > 0).all():
        raise VibError("the frequencies omega must be strictly increasing")
    with np.errstate(divide="ignore"):
        logm = np.log(m)
    left, mid, right = m[:-2], m[1:-1], m[2:]
    out = []
    for mask in ((left < mid) & (mid >= right), (left > mid) & (mid <= right)):
        idx = np.flatnonzero(mask) + 1
        xv, mv = _refine(w, logm, idx)
        zero = m[idx] == 0
        out.append(FrfExtrema(idx, np.where(zero, w[idx], xv), np.where(zero, 0.0, mv)))
    return out[0], out[1]


#: Most frequencies of one FRF grid, and most values (frequencies × DOFs) it may hold: some 64
#: bytes each are in memory at once (H, its magnitude and phase, the CSV block), 640 MB at most.
MAX_POINTS = 10_000_000
MAX_VALUES = 10_000_000
#: Highest frequency (Hz) of a grid: 2π·f must stay finite, with room for ω² (well within double range).
MAX_F_HZ = 1e150


def frequency_grid(system: object, f_min: float | None = None, f_max: float | None = None,
                   points: int = 2000, log: bool = False, dofs: int | None = None) -> np.ndarray:
    """The frequencies of an FRF, in Hz, shape (points,), both ends exactly as given.

    Parameters
    ----------
    system : System or array_like
        A system (its undamped natural frequencies set the defaults) or the natural
        frequencies ω (rad/s) themselves.
    f_min, f_max : float, optional
        The ends (Hz).  Default: from ω₁/(4π), a quarter of the lowest natural frequency, to
        2·ωₙ/(2π), twice the highest; 0.01 to 1 Hz for a system with no elastic mode.
    points : int
        How many frequencies (2 … ``MAX_POINTS``).
    log : bool
        Space them geometrically (needs f_min > 0).
    dofs : int, optional
        How many DOFs the FRF will hold per frequency (default: the system's n): points × dofs
        is bounded by ``MAX_VALUES``.

    Raises
    ------
    ParameterError
        Naming ``f_min``, ``f_max`` or ``points``: non-finite or negative frequencies, f_max above
        ``MAX_F_HZ``, f_min ≥ f_max, fewer than 2 points or more than ``MAX_POINTS``, more than
        ``MAX_VALUES`` values.
    """
    if isinstance(system, System) and dofs is None:
        dofs = system.n
    dofs = 1 if dofs is None else dofs
    if not 2 <= points <= MAX_POINTS:  # before the modes are computed
        raise ParameterError("points", f"must be between 2 and {MAX_POINTS:.0e}, got {points}")
    if points * max(dofs, 1) > MAX_VALUES:
        raise ParameterError("points", f"{points} frequencies × {dofs} DOFs = {points * dofs:.3g} values; "
                             f"at most {MAX_VALUES:.0e} (ask for fewer points, or one DOF)")
    if isinstance(system, System):
        omega_n = modal_analysis(system).omega_n
    else:
        omega_n = np.asarray(system, dtype=float)
    elastic = omega_n[omega_n > 0]
    if f_min is None:
        f_min = float(elastic.min()) / (4 * math.pi) if elastic.size else 0.01
    if f_max is None:
        f_max = 2 * float(omega_n.max()) / (2 * math.pi) if elastic.size else 1.0
    for name, value in (("f_min", f_min), ("f_max", f_max)):
        if not math.isfinite(value) or value < 0 or (name == "f_max" and value == 0):
            raise ParameterError(name, f"must be a {'positive' if name == 'f_max' else 'non-negative'} "
                                 f"finite frequency in Hz, got {value:g}")
    if f_max > MAX_F_HZ:
        raise ParameterError("f_max", f"{{f_max}} = {f_max:g} Hz is above {MAX_F_HZ:g} Hz")
    if f_min >= f_max:
        raise ParameterError("f_min", f"{{f_min}} ({f_min:g} Hz) must be below {{f_max}} ({f_max:g} Hz)")
    if log and f_min <= 0:
        raise ParameterError("f_min", "a logarithmic grid needs {f_min} > 0")
    f = np.geomspace(f_min, f_max, points) if log else np.linspace(f_min, f_max, points)
    f[0], f[-1] = f_min, f_max  # both ends exactly
    return f


def base_axis(system, base: bool | str) -> str | None:
    """The axis (``"x"``, ``"y"``, ``"z"``) along which the ground of a model of rigid bodies
    translates under support motion ``base`` (True: the model's only translation axis), or None
    for a network (its support moves along its springs).

    Parameters
    ----------
    system : System
    base : bool or str
        True, or an axis for a model of bodies.

    Raises
    ------
    ParameterError
        Naming ``base``: no axis for a model of bodies that translates along several, an axis
        for a network, or a value that is none of these.
    """
    if system.geometry is None:
        if base is not True:
            raise ParameterError("base", "an axis is for a model of rigid bodies; a network's support moves "
                                 "along its springs (base=True)")
        return None
    if base is True:
        axes = sorted({c for b in system.geometry.bodies for c in b.dofs if c in "xyz"})
        if len(axes) != 1:
            raise ParameterError("base", "moves the ground of a model of rigid bodies along one axis: give "
                                 f"x, y or z (this model translates along {', '.join(axes) or 'none'})")
        return axes[0]
    if base not in ("x", "y", "z"):
        raise ParameterError("base", f"must be True or an axis x, y or z, got {base!r}")
    return base


def base_vectors(system, base: bool | str = True,
                 C: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The load of a unit support motion: (k_g, c_g), each (n,), so that ground motion Y·e^{iΩt}
    drives the DOFs with (k_g + iΩc_g)·Y.

    For a network, the total spring (N/m) and damper (N·s/m) constants from each DOF to ground;
    for a model of rigid bodies, a rigid translation of the ground along :func:`base_axis`
    (through every spring and damper attached to ground, at its point and angle).  A damping
    matrix, modal and Rayleigh damping act on the deformation x − r·y instead: their c_g is C·r,
    r the DOFs' rigid motion with the ground (:func:`vibcli.model.support.ground_connections`;
    for bodies :func:`vibcli.analysis.participation.influence_vector` along the axis).

    Parameters
    ----------
    system : System
    base : bool or str
        True, or the axis (``"x"``, ``"y"``, ``"z"``) of a model of bodies.
    C : ndarray, shape (n, n), optional
        The damping matrix (default: the system's, :func:`vibcli.analysis.damped.damping_matrix`).

    Raises
    ------
    ParameterError
        Naming ``base``: the matrix form, nothing attached to ground, or a bad axis.
    """
    axis = base_axis(system, base)
    damping = system.damping
    if damping is not None and damping.on_deformation and C is None:
        C = damping_matrix(system)
    if axis is not None:
        k_g, c_g = system.geometry.base_vectors(axis)
        if damping is not None and damping.on_deformation:
            c_g = C @ influence_vector(system, axis)
    elif not system.is_network:
        raise ParameterError("base", "base motion needs the network form (springs to ground)")
    else:
        k_g, c_g = ground_connections(system, C)
    if not (k_g.any() or c_g.any()):
        what = "base motion moves ground, but nothing is attached to ground" if axis is None else \
            f"base motion moves ground along {axis}, but nothing attached to ground acts along it"
        raise ParameterError("base", what)
    return k_g, c_g


def frf(system, input: str | int | None = None, f_hz: object = None, base: bool | str = False,
        type: str = "receptance") -> np.ndarray:
    """The steady-state frequency response of every DOF.

    Parameters
    ----------
    system : System
    input : str or int, optional
        The DOF (name, or 0-based index) where a unit harmonic force acts; default the first.
    f_hz : array_like, shape (N,), optional
        Frequencies in Hz, ≥ 0; default :func:`frequency_grid` of the system (2000 points
        from a quarter of the lowest to twice the highest natural frequency).
    base : bool or str
        Transmissibility X/Y under harmonic support motion instead (through the springs and
        dampers to ground, and C·r for modal and Rayleigh damping, which act on the motion
        relative to the ground: :func:`base_vectors`): True for a network; for a model of rigid
        bodies a rigid translation of the ground along an axis, ``"x"``, ``"y"`` or ``"z"``
        (True: its only translation axis).  X/Y of a rotation is in rad/m.
    type : str
        For a force: ``"receptance"`` X/F, ``"mobility"`` V/F = iωX/F or ``"accelerance"``
        A/F = −ω²X/F (:func:`frf_of_type`).  Under ``base`` only the receptance's place holds:
        the transmissibility X/Y is also the ratio of the velocities and of the accelerations.

    Returns
    -------
    H : ndarray of complex, shape (N, n_dof)
        Receptance Hᵢ,input(ω) in m/N (rad/(N·m)): x = Re(H F e^{iωt}) — mobility in m/(N·s),
        accelerance in m/(N·s²); or, with ``base``, the dimensionless transmissibility Xᵢ/Y
        (|·| the amplitude ratio, arg the phase lead).

    Raises
    ------
    VibError
        An undamped natural frequency on the grid (the response is unbounded there), a bad DOF,
        base motion on a system with nothing attached to ground.

    Examples
    --------
    >>> import vibcli
    >>> H = vibcli.frf(vibcli.default_system(), input="m1", f_hz=[0.0])
    >>> H.real.round(6).tolist()  # the static compliance K⁻¹ e₁ (m/N)
    [[1.0, 1.0]]
    """
    if type not in FRF_TYPES:
        raise ParameterError("type", f"must be one of {', '.join(FRF_TYPES)}, got {type!r}")
    if base and type != "receptance":
        raise ParameterError("type", "is for a force input; under base motion the transmissibility X/Y is "
                             "also the ratio of the velocities and of the accelerations")
    system.require_linear("the frequency response")
    checks.dense_size(system, "the frequency response")
    f = frequency_grid(system) if f_hz is None else checks.frequencies(f_hz, "f_hz")
    omega = 2 * math.pi * f
    M, K = system.mass_matrix, system.stiffness_matrix
    D = structural_damping(system)  # hysteretic damping: the complex stiffness K + iD, no C
    C = damping_matrix(system) if D is None else None
    C = np.zeros_like(M) if C is None else C
    if spinning(system) is not None:  # a rotor at its speed: H = (K − ω²M + iω(C + ΩG))⁻¹
        if base:
            raise ParameterError("base", "is not available for a spinning rotor (a force input only)")
        i = 0 if input is None else system.dof_index(input, parameter="input")
        return frf_of_type(rotor_receptance(system, i, omega, K=None if D is None else K + 1j * D), f, type)
    if base:
        if input is not None:
            raise ParameterError("input", "base excites the support; input goes with a force")
        k_g, c_g = base_vectors(system, base, C)
        if D is not None:  # D acts on the deformation, as K does: the ground's motion loads with (K + iD)·r
            d_g = D @ _rigid_motion(system, base)
            return complex_stiffness_response(M, C, K + 1j * D, omega, k_g + 1j * d_g, c_g)
        with solver_errors():  # ground couplings of any sign (points, angles, rotations; C·r)
            return load_response(M, C, K, k_g, c_g, omega, rigid=system.rigid_modes)
    i = 0 if input is None else system.dof_index(input, parameter="input")
    if D is not None:
        unit = np.zeros(system.n)
        unit[i] = 1.0
        return frf_of_type(complex_stiffness_response(M, C, K + 1j * D, omega, unit), f, type)
    with solver_errors():
        H = receptance(M, C, K, omega, i, rigid=system.rigid_modes)
    return frf_of_type(H, f, type)


def _rigid_motion(system, base: bool | str) -> np.ndarray:
    """r, shape (n,): the DOFs' motion with a unit rigid motion of the ground (along the axis of a
    model of bodies)."""
    axis = base_axis(system, base)
    return influence(system) if axis is None else influence_vector(system, axis)


def undamped_zeros(K: np.ndarray, M: np.ndarray, load: np.ndarray, dof: int) -> np.ndarray:
    """The frequencies ω (rad/s, ascending) where the undamped response of ``dof`` to the load
    vector ``load`` is exactly zero: by Cramer's rule X_dof = det(A_dof)/det(A), A = K − ω²M and
    A_dof is A with column ``dof`` replaced by ``load``, so the zeros are the finite, real,
    positive eigenvalues λ = ω² of the pencil (K with that column := load, M with it := 0)."""
    import scipy.linalg

    Kd, Md = K.astype(float).copy(), M.astype(float).copy()
    Kd[:, dof], Md[:, dof] = load, 0.0
    if K.shape[0] == 1:  # X = load/(K − ω²M): no zero
        return np.zeros(0)
    with np.errstate(all="ignore"):
        lam: np.ndarray = scipy.linalg.eigvals(Kd, Md)
    scale = max(float(np.abs(lam[np.isfinite(lam)]).max(initial=0.0)), 1e-300)
    keep = np.isfinite(lam) & (np.abs(lam.imag) <= 1e-9 * scale) & (lam.real > 1e-12 * scale)
    return np.sqrt(np.sort(lam.real[keep]))


@dataclass(frozen=True)
class FrfFeature:
    """A named point of one DOF's |H(ω)|.

    ``kind``: ``"resonance"`` (an undamped natural frequency: |H| = ∞, exact), ``"peak"`` (a
    damped resonance peak, refined between grid points), ``"antiresonance"`` (a zero of H —
    exact when undamped, |H| = 0 — or, damped, a minimum within the half-power band of an
    undamped zero) or ``"minimum"`` (a local minimum that is no zero).  ``omega_rad_s`` in
    rad/s, ``magnitude`` in the unit of H; ``exact`` says whether it is a root, not a grid value.
    """

    dof: str
    kind: str
    omega_rad_s: float
    magnitude: float
    exact: bool = False


def _load_vector(system, input_index: int | None, base: bool | str) -> np.ndarray:
    if base:
        C = np.zeros((system.n, system.n)) if is_hysteretic(system) else None  # (hysteretic: no C)
        return base_vectors(system, base, C)[0]
    load = np.zeros(system.n)
    load[input_index] = 1.0
    return load


def frf_features(system, H: np.ndarray, f_hz: object, input: str | int | None = None,
                 base: bool | str = False, dofs: Iterable[int] | None = None) -> list[FrfFeature]:
    """The resonances, antiresonances and other minima of |H| for each DOF asked for.

    Parameters
    ----------
    system : System
    H : ndarray, shape (N, n)
        :func:`frf` of the system on ``f_hz`` for that ``input`` (or ``base``), of any type: the
        features are those of the |H| given (a damped mobility peaks at another frequency than
        its receptance), found and refined on its grid alike.
    f_hz : array_like, shape (N,)
        The grid (Hz), increasing.
    input, base :
        As for :func:`frf`.
    dofs : sequence of int, optional
        0-based DOFs to describe (default all).

    Returns
    -------
    list of FrfFeature
        Per DOF in ascending frequency.  An undamped system's resonances are its natural
        frequencies in the grid's range (where the mode moves both the input and the DOF) and its
        antiresonances the exact zeros of H; a damped system's come from the grid.
    """
    f = np.asarray(f_hz, dtype=float)
    omega = 2 * math.pi * f
    lo, hi = float(omega[0]), float(omega[-1])
    which = range(system.n) if dofs is None else [int(i) for i in dofs]
    i_in = None if base else (0 if input is None else system.dof_index(input, parameter="input"))
    if spinning(system) is not None:  # a rotor at its speed: its whirl is not M, K's modes; from the grid
        return _grid_features(system, H, omega, which)
    load = _load_vector(system, i_in, base)
    K, M = system.stiffness_matrix, system.mass_matrix
    damping = structural_damping(system) if is_hysteretic(system) else damping_matrix(system)
    damped = damping is not None and np.abs(damping).max() > 0
    modal = modal_analysis(system, "mass")
    participation = modal.mode_shapes.T @ load  # φⱼᵀ load: 0 where the load cannot excite mode j
    # Cramer's numerator also vanishes at the frequency of a mode the load does not excite (det A
    # is 0 there and X finite): such a root is no zero of H (a decoupled coordinate, a symmetric
    # layout of mounts).
    idle = modal.omega_n[np.abs(participation) <= 1e-9 * max(float(np.abs(participation).max(initial=0)),
                                                             1e-300)]
    out: list[FrfFeature] = []
    band = None  # the half-power band, from the damped modes (computed once, if needed)
    reach = float(np.abs(H).max(initial=0.0))
    for i in which:
        dof = system.dofs[i]
        if not np.abs(H[:, i]).max(initial=0.0) > 1e-12 * reach:
            continue  # the input never moves this DOF (a decoupled coordinate): no feature
        zeros = undamped_zeros(K, M, load, i)
        if idle.size and zeros.size:
            zeros = zeros[np.abs(zeros[:, None] - idle[None, :]).min(axis=1) > 1e-7 * zeros]
        peaks, minima = frf_extrema(omega, np.abs(H[:, i]))
        found: list[FrfFeature] = []
        if damped:
            found += [FrfFeature(dof, "peak", float(w), float(m)) for w, m in zip(peaks.omega,
                                                                                  peaks.magnitude)]
            band = band if band is not None else _half_power(system)
            for w, m in zip(minima.omega, minima.magnitude):
                near = zeros[np.abs(zeros - w) <= band * max(w, 1e-300)] if zeros.size else zeros
                found.append(FrfFeature(dof, "antiresonance" if near.size else "minimum", float(w), float(m)))
        else:
            scale = float(np.abs(modal.mode_shapes).max())
            for j, w in enumerate(modal.omega_n):
                moves = abs(modal.mode_shapes[i, j]) > 1e-9 * scale and abs(participation[j]) > 1e-9 * scale
                if w > 0 and lo <= w <= hi and moves:
                    found.append(FrfFeature(dof, "resonance", float(w), math.inf, True))
            found += [FrfFeature(dof, "antiresonance", float(w), 0.0, True) for w in zeros if lo <= w <= hi]
            for w, m in zip(minima.omega, minima.magnitude):
                if not (zeros.size and np.min(np.abs(zeros - w)) <= 1e-3 * w):
                    found.append(FrfFeature(dof, "minimum", float(w), float(m)))
        out += sorted(found, key=lambda e: e.omega_rad_s)
    return out


def _grid_features(system, H: np.ndarray, omega: np.ndarray, which: Iterable[int]) -> list[FrfFeature]:
    """The peaks and minima of each |H| on its grid (refined between points), named by kind only."""
    out: list[FrfFeature] = []
    reach = float(np.abs(H).max(initial=0.0))
    for i in which:
        if not np.abs(H[:, i]).max(initial=0.0) > 1e-12 * reach:
            continue
        peaks, minima = frf_extrema(omega, np.abs(H[:, i]))
        found = [FrfFeature(system.dofs[i], "peak", float(w), float(m))
                 for w, m in zip(peaks.omega, peaks.magnitude)]
        found += [FrfFeature(system.dofs[i], "minimum", float(w), float(m))
                  for w, m in zip(minima.omega, minima.magnitude)]
        out += sorted(found, key=lambda e: e.omega_rad_s)
    return out


def _half_power(system) -> float:
    """The relative half-power bandwidth 2ζ of the most damped mode (at least 1 %); ηᵣ under
    hysteretic damping."""
    if is_hysteretic(system):
        eta = hysteretic_modes(system).loss_factor
        return max(float(eta[np.isfinite(eta)].max(initial=0.0)), 0.01)
    zeta = damped_modes(system).damping_ratio
    zeta = zeta[np.isfinite(zeta)]
    return max(2 * float(zeta.max(initial=0.0)), 0.01)
