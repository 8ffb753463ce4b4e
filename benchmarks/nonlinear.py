"""`vib response` on a nonlinear model: a 100-mass chain with ten Duffing springs, 10⁴ output samples,
the whole command against a script that calls solve_ivp (DOP853, the same tolerances) on a vectorised
right-hand side and writes the same CSV.  Both are whole processes, timed interleaved; the goal is a
ratio ≤ 1.2 (issue 26).  The two outputs are compared too (the same integrator at the same tolerances:
their samples agree to the tolerances, not bit for bit).

    python benchmarks/nonlinear.py [--one-thread]
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from _timing import one_thread_option, print_table, ratio_spread, user_environment, vib_command, wall_times

N_MASSES = 100
SAMPLES = 10_000
T_END = 50.0
K3 = 50.0  # N/m³ on every tenth spring (k = 1 N/m, m = 1 kg, released from 0.5 m: k3·x²/k ≈ 12)

SCRIPT = '''
import sys
import numpy as np
from scipy.integrate import solve_ivp

n, samples, t_end, k3 = {n}, {samples}, {t_end!r}, {k3!r}
K = 2.0 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1)
K[-1, -1] = 1.0                                   # a chain from ground, its last mass free
cubic = np.arange(9, n, 10)                       # springs k10, k20, ...: between m(i-1) and m(i)
x0 = np.zeros(n)
x0[-1] = 0.5


def rhs(t, z):
    x, v = z[:n], z[n:]
    d = x[cubic] - x[cubic - 1]
    f = -K @ x
    f[cubic] -= k3 * d**3
    f[cubic - 1] += k3 * d**3
    return np.concatenate([v, f])


t = np.linspace(0.0, t_end, samples)
sol = solve_ivp(rhs, (0.0, t_end), np.concatenate([x0, np.zeros(n)]), method="DOP853", t_eval=t,
                rtol=1e-8, atol=1e-12)
out = np.column_stack([t, sol.y[:n].T])
sys.stdout.write(",".join(["t", *(f"m{{i + 1}}" for i in range(n))]) + "\\n")
np.savetxt(sys.stdout, out, delimiter=",", fmt="%.17g")
'''


def model() -> str:
    springs = []
    for i in range(1, N_MASSES + 1):
        a = "ground" if i == 1 else f"m{i - 1}"
        cubic = f", cubic: {K3}" if i % 10 == 0 else ""
        springs.append(f"  k{i}: {{between: [{a}, m{i}], k: 1{cubic}}}")
    return ("name: Duffing chain\nmasses: {" + ", ".join(f"m{i}: 1" for i in range(1, N_MASSES + 1))
            + "}\nsprings:\n" + "\n".join(springs) + f"\ninitial: {{displacement: {{m{N_MASSES}: 0.5}}}}\n")


def main(argv: list[str] | None = None) -> list[tuple]:
    one_thread_option(sys.argv[1:] if argv is None else argv)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "chain.yaml"
        path.write_text(model())
        script = Path(folder) / "ivp.py"
        script.write_text(SCRIPT.format(n=N_MASSES, samples=SAMPLES, t_end=T_END, k3=K3))
        vib = [*vib_command(), "response", str(path), "--t-end", repr(T_END), "--samples", str(SAMPLES), "-q"]
        ivp = [sys.executable, str(script)]
        env = user_environment()
        ours = np.loadtxt(subprocess.run(vib, capture_output=True, text=True, check=True, env=env).stdout
                          .splitlines()[1:], delimiter=",")
        theirs = np.loadtxt(subprocess.run(ivp, capture_output=True, text=True, check=True, env=env).stdout
                            .splitlines()[1:], delimiter=",")
        difference = float(np.max(np.abs(ours - theirs)))
        cpu: dict[str, list[float]] = {}
        times = wall_times({"vib": vib, "ivp": ivp}, 5, cpu)
    print(f"largest difference between the two outputs: {difference:.2e} m")
    what = f"vib response {N_MASSES} masses, 10 Duffing, {SAMPLES} samples"
    return [(what, statistics.median(times["vib"]), "solve_ivp script, vectorised rhs",
             statistics.median(times["ivp"]), "s", 1.2, ratio_spread(times, "vib", "ivp")),
            ("  the same, CPU time (user + system)", statistics.median(cpu["vib"]), "the same, CPU time",
             statistics.median(cpu["ivp"]), "s", 1.2, ratio_spread(cpu, "vib", "ivp"))]


if __name__ == "__main__":
    print_table(main())
