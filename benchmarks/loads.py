"""Time-domain loads, whole command: a 10⁵-row force table on a 200-DOF chain, every DOF sampled
10⁵ times, against the scripts a user would write instead, for each kind of damping:

* modal, ``damping: {ratio: 0.02}`` (the script builds C = MΦ diag(2ζω) ΦᵀM from
  ``scipy.linalg.eigh(K, M)``);
* Rayleigh, ``damping: {alpha: 0.001, beta: 0.01}``, C = αM + βK (ζ from 0.6 % to 6 %);
* physical: dampers of 0.05 N·s/m from every tenth mass to ground (non-proportional: complex modes;
  the network form, masses, springs and dampers written out).

For each:

* ``vib response FILE --t-end 999.99 --samples 100000 -o out.csv``, the whole process (start-up,
  reading the YAML and the table, the exact march, writing the 200-column CSV: some 390 MB);
* the script that loads the same table and runs ``scipy.signal.lsim`` (first-order hold: exact for
  a piecewise-linear input) on the same state-space system, writing nothing;

interleaved, RUNS runs each: the median wall times, and the ratio vib/script as the median of the
RUNS pairs (run i of one against run i of the other, under the same load) with the lowest and highest;
the goal is a ratio of at most 0.5; and the same for their processor time (user + system), which a
loaded machine disturbs less.  Then the error of vib relative to the peak against lsim's response
(in this process), and, for Rayleigh damping, ``solve_ivp`` (RK45, rtol 1e-9, atol 1e-12, the table
interpolated linearly), computing only, once (it is slow), and its error.

The force is on the last mass, sampled every 0.01 s for 1000 s.

    python benchmarks/loads.py [RUNS] [--no-ivp] [--one-thread]

(--no-ivp: without solve_ivp, some 3 minutes; --one-thread: one BLAS thread on both sides, for a
machine that other processes load.)
"""

from __future__ import annotations

import os
import statistics
import sys
import tempfile
import textwrap
import time

import numpy as np
from _timing import one_thread_option, print_table, ratio_spread, vib_command, wall_times

N_DOF = 200
ROWS = 100_000
DT = 0.01
ZETA = 0.02
ALPHA, BETA = 0.001, 0.01
DAMPER, EVERY = 0.05, 10
GOAL = 0.5

FORCE = f"forces:\n  f: {{on: m{N_DOF}, table: force.csv}}\n"
CHAIN = f"chain: {{n: {N_DOF}, m: 1.0, k: 1.0, ends: fixed-free}}\n"
SYSTEMS = {
    "modal": f"name: {N_DOF}-mass chain, modal damping\n{CHAIN}damping: {{ratio: {ZETA}}}\n{FORCE}",
    "Rayleigh": (f"name: {N_DOF}-mass chain, Rayleigh damping\n{CHAIN}"
                 f"damping: {{alpha: {ALPHA}, beta: {BETA}}}\n{FORCE}"),
    "physical": (f"name: {N_DOF}-mass chain, dampers on every tenth mass\nmasses:\n"
                 + "".join(f"  m{i + 1}: 1.0\n" for i in range(N_DOF)) + "springs:\n"
                 + "".join(f"  k{i + 1}: {{between: [{'ground' if i == 0 else f'm{i}'}, m{i + 1}], k: 1.0}}\n"
                           for i in range(N_DOF)) + "dampers:\n"
                 + "".join(f"  c{i + 1}: {{between: [ground, m{i + 1}], c: {DAMPER}}}\n"
                           for i in range(0, N_DOF, EVERY)) + FORCE),
}

MATRICES = f"""
import numpy as np
n = {N_DOF}
K = np.zeros((n, n)); i = np.arange(n)
K[i, i] = 2.0; K[n - 1, n - 1] = 1.0; K[i[:-1], i[:-1] + 1] = -1.0; K[i[:-1] + 1, i[:-1]] = -1.0
M = np.eye(n)
"""

DAMPING = {
    "modal": f"""
import scipy.linalg
w2, phi = scipy.linalg.eigh(K, M)  # mass-normalized
C = M @ phi @ np.diag(2 * {ZETA} * np.sqrt(w2)) @ phi.T @ M
""",
    "Rayleigh": f"""
C = {ALPHA} * M + {BETA} * K
""",
    "physical": f"""
C = np.zeros((n, n)); C[i[::{EVERY}], i[::{EVERY}]] = {DAMPER}
""",
}

STATE_SPACE = """
Minv = np.linalg.inv(M)
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
B = np.zeros((2 * n, 1)); B[n:, :] = Minv[:, n - 1:]
Cout = np.hstack([np.eye(n), np.zeros((n, n))]); D = np.zeros((n, 1))
"""

LSIM = """
import sys, scipy.signal
data = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
t, f = data[:, 0], data[:, 1]
_, y, _ = scipy.signal.lsim((A, B, Cout, D), f, t)
"""


def _inputs(tmp: str) -> tuple[str, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(1)
    t = np.arange(ROWS) * DT
    f = np.sin(0.3 * t) * np.exp(-t / 300) + 0.2 * rng.standard_normal(ROWS)
    table = os.path.join(tmp, "force.csv")
    np.savetxt(table, np.column_stack([t, f]), delimiter=",", header="t,F", comments="", fmt="%.17g")
    return table, t, f


def _matrices(kind: str) -> tuple[np.ndarray, ...]:
    scope: dict = {}
    exec(textwrap.dedent(MATRICES + DAMPING[kind] + STATE_SPACE), scope)
    return tuple(scope[k] for k in ("A", "B", "Cout", "D"))


def main(runs: int = 5, ivp: bool = True) -> list[tuple]:
    import scipy.signal

    import vibcli

    vib = vib_command()
    rows: list[tuple] = []
    with tempfile.TemporaryDirectory() as tmp:
        table, t, f = _inputs(tmp)
        t_end = repr(float(t[-1]))
        commands, out = {}, os.path.join(tmp, "out.csv")
        for kind, text in SYSTEMS.items():
            system = os.path.join(tmp, f"{kind}.yaml")
            with open(system, "w") as fh:
                fh.write(text)
            script = os.path.join(tmp, f"lsim_{kind}.py")
            with open(script, "w") as fh:
                fh.write(textwrap.dedent(MATRICES + DAMPING[kind] + STATE_SPACE + LSIM))
            commands[f"vib {kind}"] = [*vib, "response", system, "--t-end", t_end, "--samples", str(ROWS),
                                       "-o", out]
            commands[f"lsim {kind}"] = [sys.executable, script, table]
        cpu: dict[str, list[float]] = {}
        times = wall_times(commands, runs, cpu)
        with open(out) as fh:
            assert fh.readline().startswith("t,m1,") and sum(1 for _ in fh) == ROWS
        grid = np.linspace(0.0, t[-1], ROWS)  # the command's --samples grid
        for kind in SYSTEMS:
            med = statistics.median(times[f"vib {kind}"]), statistics.median(times[f"lsim {kind}"])
            rows.append((f"vib response -o, 200-DOF chain, {kind} damping", med[0],
                         "load table + scipy.signal.lsim script", med[1], "s", GOAL,
                         ratio_spread(times, f"vib {kind}", f"lsim {kind}")))
            rows.append(("  the same, CPU time (user + system)", statistics.median(cpu[f"vib {kind}"]),
                         "the same, CPU time", statistics.median(cpu[f"lsim {kind}"]), "s", GOAL,
                         ratio_spread(cpu, f"vib {kind}", f"lsim {kind}")))
        for kind in SYSTEMS:
            ours = vibcli.solve(vibcli.load(os.path.join(tmp, f"{kind}.yaml"))).evaluate(
                grid, derivatives=0).displacement
            A, B, Cout, D = _matrices(kind)
            _, reference, _ = scipy.signal.lsim((A, B, Cout, D), f, t)
            peak = float(np.abs(reference).max())
            rows.append((f"  max |vib - lsim| / peak, {kind} damping", float(np.abs(ours - reference).max())
                         / peak, "(lsim: first-order hold, exact here)", None, " "))
            if kind == "Rayleigh" and ivp:
                rows.append(_solve_ivp(A, B[:, 0], t, f, reference, statistics.median(times["vib Rayleigh"])))
    return rows


def _solve_ivp(A: np.ndarray, b: np.ndarray, t: np.ndarray, f: np.ndarray, reference: np.ndarray,
               vib: float) -> tuple:
    """solve_ivp (RK45, rtol 1e-9, atol 1e-12, the table interpolated linearly), computing only."""
    from scipy.integrate import solve_ivp

    start = time.perf_counter()
    sol = solve_ivp(lambda tt, y: A @ y + b * np.interp(tt, t, f), (0.0, t[-1]), np.zeros(2 * N_DOF),
                    t_eval=t, rtol=1e-9, atol=1e-12)
    t_ivp = time.perf_counter() - start
    err = float(np.abs(sol.y[:N_DOF].T - reference).max()) / float(np.abs(reference).max())
    print(f"solve_ivp: {t_ivp:.4g} s, its max error / peak against lsim {err:.2g}")
    return ("vib response -o, Rayleigh damping", vib, "solve_ivp RK45 rtol 1e-9 (compute only)", t_ivp, "s")


if __name__ == "__main__":
    args = [a for a in one_thread_option(sys.argv[1:]) if a != "--no-ivp"]
    print_table(main(int(args[0]) if args else 5, ivp="--no-ivp" not in sys.argv))
