"""Start-up: `vib modes --format csv` on the default system vs `python -c "import numpy"`.

Shell loops call vib hundreds of times, so its whole-process wall time should stay
close to the cost of importing numpy alone: the goal is a ratio of at most 1.25.  Median of
N interleaved runs (default 21), with the spread of the per-run ratios (each vib run over the
numpy run beside it), the same ratio in CPU time (user + system, less disturbed by other jobs
on a shared machine than the wall time) and the load average.  ``--instructions`` also counts
the instructions each command executes (valgrind's callgrind, some 15 s a command): the one
figure that other jobs on the machine do not change.

    python benchmarks/startup.py [RUNS] [--instructions]
"""

from __future__ import annotations

import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

from _timing import print_table, vib_command, wall_times

#: The start-up goal: ``vib modes --format csv`` at most this many times ``import numpy``.
GOAL = 1.25


def _spread(a: list[float], b: list[float]) -> str:
    paired = sorted(x / y for x, y in zip(a, b))
    q = statistics.quantiles(paired, n=4)
    return f"per-run ratios {q[0]:.3f}-{q[2]:.3f} (quartiles), {paired[0]:.3f}-{paired[-1]:.3f} (range)"


def instructions(command: list[str]) -> int:
    """Instructions the command executes (callgrind's Ir), with a fixed hash seed."""
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    with tempfile.TemporaryDirectory() as tmp:
        proc = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={tmp}/out", *command],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env,
                              check=True)
    return int(re.search(r"Collected : (\d+)", proc.stderr).group(1))


def print_instructions() -> None:
    if shutil.which("valgrind") is None:
        print("instructions: valgrind is not installed")
        return
    vib = instructions([*vib_command(), "modes", "--format", "csv"])
    numpy = instructions([sys.executable, "-c", "import numpy"])
    print(f"  instructions: {vib / 1e6:.0f} M / {numpy / 1e6:.0f} M = {vib / numpy:.3f}")


def main(runs: int = 21) -> list[tuple[str, float, str, float, str]]:
    load = os.getloadavg()[0]
    cpu: dict[str, list[float]] = {}
    times = wall_times({
        "vib": [*vib_command(), "modes", "--format", "csv"],
        "numpy": [sys.executable, "-c", "import numpy"],
        "table": [*vib_command(), "modes"],
    }, runs, cpu)
    med = {name: statistics.median(t) for name, t in times.items()}
    cpu_med = {name: statistics.median(t) for name, t in cpu.items()}
    print(f"start-up, {runs} interleaved runs, load average {load:.2f} before and "
          f"{os.getloadavg()[0]:.2f} after (on {os.cpu_count()} cores):\n"
          f"  wall: vib modes --format csv / import numpy = {med['vib']:.4f} s / {med['numpy']:.4f} s = "
          f"{med['vib'] / med['numpy']:.3f} (goal <= {GOAL}); {_spread(times['vib'], times['numpy'])}\n"
          f"  cpu:  {cpu_med['vib']:.4f} s / {cpu_med['numpy']:.4f} s = "
          f"{cpu_med['vib'] / cpu_med['numpy']:.3f}; "
          f"{_spread(cpu['vib'], cpu['numpy'])}\n"
          f"  vib modes (table) / import numpy: wall {med['table'] / med['numpy']:.3f}, "
          f"cpu {cpu_med['table'] / cpu_med['numpy']:.3f}")
    return [
        ("vib modes --format csv (median wall time)", med["vib"], 'python -c "import numpy"',
         med["numpy"], "s"),
        ("vib modes (rich table)", med["table"], 'python -c "import numpy"', med["numpy"], "s"),
    ]


if __name__ == "__main__":
    numbers = [a for a in sys.argv[1:] if a.isdigit()]
    rows = main(int(numbers[0]) if numbers else 21)
    if "--instructions" in sys.argv:
        print_instructions()
    print_table(rows)
