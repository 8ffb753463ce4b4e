"""The force a network transmits to ground, and vibration isolation at a frequency.

For a unit harmonic force F on one DOF of a network, each spring and damper between a DOF i and
ground carries the force (k + iωc)·Xᵢ to ground: :func:`transmitted_force` gives these ratios
F_T/F per ground attachment and their sum, the total (which is also F + ω²·Σ rᵢ mᵢ Xᵢ, the force
the masses do not take up: Newton's law of the whole network).  With a damping matrix, modal or
Rayleigh damping, which act on the motion relative to the ground, the damping's share of the total is
C·r (:func:`vibcli.model.support.ground_connections`), one row per DOF it reaches.  Under support
motion the transmissibility is the absolute displacement ratio X/Y (:func:`vibcli.frf` with
``base``).  :func:`isolation` states both at one frequency as an isolation table: the frequency
ratio r = ω/ω₁, the transmissibility TR, the isolation efficiency (1 − TR)·100 % and the static
deflection g/ω₁² of a single oscillator whose natural frequency gives this r.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, VibError
from ..model import checks
from ..model.network_elements import Damper, Spring
from ..model.support import ground_connections, influence
from .damped import damping_matrix
from .frf import FrfFeature, frequency_grid, frf, frf_extrema, undamped_zeros
from .modal import modal_analysis

__all__ = ["Attachment", "ground_attachments", "TransmittedForce", "transmitted_force",
           "transmitted_features", "Isolation", "isolation", "STANDARD_GRAVITY"]

#: Standard gravity g (m/s², exact by definition), for the static deflection δ = g/ωₙ².
STANDARD_GRAVITY = 9.80665


@dataclass(frozen=True)
class Attachment:
    """One spring or damper between a DOF and ground (or the share C·r of a damping matrix at a DOF).

    ``name``: the element's (``"damping.DOF"`` for a damping matrix, modal or Rayleigh damping);
    ``kind``: ``"spring"``, ``"damper"`` or ``"damping"``; ``dof``: the 0-based DOF it holds;
    ``k`` (N/m, N·m/rad) and ``c`` (N·s/m, N·m·s/rad): it carries (k + iωc)·X_dof to ground.
    """

    name: str
    kind: str
    dof: int
    k: float = 0.0
    c: float = 0.0


def ground_attachments(system, C: np.ndarray | None = None) -> tuple[Attachment, ...]:
    """The springs and dampers of a network between a DOF and ground, in the file's order.

    Parameters
    ----------
    system : System
        A network (masses or discs, springs or shafts, dampers).
    C : ndarray, shape (n, n), optional
        The damping matrix (default the system's), for damping that acts on the deformation.

    Raises
    ------
    ParameterError
        Naming ``transmitted``: not a network (the matrix form, a model of bodies or a structure),
        or nothing attached to ground.
    """
    if not system.is_network or system.geometry is not None or not system.elements:
        raise ParameterError("transmitted", "the force transmitted to ground is computed for a network of "
                             "springs and dampers (masses, springs, dampers), each to ground an attachment",
                             depends_on_input=True)
    out = []
    for e in system.elements:
        if isinstance(e, (Spring, Damper)) and "ground" in e.bodies and e.bodies != ("ground", "ground"):
            other = e.bodies[1] if e.bodies[0] == "ground" else e.bodies[0]
            if isinstance(e, Spring):
                out.append(Attachment(e.name, "spring", system.dof_index(other), k=float(e.k)))
            elif not (system.damping is not None and system.damping.on_deformation):
                out.append(Attachment(e.name, "damper", system.dof_index(other), c=float(e.c)))
    damping = system.damping
    k_g, c_g = ground_connections(system, damping_matrix(system) if C is None and damping is not None else C)
    if damping is not None and damping.on_deformation:
        out += [Attachment(f"damping.{system.dofs[i]}", "damping", int(i), c=float(c_g[i]))
                for i in np.flatnonzero(c_g)]
    k_sum, c_sum = np.zeros(system.n), np.zeros(system.n)
    for a in out:
        k_sum[a.dof] += a.k
        c_sum[a.dof] += a.c
    scale = max(float(np.abs(k_g).max(initial=0.0)), 1e-300)
    if not (np.allclose(k_sum, k_g, rtol=1e-12, atol=1e-12 * scale) and np.allclose(c_sum, c_g, rtol=1e-12,
                                                                                    atol=1e-300)):
        raise VibError("the springs and dampers to ground do not add up to the network's ground coupling")
    if not out:
        raise ParameterError("transmitted", "nothing is attached to ground: no force is transmitted",
                             depends_on_input=True)
    return tuple(out)


@dataclass(frozen=True, eq=False)
class TransmittedForce:
    """The force transmitted to ground over the exciting force, per ground attachment.

    Attributes
    ----------
    f_hz : ndarray, shape (N,)
    input : int
        The 0-based DOF the force acts on.
    attachments : tuple of Attachment, length a
    ratio : ndarray of complex, shape (N, a)
        F_T/F of each attachment: (k + iωc)·H_dof,input (dimensionless; |·| the amplitude ratio,
        arg its phase lead on the force).
    """

    f_hz: np.ndarray
    input: int
    attachments: tuple[Attachment, ...]
    ratio: np.ndarray

    @property
    def total(self) -> np.ndarray:
        """The total transmitted force over the exciting force, shape (N,) complex."""
        return self.ratio.sum(axis=1)


def transmitted_force(system, input: str | int | None = None, f_hz: object = None) -> TransmittedForce:
    """The force transmitted to ground by each spring and damper to ground, over a unit harmonic force.

    Parameters
    ----------
    system : System
        A network with something attached to ground (:func:`ground_attachments`).
    input : str or int, optional
        The DOF (name, or 0-based index) the force acts on; default the first.
    f_hz : array_like, shape (N,), optional
        Frequencies (Hz, ≥ 0); default :func:`vibcli.frequency_grid` of the system.

    Returns
    -------
    TransmittedForce

    Raises
    ------
    ParameterError
        Not a network, nothing attached to ground, a bad DOF, or an input that reaches no ground
        attachment (a free sub-network).
    VibError
        An undamped natural frequency on the grid.

    Examples
    --------
    >>> import vibcli
    >>> from vibcli.analysis.transmitted import transmitted_force
    >>> t = transmitted_force(vibcli.default_system(), f_hz=[0.0])
    >>> [a.name for a in t.attachments], t.total.real.round(12).tolist()  # statically all of F
    (['k1'], [1.0])
    """
    i = 0 if input is None else system.dof_index(input, parameter="input")
    attachments = ground_attachments(system)
    if influence(system)[i] == 0:
        raise ParameterError("input", f"a force on {system.dofs[i]} reaches no ground attachment "
                             "(its sub-network is free)", depends_on_input=True)
    f = frequency_grid(system) if f_hz is None else checks.frequencies(f_hz, "f_hz")
    H = frf(system, input=i, f_hz=f)
    omega = 2 * math.pi * f
    ratio = np.column_stack([(a.k + 1j * omega * a.c) * H[:, a.dof] for a in attachments])
    return TransmittedForce(f, i, attachments, ratio)


def transmitted_features(system, result: TransmittedForce) -> list[FrfFeature]:
    """The peaks and minima of each attachment's |F_T/F| and of the total (``dof`` = the attachment's
    name, or ``"total"``), refined on the grid as :func:`vibcli.frf_features` refines a damped
    FRF's; undamped, the resonances are the natural frequencies exactly (|F_T/F| = ∞) and the
    antiresonances the exact zeros of F_T/F (the roots of Cramer's numerator), other minima from
    the grid.  For the
    total also each ``"crossover"``, where |F_T/F| = 1 (isolation begins above a resonance, at
    ωₙ√2 for a single oscillator whatever its damping): a root found between grid points to
    1e-15 of its frequency.
    """
    f = result.f_hz
    omega = 2 * math.pi * f
    C = damping_matrix(system)
    damped = C is not None and np.abs(C).max() > 0
    modal = modal_analysis(system, "mass")
    shapes = modal.mode_shapes
    scale = float(np.abs(shapes).max())
    excited = np.abs(shapes[result.input]) > 1e-9 * scale
    K, M = system.stiffness_matrix, system.mass_matrix
    load = np.zeros(system.n)
    load[result.input] = 1.0
    k_g = sum((a.k * np.eye(system.n)[a.dof] for a in result.attachments), np.zeros(system.n))
    # Cramer, with A = K − ω²M symmetric: an attachment's F_T/F ∝ e_dofᵀA⁻¹e_in vanishes where the
    # input's response does at the DOF, the undamped total k_gᵀA⁻¹e_in = e_inᵀA⁻¹k_g where the input
    # DOF's response to the load k_g does.
    curves = [(a.name, result.ratio[:, j], [a.dof], (load, a.dof)) for j, a in enumerate(result.attachments)]
    curves.append(("total", result.total, sorted({a.dof for a in result.attachments}), (k_g, result.input)))
    out: list[FrfFeature] = []
    for name, T, dofs, (vector, dof) in curves:
        magnitude = np.abs(T)
        peaks, minima = frf_extrema(omega, magnitude)
        found: list[FrfFeature] = []
        if damped:
            found += [FrfFeature(name, "peak", float(w), float(m))
                      for w, m in zip(peaks.omega, peaks.magnitude)]
            found += [FrfFeature(name, "minimum", float(w), float(m))
                      for w, m in zip(minima.omega, minima.magnitude)]
        else:
            modes = [float(w) for j, w in enumerate(modal.omega_n)
                     if w > 0 and omega[0] <= w <= omega[-1] and excited[j]
                     and np.abs(shapes[dofs, j]).max() > 1e-9 * scale]
            found += [FrfFeature(name, "resonance", w, math.inf, True) for w in modes]
            zeros = undamped_zeros(K, M, vector, dof)
            zeros = np.array([z for z in zeros if not np.any(np.abs(modal.omega_n - z) <= 1e-7 * z)])
            found += [FrfFeature(name, "antiresonance", float(z), 0.0, True)
                      for z in zeros if omega[0] <= z <= omega[-1]]
            found += [FrfFeature(name, "minimum", float(w), float(m))
                      for w, m in zip(minima.omega, minima.magnitude)
                      if not (zeros.size and np.min(np.abs(zeros - w)) <= 1e-3 * w)]
        if name == "total":
            found += _crossovers(system, result, magnitude)
        out += sorted(found, key=lambda e: e.omega_rad_s)
    return out


def _crossovers(system, result: TransmittedForce, magnitude: np.ndarray) -> list[FrfFeature]:
    from scipy.optimize import brentq

    f = result.f_hz
    above = magnitude > 1
    out = []
    for j in np.flatnonzero(above[:-1] != above[1:]):
        def excess(x: float) -> float:
            return float(abs(transmitted_force(system, result.input, [x]).total[0])) - 1.0

        try:
            root = brentq(excess, float(f[j]), float(f[j + 1]), xtol=1e-300, rtol=1e-15, maxiter=200)
        except (ValueError, VibError):  # no sign change of the exact curve (an undamped resonance)
            continue
        out.append(FrfFeature("total", "crossover", 2 * math.pi * root, 1.0, True))
    return out


@dataclass(frozen=True)
class Isolation:
    """Vibration isolation at one frequency.

    Attributes
    ----------
    f_hz, omega_rad_s : float
        The frequency of the disturbance.
    omega_1_rad_s : float
        The lowest elastic undamped natural frequency ω₁ (rad/s).
    frequency_ratio : float
        r = ω/ω₁.
    kind : str
        ``"force"`` (the force transmitted to ground over the exciting force) or ``"base"``
        (the absolute displacement transmissibility X/Y).
    names : tuple of str
        The rows: each ground attachment then ``"total"`` (force), or each DOF (base).
    transmissibility : tuple of float
        TR of each row.
    static_deflection_m : float or None
        g/ω₁² (m): the static deflection under its own weight of a single oscillator of natural
        frequency ω₁, the isolator that gives this r; None for a torsional system.
    """

    f_hz: float
    omega_rad_s: float
    omega_1_rad_s: float
    frequency_ratio: float
    kind: str
    names: tuple[str, ...]
    transmissibility: tuple[float, ...]
    static_deflection_m: float | None

    @property
    def efficiency_percent(self) -> tuple[float, ...]:
        """(1 − TR)·100 of each row: negative where the mount amplifies."""
        return tuple((1.0 - tr) * 100.0 for tr in self.transmissibility)


def isolation(system, f_hz: float, input: str | int | None = None, base: bool = False) -> Isolation:
    """The isolation table of a network at the frequency ``f_hz``.

    Parameters
    ----------
    system : System
        A network with something attached to ground.
    f_hz : float
        The disturbance's frequency (Hz, > 0).
    input : str or int, optional
        The DOF the force acts on (default the first); not with ``base``.
    base : bool
        Support motion instead: TR = |Xᵢ/Y| of each DOF.

    Raises
    ------
    ParameterError
        Naming ``f_hz``: not a positive finite frequency; or as :func:`transmitted_force`; a
        system with no elastic mode.

    Examples
    --------
    >>> import vibcli
    >>> from vibcli.analysis.transmitted import isolation
    >>> iso = isolation(vibcli.default_system(), 2 * 0.6180339887498949 / (2 * 3.141592653589793))
    >>> round(iso.frequency_ratio, 12), round(iso.transmissibility[-1], 9)  # r = 2: k₁·|(k₂ − ω²m)/det|
    (2.0, 0.422553694)
    """
    if not (isinstance(f_hz, (int, float)) and math.isfinite(f_hz) and 0 < f_hz <= 1e150):
        raise ParameterError("f_hz", f"the isolation frequency must be a positive finite frequency in Hz, "
                             f"got {f_hz!r}")
    if base and input is not None:
        raise ParameterError("input", "base excites the support; input goes with a force")
    omega_n = modal_analysis(system).omega_n
    elastic = omega_n[omega_n > 0]
    if not elastic.size:
        raise ParameterError("f_hz", "the system has no elastic mode: no frequency ratio")
    w1 = float(elastic.min())
    omega = 2 * math.pi * f_hz
    if base:
        X = frf(system, f_hz=[f_hz], base=True)[0]
        names, tr = tuple(system.dofs), tuple(float(v) for v in np.abs(X))
    else:
        t = transmitted_force(system, input, [f_hz])
        names = (*(a.name for a in t.attachments), "total")
        tr = (*(float(v) for v in np.abs(t.ratio[0])), float(abs(t.total[0])))
    deflection = None if system.units.kind == "torsional" else STANDARD_GRAVITY / w1**2
    return Isolation(float(f_hz), omega, w1, omega / w1, "base" if base else "force", names, tr, deflection)
