"""``vib fit --method lscf --order 60`` on four channels × 5000 lines, the whole command, beside the
scripts a user would write instead:

* a numpy script: ``numpy.loadtxt`` of the same CSV, the LSCF normal equations of every order 1 … 60
  (the Toeplitz blocks, the reduced matrix, the roots: the same estimator, no stability chart, no
  LSFD), the poles of the highest order printed as JSON;
* where sdypy-EMA is installed (``pip install "vibcli[compare]"``): a script that imports it, builds
  its ``Model`` on the same data (``pol_order_high=60``) and calls ``get_poles`` — the issue's
  baseline (goal: vib ≤ 1 × it) — and the check that its physical poles of the highest order are
  vib's within 1e-3 in frequency (sdypy's own stability tolerance).

Every figure is the wall time of a whole process, median of RUNS interleaved runs; the ratio is the
median of the runs' pairs (run i against run i).  The FRF: three modes (50, 120, 270 Hz; ζ 1 %, 2 %,
1.5 %) from the closed-form sum of modes with 1 % complex noise (seeded), written with ``%.17g``.

    python benchmarks/fit.py [RUNS] [--one-thread]
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import textwrap

import numpy as np
from _timing import one_thread_option, print_table, ratio_spread, user_environment, vib_command, wall_times

#: The ratio wanted: the whole vib command over the sdypy-EMA script.
GOAL = 1.0
LINES, ORDER = 5000, 60


def write_frf(path: str) -> None:
    f = np.linspace(0.0, 400.0, LINES + 1)[1:]
    w = 2 * np.pi * f
    fn, zeta = np.array([50.0, 120.0, 270.0]), np.array([0.01, 0.02, 0.015])
    shapes = np.array([[1.0, 0.8, 0.3], [0.6, -1.0, 0.9], [0.2, 0.5, -1.0], [0.9, 0.1, 0.6]])
    wn = 2 * np.pi * fn
    H = sum(np.outer(1 / (wn[r] ** 2 - w**2 + 2j * zeta[r] * wn[r] * w), shapes[:, r] * wn[r] ** 2)
            for r in range(3))
    rng = np.random.default_rng(7)
    H = H * (1 + 0.01 * (rng.standard_normal(H.shape) + 1j * rng.standard_normal(H.shape)) / np.sqrt(2))
    columns = [f] + [part for j in range(4) for part in (H[:, j].real, H[:, j].imag)]
    header = "f_hz," + ",".join(f"re_{c},im_{c}" for c in "abcd")
    np.savetxt(path, np.column_stack(columns), delimiter=",", header=header, comments="", fmt="%.17g")


_READ = """
import json, sys
import numpy as np
rows = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
f = rows[:, 0]
H = rows[:, 1::2] + 1j * rows[:, 2::2]
"""

NUMPY = _READ + textwrap.dedent(f"""
    order = {ORDER}
    d_max = 2 * order
    dt = 1 / (2 * f[-1])
    E = np.exp(1j * np.outer(2 * np.pi * f * dt, np.arange(d_max + 1)))
    r = E.sum(axis=0).real
    t = (np.sum(np.abs(H) ** 2, axis=1) @ E).real
    sp, sm = -(H.T @ E).real, -(H.T @ E.conj()).real
    i = np.arange(d_max + 1)
    lag = i[:, None] - i[None, :]
    R, T = r[np.abs(lag)], t[np.abs(lag)]
    S = [np.where(lag >= 0, sp[o][np.abs(lag)], sm[o][np.abs(lag)]) for o in range(H.shape[1])]
    for n in range(1, order + 1):
        d = 2 * n
        Sn = np.stack([s[:d + 1, :d + 1] for s in S])
        RinvS = np.linalg.solve(R[:d + 1, :d + 1], Sn)
        M = T[:d + 1, :d + 1] - np.tensordot(Sn, RinvS, axes=([0, 1], [0, 1]))
        alpha = np.append(np.linalg.solve(M[:d, :d], -M[:d, d]), 1.0)
        s = -np.log(np.roots(alpha[::-1]).astype(complex)) / dt
    s = s[(s.imag > 0) & (s.real < 0)]
    poles = {{"f_hz": (np.abs(s) / (2 * np.pi)).tolist(), "zeta": (-s.real / np.abs(s)).tolist()}}
    json.dump(poles, sys.stdout)
""")

SDYPY = _READ + textwrap.dedent(f"""
    from sdypy import EMA
    model = EMA.Model(frf=H.T, freq=f, lower=0, upper=float(f[-1]), pol_order_high={ORDER},
                      frf_form="receptance")
    model.get_poles(show_progress=False)
    s = -np.asarray(model.all_poles[-1])  # sdypy's poles are −s
    s = s[(s.imag > 0) & (s.real < 0)]
    poles = {{"f_hz": (np.abs(s) / (2 * np.pi)).tolist(), "zeta": (-s.real / np.abs(s)).tolist()}}
    json.dump(poles, sys.stdout)
""")


def _has_sdypy() -> bool:
    try:
        import sdypy.EMA  # noqa: F401
    except ImportError:
        return False
    return True


def _same_poles(frf: str, script: str) -> str:
    """How the sdypy script's poles compare with vib's modes (each vib mode's nearest sdypy pole)."""
    env = user_environment()
    vib = json.loads(subprocess.run([*vib_command(), "fit", frf, "--method", "lscf", "--order", str(ORDER),
                                     "--format", "json"], capture_output=True, check=True, env=env).stdout)
    theirs = json.loads(subprocess.run([sys.executable, script, frf], capture_output=True, check=True,
                                       env=env).stdout)
    worst_f = worst_z = 0.0
    for m in vib["modes"]:
        j = int(np.argmin(np.abs(np.array(theirs["f_hz"]) - m["f_hz"])))
        worst_f = max(worst_f, abs(theirs["f_hz"][j] / m["f_hz"] - 1))
        worst_z = max(worst_z, abs(theirs["zeta"][j] / m["damping_ratio"] - 1))
    return (f"sdypy-EMA's poles beside vib's {len(vib['modes'])} modes: frequencies within {worst_f:.2e}, "
            f"ζ within {worst_z:.2e} ({'the same poles' if worst_f <= 1e-3 else 'NOT the same poles'} "
            "at sdypy's 1e-3)")


def main(argv: list[str] | None = None) -> list[tuple]:
    args = one_thread_option(list(sys.argv[1:] if argv is None else argv))
    runs = int(args[0]) if args else 10
    rows: list[tuple] = []
    with tempfile.TemporaryDirectory() as tmp:
        frf = os.path.join(tmp, "frf.csv")
        write_frf(frf)
        scripts = {"numpy": NUMPY, "sdypy": SDYPY}
        for name, text in scripts.items():
            with open(os.path.join(tmp, f"{name}_baseline.py"), "w") as fh:
                fh.write(text)
        commands = {"vib": [*vib_command(), "fit", frf, "--method", "lscf", "--order", str(ORDER),
                            "--format", "json"],
                    "numpy": [sys.executable, os.path.join(tmp, "numpy_baseline.py"), frf]}
        sdypy = _has_sdypy()
        if sdypy:
            commands["sdypy"] = [sys.executable, os.path.join(tmp, "sdypy_baseline.py"), frf]
        cpu: dict[str, list[float]] = {}
        times = wall_times(commands, runs, cpu)
        med = {name: statistics.median(t) for name, t in times.items()}
        what = f"vib fit --method lscf --order {ORDER}, 4 × {LINES}"
        rows.append((what, med["vib"], "numpy.loadtxt + LSCF poles script", med["numpy"], "s", None,
                     ratio_spread(times, "vib", "numpy")))
        if sdypy:
            rows.append((what, med["vib"], "sdypy-EMA Model + get_poles", med["sdypy"], "s", GOAL,
                         ratio_spread(times, "vib", "sdypy")))
            rows.append(("  the same, CPU time (user + system)", statistics.median(cpu["vib"]),
                         "sdypy-EMA, CPU time", statistics.median(cpu["sdypy"]), "s", None,
                         ratio_spread(cpu, "vib", "sdypy")))
            print(_same_poles(frf, os.path.join(tmp, "sdypy_baseline.py")))
        else:
            print('sdypy-EMA is not installed (pip install "vibcli[compare]"): its baseline is left out')
    return rows


if __name__ == "__main__":
    print_table(main())
