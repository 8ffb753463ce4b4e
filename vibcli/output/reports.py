"""Results → neutral records: JSON objects, CSV rows and display strings.

Nothing here prints; the CLI hands a :class:`Report` to one emitter.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from ..analysis.modal import ModalResult
from ..model.joints import gravity_stiffness_of
from ..model.system import System, Units
from .notation import format_coefficient, format_number, format_polynomial, omega0_text
from .table import render_frf, render_isolation, render_modes, render_peaks, render_static, render_transmitted

__all__ = [
    "Report",
    "NumericRows",
    "format_number",
    "format_coefficient",
    "format_polynomial",
    "omega0_text",
    "modes_report",
    "peaks_report",
    "frf_report",
    "transmitted_report",
    "isolation_report",
    "static_report",
    "column_unit",
    "matrix_data",
    "system_fields",
]



@dataclass(frozen=True, eq=False)
class NumericRows:
    """CSV rows made of leading label cells and a float block, written by the fast CSV writer.

    ``labels``: one list of label cells (text or int) per row, or empty; ``values``: shape
    (rows, columns), NaN for an empty cell.
    """

    labels: Sequence[Sequence[Any]]
    values: np.ndarray


@dataclass(frozen=True, eq=False)
class Report:
    """What one command prints, in every format.

    ``data`` is the JSON object; ``header``/``rows`` the CSV table (``rows`` a sequence of
    rows, or :class:`NumericRows` for large numeric tables); ``render`` draws the human table on
    a rich console (called only for ``--format table``); ``extra`` builds the text of formats
    only this report has (``vib derive``'s latex); ``csv_warnings`` say on stderr what the table
    and the JSON hold that a CSV has no room for (a rigid-body mode's note), when it is one.
    """

    data: dict[str, Any]
    header: Sequence[str]
    rows: Sequence[Sequence[Any]] | NumericRows
    render: Callable[[Any], None]
    warnings: Sequence[str] = field(default_factory=tuple)
    extra: dict[str, Callable[[], str]] = field(default_factory=dict)
    csv_warnings: Sequence[str] = field(default_factory=tuple)

    def warnings_in(self, fmt: str) -> tuple[str, ...]:
        """The warnings the report deserves when written in format ``fmt``."""
        return (*(self.csv_warnings if fmt == "csv" else ()), *self.warnings)


def _json_float(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def _json_coefficient(c: Fraction | float) -> int | float | None:
    if isinstance(c, Fraction) and c.denominator == 1:
        return int(c)
    try:
        value = float(c)
    except OverflowError:  # an exact coefficient beyond double range: only its exact text
        return None
    return value if math.isfinite(value) else None


def matrix_data(a: np.ndarray) -> list[list[float]]:
    return [[float(v) for v in row] for row in a]


def system_fields(system: System, source: str, units: Units | None = None) -> dict[str, Any]:
    """The JSON fields that describe the system itself (shared by modes and check)."""
    u = units or system.units
    fields: dict[str, Any] = {
        "name": system.name,
        "source": source,
        "kind": u.kind,
        "units": {"mass": u.mass, "stiffness": u.stiffness, "coordinate": u.coordinate},
        "dofs": list(system.dofs),
        "omega0_rad_s": system.omega0,
        "omega0_source": system.reference.source,
        "reference": {u.mass_symbol: float(u.value("mass", system.reference.mass)),
                      "k": float(u.value("stiffness", system.reference.stiffness))},
    }
    if u.system != "SI":
        fields["units"]["system"] = u.system
    pins = gravity_stiffness_of(system)
    if pins:
        fields["gravity_stiffness"] = pins
    return fields


def _in_units(result: ModalResult, units: Units) -> ModalResult:
    """The modes with mass-normalized shapes scaled to φᵀMφ = 1 in ``units`` (other shapes are
    ratios of coordinates, the same in any unit)."""
    if result.normalization != "mass" or units.scale.get("mass", 1.0) == 1.0:
        return result
    import dataclasses

    return dataclasses.replace(result, mode_shapes=result.mode_shapes * math.sqrt(units.scale["mass"]))


def _with_hysteretic_modes(data: dict, header: list[str], block: np.ndarray,
                           hysteretic: Any) -> tuple[list[str], np.ndarray]:
    """The complex modes of hysteretic damping in a modes report: each mode's ``loss_factor``,
    ``omega_r_rad_s``, ``eigenvalue`` λ = ω_r²(1 + iη) as [re, im], ``damping`` and, for complex
    shapes, ``shape_complex`` (in ``data``, in place); the CSV's header and block with
    ``loss_factor,omega_r_rad_s``."""
    complex_shapes = np.ascontiguousarray(np.stack([hysteretic.mode_shapes.real.T,
                                                    hysteretic.mode_shapes.imag.T], axis=-1))
    for j, mode in enumerate(data["modes"]):
        lam = complex(hysteretic.eigenvalues[j])
        mode["loss_factor"] = _json_float(float(hysteretic.loss_factor[j]))
        mode["omega_r_rad_s"] = float(hysteretic.omega_n[j])
        mode["eigenvalue"] = [lam.real, lam.imag]
        mode["damping"] = "hysteretic"
        if not hysteretic.proportional:
            mode["shape_complex"] = complex_shapes[j]
    data["damping"] = {"kind": "hysteretic", "proportional": bool(hysteretic.proportional),
                       "notes": list(hysteretic.notes)}
    return [*header, "loss_factor", "omega_r_rad_s"], np.hstack(
        [block, np.column_stack([hysteretic.loss_factor, hysteretic.omega_n])])


def modes_report(result: ModalResult, *, matrices: bool = False, source: str = "",
                 digits: int = 4, damped: Any = None, units: Units | None = None,
                 freq_unit: str | None = None, hysteretic: Any = None) -> Report:
    """The report of ``vib modes``.

    JSON keys: ``name``, ``source``, ``kind``, ``units``, ``dofs``,
    ``omega0_rad_s``, ``omega0_source``, ``normalization``,
    ``characteristic_polynomial`` (numbers), ``characteristic_polynomial_exact``
    (strings, or null), ``characteristic_variable``, ``modes`` (``mode``,
    ``omega_rad_s``, ``f_hz``, ``period_s`` (null when rigid), ``ratio``,
    ``shape`` (a row of a numpy array, written as a list), ``reference_dof``, ``modal_mass``,
    ``residual``; for a model of rigid bodies ``kinetic_energy_fraction``, the share of the mode's
    kinetic energy in each DOF), ``notes``,
    ``warnings`` and, with ``matrices``, ``mass_matrix`` and ``stiffness_matrix``.
    With ``damped`` (a ``DampedModes``) each mode gains ``damping_ratio``,
    ``omega_d_rad_s`` (null unless under-damped), ``eigenvalue`` ([re, im], the
    root with positive imaginary part), ``damping`` (the kind) and, for
    non-proportional damping, ``shape_complex`` ([[re, im], ...], also an array); the CSV gains
    ``damping_ratio,omega_d_rad_s``.  With ``hysteretic`` (a ``HystereticModes``, the complex modes of
    (K + iD − λM)φ = 0) each mode gains ``loss_factor`` ηᵣ = Im λ/Re λ (null when rigid),
    ``omega_r_rad_s`` √(Re λ), ``eigenvalue`` λ as [re, im] (rad²/s²), ``damping`` ("hysteretic")
    and, when D is not diagonal in the undamped modes, ``shape_complex``; the CSV gains
    ``loss_factor,omega_r_rad_s``.  ``units`` (default the system's, SI): the units of the
    reference, the modal masses, the matrices and mass-normalized shapes (``units.system`` is
    then in ``units``).  ``freq_unit`` (``rad/s``, ``Hz``, ``rpm``): the table's one frequency
    column (default ω and f); CSV and JSON keep ``omega_rad_s`` and ``f_hz``.
    """
    s = result.system
    u = units or s.units
    result = _in_units(result, u)
    poly = result.characteristic_polynomial
    exact = poly is not None and all(isinstance(c, Fraction) for c in poly)
    # each mode's shape a row of one array, never a list of floats: orjson writes it as a list (the same
    # text), the CSV and the table do not need it (1e6 floats made Python objects took 0.2 s per 1000 DOF)
    shapes = np.ascontiguousarray(result.mode_shapes.T)
    omega, f_hz, ratio = result.omega_n.tolist(), result.f_hz.tolist(), result.ratio.tolist()
    period, modal_mass = result.period_s.tolist(), u.value("mass", result.modal_mass).tolist()
    residual = result.residuals.tolist()
    modes = [{"mode": j + 1, "omega_rad_s": omega[j], "f_hz": f_hz[j], "period_s": _json_float(period[j]),
              "ratio": ratio[j], "shape": shapes[j], "reference_dof": s.dofs[int(result.reference_dof[j])],
              "modal_mass": modal_mass[j], "residual": residual[j]} for j in range(len(omega))]
    if s.geometry is not None:  # how far the modes of rigid bodies couple their coordinates
        for mode, energy in zip(modes, result.energy_fraction.T.tolist()):
            mode["kinetic_energy_fraction"] = energy
    if damped is not None:
        complex_shapes = np.ascontiguousarray(np.stack([damped.mode_shapes.real.T, damped.mode_shapes.imag.T],
                                                       axis=-1))  # (orjson writes C-contiguous arrays)
        for j, mode in enumerate(modes):
            zeta = float(damped.damping_ratio[j])
            root = complex(damped.roots[j, 0])
            mode["damping_ratio"] = _json_float(zeta)
            mode["omega_d_rad_s"] = _json_float(float(damped.omega_d[j])) \
                if damped.kind[j] == "underdamped" else None
            mode["eigenvalue"] = [root.real, abs(root.imag)]
            mode["damping"] = damped.kind[j]
            if not damped.proportional:
                mode["shape_complex"] = complex_shapes[j]
    data: dict[str, Any] = {
        **system_fields(s, source, u),
        "normalization": result.normalization,
        "characteristic_variable": "(omega/omega0)^2",
        "characteristic_polynomial": None if poly is None else [_json_coefficient(c) for c in poly],
        "characteristic_polynomial_exact": [format_coefficient(c) for c in poly]
        if exact and poly is not None else None,
        "modes": modes,
        "notes": list(result.notes),
        "warnings": list(result.warnings),
    }
    if damped is not None:
        data["damping"] = {"proportional": bool(damped.proportional), "notes": list(damped.notes)}
    if matrices:
        data["mass_matrix"] = matrix_data(u.value("mass", s.mass_matrix))
        data["stiffness_matrix"] = matrix_data(u.value("stiffness", s.stiffness_matrix))

    header = ["mode", "omega_rad_s", "f_hz", "period_s", "ratio", *(f"shape_{d}" for d in s.dofs)]
    with np.errstate(divide="ignore"):
        columns = [result.omega_n, result.f_hz, np.where(np.isinf(result.period_s), np.nan, result.period_s),
                   result.ratio]
    block = np.column_stack([*columns, result.mode_shapes.T])
    if damped is not None:
        header += ["damping_ratio", "omega_d_rad_s"]
        extra = np.column_stack([damped.damping_ratio, np.where(np.array(damped.kind) == "underdamped",
                                                                damped.omega_d, np.nan)])
        block = np.hstack([block, extra])
    if hysteretic is not None:
        header, block = _with_hysteretic_modes(data, header, block, hysteretic)
    rows = NumericRows([[j + 1] for j in range(len(omega))], block)

    def render(console: Any) -> None:
        render_modes(console, result, data, matrices=matrices, digits=digits, damped=damped, units=u,
                     freq_unit=freq_unit, hysteretic=hysteretic)

    rigid = [note for note in result.notes if "rigid-body mode" in note][:1] if result.rigid_body_modes \
        else []
    return Report(data, header, rows, render, tuple(result.warnings), csv_warnings=tuple(rigid))


# -- spectrum: the peaks --------------------------------------------------------------------

def peaks_report(result: Any, *, source: str = "", digits: int = 4) -> Report:
    """The report of ``vib spectrum``: the refined peaks, matched to the natural (or forcing)
    frequencies.

    ``result`` is a :class:`~vibcli.analysis.spectrum.SpectrumResult`.  JSON keys: ``name``,
    ``source``, ``dofs``, ``window``, ``samples``, ``dt_s``, ``fft_length``, ``resolution_hz``,
    ``initial_displacement``, ``initial_velocity``, ``natural_frequencies_rad_s``,
    ``forcing_frequencies_rad_s``, ``peaks`` (``dof``, ``f_hz``, ``omega_rad_s``, ``amplitude``,
    ``source`` mode|forcing, ``mode`` (0 for forcing), ``omega_n_rad_s`` (the matched ω),
    ``relative_difference``), ``warnings``.
    """
    spectrum, peaks, solution = result.spectrum, result.peaks, result.solution
    system = solution.system
    peak_data = [{
        "dof": p.dof, "f_hz": p.f_hz, "omega_rad_s": p.omega_rad_s, "amplitude": p.amplitude,
        "source": p.source, "mode": p.mode, "omega_n_rad_s": _json_float(p.omega_n),
        "relative_difference": _json_float(p.relative_difference),
    } for p in peaks]
    data = {
        "name": system.name,
        "source": source,
        "dofs": list(system.dofs),
        "window": spectrum.window,
        "samples": spectrum.samples,
        "dt_s": spectrum.dt,
        "fft_length": spectrum.fft_length,
        "resolution_hz": spectrum.resolution_hz,
        "initial_displacement": [float(v) for v in solution.initial_displacement],
        "initial_velocity": [float(v) for v in solution.initial_velocity],
        "natural_frequencies_rad_s": [float(v) for v in solution.modal.omega_n],
        "forcing_frequencies_rad_s": [float(v) for v in solution.forcing],
        "peaks": peak_data,
        "warnings": list(result.warnings),
    }
    header = ["dof", "f_hz", "omega_rad_s", "amplitude", "source", "mode", "omega_n_rad_s",
              "relative_difference"]
    rows = [[p["dof"], p["f_hz"], p["omega_rad_s"], p["amplitude"], p["source"], p["mode"],
             p["omega_n_rad_s"],
             p["relative_difference"]] for p in peak_data]

    def render(console: Any) -> None:
        render_peaks(console, spectrum, peaks, system, digits)

    return Report(data, header, rows, render)


# -- frf ----------------------------------------------------------------------------------------

def frf_report(system: System, f_hz: np.ndarray, features: Sequence[Any], *, input_dof: str | None,
               base: bool | str, source: str = "", digits: int = 4, unit: str | None = None,
               frf_type: str = "receptance", unbalance: Any = None) -> Report:
    """The report of ``vib frf``: the resonances, antiresonances and other minima of |H| per DOF.

    ``features`` from :func:`vibcli.frf_features`.  JSON keys: ``name``, ``source``, ``kind``
    (``frf_type`` — ``receptance``, ``mobility``, ``accelerance`` — or, with ``base``,
    ``transmissibility``), ``input``, ``unit``, ``points``, ``f_min_hz``,
    ``f_max_hz``, ``extrema`` (``dof``, ``type`` resonance|peak|antiresonance|minimum, ``f_hz``,
    ``omega_rad_s``, ``magnitude`` — null where unbounded, an undamped resonance —, ``exact``),
    ``notes``; ``base_axis``: the axis the ground of a model of rigid bodies translates along
    (null otherwise).  ``unit`` overrides the unit of |H| (default m/N, or 1 with ``base``; give
    the type's own: m/(N·s) for a mobility, m/(N·s²) for an accelerance).  With ``unbalance`` (an
    :class:`~vibcli.analysis.unbalance.UnbalanceResponse`, ``frf_type`` "unbalance": |H| is
    X·M/(m·e)) also ``total_mass_kg`` (M) and ``omega_1_rad_s`` (ω₁ of r = ω/ω₁).
    """
    extrema = [{"dof": e.dof, "type": e.kind, "f_hz": e.omega_rad_s / (2 * math.pi),
                "omega_rad_s": e.omega_rad_s,
                "magnitude": _json_float(e.magnitude), "exact": e.exact} for e in features]
    notes = []
    if any(e.kind == "resonance" for e in features):
        notes.append("undamped: each resonance is a natural frequency, exactly, where |H| is unbounded "
                     "(null in JSON); each antiresonance is an exact zero of H")
    unit = unit or ("1" if base else f"{system.units.coordinate}/N")
    data = {
        "name": system.name,
        "source": source,
        "kind": "transmissibility" if base else frf_type,
        "input": "base" if base else input_dof,
        "base_axis": base if isinstance(base, str) else None,
        "unit": unit,
        "points": int(len(f_hz)),
        "f_min_hz": float(f_hz[0]),
        "f_max_hz": float(f_hz[-1]),
        "extrema": extrema,
        "notes": notes,
    }
    if unbalance is not None:
        data["total_mass_kg"], data["omega_1_rad_s"] = unbalance.total_mass, unbalance.omega_1
        notes.append(f"X·M/(m·e) = M·ω²·|H|, M = {unbalance.total_mass:.6g} kg the total mass; r = ω/ω₁, "
                     f"ω₁ = {unbalance.omega_1:.6g} rad/s; far above the resonances the pushed DOF's "
                     "tends to M over its own mass (1 for a single mass)")
    header = ["dof", "type", "f_hz", "omega_rad_s", "magnitude", "exact"]
    rows = [[e["dof"], e["type"], e["f_hz"], e["omega_rad_s"], e["magnitude"], e["exact"]] for e in extrema]

    def render(console: Any) -> None:
        render_frf(console, system, data, digits)

    return Report(data, header, rows, render)


def transmitted_report(system: System, result: Any, features: Sequence[Any], *, source: str = "",
                       digits: int = 4) -> Report:
    """The report of ``vib frf --transmitted``: the features of the force transmitted to ground over
    the exciting force, per ground attachment and total.

    ``result`` a :class:`~vibcli.analysis.transmitted.TransmittedForce`, ``features`` from
    :func:`~vibcli.analysis.transmitted.transmitted_features`.  JSON keys: ``name``, ``source``,
    ``kind`` (``transmitted force``), ``input``, ``unit`` (``1``), ``points``, ``f_min_hz``,
    ``f_max_hz``, ``attachments`` (``name``, ``kind`` spring|damper|damping, ``dof``, ``k``, ``c``
    in SI), ``extrema`` (``attachment`` — a name or ``total`` —, ``type``
    peak|resonance|minimum|crossover, ``f_hz``, ``omega_rad_s``, ``magnitude``, null where unbounded,
    ``exact``), ``notes``.
    """
    extrema = [{"attachment": e.dof, "type": e.kind, "f_hz": e.omega_rad_s / (2 * math.pi),
                "omega_rad_s": e.omega_rad_s, "magnitude": _json_float(e.magnitude), "exact": e.exact}
               for e in features]
    notes = []
    if any(e.kind == "resonance" for e in features):
        notes.append("undamped: each resonance is a natural frequency, exactly, where |F_T/F| is unbounded "
                     "(null in JSON)")
    if any(e.kind == "crossover" for e in features):
        notes.append("crossover: |F_T/F| = 1, a root between grid points, where the force to ground turns "
                     "from amplified (above 1) to attenuated (below 1) or back")
    f = result.f_hz
    data = {
        "name": system.name, "source": source, "kind": "transmitted force",
        "input": system.dofs[result.input], "unit": "1", "points": int(len(f)),
        "f_min_hz": float(f[0]), "f_max_hz": float(f[-1]),
        "attachments": [{"name": a.name, "kind": a.kind, "dof": system.dofs[a.dof], "k": a.k, "c": a.c}
                        for a in result.attachments],
        "extrema": extrema, "notes": notes,
    }
    header = ["attachment", "type", "f_hz", "omega_rad_s", "magnitude", "exact"]
    rows = [[e["attachment"], e["type"], e["f_hz"], e["omega_rad_s"], e["magnitude"], e["exact"]]
            for e in extrema]

    def render(console: Any) -> None:
        render_transmitted(console, system, data, digits)

    return Report(data, header, rows, render)


def isolation_report(system: System, result: Any, *, input_dof: str | None, source: str = "",
                     digits: int = 4, units: Units | None = None) -> Report:
    """The report of ``vib frf --isolate F_HZ``: the isolation table at one frequency.

    ``result`` an :class:`~vibcli.analysis.transmitted.Isolation`.  JSON keys: ``name``,
    ``source``, ``kind`` (``force``: transmitted force over exciting force; ``base``: absolute
    displacement transmissibility X/Y), ``input`` (null under base), ``f_hz``, ``omega_rad_s``,
    ``omega_1_rad_s``, ``frequency_ratio``, ``static_deflection`` (g/ω₁², null for a torsional
    system) and ``static_deflection_unit``, ``rows`` (``name``, ``transmissibility``,
    ``isolation_percent``).  CSV: ``name,transmissibility,isolation_percent``.
    """
    u = units or system.units
    delta = result.static_deflection_m
    rows = [{"name": n, "transmissibility": tr, "isolation_percent": e}
            for n, tr, e in zip(result.names, result.transmissibility, result.efficiency_percent)]
    data = {
        "name": system.name, "source": source, "kind": result.kind, "input": input_dof,
        "f_hz": result.f_hz, "omega_rad_s": result.omega_rad_s, "omega_1_rad_s": result.omega_1_rad_s,
        "frequency_ratio": result.frequency_ratio,
        "static_deflection": None if delta is None else float(u.value("coordinate", delta)),
        "static_deflection_unit": None if delta is None else u.coordinate,
        "rows": rows,
    }
    header = ["name", "transmissibility", "isolation_percent"]
    table_rows = [[r["name"], r["transmissibility"], r["isolation_percent"]] for r in rows]

    def render(console: Any) -> None:
        render_isolation(console, system, data, digits)

    return Report(data, header, table_rows, render)


# -- static ---------------------------------------------------------------------------------------

def column_unit(unit: str) -> str:
    """A unit as a CSV column name's suffix: ``lbf·in/rad`` → ``lbf_in_per_rad``."""
    return unit.replace("·", "_").replace("/", "_per_").replace("²", "2").replace("(", "").replace(")", "")


def static_report(result: Any, *, source: str = "", digits: int = 4, units: Units | None = None) -> Report:
    """The report of ``vib static``: the deflection K x = F.

    ``result`` is a :class:`~vibcli.analysis.static.StaticResult`.  JSON keys: ``name``,
    ``source``, ``units`` (``force``, ``displacement``; ``system`` unless SI), ``dofs``, ``at_s``
    (null: the held values), ``force`` and ``displacement`` (lists in ``dofs`` order), ``notes``;
    on a structure also ``members`` (per element name, ``arm[3]``: ``element``, its ``nodes``,
    ``end_forces`` by component, ``N1, V1, M1, N2, V2, M2`` in the element's local axes, and their
    ``units``) and ``reactions`` (per held coordinate, ``A.y``: ``value`` and ``unit``): see
    :func:`vibcli.analysis.static.member_forces`.  The CSV has the deflections only.
    CSV: ``dof,force,displacement`` in SI; in other ``units`` (default the system's) the columns
    name theirs: ``dof,force_lbf,displacement_in``.
    """
    system = result.system
    u = units or system.units
    force, x = u.value("force", result.force).tolist(), u.value("coordinate", result.displacement).tolist()
    data = {"name": system.name, "source": source,
            "units": {"force": u.force, "displacement": u.coordinate},
            "dofs": list(system.dofs), "at_s": result.at, "force": force, "displacement": x,
            "notes": list(result.notes)}
    header = ["dof", "force", "displacement"]
    if u.system != "SI":
        data["units"]["system"] = u.system
        header = ["dof", f"force_{column_unit(u.force)}", f"displacement_{column_unit(u.coordinate)}"]
    rows = [[d, force[i], x[i]] for i, d in enumerate(system.dofs)]
    if result.members:
        data["members"] = {m.name: {"element": m.element, "nodes": list(m.nodes),
                                    "end_forces": dict(zip(m.components, m.values.tolist())),
                                    "units": dict(zip(m.components, m.units))} for m in result.members}
        data["reactions"] = {r.coordinate: {"value": r.value, "unit": r.unit} for r in result.reactions}

    def render(console: Any) -> None:
        render_static(console, result, data, digits)

    return Report(data, header, rows, render)
