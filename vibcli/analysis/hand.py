"""The approximate methods students are examined on (Rao ch. 7), each with its working.

* :func:`dunkerley` — 1/ω₁² ≈ Σᵢ aᵢᵢmᵢ from the flexibility influence coefficients a = K⁻¹ (in
  general trace(K⁻¹M)): a lower bound of ω₁, since trace(K⁻¹M) = Σ 1/ωⱼ² ≥ 1/ω₁².
* :func:`rayleigh` — ω² ≈ xᵀKx / xᵀMx for the static deflection under the weights or a given shape:
  an upper bound of ω₁ (the Rayleigh quotient is at least the smallest eigenvalue).  The weights act
  along one direction on the translations only (:func:`weights`): along −y on rigid bodies, along
  the DOFs of a network of masses.
* :func:`holzer` — for chains and torsional shafts: a trial ω sets the first mass moving with unit
  amplitude, each spring's force follows from the inertia forces, and the residual (the force at a
  free end, the displacement at a fixed one) vanishes at a natural frequency; the roots are refined
  by bisection-and-secant (Brent) to full precision.
* :func:`matrix_iteration` — the power method on the dynamical matrix D = K⁻¹M (its largest
  eigenvalue is 1/ω₁²), with sweeping (deflation by the found modes) for the higher ones.
* :func:`jacobi` — cyclic Jacobi rotations on the mass-scaled L⁻¹KL⁻ᵀ, every frequency at once.

Each returns an :class:`Estimate`: the estimates (rad/s), the exact values (the modal analysis),
the relative errors, and the steps of the working (a table of plain numbers).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import ModelError, ParameterError, VibError
from ..model.gravity import gravity_text, pin_weights, turned_weights
from ..model.gravity import weights as weights_of_gravity
from ..model.matrices import Diagonal, Links
from ..model.system import System
from .modal import modal_analysis
from .participation import influence_vector

__all__ = ["METHODS", "MAX_DOF", "Estimate", "estimate", "check_size", "Breakdown", "dunkerley", "rayleigh",
           "weights", "holzer", "matrix_iteration", "jacobi"]

METHODS = ("dunkerley", "rayleigh", "holzer", "iteration", "jacobi")
#: Largest system the hand methods take (dense matrices, and every exact mode beside them).
MAX_DOF = 3000
#: Iterations stop when successive estimates of ω² agree to this (relative).
TOLERANCE = 1e-10
_MAX_STEPS = 10_000
G = 9.80665  # standard gravity, m/s²: the weights of Rayleigh's static deflection


@dataclass(frozen=True, eq=False)
class Estimate:
    """What an approximate method gives, beside the exact answer.

    Attributes
    ----------
    method : str
    estimate_rad_s : ndarray, shape (p,)
        The frequencies the method gives (Dunkerley and Rayleigh: ω₁ only), rad/s.
    exact_rad_s : ndarray, shape (p,)
        The same frequencies from the exact modal analysis, rad/s.
    mode_numbers : tuple of int
        Which mode (1 = the lowest) each estimate is of.
    bound : str
        ``"lower"``, ``"upper"`` or ``""``: what the estimate is of ω₁ by theory.
    columns : tuple of str
        The headings of ``steps``.
    steps : list of tuple
        The working, one row per step (trial ω and residual; iteration and estimate; ...).
    notes : tuple of str
    assumption : str
        What the estimate rests on, said beside its result (Rayleigh's static deflection: where
        the weights act), or "".
    """

    method: str
    estimate_rad_s: np.ndarray
    exact_rad_s: np.ndarray
    mode_numbers: tuple[int, ...]
    bound: str = ""
    columns: tuple[str, ...] = ()
    steps: list = field(default_factory=list)
    notes: tuple[str, ...] = ()
    assumption: str = ""

    @property
    def error_percent(self) -> np.ndarray:
        """(estimate − exact)/exact × 100 per frequency (0 where both are 0)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            e = (self.estimate_rad_s - self.exact_rad_s) / self.exact_rad_s * 100
        return np.where(self.exact_rad_s == 0, np.where(self.estimate_rad_s == 0, 0.0, np.inf), e)


def _exact(system: System) -> np.ndarray:
    return modal_analysis(system).omega_n


def _restrained(system: System, method: str) -> None:
    if system.rigid_modes:
        raise VibError(f"the {method} method needs a restrained system (K invertible); this one has "
                       f"{system.rigid_modes} rigid-body mode{'s' if system.rigid_modes > 1 else ''}")


def dunkerley(system: System) -> Estimate:
    """Dunkerley's lower bound of ω₁: 1/ω₁² ≈ Σᵢ aᵢᵢmᵢ (a = K⁻¹, the flexibility influence
    coefficients; trace(K⁻¹M) in general).

    Parameters
    ----------
    system : System
        Restrained (no rigid-body mode).
    """
    _restrained(system, "Dunkerley")
    a = np.linalg.inv(system.stiffness_matrix)
    M = system.mass_matrix
    terms = np.diag(a @ M) if not system.mass.is_diagonal else np.diag(a) * np.diag(M)
    steps = [(d, float(a[i, i]), float(M[i, i]), float(terms[i]), 1 / math.sqrt(terms[i]))
             for i, d in enumerate(system.dofs)]
    omega = 1 / math.sqrt(float(np.trace(a @ M)))
    return Estimate("dunkerley", np.array([omega]), _exact(system)[:1], (1,), "lower",
                    ("DOF", "a_ii", "m_i", "a_ii·m_i", "ω_i = 1/√(a_ii·m_i)"), steps,
                    ("1/ω₁² ≈ Σ a_ii·m_i = trace(K⁻¹M) = Σ_j 1/ω_j² ≥ 1/ω₁²: a lower bound of ω₁",))


def weights(system: System) -> tuple[np.ndarray, str]:
    """The load of Rayleigh's static deflection, shape (n,), and what the deflection is (a phrase).

    Bodies on pivots under gravity (pendulums): the weights turned by +90° in the plane
    (:func:`vibcli.model.gravity.turned_weights`; at rest the weights do not deflect them, and
    their restoring stiffness m·g·l is gravity's, in K).  Else the file's ``gravity`` when it gives
    one (:func:`vibcli.model.gravity.weights`); else g acts along
    one direction, on the translations only (the direction is the convention):

    * rigid bodies: along −y, −g·M·r with r the rigid translation along y (1 on each body's y, 0
      on its rotations; M·r also gives the moment of a weight off a body's reference point);
      VibError when no coordinate translates along y;
    * a network of masses: along its DOFs, g·M·1 (the chain hangs along its one axis);
    * a torsional network carries no weight: torques J·1, the inertias' own loading (any scale);
    * the matrix form does not say which coordinates translate: every one is loaded by its row
      of M·g·1, and the line says so.
    """
    n = system.n
    M = system.mass_matrix
    turned = turned_weights(system)
    if turned is not None:  # pendulums: gravity is their stiffness, and their weights at rest load nothing
        return turned, (f"the static deflection under the weights turned horizontal, ẑ × g⃗ "
                        f"({gravity_text(system)}; at rest a pendulum's weights do not deflect it, and "
                        "gravity's stiffness is in K), x = K⁻¹·Σ m·Jᵀ(ẑ × g⃗)")
    if system.gravity is not None:  # the file's own gravity
        return weights_of_gravity(system), (f"the static deflection under the weights, "
                                            f"{gravity_text(system)} (the file's gravity), x = K⁻¹·M·r_g")
    if system.geometry is not None and system.geometry.poses is not None:  # bodies on pins, no gravity
        load = pin_weights(system, (0.0, -G, 0.0))
        if not load.any():
            raise VibError("the weights along −y do not deflect these bodies on their pins: give a trial "
                           "shape (--shape)")
        return load, ("the static deflection under the weights along −y through the pins, "
                      "x = K⁻¹·Σ m·Jᵀ(−g·ŷ)")
    if system.geometry is not None:
        r = influence_vector(system, "y")
        if not r.any():
            raise VibError("the static deflection takes the weights along −y, and no coordinate of these "
                           "bodies translates along y: give a trial shape (--shape)")
        return -G * (M @ r), ("the static deflection under the weights along −y (g on the translations "
                              "along y, none on the rotations), x = K⁻¹·(−g·M·r_y)")
    if system.units.kind == "torsional":
        return M @ np.ones(n), ("the deflection under torques J·1 on the discs (a torsional system "
                                "carries no weight), x = K⁻¹·J·1")
    if system.units.kind == "matrix":
        return G * (M @ np.ones(n)), ("K⁻¹·M·g·1, every coordinate loaded by its row of M·g (the matrix "
                                      "form does not say which coordinates translate or which way is down)")
    return G * (M @ np.ones(n)), ("the static deflection under the weights along the DOFs, "
                                  "x = K⁻¹·M·g·1")


def rayleigh(system: System, shape: np.ndarray | None = None) -> Estimate:
    """Rayleigh's quotient ω² = xᵀKx / xᵀMx: an upper bound of ω₁.

    Parameters
    ----------
    system : System
    shape : array_like of shape (n,), optional
        The trial shape x (any scale).  Default: the static deflection x = K⁻¹·f under the
        weights f of :func:`weights` (along −y on the translations of rigid bodies, along the
        DOFs of a network; needs a restrained system).
    """
    n = system.n
    K, M = system.stiffness_matrix, system.mass_matrix
    if shape is None:
        _restrained(system, "Rayleigh (static deflection)")
        load, assumption = weights(system)
        x = np.linalg.solve(K, load)
        note = f"x: {assumption}"
    else:
        x = np.asarray(shape, dtype=float)
        if x.shape != (n,) or not np.isfinite(x).all() or not x.any():
            raise ParameterError("shape", f"must be {n} finite numbers, not all 0, got {shape!r}")
        note, assumption = "x: the shape given", ""
    kx, mx = float(x @ K @ x), float(x @ M @ x)
    quotient = f"ω² = xᵀKx / xᵀMx = {kx:.6g} / {mx:.6g}"
    if not (math.isfinite(kx) and math.isfinite(mx) and mx > 0):  # the quotient is free of the scales
        xs = np.ldexp(x, -math.frexp(float(np.abs(x).max()))[1])  # of x and of K and M: each brought to
        sk = math.frexp(float(np.abs(K).max()))[1]  # about 1 by a power of two, exactly
        sm = math.frexp(float(np.abs(M).max()))[1]
        ratio = float(xs @ np.ldexp(K, -sk) @ xs) / float(xs @ np.ldexp(M, -sm) @ xs)
        omega = math.sqrt(max(ratio, 0.0)) * math.sqrt(math.ldexp(1.0, sk - sm))
        quotient = f"ω² = xᵀKx / xᵀMx = {omega * omega:.6g} (formed on x, K and M scaled: their products " \
                   "are beyond double range)"
    else:
        omega = math.sqrt(max(kx / mx, 0.0))
    steps = [(d, float(x[i])) for i, d in enumerate(system.dofs)]
    return Estimate("rayleigh", np.array([omega]), _exact(system)[:1], (1,), "upper", ("DOF", "x"), steps,
                    (note, quotient), assumption)


def _chain(system: System) -> tuple[list[int], np.ndarray, np.ndarray, np.ndarray]:
    """The DOFs in order along a chain, their masses, the springs between neighbours (``k[i]``
    joins ``order[i]`` and ``order[i + 1]``) and each mass's springs to ground.  Refuses anything
    that is not one chain of point masses (or discs) on springs (shafts)."""
    if not system.is_network or not system.mass.is_diagonal:
        raise VibError("Holzer's method needs a chain of masses (or discs) on springs (shafts); "
                       "this system is given by matrices")
    stiffness, mass = system.stiffness, system.mass
    assert isinstance(stiffness, Links) and isinstance(mass, Diagonal)  # a network's M is its diagonal
    n = system.n
    links: dict[int, dict[int, float]] = {i: {} for i in range(n)}
    ground = np.zeros(n)
    for (a, b), k in zip(stiffness.nodes.tolist(), stiffness.values.tolist()):
        if a == n or b == n:
            ground[b if a == n else a] += k
        elif a != b:
            links[a][b] = links[a].get(b, 0.0) + k
            links[b][a] = links[b].get(a, 0.0) + k
    if any(len(v) > 2 for v in links.values()):
        raise VibError("Holzer's method needs a chain: each mass joined to at most two others")
    ends = [i for i in range(n) if len(links[i]) <= 1]
    if not ends:
        raise VibError("Holzer's method needs a chain (this network is a ring)")
    order = [ends[0]]
    while len(order) < n:
        ahead = [j for j in links[order[-1]] if j not in order]
        if not ahead:
            raise VibError("Holzer's method needs one connected chain of masses")
        order.append(ahead[0])
    if len(ends) > 1 and ground[ends[-1]] and not ground[ends[0]]:
        order.reverse()  # start from a grounded end, as the textbook tables do
    masses = mass.values[order]
    springs = np.array([links[a][b] for a, b in zip(order, order[1:])])
    return order, masses, springs, ground[order]


def _march(omega: float, masses: np.ndarray, springs: np.ndarray, ground: np.ndarray
           ) -> tuple[np.ndarray, float]:
    """March along the chain at ω with the first mass's amplitude 1: mass i's equation
    −mᵢω²xᵢ = Tᵢ₊₁ − Tᵢ − gᵢxᵢ gives the tension Tᵢ₊₁ of the spring beyond it, and
    xᵢ₊₁ = xᵢ + Tᵢ₊₁/kᵢ₊₁.  Returns the amplitudes and the residual Σ (mᵢω² − gᵢ)·xᵢ = −Tₙ (Rao's
    Σ Jω²θ): the load an outside hand would have to apply beyond the last mass to keep up the
    motion, 0 at a natural frequency."""
    w2 = omega * omega
    n = masses.shape[0]
    x = np.empty(n)
    x[0], tension = 1.0, 0.0
    for i in range(n):
        tension += (ground[i] - masses[i] * w2) * x[i]
        if i + 1 < n:
            x[i + 1] = x[i] + tension / springs[i]
    return x, -tension


def holzer(system: System, omega_range: tuple[float, float] | None = None, points: int = 40) -> Estimate:
    """Holzer's method: the residual of trial frequencies, and its roots (the natural frequencies).

    Parameters
    ----------
    system : System
        A chain of masses (or discs) on springs (shafts): each joined to at most two others,
        with springs (shafts) to ground anywhere.
    omega_range : (float, float), optional
        The trial frequencies' range (rad/s); default 0 to 1.2 × the highest natural frequency.
    points : int
        Trial frequencies in the table, evenly spaced over the range (4 to 100000).
    """
    order, masses, springs, ground = _chain(system)
    exact = _exact(system)
    low, top = (0.0, 1.2 * float(exact.max())) if omega_range is None else map(float, omega_range)
    if not (math.isfinite(top) and 0 <= low < top):
        raise ParameterError("omega_range", f"must be two frequencies 0 ≤ low < high (rad/s), "
                                            f"got {omega_range}")
    inside = (exact >= low) & (exact <= top)
    if isinstance(points, bool) or not isinstance(points, int) or not 4 <= points <= 100_000:
        raise ParameterError("points", f"must be a whole number from 4 to 100000, got {points!r}")

    def residual(w: float) -> float:
        return _march(w, masses, springs, ground)[1]

    trial = np.linspace(low, top, points)
    marches = [_march(w, masses, springs, ground) for w in trial]
    # The roots are searched on a grid fine enough to separate them (the residual is a polynomial
    # in ω² with simple roots); the table keeps the trial frequencies asked for.
    roots: list[float] = []
    for size in (max(points, 50 * system.n), 400 * system.n, 4000 * system.n):
        grid = np.linspace(low, top, size)
        roots = _roots(residual, grid, [residual(w) for w in grid])
        if len(roots) >= int(np.count_nonzero(inside)):
            break
    torsional = system.units.kind == "torsional"
    load, body = ("torque", "disc") if torsional else ("force", "mass")
    notes = [f"chain order: {', '.join(system.dofs[i] for i in order)}",
             f"residual: Σ (mω² − k_ground)·x, the {load} needed beyond the last {body} to keep up "
             "the motion when the first moves with amplitude 1 (0 at a natural frequency)",
             "roots refined by Brent's method between sign changes of the residual"]
    missed = int(np.count_nonzero(inside)) - len(roots)
    if missed > 0:
        notes.append(f"{missed} natural frequenc{'ies' if missed > 1 else 'y'} from {low:.6g} to {top:.6g} "
                     "rad/s not separated by the trial grid")
    steps = [(float(w), *x.tolist(), float(r)) for w, (x, r) in zip(trial, marches)]
    nearest = [int(np.argmin(np.abs(exact - r))) for r in roots]
    columns = ("ω (rad/s)", *(system.dofs[i] for i in order), f"residual {load}")
    return Estimate("holzer", np.array(roots), exact[nearest], tuple(j + 1 for j in nearest), "", columns,
                    steps, tuple(notes))


def _roots(fn, grid: np.ndarray, values: list[float]) -> list[float]:
    from scipy.optimize import brentq

    roots = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:]):
        if fa == 0.0:
            roots.append(float(a))
        elif fa * fb < 0:
            roots.append(float(brentq(fn, a, b, xtol=1e-14 * max(abs(b), 1.0), rtol=4 * np.finfo(float).eps,
                                      maxiter=500)))
    if values and values[-1] == 0.0:
        roots.append(float(grid[-1]))
    return sorted(set(roots))


def matrix_iteration(system: System, count: int | None = None) -> Estimate:
    """The power method on D = K⁻¹M (its dominant eigenvalue is 1/ω₁²), with sweeping for the
    higher modes: D ← D − (1/ωⱼ²)·φⱼφⱼᵀM/(φⱼᵀMφⱼ) once mode j has converged.

    Parameters
    ----------
    system : System
        Restrained (K invertible).
    count : int, optional
        How many modes (default all, at most 12: sweeping loses a digit or so per mode).
    """
    _restrained(system, "matrix iteration")
    n = system.n
    count = min(n, 12) if count is None else count
    if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= n:
        raise ParameterError("count", f"must be a whole number from 1 to {n}, got {count!r}")
    K, M = system.stiffness_matrix, system.mass_matrix
    D = np.linalg.solve(K, M)
    shapes: list[np.ndarray] = []
    steps: list[tuple[float, ...]]
    found, steps, notes = [], [], [f"converged when successive shapes agree to {TOLERANCE:g} "
                                   "(largest component 1); ω from the Rayleigh quotient of the shape"]
    for j in range(count):
        x, converged, skipped = _power(D, K, M, shapes, steps, j + 1)
        if not converged:
            notes.append(f"mode {j + 1}: not converged in {_MAX_STEPS} iterations (close frequencies)")
        if skipped:
            notes.append(f"mode {j + 1}: every start vector missed a lower mode (Sylvester count)")
        found.append(math.sqrt(max(float(x @ K @ x) / float(x @ M @ x), 0.0)))
        shapes.append(x)
    return Estimate("iteration", np.array(found), _exact(system)[:count], tuple(range(1, count + 1)), "",
                    ("mode", "iteration", "ω (rad/s)", *system.dofs), steps, tuple(notes))


def _below(K: np.ndarray, M: np.ndarray, omega2: float) -> int:
    """How many natural frequencies lie below ω (Sylvester's law of inertia: the negative
    eigenvalues of the block-diagonal factor of K − ω²M = LDLᵀ)."""
    from scipy.linalg import ldl

    _, d, _ = ldl(K - omega2 * M)
    return int(np.count_nonzero(np.linalg.eigvalsh(d) < 0))


def _starts(n: int):
    """[1, 1, …] (the textbook's start), [1, 2, …], then seeded random vectors."""
    yield np.ones(n)
    yield np.arange(1.0, n + 1)
    rng = np.random.default_rng(0)
    for _ in range(8):
        yield rng.standard_normal(n)


def _power(D: np.ndarray, K: np.ndarray, M: np.ndarray, swept: list[np.ndarray], steps: list, mode: int
           ) -> tuple[np.ndarray, bool, bool]:
    """The dominant mode of D = K⁻¹M once the ``swept`` shapes are taken out of every iterate
    (the sweeping matrix S = I − Σ φφᵀM/φᵀMφ).  A start vector with no part of the next mode
    (a symmetric start on an antisymmetric mode) converges to a higher one: Sylvester's count of
    the frequencies below the result catches that, and the next start vector is tried.

    Returns the shape (largest component 1), whether it converged, and whether a mode was missed.
    """
    n = D.shape[0]
    scale = float(np.abs(D).max())

    def sweep(v: np.ndarray) -> np.ndarray:
        for phi in swept:
            v = v - phi * (float(phi @ M @ v) / float(phi @ M @ phi))
        return v

    best = None
    x: np.ndarray | None
    for start in _starts(n):
        x, converged, big = sweep(start), False, -1
        for step in range(1, _MAX_STEPS + 1):
            y = sweep(D @ x)
            top = int(np.argmax(np.abs(y)))
            # keep scaling by the same component while it stays (within round-off) the largest:
            # a symmetric mode has two, and alternating between them flips the sign each step
            big = big if big >= 0 and abs(y[big]) >= (1 - 1e-9) * abs(y[top]) else top
            size = abs(float(y[big]))
            if size <= 1e-13 * scale:
                x = None  # the start vector lies in the modes already swept out
                break
            new = y / y[big]
            steps.append((mode, step, 1 / math.sqrt(size), *new.tolist()))
            converged = float(np.abs(new - x).max()) <= TOLERANCE
            x = new
            if converged:
                break
        else:
            converged = False
        if x is None:
            continue
        omega2 = float(x @ K @ x) / float(x @ M @ x)
        if _below(K, M, omega2 * (1 - 1e-8)) <= len(swept):
            return x, converged, False
        best = best if best is not None else (x, converged)
    if best is None:
        raise VibError("matrix iteration found no further mode (the dynamical matrix is singular)")
    return best[0], best[1], True


def jacobi(system: System) -> Estimate:
    """Cyclic Jacobi rotations on the mass-scaled A = L⁻¹KL⁻ᵀ (M = L Lᵀ) until its off-diagonal
    part is below 1e-12 of its norm: every natural frequency at once.

    Parameters
    ----------
    system : System
    """
    n = system.n
    if n > 200:
        raise VibError(f"the Jacobi method is for small systems (at most 200 DOFs, this one has {n})")
    L = np.linalg.cholesky(system.mass_matrix)
    A = np.linalg.solve(L, np.linalg.solve(L, system.stiffness_matrix).T)
    A = A / 2 + A.T / 2
    scale = float(np.linalg.norm(A)) or 1.0
    steps = []
    for sweep in range(101):
        off = math.sqrt(max(float(np.sum(A * A) - np.sum(np.diag(A) ** 2)), 0.0))
        steps.append((sweep, off / scale, *np.sqrt(np.maximum(np.sort(np.diag(A)), 0.0)).tolist()))
        if off <= 1e-12 * scale:
            break
        for p in range(n - 1):
            for q in range(p + 1, n):
                _rotate(A, p, q)
    omega = np.sqrt(np.maximum(np.sort(np.diag(A)), 0.0))
    return Estimate("jacobi", omega, _exact(system), tuple(range(1, n + 1)), "",
                    ("sweep", "off-diagonal / ‖A‖", *(f"ω{j + 1}" for j in range(n))), steps,
                    ("A = L⁻¹KL⁻ᵀ (M = LLᵀ) rotated until its off-diagonal part is below 1e-12 of its norm",))


def _rotate(A: np.ndarray, p: int, q: int) -> None:
    """One Jacobi rotation in the (p, q) plane, in place, making A[p, q] zero."""
    if A[p, q] == 0.0:
        return
    theta = 0.5 * math.atan2(2 * A[p, q], A[p, p] - A[q, q])
    c, s = math.cos(theta), math.sin(theta)
    rows = A[[p, q], :]
    A[p, :], A[q, :] = c * rows[0] + s * rows[1], -s * rows[0] + c * rows[1]
    cols = A[:, [p, q]]
    A[:, p], A[:, q] = c * cols[:, 0] + s * cols[:, 1], -s * cols[:, 0] + c * cols[:, 1]
    A[p, q] = A[q, p] = 0.0


def check_size(system: System) -> None:
    """Refuse a system of more than :data:`MAX_DOF` DOFs (every method works on dense matrices)."""
    if system.n > MAX_DOF:
        raise ModelError(f"the hand methods work on dense matrices, up to {MAX_DOF:,} DOFs; this system has "
                         f"{system.n:,} (vib modes --count K gives the lowest modes of a large one)")


def estimate(system: System, method: str, shape: object = None,
             omega_range: tuple[float, float] | None = None, points: int = 40,
             count: int | None = None) -> Estimate:
    """Run one approximate method by name (see the module docstring).

    Parameters
    ----------
    system : System
    method : {"dunkerley", "rayleigh", "holzer", "iteration", "jacobi"}
    shape : array_like, optional
        Rayleigh's trial shape (default the static deflection under the weights).
    omega_range, points :
        Holzer's trial range (rad/s, default 0 to 1.2 × the highest natural frequency) and table size.
    count : int, optional
        Matrix iteration: how many modes.
    """
    system.require_linear("the hand methods")
    check_size(system)
    runs = {"dunkerley": lambda: dunkerley(system),
            "rayleigh": lambda: rayleigh(system, None if shape is None else np.asarray(shape, dtype=float)),
            "holzer": lambda: holzer(system, omega_range, points),
            "iteration": lambda: matrix_iteration(system, count), "jacobi": lambda: jacobi(system)}
    if method not in runs:
        raise ParameterError("method", f"unknown method '{method}' (valid: {', '.join(METHODS)})")
    try:
        with np.errstate(all="ignore"):
            result = runs[method]()
    except VibError:  # a ValueError too: the method's own refusals (a rigid-body mode, not a chain)
        raise
    except np.linalg.LinAlgError:
        raise _breakdown(system, method, "a matrix singular to double precision") from None
    except ZeroDivisionError:
        raise _breakdown(system, method, "a division by a value rounded to 0") from None
    except (OverflowError, FloatingPointError, ValueError):  # math's domain, a root finder's NaN
        raise _breakdown(system, method, "a value beyond double range") from None
    numbers = [v for row in result.steps for v in row if isinstance(v, float)]
    frequencies = (result.estimate_rad_s, result.exact_rad_s)
    if not (all(np.isfinite(f).all() for f in frequencies) and all(math.isfinite(v) for v in numbers)):
        raise _breakdown(system, method, "a value beyond double range")
    return result


class Breakdown(ModelError):
    """A hand method overflowed or divided by a rounded zero on values spanning many orders of
    magnitude (``what``: how; ``span``: the range of the diagonals of M and K)."""

    def __init__(self, method: str, what: str, span: str) -> None:
        super().__init__(f"{method} breaks down in double precision ({what}; {span}): rescale the units")
        self.method, self.what, self.span = method, what, span


def _breakdown(system: System, method: str, what: str) -> Breakdown:
    values = np.abs(np.concatenate([np.diag(system.mass_matrix), np.diag(system.stiffness_matrix)]))
    values = values[values > 0]
    span = f"the diagonals of M and K run from {values.min():.3g} to {values.max():.3g}" if values.size \
        else ""
    return Breakdown(method, what, span)
