"""Helpers shared by the benchmark scripts: whole-process timing and the result table."""

from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import time


def vib_command() -> list[str]:
    """The installed ``vib`` script, or ``python -m vibcli`` when it is not on PATH."""
    exe = shutil.which("vib")
    return [exe] if exe else [sys.executable, "-m", "vibcli"]


def _user_environment() -> dict[str, str]:
    """The environment a user's shell has: bytecode caching on (a developer setting such as
    PYTHONDONTWRITEBYTECODE would make every run recompile vibcli and skew start-up)."""
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env


def median_wall_time(commands: dict[str, list[str]], runs: int = 10) -> dict[str, float]:
    """Median wall time (s) of each command over ``runs`` interleaved runs (one warm-up each)."""
    return {name: statistics.median(t) for name, t in wall_times(commands, runs).items()}


def wall_times(commands: dict[str, list[str]], runs: int = 10,
               cpu: dict[str, list[float]] | None = None) -> dict[str, list[float]]:
    """Every wall time (s) of each command over ``runs`` interleaved runs (one warm-up each).

    ``cpu``, if given, receives each run's CPU time (user + system, s), which a machine shared
    with other jobs disturbs less than the wall time.
    """
    import resource

    def used() -> float:
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        return r.ru_utime + r.ru_stime

    times: dict[str, list[float]] = {name: [] for name in commands}
    env = _user_environment()
    for cmd in commands.values():
        subprocess.run(cmd, stdout=subprocess.DEVNULL, check=True, env=env)
    for _ in range(runs):
        for name, cmd in commands.items():
            c0, t0 = used(), time.perf_counter()
            subprocess.run(cmd, stdout=subprocess.DEVNULL, check=True, env=env)
            times[name].append(time.perf_counter() - t0)
            if cpu is not None:
                cpu.setdefault(name, []).append(used() - c0)
    return times


def best_of(fn, runs: int = 3) -> float:
    """The shortest wall time (s) of ``runs`` calls of ``fn`` in this process."""
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def print_table(rows: list[tuple[str, float, str, float, str]]) -> None:
    """Rows of (what, figure, baseline name, baseline figure, unit); prints figure/baseline."""
    print(f"{'benchmark':<52} {'figure':>10} {'baseline':<36} {'baseline':>10} {'ratio':>7}")
    for what, fig, base_name, base, unit in rows:
        print(f"{what:<52} {fig:>9.4g}{unit:<1} {base_name:<36} {base:>9.4g}{unit:<1} "
              f"{fig / base:>7.2f}")
