"""The structural and shock subcommands, whole command, each beside the script a user would write
instead, timed in the same run (median of RUNS interleaved runs, wall clock, start-up included):

* ``vib srs examples/el_centro_1940_ns.csv --g --points 200 --f-min 0.1 --f-max 50 -o srs.csv``
  against a script that loads the record and, for each of the 200 frequencies, runs
  ``scipy.signal.lsim`` (first-order hold: linear between samples, exact at the samples for the
  piecewise-linear record) on the SDOF base-excitation state space, takes max |absolute
  acceleration| and max |relative displacement| over the record's samples and writes the same CSV
  columns. The script reads peaks only at the samples and ignores the free decay after the record
  (vib includes both); the spectra's differences are reported, and explained by a refined script
  (64 samples per period and the free decay for 3 periods after the record, in this process); and
  at every 20th frequency a dense DOP853 solution (rtol 1e-12, restarted at every row, sampled at
  256 points per period and its extremes refined on its dense output, and 3 periods of free decay)
  checks vib's stated bound on its peaks (1e-9);
* ``vib random examples/isolated_box.yaml --psd examples/random_base.csv --base --g --format json``
  against a script: the SDOF's FRF on 10⁵ log-spaced frequencies over the PSD's band times the PSD,
  ``numpy.trapezoid`` for m0, m2, m4 and the absolute acceleration's variance, ``json.dump``. The
  baseline's error against vib's adaptive integrals at several point counts, and the count that
  reaches 1e-6 relative;
* ``vib rsa examples/shear_frame.yaml --spectrum examples/design_spectrum.csv --format json``
  against a numpy script (``numpy.linalg.eigh`` of M^-1/2 K M^-1/2, Γ, Sa interpolated in period,
  SRSS of displacements, storey forces and base shear, ``json.dump``): start-up dominates both;
* ``vib modes FILE --participation --format csv`` on the 2000-mass explicit chain of
  ``benchmarks/whole.py`` against ``vib modes FILE --format csv`` on the same file (the cost of the
  participation) and against ``scipy.linalg.eigh(K, M)`` + Γ + effective masses + ``numpy.savetxt``;
  the two ``vib modes`` commands again in this process through click, warm (best of 3: the
  participation's cost without start-up's noise); and ``vibcli.participation`` alone beside
  ``vibcli.modes`` alone, in this process.

    python benchmarks/structural.py [RUNS]
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import textwrap

import numpy as np
from _timing import best_of, median_wall_time, print_table, vib_command
from whole import chain_yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RECORD = os.path.join(ROOT, "examples", "el_centro_1940_ns.csv")
BOX = os.path.join(ROOT, "examples", "isolated_box.yaml")
PSD = os.path.join(ROOT, "examples", "random_base.csv")
FRAME = os.path.join(ROOT, "examples", "shear_frame.yaml")
SPECTRUM = os.path.join(ROOT, "examples", "design_spectrum.csv")
ZETA = 0.05
SRS_POINTS, F_MIN, F_MAX = 200, 0.1, 50.0
RANDOM_POINTS = 100_000
CHAIN = 2000

SRS_SCRIPT = f"""
import sys
import numpy as np
import scipy.signal
rows = [line for line in open(sys.argv[1]) if not line.startswith("#")][1:]
t, a = np.loadtxt(rows, delimiter=",", unpack=True)
a = a * 9.80665
zeta = {ZETA}
f = np.geomspace({F_MIN}, {F_MAX}, {SRS_POINTS})
acc, disp = np.empty(f.size), np.empty(f.size)
for j, w in enumerate(2 * np.pi * f):
    # z'' + 2 zeta w z' + w^2 z = -a; absolute acceleration = -2 zeta w z' - w^2 z
    A = [[0.0, 1.0], [-w * w, -2 * zeta * w]]
    B = [[0.0], [-1.0]]
    C = [[1.0, 0.0], [-w * w, -2 * zeta * w]]
    _, y, _ = scipy.signal.lsim((A, B, C, [[0.0], [0.0]]), a, t)
    disp[j], acc[j] = np.abs(y).max(axis=0)
np.savetxt(sys.argv[2], np.column_stack([f, acc, disp, 2 * np.pi * f * disp]), delimiter=",",
           header="f_hz,absolute_acceleration,relative_displacement,pseudo_velocity", comments="")
"""

RANDOM_SCRIPT = """
import json, sys
import numpy as np
import yaml
doc = yaml.safe_load(open(sys.argv[1]))
m = float(doc["masses"]["box"]); k = float(doc["springs"]["isolators"]["k"])
zeta = float(doc["damping"]["ratio"])
rows = [line for line in open(sys.argv[2]) if not line.startswith("#")][1:]
fp, gp = np.loadtxt(rows, delimiter=",", unpack=True)
n = int(sys.argv[3])
f = np.geomspace(fp[0], fp[-1], n)
G = np.interp(f, fp, gp) * 9.80665**2
w = 2 * np.pi * f
wn = np.sqrt(k / m)
H = 1.0 / (wn**2 - w**2 + 2j * zeta * wn * w)            # relative displacement per base acceleration
T = (wn**2 + 2j * zeta * wn * w) * H                      # absolute acceleration per base acceleration
Gz = np.abs(H) ** 2 * G
m0, m2, m4 = (float(np.trapezoid(w**p * Gz, f)) for p in (0, 2, 4))
a_rms = float(np.sqrt(np.trapezoid(np.abs(T) ** 2 * G, f)))
nu = np.sqrt(m2 / m0) / (2 * np.pi)
r = np.sqrt(2 * np.log(nu * 1.0))
json.dump({"rms_displacement": [np.sqrt(m0)], "rms_velocity": [np.sqrt(m2)], "rms_acceleration": [a_rms],
           "m0": [m0], "m2": [m2], "m4": [m4], "upcrossing_rate_hz": [nu],
           "peak_factor": [r + 0.5772 / r]}, sys.stdout, indent=2)
"""

RSA_SCRIPT = """
import json, sys
import numpy as np
m, k = 1.0e4, 2.0e7
M = np.diag([2 * m, 2 * m, m]); ks = np.array([3 * k, 2 * k, k])
K = np.array([[ks[0] + ks[1], -ks[1], 0], [-ks[1], ks[1] + ks[2], -ks[2]], [0, -ks[2], ks[2]]])
rows = [line for line in open(sys.argv[1]) if not line.startswith("#")][1:]
tp, sp = np.loadtxt(rows, delimiter=",", unpack=True)
s = 1 / np.sqrt(np.diag(M))
w2, v = np.linalg.eigh(s[:, None] * K * s[None, :])
phi = s[:, None] * v                                       # mass-normalized shapes
w = np.sqrt(w2); T = 2 * np.pi / w
r = np.ones(3)
gamma = phi.T @ M @ r
sa = np.interp(T, tp, sp)
q = gamma * sa / w2
u = phi * q                                                # column j: mode j's peak displacements
forces = ks[:, None] * np.diff(np.vstack([np.zeros(3), u]), axis=0)
shear = r @ K @ u
srss = lambda x: np.sqrt((x**2).sum(axis=-1))
json.dump({"modes": [{"mode": j + 1, "period_s": T[j], "sa": sa[j], "participation_factor": gamma[j],
                      "modal_coordinate": q[j], "displacement": u[:, j].tolist(),
                      "spring_forces": forces[:, j].tolist(), "base_shear": shear[j]} for j in range(3)],
           "combined": {"displacement": srss(u).tolist(), "spring_forces": srss(forces).tolist(),
                        "base_shear": float(srss(shear))}}, sys.stdout, indent=2)
"""

MODES_SCRIPT = f"""
import sys
import numpy as np
import scipy.linalg
n = {CHAIN}
K = np.zeros((n, n)); i = np.arange(n)
K[i, i] = 2.0; K[n - 1, n - 1] = 1.0; K[i[:-1], i[:-1] + 1] = -1.0; K[i[:-1] + 1, i[:-1]] = -1.0
M = np.eye(n)
w2, phi = scipy.linalg.eigh(K, M)
phi = phi / phi[-1]
w = np.sqrt(w2)
r = np.ones(n)
mm = np.einsum("ij,ij->j", phi, M @ phi)
gamma = (phi.T @ (M @ r)) / mm
meff = gamma**2 * mm
frac = meff / (r @ M @ r)
np.savetxt(sys.stdout, np.column_stack([np.arange(1, n + 1), w, w / (2 * np.pi), 2 * np.pi / w, phi.T,
                                        gamma, meff, frac, np.cumsum(frac)]), delimiter=",")
"""


def _script(tmp: str, name: str, code: str) -> str:
    path = os.path.join(tmp, name)
    with open(path, "w") as fh:
        fh.write(textwrap.dedent(code))
    return path


def _record() -> tuple[np.ndarray, np.ndarray]:
    with open(RECORD) as fh:
        rows = [line for line in fh if not line.startswith("#")][1:]
    t, a = np.loadtxt(rows, delimiter=",", unpack=True)
    return t, a * 9.80665


def _refined_srs(f: np.ndarray, per_period: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """max |absolute acceleration| with lsim on the record refined to ≥ ``per_period`` samples per
    period (exact: the record is linear between its rows), over the record and over the free decay
    for 3 periods after it (sampled as finely)."""
    import scipy.signal

    t, a = _record()
    dt = t[1] - t[0]
    during, after = np.empty(f.size), np.empty(f.size)
    for j, fj in enumerate(f):
        w = 2 * np.pi * fj
        sys_ = ([[0.0, 1.0], [-w * w, -2 * ZETA * w]], [[0.0], [-1.0]], [[-w * w, -2 * ZETA * w]], [[0.0]])
        sub = max(1, int(np.ceil(per_period * fj * dt)))
        tr = np.linspace(t[0], t[-1], (t.size - 1) * sub + 1)
        _, y, x = scipy.signal.lsim(sys_, np.interp(tr, t, a), tr)
        td = np.linspace(0.0, 3.0 / fj, 3 * per_period + 1)
        _, yd, _ = scipy.signal.lsim(sys_, np.zeros(td.size), td, X0=x[-1])
        during[j], after[j] = np.abs(y).max(), np.abs(yd).max()
    return during, after


def _dop853_srs(f: np.ndarray, per_period: int = 256) -> np.ndarray:
    """max |absolute acceleration| by DOP853 (rtol 1e-12), restarted at every row (the record is
    linear between rows), its dense output sampled at ≥ ``per_period`` points per period and each
    sampled extreme within 1 % of the largest refined on it (bounded Brent, x tolerance 1e-14 s),
    over the record and 3 periods of free decay after it: an oracle for vib's peaks, independent of
    its method (sampling alone, even at 16384 points per period, leaves 1.8e-8: more than vib's
    bound)."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import minimize_scalar

    t, a = _record()
    out = np.empty(f.size)
    for j, fj in enumerate(f):
        w, z = 2 * np.pi * fj, ZETA
        y = [0.0, 0.0]
        pieces = [(t[k], t[k + 1], a[k], (a[k + 1] - a[k]) / (t[k + 1] - t[k])) for k in range(t.size - 1)]
        pieces.append((t[-1], t[-1] + 3.0 / fj, 0.0, 0.0))
        samples = []
        for t0, t1, a0, slope in pieces:
            def rhs(tt, y, t0=t0, a0=a0, slope=slope, z=z, w=w):
                return [y[1], -(a0 + slope * (tt - t0)) - 2 * z * w * y[1] - w * w * y[0]]

            sol = solve_ivp(rhs, (t0, t1), y, method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)
            s = np.linspace(t0, t1, max(8, int(np.ceil(per_period * fj * (t1 - t0)))) + 1)
            zz, vv = sol.sol(s)
            samples.append((sol, s, np.abs(-2 * z * w * vv - w * w * zz)))
            y = sol.y[:, -1]
        top = max(float(v.max()) for _, _, v in samples)
        for sol, s, v in samples:
            m = int(np.argmax(v))
            if v[m] < 0.99 * top:
                continue

            def g(x, sol=sol, z=z, w=w):
                zz, vv = sol.sol(x)
                return -abs(-2 * z * w * vv - w * w * zz)

            bounds = (s[max(m - 1, 0)], s[min(m + 1, len(s) - 1)])
            found = -minimize_scalar(g, bounds=bounds, method="bounded", options={"xatol": 1e-14}).fun
            top = max(top, found)
        out[j] = top
    return out


def _srs_rows(tmp: str, runs: int) -> list[tuple[str, float, str, float, str]]:
    script = _script(tmp, "srs.py", SRS_SCRIPT)
    ours, theirs = os.path.join(tmp, "srs_vib.csv"), os.path.join(tmp, "srs_lsim.csv")
    med = median_wall_time({
        "vib": [*vib_command(), "srs", RECORD, "--g", "--points", str(SRS_POINTS), "--f-min", str(F_MIN),
                "--f-max", str(F_MAX), "-o", ours],
        "lsim": [sys.executable, script, RECORD, theirs],
    }, runs)
    v = np.loadtxt(ours, delimiter=",", skiprows=1)
    b = np.loadtxt(theirs, delimiter=",", skiprows=1)
    assert np.allclose(v[:, 0], b[:, 0], rtol=1e-12)
    f = v[:, 0]
    diff = np.abs(v[:, 1] - b[:, 1]) / v[:, 1]
    ddiff = np.abs(v[:, 2] - b[:, 2]) / v[:, 2]
    during, after = _refined_srs(f)
    refined = np.maximum(during, after)
    rdiff = np.abs(v[:, 1] - refined) / v[:, 1]
    every = slice(None, None, 20)
    fine = _dop853_srs(f[every])
    low = (fine - v[every, 1]) / fine
    j, jd, jr = int(diff.argmax()), int(ddiff.argmax()), int(rdiff.argmax())
    print(f"srs: vib vs lsim at the samples: accel max rel. diff {diff[j]:.3g} at {f[j]:.3g} Hz "
          f"(vib {v[j, 1]:.6g}, lsim {b[j, 1]:.6g}); below 5 Hz {diff[f < 5].max():.3g}; "
          f"rel. disp. {ddiff[jd]:.3g} at {f[jd]:.3g} Hz; vib - lsim min {(v[:, 1] - b[:, 1]).min():.3g}")
    print(f"srs: vib vs lsim refined to 64 samples/period + 3 periods of free decay: accel max rel. diff "
          f"{rdiff[jr]:.3g} at {f[jr]:.3g} Hz; the free decay sets the peak at {int(np.sum(after > during))} "
          f"of {f.size} frequencies; below 1 Hz lsim@samples is {diff[f < 1].max():.3g} low")
    print(f"srs: vib below a dense DOP853 solution (peaks refined on its dense output), at {low.size} of the "
          f"frequencies: {low.min():.3g} to {low.max():.3g} (vib's stated bound: 1e-9 of the peak low)")
    what = f"vib srs El Centro --g, {SRS_POINTS} freqs -o"
    return [(what, med["vib"], f"lsim ×{SRS_POINTS} + savetxt script", med["lsim"], "s"),
            ("  accel SRS max rel. diff vs lsim@samples", diff[j], "below 5 Hz", diff[f < 5].max(), " "),
            ("  accel SRS max rel. diff vs lsim refined+decay", rdiff[jr], "rel. disp vs lsim@samples",
             ddiff[jd], " ")]


def _random_rows(tmp: str, runs: int) -> list[tuple[str, float, str, float, str]]:
    script = _script(tmp, "random.py", RANDOM_SCRIPT)
    vib = [*vib_command(), "random", BOX, "--psd", PSD, "--base", "--g", "--format", "json"]
    med = median_wall_time({"vib": vib, "trap": [sys.executable, script, BOX, PSD, str(RANDOM_POINTS)]}, runs)
    ours = json.loads(subprocess.run(vib, capture_output=True, text=True, check=True).stdout)
    keys = ("m0", "m2", "m4", "rms_acceleration")
    errors = {}
    for n in (1000, 3000, 10_000, 30_000, 100_000, 300_000, 1_000_000):
        out = subprocess.run([sys.executable, script, BOX, PSD, str(n)], capture_output=True, text=True,
                             check=True).stdout
        theirs = json.loads(out)
        errors[n] = max(abs(theirs[key][0] - ours[key][0]) / abs(ours[key][0]) for key in keys)
    print("random: trapezoid max rel. error (m0, m2, m4, a rms) against vib, by points: "
          + ", ".join(f"{n}: {e:.2g}" for n, e in errors.items()))
    enough = min((n for n, e in errors.items() if e <= 1e-6), default=None)
    return [("vib random box --base --g --format json", med["vib"],
             f"FRF×PSD trapezoid, {RANDOM_POINTS} pts", med["trap"], "s"),
            (f"  trapezoid {RANDOM_POINTS} pts: max rel. error vs vib", errors[RANDOM_POINTS],
             f"points for 1e-6: {enough}", errors.get(enough, float("nan")), " ")]


def _rsa_rows(tmp: str, runs: int) -> list[tuple[str, float, str, float, str]]:
    script = _script(tmp, "rsa.py", RSA_SCRIPT)
    vib = [*vib_command(), "rsa", FRAME, "--spectrum", SPECTRUM, "--format", "json"]
    med = median_wall_time({"vib": vib, "numpy": [sys.executable, script, SPECTRUM]}, runs)
    ours = json.loads(subprocess.run(vib, capture_output=True, text=True, check=True).stdout)["combined"]
    theirs = json.loads(subprocess.run([sys.executable, script, SPECTRUM], capture_output=True, text=True,
                                       check=True).stdout)["combined"]
    a = np.array([*ours["displacement"], *ours["spring_forces"].values(), ours["base_shear"]])
    b = np.array([*theirs["displacement"], *theirs["spring_forces"], theirs["base_shear"]])
    diff = float(np.max(np.abs(a - b) / np.abs(b)))
    print(f"rsa: vib vs numpy script, combined responses, max rel. diff {diff:.2g}")
    return [("vib rsa shear frame --format json", med["vib"], "numpy eigh + Γ + Sa + SRSS script",
             med["numpy"], "s")]


def _modes_rows(tmp: str, runs: int) -> list[tuple[str, float, str, float, str]]:
    path = os.path.join(tmp, "chain.yaml")
    chain_yaml(path, CHAIN)
    script = _script(tmp, "modes.py", MODES_SCRIPT)
    med = median_wall_time({
        "participation": [*vib_command(), "modes", path, "--participation", "--format", "csv"],
        "modes": [*vib_command(), "modes", path, "--format", "csv"],
        "eigh": [sys.executable, script],
    }, runs)
    import vibcli

    system = vibcli.load(path)
    result = vibcli.modes(system)
    part = best_of(lambda: vibcli.participation(system, modes=result))
    solve = best_of(lambda: vibcli.modes(system), runs=1)
    warm = _warm_cli(path)
    what = f"vib modes --participation csv, {CHAIN}-mass chain"
    return [(what, med["participation"], "vib modes --format csv, same file", med["modes"], "s"),
            (what, med["participation"], "eigh + Γ + meff + savetxt script", med["eigh"], "s"),
            ("  the same in process, warm (best of 3)", warm["participation"], "without --participation",
             warm["modes"], "s"),
            ("  participation() alone, in process", part, "modes() alone, in process", solve, "s")]


def _warm_cli(path: str, runs: int = 3) -> dict[str, float]:
    """The two ``vib modes`` commands through click in this process, after a first run of each
    (imports done): the participation's whole cost without start-up's noise, interleaved, best of
    ``runs``."""
    import time

    from click.testing import CliRunner

    from vibcli.cli.app import main as cli

    runner = CliRunner()
    commands = {"participation": ["modes", path, "--participation", "--format", "csv"],
                "modes": ["modes", path, "--format", "csv"]}
    times: dict[str, list[float]] = {name: [] for name in commands}
    for args in commands.values():
        assert runner.invoke(cli, args).exit_code == 0
    for _ in range(runs):
        for name, args in commands.items():
            t0 = time.perf_counter()
            runner.invoke(cli, args)
            times[name].append(time.perf_counter() - t0)
    return {name: min(t) for name, t in times.items()}


def main(runs: int = 5) -> list[tuple[str, float, str, float, str]]:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        rows += _srs_rows(tmp, runs)
        rows += _random_rows(tmp, 2 * runs)
        rows += _rsa_rows(tmp, 2 * runs)
        rows += _modes_rows(tmp, runs)
    return rows


if __name__ == "__main__":
    print_table(main(int(sys.argv[1]) if len(sys.argv) > 1 else 5))
