"""Whole commands as a user types them, each beside the script a user would write instead.

Every figure is the wall time of a whole process (start-up, reading the file, computing, writing
the output), median of RUNS interleaved runs; the ratio is the median of the RUNS pairs' ratios (run i
against run i, under the same load), with the lowest and highest, and the same for their processor
time (user + system), which a loaded machine disturbs less; the baseline
script computes and writes the same numbers with numpy/scipy directly:

* ``vib modes FILE --format csv`` on a 2000-mass explicit chain (every mode, every shape) against
  building K and M, ``scipy.linalg.eigh(K, M)`` and ``numpy.savetxt`` of ω and the shapes (goal: a
  ratio of at most 1.2);
* ``vib modes FILE --format json`` on a 1000-mass damped chain (dampers on every tenth mass: not
  proportional) against the state matrix, ``scipy.linalg.eig`` and ``json.dump`` of ωₙ, ζ, ω_d
  (goal: at most 1.5);
* ``vib frf FILE -o frf.csv`` over 10⁴ frequencies on a 100-mass damped chain against a chunked,
  batched ``numpy.linalg.solve`` of (K − ω²M + iωC)x = e₁ writing the same columns with
  ``numpy.savetxt``;
* all 3000 modes of a 3000-mass chain, whole command, under a generous limit (60 s): the guard
  against per-mode O(n²) work in the reports (a 2000-mass run once took 39 s that way).

    python benchmarks/whole.py [RUNS] [--one-thread]

(--one-thread: one BLAS thread on both sides, for a machine that other processes load.)
"""

from __future__ import annotations

import os
import statistics
import sys
import tempfile
import textwrap

from _timing import median_wall_time, one_thread_option, print_table, ratio_spread, vib_command, wall_times

#: The ratios wanted (whole command / the user's script): the 2000-mass chain's modes, the damped chain's.
GOAL_MODES, GOAL_DAMPED = 1.2, 1.5


def chain_yaml(path: str, n: int, damper_every: int = 0) -> None:
    with open(path, "w") as fh:
        fh.write(f"name: {n}-mass chain\nmasses:\n")
        fh.writelines(f"  m{i + 1}: 1.0\n" for i in range(n))
        fh.write("springs:\n")
        fh.writelines(f"  k{i + 1}: {{between: [{'ground' if i == 0 else f'm{i}'}, m{i + 1}], k: 1.0}}\n"
                      for i in range(n))
        if damper_every:
            fh.write("dampers:\n")
            fh.writelines(f"  c{i + 1}: {{between: [ground, m{i + 1}], c: 0.01}}\n"
                          for i in range(0, n, damper_every))


_MATRICES = """
import numpy as np
n = {n}
K = np.zeros((n, n)); i = np.arange(n)
K[i, i] = 2.0; K[n - 1, n - 1] = 1.0; K[i[:-1], i[:-1] + 1] = -1.0; K[i[:-1] + 1, i[:-1]] = -1.0
M = np.eye(n)
C = np.zeros((n, n)); C[i[::{every}], i[::{every}]] = 0.01
"""

EIGH_SCRIPT = _MATRICES + """
import sys, scipy.linalg
w2, phi = scipy.linalg.eigh(K, M)
phi = phi / phi[-1]
np.savetxt(sys.stdout, np.column_stack([np.sqrt(w2), phi.T]), delimiter=",")
"""

EIG_SCRIPT = _MATRICES + """
import sys, json, scipy.linalg
Minv = np.linalg.inv(M)
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
lam, V = scipy.linalg.eig(A)
lam = lam[lam.imag > 0]
order = np.argsort(np.abs(lam)); lam = lam[order]
wn = np.abs(lam)
json.dump({{"modes": [{{"omega_rad_s": float(w), "damping_ratio": float(-l.real / w),
                        "omega_d_rad_s": float(l.imag)}} for w, l in zip(wn, lam)]}}, sys.stdout, indent=2)
"""

SOLVE_SCRIPT = _MATRICES + """
import sys
f = np.linspace({f_min}, {f_max}, {points})
w = 2 * np.pi * f
out = open(sys.argv[1], "w")
out.write("f_hz,omega_rad_s," + ",".join(f"m{{j + 1}}_mag,m{{j + 1}}_phase_deg" for j in range(n)) + "\\n")
b = np.zeros(n, complex); b[0] = 1.0
for s in range(0, len(w), 256):
    ws = w[s:s + 256, None, None]
    H = np.linalg.solve(K - ws**2 * M + 1j * ws * C, np.broadcast_to(b, (len(ws), n))[..., None])[..., 0]
    cols = [f[s:s + 256], w[s:s + 256]]
    for j in range(n):
        cols += [np.abs(H[:, j]), np.degrees(np.angle(H[:, j]))]
    np.savetxt(out, np.column_stack(cols), delimiter=",")
"""


def _script(tmp: str, name: str, code: str) -> str:
    path = os.path.join(tmp, name)
    with open(path, "w") as fh:
        fh.write(textwrap.dedent(code))
    return path


def main(runs: int = 5) -> list[tuple]:
    vib = vib_command()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        c2000, d1000, d100, c3000 = (os.path.join(tmp, f"{name}.yaml")
                                     for name in ("c2000", "d1000", "d100", "c3000"))
        chain_yaml(c2000, 2000)
        chain_yaml(d1000, 1000, damper_every=10)
        chain_yaml(d100, 100, damper_every=10)
        chain_yaml(c3000, 3000)
        eigh = _script(tmp, "eigh.py", EIGH_SCRIPT.format(n=2000, every=10))
        eig = _script(tmp, "eig.py", EIG_SCRIPT.format(n=1000, every=10))
        solve = _script(tmp, "solve.py", SOLVE_SCRIPT.format(n=100, every=10, f_min=0.001, f_max=0.4,
                                                            points=10_000))
        out = os.path.join(tmp, "frf.csv")
        cpu: dict[str, list[float]] = {}
        times = wall_times({
            "modes": [*vib, "modes", c2000, "--format", "csv"],
            "eigh": [sys.executable, eigh],
            "damped": [*vib, "modes", d1000, "--format", "json"],
            "eig": [sys.executable, eig],
            "frf": [*vib, "frf", d100, "--f-min", "0.001", "--f-max", "0.4", "--points", "10000", "-o", out],
            "solve": [sys.executable, solve, os.path.join(tmp, "solve.csv")],
        }, runs, cpu)
        med = {name: statistics.median(t) for name, t in times.items()}
        rows.append(("vib modes FILE --format csv, 2000-mass chain", med["modes"],
                     "eigh(K, M) + savetxt script", med["eigh"], "s", GOAL_MODES,
                     ratio_spread(times, "modes", "eigh")))
        rows.append(("  the same, CPU time (user + system)", statistics.median(cpu["modes"]),
                     "the same, CPU time", statistics.median(cpu["eigh"]), "s", GOAL_MODES,
                     ratio_spread(cpu, "modes", "eigh")))
        rows.append(("vib modes FILE --format json, 1000-mass damped", med["damped"],
                     "state-space eig + json script", med["eig"], "s", GOAL_DAMPED,
                     ratio_spread(times, "damped", "eig")))
        rows.append(("  the same, CPU time (user + system)", statistics.median(cpu["damped"]),
                     "the same, CPU time", statistics.median(cpu["eig"]), "s", GOAL_DAMPED,
                     ratio_spread(cpu, "damped", "eig")))
        rows.append(("vib frf FILE -o (10^4 freqs, 100-mass damped)", med["frf"],
                     "batched solve + savetxt script", med["solve"], "s", None,
                     ratio_spread(times, "frf", "solve")))
        guard = median_wall_time({"all": [*vib, "modes", c3000, "--count", "3000", "--format", "csv"]}, 1)
        rows.append(("vib modes, 3000-mass chain, all modes (guard)", guard["all"], "limit", 60.0, "s"))
    return rows


if __name__ == "__main__":
    args = one_thread_option(sys.argv[1:])
    print_table(main(int(args[0]) if args else 5))
