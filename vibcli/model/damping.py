"""What C is: dampers, a damping matrix, modal damping or Rayleigh damping (one of them) — or
hysteretic damping, which has no C.

Dampers (:class:`~vibcli.model.dampers.DamperSet`, in :mod:`vibcli.model.dampers`) are assembled
from the dashpot elements; the three kinds here give the structure's damping as a whole.  Each kind
is a small frozen dataclass with ``kind`` and ``matrix(system, modes)``, C of shape
(n, n) in N·s/m (N·m·s/rad); ``modes`` is a callable returning the undamped (ω (m,), Φ (n, m)
mass-normalized), called only by modal damping (the analysis layer supplies it, so the model does
not depend on the analysis).  :func:`rayleigh_damping` and :func:`modal_damping` are the one
implementation of each.

Under support motion y(t) (rigid influence vector r, :func:`vibcli.model.support.influence`) the kinds
differ in what C acts on.  Dampers are dashpots: each acts on the velocity across its two ends, so
those to ground already couple the DOFs to the support (``on_deformation`` False: their ground
links are the coupling).  A damping matrix, modal and Rayleigh damping describe the structure's own
damping: C acts on the deformation x − r·y (``on_deformation`` True), so the support's velocity
loads the DOFs with C·r·ẏ, in every form of support motion alike.

Hysteretic (structural) damping (:class:`HystereticDamping`) is a complex stiffness instead:
K + iD, with D = ηK for one loss factor η of the whole system, or D = Σ ηₛkₛgₛgₛᵀ for a loss factor
per spring (each spring k(1 + iη)).  It is defined at a steady frequency only — its impulse response
is non-causal — so it has no damping matrix C: ``matrix`` refuses (every time-domain analysis asks
for C through it), the frequency-domain analyses take D (``structural_matrix``), and
``equivalent_viscous(ω)`` gives the viscous damping c = ηk/ω that dissipates as much at ω.  Under
support motion D acts on the deformation, as K does (D·r loads the DOFs with iD·r·y).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import ModelError
from . import checks
from .assembly import non_negative
from .dampers import DamperSet, Modes
from .matrices import Links

__all__ = ["DampingMatrix", "ModalDamping", "RayleighDamping", "HystereticDamping", "is_hysteretic",
           "rayleigh_damping", "modal_damping"]

_ORTHO_TOL = 1e-8  # modal_damping: |ΦᵀMΦ − I| allowed after normalization


@dataclass(frozen=True, eq=False)
class DampingMatrix:
    """A damping matrix C given whole (matrix form), shape (n, n)."""

    array: np.ndarray | Sequence[Sequence[float]]  # the rows as read; checked() gives the (n, n) array
    kind = "matrix"
    #: C acts on the deformation x − r·y under support motion (see the module docstring).
    on_deformation = True
    section = "damping_matrix"

    def matrix(self, system, modes: Modes | None = None) -> np.ndarray:
        return np.asarray(self.array)  # the array itself once checked

    def checked(self, n: int) -> DampingMatrix:
        """C symmetric n×n and positive semi-definite (ModelError at ``damping_matrix``)."""
        C = checks.symmetric(self.array, n=n, key="damping_matrix")
        checks.semidefinite(C, what="negative damping", key="damping_matrix")
        return DampingMatrix(C)


@dataclass(frozen=True, eq=False)
class ModalDamping:
    """Each undamped mode gets its damping ratio: ``ratio`` for all, or ``ratios`` per mode."""

    ratio: float | None = None
    ratios: tuple[float, ...] | None = None
    kind = "modal"
    #: C acts on the deformation x − r·y under support motion (see the module docstring).
    on_deformation = True
    section = "damping"

    def matrix(self, system, modes: Modes | None = None) -> np.ndarray:
        if modes is None:
            raise ModelError("modal damping needs the undamped modes")
        omega, shapes = modes()
        zeta = self.ratios if self.ratios is not None else self.ratio
        if zeta is None:
            raise ModelError("modal damping needs 'ratio' or 'ratios'", "damping")
        return modal_damping(system.mass_matrix, shapes, omega, np.broadcast_to(zeta, omega.shape),
                             orthogonality_tol=None)

    def checked(self, n: int) -> ModalDamping:
        """Ratios non-negative and finite, one per mode (ModelError at ``damping.ratio(s)``)."""
        if self.ratio is None and self.ratios is None:
            raise ModelError("modal damping needs 'ratio' or 'ratios'", "damping")
        if self.ratio is not None:
            non_negative(self.ratio, "damping.ratio", "damping ratio")
        if self.ratios is not None:
            if len(self.ratios) != n:
                raise ModelError(f"needs one ratio per mode ({n}), got {len(self.ratios)}", "damping.ratios")
            for i, z in enumerate(self.ratios):
                non_negative(z, f"damping.ratios.{i}", "damping ratio")
        return self


@dataclass(frozen=True, eq=False)
class RayleighDamping:
    """C = αM + βK: mode j gets ζⱼ = (α/ωⱼ + βωⱼ)/2.  α in 1/s, β in s.

    Given α and β, or the two undamped modes (1-based, ``modes``) and their damping ratios
    (``ratios``) that fix them: ζᵢ = α/(2ωᵢ) + βωᵢ/2 at both, so that
    α = 2ωᵢωⱼ(ζᵢωⱼ − ζⱼωᵢ)/(ωⱼ² − ωᵢ²) and β = 2(ζⱼωⱼ − ζᵢωᵢ)/(ωⱼ² − ωᵢ²).
    """

    alpha: float = 0.0
    beta: float = 0.0
    modes: tuple[int, int] | None = None
    ratios: tuple[float, float] | None = None
    kind = "rayleigh"
    #: C acts on the deformation x − r·y under support motion (see the module docstring).
    on_deformation = True
    section = "damping"

    def coefficients(self, modes: Modes | None = None) -> tuple[float, float]:
        """(α, β): as given, or solved from the two modes' ω (``modes``: the undamped modes).

        Raises
        ------
        ModelError
            The two modes have one ω, or the ratios asked for need a negative α or β (C would
            then not be positive semi-definite: some mode would gain energy).
        """
        if self.modes is None:
            return self.alpha, self.beta
        if modes is None:
            raise ModelError("Rayleigh damping from two modes needs the undamped modes")
        assert self.ratios is not None  # checked: given with the modes
        omega = modes()[0]
        (i, j), (zi, zj) = self.modes, self.ratios
        wi, wj = float(omega[i - 1]), float(omega[j - 1])
        gap = (wj - wi) * (wj + wi)
        if not abs(gap) > 1e-12 * wj * wj:
            raise ModelError(f"modes {i} and {j} have one natural frequency ({wi:.6g} rad/s): they cannot "
                             "fix both α and β", "damping.rayleigh.modes")
        alpha = 2 * wi * wj * (zi * wj - zj * wi) / gap
        beta = 2 * (zj * wj - zi * wi) / gap
        if alpha < 0 or beta < 0:
            which = "α" if alpha < 0 else "β"
            raise ModelError(f"ζ = {zi:g} at mode {i} ({wi:.6g} rad/s) and {zj:g} at mode {j} "
                             f"({wj:.6g} rad/s) need α = {alpha:.6g} 1/s, β = {beta:.6g} s: a negative "
                             f"{which} gives some modes negative damping", "damping.rayleigh.ratios")
        return alpha, beta

    def matrix(self, system, modes: Modes | None = None) -> np.ndarray:
        alpha, beta = self.coefficients(modes)
        return rayleigh_damping(system.mass_matrix, system.stiffness_matrix, alpha, beta)

    def checked(self, n: int) -> RayleighDamping:
        """α and β non-negative and finite (ModelError at ``damping.alpha``, ``damping.beta``); the
        two modes distinct, each 1…n, their ratios non-negative."""
        non_negative(self.alpha, "damping.alpha", "alpha")
        non_negative(self.beta, "damping.beta", "beta")
        if self.modes is not None:
            key = "damping.rayleigh.modes"
            if self.ratios is None or len(self.modes) != 2 or len(self.ratios) != 2:
                raise ModelError("Rayleigh damping from modes needs two modes and their two ratios", key)
            if self.modes[0] == self.modes[1]:
                raise ModelError(f"two different modes fix α and β, got mode {self.modes[0]} twice", key)
            for m in self.modes:
                if not 1 <= m <= n:
                    raise ModelError(f"mode {m} is not one of the system's {n} (1…{n})", key)
            for k, z in enumerate(self.ratios):
                non_negative(z, f"damping.rayleigh.ratios.{k}", "damping ratio")
        return self


@dataclass(frozen=True, eq=False)
class HystereticDamping:
    """Hysteretic damping: the complex stiffness K + iD, one loss factor or one per spring.

    ``loss_factor`` η: D = ηK for the whole system (``damping: {loss_factor: 0.02}``).
    ``spring_loss_factors``: (spring name, η) pairs of a network's springs (``eta:`` on a spring),
    each spring k(1 + iη), D = Σ ηₛkₛgₛgₛᵀ; the springs not named have η = 0.  Exactly one of the two.
    """

    loss_factor: float | None = None
    spring_loss_factors: tuple[tuple[str, float], ...] | None = None
    springs_section: str = "springs"  # where the springs' loss factors were given (or "shafts")
    kind = "hysteretic"
    #: D acts on the deformation x − r·y, as K does (see the module docstring).
    on_deformation = True

    @property
    def section(self) -> str:
        return "damping" if self.loss_factor is not None else self.springs_section

    @property
    def key(self) -> str:
        """Where the input gave it: ``damping.loss_factor`` or the first spring's ``eta``."""
        if self.loss_factor is not None or not self.spring_loss_factors:
            return "damping.loss_factor"
        return f"{self.springs_section}.{self.spring_loss_factors[0][0]}.eta"

    def matrix(self, system, modes: Modes | None = None) -> np.ndarray:
        """Refused: hysteretic damping has no viscous C (ModelError at :attr:`key`)."""
        raise ModelError("hysteretic damping (complex stiffness k(1 + iη)) is non-causal: it has no viscous "
                         "damping matrix for the time domain; vib frf, vib random and vib modes take it, and "
                         "vib response --equivalent-at F_HZ takes the equivalent viscous "
                         "damping c = ηk/ω at F_HZ", self.key)

    def structural_matrix(self, system) -> np.ndarray:
        """D, shape (n, n), N/m (N·m/rad): the imaginary part of the complex stiffness K + iD."""
        K = system.stiffness_matrix
        with np.errstate(over="ignore", invalid="ignore"):
            if self.loss_factor is not None:
                D = float(self.loss_factor) * K
            else:
                eta = dict(self.spring_loss_factors or ())
                links = system.stiffness
                factors = np.array([eta.get(name, 0.0) for name in links.names], dtype=float)
                D = Links(links.n, links.nodes, links.values * factors).dense()
        if not np.isfinite(D).all():  # η·k beyond double range: no complex mode or FRF can be formed
            key = self.key
            if self.spring_loss_factors:
                with np.errstate(over="ignore", invalid="ignore"):
                    bad = ~np.isfinite(system.stiffness.values * factors)
                if bad.any():
                    key = f"{self.springs_section}.{system.stiffness.names[int(np.argmax(bad))]}.eta"
            raise ModelError("the loss stiffness η·k is beyond double range (a loss factor is a fraction "
                             "of the stiffness: rescale)", key)
        return D

    def equivalent_viscous(self, system, omega: float):
        """The viscous damping c = ηk/ω that dissipates per cycle at ``omega`` (rad/s, > 0) what this
        hysteretic damping does: C = D/ω, so that iωC = iD at ω.  Rayleigh damping β = η/ω for one
        loss factor; dashpots c = ηk/ω beside the springs for per-spring loss factors."""
        if not (math.isfinite(omega) and omega > 0):
            raise ModelError(f"the equivalent viscous damping needs a positive frequency, got {omega:g} "
                             "rad/s")
        if self.loss_factor is not None:
            return RayleighDamping(beta=float(self.loss_factor) / omega)
        eta = dict(self.spring_loss_factors or ())
        links = system.stiffness
        factors = np.array([eta.get(name, 0.0) for name in links.names], dtype=float)
        keep = factors > 0
        return DamperSet(Links(links.n, links.nodes[keep], links.values[keep] * factors[keep] / omega))

    def checked(self, n: int) -> HystereticDamping:
        """Each η non-negative and finite (ModelError at ``damping.loss_factor`` or the spring's
        ``eta``); exactly one of the two ways given."""
        if (self.loss_factor is None) == (self.spring_loss_factors is None):
            raise ModelError("hysteretic damping needs one loss factor or one per spring", "damping")
        if self.loss_factor is not None:
            non_negative(self.loss_factor, "damping.loss_factor", "loss factor")
        for name, eta in self.spring_loss_factors or ():
            non_negative(eta, f"{self.springs_section}.{name}.eta", "loss factor")
        return self


def is_hysteretic(system) -> bool:
    """Whether the system's damping is hysteretic (a complex stiffness K + iD, no C)."""
    return isinstance(system.damping, HystereticDamping)


def rayleigh_damping(M: object, K: object, alpha: float, beta: float) -> np.ndarray:
    """Rayleigh (proportional) damping C = αM + βK.

    Parameters
    ----------
    M : array_like, shape (n, n)
        Mass matrix, symmetric positive definite (kg).
    K : array_like, shape (n, n)
        Stiffness matrix, symmetric positive semi-definite (N/m).
    alpha : float
        Mass coefficient α ≥ 0 (1/s).
    beta : float
        Stiffness coefficient β ≥ 0 (s).

    Returns
    -------
    C : ndarray, shape (n, n)
        N·s/m.  Mode j gets ζⱼ = (α/ωⱼ + βωⱼ)/2.
    """
    M = checks.symmetric(M, "mass matrix M")
    checks.positive_definite(M, "mass matrix M")
    K = checks.symmetric(K, "stiffness matrix K", M.shape[0], match="like the mass matrix")
    checks.semidefinite(K, "stiffness matrix K", "negative stiffness")
    return checks.nonnegative(alpha, "alpha") * M + checks.nonnegative(beta, "beta") * K


def modal_damping(M: object, mode_shapes: object, omega_n: object, ratios: object,
                  orthogonality_tol: float | None = _ORTHO_TOL) -> np.ndarray:
    """The damping matrix that gives each undamped mode its own damping ratio.

    C = (MΦ) diag(2ζⱼωⱼ) (MΦ)ᵀ with Φ mass-normalized, so that ΦᵀCΦ = diag(2ζⱼωⱼ).

    Parameters
    ----------
    M : array_like, shape (n, n)
        Mass matrix (kg).
    mode_shapes : array_like, shape (n, m), m ≤ n
        Undamped mode shapes as columns, in any scaling (normalized here); they must be
        M-orthogonal, as :func:`vibcli.modes` returns them.  Modes left out (m < n) get no damping.
    omega_n : array_like, shape (m,)
        Their natural frequencies (rad/s), ≥ 0.  Rigid-body modes (ω = 0) get zero damping.
    ratios : float or array_like, shape (m,)
        Damping ratios ζⱼ ≥ 0.
    orthogonality_tol : float or None
        Largest |ΦᵀMΦ − I| accepted after normalization (None: not checked, for shapes that
        come from :func:`vibcli.modes` itself).

    Returns
    -------
    C : ndarray, shape (n, n)
        Symmetric positive semi-definite, N·s/m.
    """
    M = checks.symmetric(M, "mass matrix M")
    checks.positive_definite(M, "mass matrix M")
    n = M.shape[0]
    try:
        phi = np.array(mode_shapes, dtype=float)
    except (TypeError, ValueError):
        raise ModelError("mode_shapes must be a real matrix (n, m)") from None
    if phi.ndim == 1:
        phi = phi[:, None]
    if phi.ndim != 2 or phi.shape[0] != n or not 1 <= phi.shape[1] <= n:
        raise ModelError(f"mode_shapes must have shape ({n}, m) with 1 ≤ m ≤ {n}, got {phi.shape}")
    if not np.isfinite(phi).all():
        raise ModelError("mode_shapes has non-finite entries")
    m = phi.shape[1]
    omega = checks.vector(omega_n, m, "omega_n")
    if (omega < 0).any():
        raise ModelError(f"omega_n must be ≥ 0 rad/s, got {float(omega.min()):g}")
    zeta = checks.vector(ratios, m, "ratios")
    if (zeta < 0).any():
        raise ModelError(f"damping ratios must be ≥ 0, got {float(zeta.min()):g}")
    modal_mass = np.einsum("ij,ij->j", phi, M @ phi)
    if (modal_mass <= 0).any():
        raise ModelError(f"mode shape {int(np.argmin(modal_mass)) + 1} is zero")
    phi = phi / np.sqrt(modal_mass)
    gram = phi.T @ M @ phi
    off = np.abs(gram - np.eye(m))
    if orthogonality_tol is not None and off.max() > orthogonality_tol:
        i, j = np.unravel_index(int(np.argmax(off)), off.shape)
        raise ModelError(f"mode shapes {i + 1} and {j + 1} are not M-orthogonal "
                         f"(φᵀMφ = {gram[i, j]:.3g} after normalization)")
    mp = M @ phi
    C = (mp * (2 * zeta * omega)) @ mp.T
    return C / 2 + C.T / 2  # halves first: no overflow where C is near the top of double range
