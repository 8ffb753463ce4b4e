"""CSV writing: vibcli's streaming writer against numpy.savetxt on the same array, same run.

Also the whole `vib response` command at 10⁶ samples, and its peak memory at 10⁷
samples (streamed in blocks, never 10⁷ rows in memory).

    python benchmarks/csv_writer.py [SAMPLES]
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile

import numpy as np
from _timing import best_of, print_table, vib_command

from vibcli import default_system
from vibcli import modes as modal_analysis
from vibcli.analysis.free import free_vibration
from vibcli.output.csv_text import write_csv


def peak_rss_mb(cmd: list[str]) -> float:
    """Peak resident memory (MB) of one run of ``cmd``, measured by a small fresh parent.

    (RUSAGE_CHILDREN of a tiny parent: ru_maxrss survives exec, so it must not be this
    process, whose own peak is large.)
    """
    probe = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True, "
             "stdout=subprocess.DEVNULL); "
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run(["/bin/sh", "-c", 'exec "$0" "$@"', sys.executable, "-c", probe, *cmd],
                         capture_output=True, text=True, check=True)
    return int(out.stdout.strip()) / 1024


def main(samples: int = 1_000_000, big: int = 10_000_000) -> list[tuple[str, float, str, float, str]]:
    modal = modal_analysis(default_system())
    sol = free_vibration(modal, np.array([0.0, 1.0]), np.zeros(2))
    t = np.arange(samples) * 0.05
    r = sol.evaluate(t)
    data = np.column_stack([t, r.displacement])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        ours_path = os.path.join(tmp, "ours.csv")
        theirs_path = os.path.join(tmp, "savetxt.csv")

        def ours() -> None:
            with open(ours_path, "wb") as fh:
                write_csv(fh, ["t", "m1", "m2"], (data[i:i + 65536] for i in range(0, samples, 65536)))

        def theirs() -> None:
            np.savetxt(theirs_path, data, delimiter=",", header="t,m1,m2", comments="")

        t_ours, t_theirs = best_of(ours), best_of(theirs)
        check = np.loadtxt(ours_path, delimiter=",", skiprows=1)
        assert np.array_equal(check, data), "CSV does not round-trip"
        rows.append((f"write_csv, {samples:.0e} rows x 3 (best of 3)", t_ours,
                     "numpy.savetxt, same array", t_theirs, "s"))

        out = os.path.join(tmp, "cmd.csv")
        cmd = [*vib_command(), "response", "--samples", str(samples), "--t-end",
               str(0.05 * (samples - 1)), "-o", out]
        whole = statistics.median(best_of(lambda: subprocess.run(cmd, check=True), 1)
                                  for _ in range(3))
        rows.append((f"vib response --samples {samples:.0e} -o (median 3)", whole,
                     "numpy.savetxt of the array", t_theirs, "s"))

        big_cmd = [*vib_command(), "response", "--samples", str(big), "-o", out]
        numpy_only = [sys.executable, "-c", "import numpy"]
        rows.append((f"peak memory, vib response --samples {big:.0e}", peak_rss_mb(big_cmd),
                     'python -c "import numpy"', peak_rss_mb(numpy_only), "M"))
    return rows


if __name__ == "__main__":
    print_table(main(int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000))
