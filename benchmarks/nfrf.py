"""Nonlinear frequency response, whole command: a 500-point harmonic-balance curve on a 10-DOF chain
with a Duffing spring (goal: ≤ 3 s).

* ``vib nfrf FILE --input m10 --amplitude 1 --f-min 0.16 --f-max 2 --points 500 --format csv``, the
  whole process (start-up, the YAML, the continuation with 5 harmonics through the resonances, the
  stability of the points, the folds, the backbone, the CSV), median of RUNS wall times, and its CPU
  time (user + system: what a loaded machine disturbs less);
* the same with ``--harmonics 1`` beside it (the classic one-harmonic balance): what the harmonics cost.

The system: 10 masses of 1 kg in a fixed-free chain of 1000 N/m springs (ω₁ ≈ 4.7 rad/s … ω₁₀ ≈ 63
rad/s), the first spring hardening (k3 = 1e6 N/m³), 2 % modal damping; the force on the free end.

    python benchmarks/nfrf.py [RUNS] [--one-thread]
"""

from __future__ import annotations

import os
import statistics
import sys
import tempfile

from _timing import one_thread_option, print_table, vib_command, wall_times

N_DOF = 10
POINTS = 500
GOAL = 3.0


def system_text() -> str:
    lines = ["name: 10-mass chain with a Duffing spring", "masses:"]
    lines += [f"  m{i}: 1" for i in range(1, N_DOF + 1)]
    lines += ["springs:", "  k1: {between: [ground, m1], k: 1000, cubic: 1e6}"]
    lines += [f"  k{i}: {{between: [m{i - 1}, m{i}], k: 1000}}" for i in range(2, N_DOF + 1)]
    lines += ["damping: {ratio: 0.02}"]
    return "\n".join(lines) + "\n"


def main(runs: int = 3) -> list[tuple[str, float, str, float, str]]:
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "chain.yaml")
        with open(path, "w") as f:
            f.write(system_text())
        base = [*vib_command(), "nfrf", path, "--input", "m10", "--amplitude", "1", "--f-min", "0.16",
                "--f-max", "2", "--points", str(POINTS), "--format", "csv"]
        commands = {"H5": base, "H1": [*base, "--harmonics", "1"]}
        cpu: dict[str, list[float]] = {}
        times = wall_times(commands, runs, cpu)
        out = os.path.join(folder, "curve.csv")
        import subprocess

        subprocess.run([*base, "-o", out], check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            points = sum(1 for _ in f) - 1
    wall = {k: statistics.median(v) for k, v in times.items()}
    used = {k: statistics.median(v) for k, v in cpu.items()}
    print(f"vib nfrf, --points {POINTS} ({points} points traced) on a {N_DOF}-DOF chain, 5 harmonics, whole "
          f"command: {wall['H5']:.2f} s wall, {used['H5']:.2f} s CPU (goal ≤ {GOAL:g} s)")
    print(f"the same with 1 harmonic: {wall['H1']:.2f} s wall, {used['H1']:.2f} s CPU")
    return [(f"vib nfrf {POINTS} pts × {N_DOF} DOF, H = 5 (whole command)", wall["H5"],
             "goal", GOAL, "s")]


if __name__ == "__main__":
    argv = one_thread_option(sys.argv[1:])
    print_table(main(int(argv[0]) if argv else 3))
