"""The static deflection under the loads: K x = F at one time, or under the loads' held values.

Each load gives its right-hand side at a time t (``force_at``) or as t → ∞ (``held_force``: a
step's value, a held ramp's top, a support displacement table's last row, 0 after a pulse, an
impulse or a force or acceleration table, which is 0 after its last row); harmonic and
periodic loads settle to no value and are left out of the default (with a note).  Support
acceleration enters as −M r a (the deflection relative to ground).  A system with rigid-body modes
has a singular K: refused.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ModelError, ParameterError
from ..model.checks import dense_size
from ..model.exact import exact_solve
from ..model.system import System

__all__ = ["StaticResult", "static"]


@dataclass(frozen=True, eq=False)
class StaticResult:
    """The static deflection of a system.

    Attributes
    ----------
    system : System
    at : float or None
        The time (s) whose load values were used; None for the held values.
    force : ndarray, shape (n,)
        F in N (N·m), DOFs in ``system.dofs`` order.
    displacement : ndarray, shape (n,)
        x = K⁻¹F in m (rad).
    notes : tuple of str
    """

    system: System
    at: float | None
    force: np.ndarray
    displacement: np.ndarray
    notes: tuple[str, ...] = ()


def static(system: System, at: float | None = None) -> StaticResult:
    """The static deflection K x = F under the system's loads.

    Parameters
    ----------
    system : System
        With ``forces`` or ``base`` loads.
    at : float, optional
        The time (s) whose load values make F; default the values the loads settle to (a step's
        value, the last row of a support displacement table, 0 after a pulse or a force table).

    Returns
    -------
    StaticResult
        ``displacement`` and ``force``, each shape (n,), SI units.

    Raises
    ------
    ModelError
        No loads, or rigid-body modes (K singular: the system is not held by springs).
    ParameterError
        (``at``) not finite, or a load that grows without bound when no time is given.

    Examples
    --------
    >>> import vibcli
    >>> s = vibcli.loads("masses: {m: 1}\\nsprings: {k: {between: [ground, m], k: 4}}\\n"
    ...                  "forces: {f: {on: m, step: 2}}\\n")
    >>> vibcli.static(s).displacement.tolist()
    [0.5]
    """
    system.require_linear("the static deflection")
    if at is not None and not np.isfinite(at):
        raise ParameterError("at", f"must be a finite time in s, got {at}")
    if not system.loads:
        raise ModelError("the system has no loads ('forces' or 'base'): nothing deflects it", "forces")
    if system.rigid_modes:
        r = system.rigid_modes
        raise ModelError(f"K is singular: the system has {r} rigid-body mode{'s' if r > 1 else ''} (a part "
                         "not held by springs to ground), so K x = F has no unique static deflection")
    force = np.zeros(system.n)
    notes = []
    for load in system.loads:
        where = f"forces.{load.name}" if load.section == "forces" else "base"
        if at is not None:
            force += load.force_at(system, float(at))
            continue
        held = load.held_force(system)
        if held is not None:
            force += held
        elif load.unbounded:
            raise ParameterError("at", f"{where} grows without bound: give {{at}}")
        else:
            notes.append(f"{where} is harmonic or periodic and settles to no value: not included "
                         "(give a time)")
        if load.static_note:
            notes.append(load.static_note)
    x = _solve(system, force)
    return StaticResult(system, at, force, x, tuple(notes))


def _solve(system: System, force: np.ndarray) -> np.ndarray:
    """K x = F: in doubles, or exactly on the values as given where K is singular to double
    precision (a spring of 1e-154 N/m beside springs of 1 N/m: 1 + 1e-154 rounds to 1)."""
    dense_size(system, "the static deflection")
    K = system.stiffness_matrix
    exact = system.exact_stiffness_ratio  # K/k as given, exactly (small systems of exact values)
    try:
        x = np.linalg.solve(K, force)
        solved = bool(np.isfinite(x).all())
    except np.linalg.LinAlgError:
        x, solved = None, False
    if x is not None and solved and (exact is None or np.linalg.cond(K) < 1e12):
        return x
    if exact is not None and system.reference.stiffness > 0:
        from fractions import Fraction

        try:
            ratio = exact_solve(exact, force)
        except ZeroDivisionError:  # singular in fact: the rigid-body modes are refused before
            ratio = None
        if ratio is not None:
            k_ref = Fraction(system.reference.stiffness)
            try:
                return np.array([float(v / k_ref) for v in ratio])
            except OverflowError:
                raise _beyond_range() from None
    if x is not None and np.linalg.cond(K) < 1e12:  # solved, well conditioned, and not finite
        raise _beyond_range()
    values = np.abs(np.diag(K))
    raise ModelError(f"the stiffness matrix is singular to double precision (its diagonal runs from "
                     f"{values.min():.3g} to {values.max():.3g}): the static deflection cannot be solved; "
                     "rescale the units")


def _beyond_range() -> ModelError:
    return ModelError("the static deflection is beyond double range (the loads' held values over the "
                      "stiffnesses): rescale the units")
