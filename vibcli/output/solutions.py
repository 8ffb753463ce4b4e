"""The closed-form solution as records and formulas: ``vib response --solution``.

One entry point, :func:`solution_report`, for every kind of solution (``Solution.kind``: free,
damped, forced).  Values below the problem's rounding level (1e3·eps of its largest amplitude)
print as 0 in tables and formulas — a rigid-body offset of −2e-19 is rounding, not a result;
CSV and JSON keep every digit.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..analysis.free import fold_phase
from ..analysis.intervals import NoClosedForm, intervals
from .notation import ROUNDING, format_number
from .reports import Report
from .table import render_load_solution, render_solution

__all__ = ["solution_report", "free_formulas", "damped_formulas", "interval_formulas", "ROUNDING"]

#: Relative to the problem's largest amplitude, what is rounding noise.


def _vector(values: np.ndarray) -> list[float]:
    return [float(v) for v in values]


def _signed(terms: list[tuple[float, str]]) -> str:
    """[(value, body)] as ``body - body + ...`` with each term's sign in front."""
    out = ""
    for value, body in terms:
        if not out:
            out = f"-{body}" if value < 0 else body
        else:
            out += f" - {body}" if value < 0 else f" + {body}"
    return out or "0"


def _free_scale(free: Any) -> float:
    return max(float(np.abs(free.amplitudes).max(initial=0)), float(np.abs(free.offset).max(initial=0)),
               float(np.abs(free.drift).max(initial=0)), 1e-300)


def free_formulas(free: Any, digits: int = 4) -> list[str]:
    """``xᵢ(t) = Σ Aᵢⱼ·sin(ωⱼt + φⱼ) (+ offset + drift·t)`` per DOF of an undamped solution."""
    A, w, ph = free.amplitudes, free.omega_n, free.phases
    tol = ROUNDING * _free_scale(free)
    fmt = lambda v: format_number(abs(v), digits)  # noqa: E731
    lines = []
    for i in range(len(free.dofs)):
        terms: list[tuple[float, str]] = []
        for j in range(len(w)):
            if not free.rigid[j] and abs(A[i, j]) > tol:
                p = ph[j]
                phase = "" if p == 0 else (f" + {fmt(p)}" if p > 0 else f" - {fmt(p)}")
                terms.append((float(A[i, j]), f"{fmt(A[i, j])}·sin({format_number(w[j], digits)}t{phase})"))
        offset, drift = float(free.offset[i].sum()), float(free.drift[i].sum())
        if abs(offset) > tol:
            terms.append((offset, fmt(offset)))
        if abs(drift) > tol:
            terms.append((drift, f"{fmt(drift)}t"))
        lines.append(f"x{i + 1}(t) = {_signed(terms)}")
    return lines


def _damped_term(a: float, b: float, sigma: float, wd: float, phase: float, digits: int) -> str:
    """One term (A + Bt)·e^(−σt)·sin(ω_d t + φ) as text (without its sign)."""
    fmt = lambda v: format_number(v, digits)  # noqa: E731
    parts = [fmt(abs(a)) if b == 0 else f"({fmt(a)} + {fmt(b)}t)"]
    if sigma > 0:
        parts.append(f"e^(-{fmt(sigma)}t)")
    if wd > 0:
        p = "" if phase == 0 else (f" + {fmt(phase)}" if phase > 0 else f" - {fmt(-phase)}")
        parts.append(f"sin({fmt(wd)}t{p})")
    elif abs(phase - math.pi / 2) > 1e-12:
        parts.append(f"sin({fmt(phase)})")
    return "·".join(parts)


def _parts(solution: Any) -> tuple[Any, Any]:
    """(the free part's closed form or None, the forced solution or None)."""
    forced = solution.dynamic if solution.kind == "forced" else None
    free = forced.transient if forced is not None else solution.dynamic
    return free.closed_form, forced


def damped_formulas(solution: Any, digits: int = 4) -> list[str] | None:
    """xᵢ(t) of a damped (and/or forced) solution, or None when there is no closed form."""
    cf, forced = _parts(solution)
    if cf is None:
        return None
    scale = max(float(np.abs(cf.amplitude).max(initial=0)), float(np.abs(cf.rate_amplitude).max(initial=0)),
                float(np.abs(forced.steady_state).max(initial=0)) if forced is not None else 0.0, 1e-300)
    tol = ROUNDING * scale
    lines = []
    for i in range(len(solution.system.dofs)):
        terms: list[tuple[float, str]] = []
        for j in range(len(cf.decay_rate)):
            a, b = float(cf.amplitude[i, j]), float(cf.rate_amplitude[i, j])
            if abs(a) <= tol and abs(b) <= tol:
                continue
            b = b if abs(b) > tol else 0.0
            body = _damped_term(a, b, float(cf.decay_rate[j]), float(cf.omega_d[j]), float(cf.phase[i, j]),
                                digits)
            terms.append((a if b == 0 else 1.0, body))
        for k, omega in enumerate(forced.Omega if forced is not None else ()):
            x = complex(forced.steady_state[k, i])
            if abs(x) > tol:
                amp, phase = (float(v) for v in fold_phase(np.float64(abs(x)), np.float64(np.angle(x))))
                terms.append((amp, _damped_term(amp, 0.0, 0.0, float(omega), phase, digits)))
        lines.append(f"x{i + 1}(t) = {_signed(terms)}")
    return lines


def _free_report(solution: Any) -> tuple[dict, list[str], list[list]]:
    free = solution.free
    modes: list[dict[str, Any]] = [
        {"mode": j + 1, "omega_rad_s": float(free.omega_n[j]), "rigid": bool(free.rigid[j]),
         "phase_rad": float(free.phases[j]), "amplitudes": _vector(free.amplitudes[:, j]),
         "offset": _vector(free.offset[:, j]), "drift": _vector(free.drift[:, j])}
        for j in range(len(free.omega_n))]
    header = ["dof", "mode", "omega_rad_s", "amplitude", "phase_rad", "offset", "drift"]
    rows = [[d, m["mode"], m["omega_rad_s"], m["amplitudes"][i], m["phase_rad"], m["offset"][i],
             m["drift"][i]]
            for i, d in enumerate(solution.system.dofs) for m in modes]
    return {"modes": modes, "formulas": free_formulas(free, 6)}, header, rows


def _damped_report(solution: Any) -> tuple[dict, list[str], list[list]]:
    cf, forced = _parts(solution)
    terms: list[dict[str, Any]] = [] if cf is None else [{
        "mode": int(cf.mode[j]) + 1, "decay_rate_per_s": float(cf.decay_rate[j]),
        "omega_d_rad_s": float(cf.omega_d[j]), "amplitudes": _vector(cf.amplitude[:, j]),
        "rate_amplitudes": _vector(cf.rate_amplitude[:, j]), "phases_rad": _vector(cf.phase[:, j]),
    } for j in range(len(cf.decay_rate))]
    steady: list[dict[str, Any]] = [] if forced is None else [{
        "omega_rad_s": float(omega), "amplitudes": _vector(np.abs(forced.steady_state[k])),
        "phases_rad": _vector(np.angle(forced.steady_state[k])),
    } for k, omega in enumerate(forced.Omega)]
    dofs = solution.system.dofs
    header = ["dof", "kind", "mode", "decay_rate_per_s", "omega_rad_s", "amplitude", "phase_rad"]
    rows = [[d, "free", t["mode"], t["decay_rate_per_s"], t["omega_d_rad_s"], t["amplitudes"][i],
             t["phases_rad"][i]] for i, d in enumerate(dofs) for t in terms]
    rows += [[d, "steady", "", 0.0, st["omega_rad_s"], st["amplitudes"][i], st["phases_rad"][i]]
             for i, d in enumerate(dofs) for st in steady]
    return {"terms": terms, "steady_state": steady, "formulas": damped_formulas(solution, 6)}, header, rows


def _power(var: str, k: int) -> str:
    return "" if k == 0 else (var if k == 1 else f"{var}{'²³'[k - 2]}")


def _interval_term(term: Any, var: str, digits: int) -> tuple[float, str]:
    """(sign value, text) of (A + Bτ)·e^(−στ)·sin(ωτ + φ) with τ written ``var``."""
    fmt = lambda v: format_number(v, digits)  # noqa: E731
    if term.rate == 0:
        parts, sign = [fmt(abs(term.amplitude))], term.amplitude
    elif term.amplitude == 0:
        parts, sign = [f"{fmt(abs(term.rate))}{var}"], term.rate
    else:
        parts, sign = [f"({fmt(term.amplitude)} + {fmt(term.rate)}{var})"], 1.0
    if term.sigma > 0:
        parts.append(f"e^(-{fmt(term.sigma)}{var})")
    if term.omega > 0:
        p = term.phase
        phase = "" if p == 0 else (f" + {fmt(p)}" if p > 0 else f" - {fmt(-p)}")
        parts.append(f"sin({fmt(term.omega)}{var}{phase})")
    return sign, "·".join(parts)


def interval_formulas(intervals: list, digits: int = 4) -> list[tuple[str, list[str]]]:
    """[(the interval, e.g. ``0.5 ≤ t < 1 s``, [``x1(t) = ...`` per DOF])] of a loaded solution
    (:func:`vibcli.analysis.intervals.intervals`)."""
    fmt = lambda v: format_number(v, digits)  # noqa: E731
    out = []
    for iv in intervals:
        var = "t" if iv.start == 0 else f"(t - {fmt(iv.start)})"
        when = (f"{fmt(iv.start)} ≤ t < {fmt(iv.end)} s" if math.isfinite(iv.end)
                else f"t ≥ {fmt(iv.start)} s")
        lines = []
        for i, terms in enumerate(iv.terms):
            parts: list[tuple[float, str]] = []
            for k in range(4):
                c = float(iv.polynomial[i, k])
                if c != 0:
                    parts.append((c, f"{fmt(abs(c))}{'·' if k else ''}{_power(var, k)}"))
            parts += [_interval_term(term, var, digits) for term in terms]
            lines.append(f"x{i + 1}(t) = {_signed(parts)}")
        out.append((when, lines))
    return out


def _load_report(solution: Any) -> tuple[dict, list[str], list[list]]:
    header = ["start_s", "end_s", "dof", "formula"]
    try:
        found = intervals(solution)
    except NoClosedForm as e:
        return {"intervals": None, "note": no_intervals(e.reason)}, header, []
    records, rows = [], []
    for iv, (_, lines) in zip(found, interval_formulas(found, 6)):
        end = iv.end if math.isfinite(iv.end) else None
        records.append({"start_s": iv.start, "end_s": end, "formulas": lines})
        rows += [[iv.start, "" if end is None else end, d, line]
                 for d, line in zip(solution.system.dofs, lines)]
    return {"intervals": records}, header, rows


def no_intervals(reason: str) -> str:
    """What --solution says when the loads have no printed closed form, and why."""
    return f"no closed form printed: {reason}; the samples of vib response are exact all the same"


def solution_report(solution: Any, *, source: str = "", digits: int = 4) -> Report:
    """The report of ``vib response --solution`` for any :class:`~vibcli.analysis.simulate.Solution`.

    JSON keys: ``name``, ``source``, ``kind`` (free, damped, forced), ``dofs``, ``units``,
    ``initial_displacement``, ``initial_velocity`` (x(0), ẋ(0) used), ``formulas``, and
    — undamped — ``modes`` (``mode``, ``omega_rad_s``, ``rigid``, ``phase_rad``, ``amplitudes`` per
    DOF, ``offset``, ``drift``); — damped or forced — ``terms`` (``mode``, ``decay_rate_per_s``,
    ``omega_d_rad_s``, ``amplitudes``, ``rate_amplitudes``, ``phases_rad``: xᵢ = Σ (A + Bt)e^(−σt)
    sin(ω_d t + φᵢ)) and ``steady_state`` (``omega_rad_s``, ``amplitudes``, ``phases_rad``).
    CSV: one row per DOF and term.  With time-domain loads: ``intervals`` (``start_s``, ``end_s``
    (null for the last), ``formulas`` one per DOF), or null with a ``note`` when there is no printed
    closed form; CSV ``start_s,end_s,dof,formula``.
    """
    system = solution.system
    loaded = solution.loading is not None
    body, header, rows = (_load_report if loaded else _free_report if solution.kind == "free"
                          else _damped_report)(solution)
    data = {"name": system.name, "source": source, "kind": solution.kind, "dofs": list(system.dofs),
            "units": {"coordinate": system.units.coordinate, "time": "s"},
            "initial_displacement": _vector(solution.initial_displacement),
            "initial_velocity": _vector(solution.initial_velocity), **body}

    def render(console: Any) -> None:
        if loaded:
            try:
                lines: list | str = interval_formulas(intervals(solution), digits)
            except NoClosedForm as e:
                lines = no_intervals(e.reason)
            render_load_solution(console, solution, lines, digits)
            return
        render_solution(console, solution, free_formulas(solution.free, digits) if solution.kind == "free"
                        else damped_formulas(solution, digits), digits)

    return Report(data, header, rows, render)
