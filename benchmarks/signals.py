"""A long record's PSD, whole command, beside the script a user would write instead, in one run
(median of RUNS interleaved runs, wall clock, start-up included):

* ``vib spectrum RECORD.csv -o psd.csv`` on a record of SECONDS s at 10 kHz with four channels
  (the issue's figure: 600 s, 6·10⁶ rows, some 390 MB of CSV) against a script that reads the same
  CSV with ``numpy.loadtxt`` (the reader vib uses), calls ``scipy.signal.welch`` with vib's
  defaults (8 Hann segments, 50 % overlap, the mean kept) and writes the same CSV columns with
  ``numpy.savetxt``.  The two PSDs are compared (largest relative difference over the bins above
  1 % of each channel's peak).  The record: four sinusoids in seeded white noise, written once
  into a temporary folder.

    python benchmarks/signals.py [RUNS] [--seconds S] [--one-thread]
"""

from __future__ import annotations

import os
import sys
import tempfile
import textwrap

import numpy as np
from _timing import one_thread_option, print_table, ratio_spread, vib_command, wall_times

RATE = 10_000.0  # Hz
CHANNELS = ("a1", "a2", "a3", "a4")

SCRIPT = textwrap.dedent("""\
    import sys
    import numpy as np
    from scipy.signal import welch
    data = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, ndmin=2)
    t, x = data[:, 0], data[:, 1:]
    n = len(t)
    nperseg = int(n / (1 + 7 * 0.5))
    f, p = welch(x, fs=1 / (t[1] - t[0]), window="hann", nperseg=nperseg, noverlap=round(nperseg / 2),
                 detrend=False, axis=0)
    np.savetxt(sys.argv[2], np.column_stack([f, p]), delimiter=",", fmt="%.17g", comments="",
               header="f_hz," + ",".join("psd_a%d" % (i + 1) for i in range(x.shape[1])))
    """)


def write_record(path: str, seconds: float) -> int:
    """The record (seeded): rows written in blocks, so that memory stays bounded; returns the rows."""
    rng = np.random.default_rng(20261224)
    rows = int(seconds * RATE)
    with open(path, "w") as f:
        f.write("t," + ",".join(CHANNELS) + "\n")
        block = 200_000
        for start in range(0, rows, block):
            t = np.arange(start, min(rows, start + block)) / RATE
            x = rng.standard_normal((len(t), len(CHANNELS)))
            for i, hz in enumerate((31.0, 120.0, 447.0, 1210.0)):
                x[:, i] += 3.0 * np.sin(2 * np.pi * hz * t)
            np.savetxt(f, np.column_stack([t, x]), delimiter=",", fmt=["%.10g"] + ["%.6g"] * len(CHANNELS))
    return rows


def main(runs: int, seconds: float) -> None:
    with tempfile.TemporaryDirectory() as folder:
        record = os.path.join(folder, "record.csv")
        rows = write_record(record, seconds)
        script = os.path.join(folder, "psd.py")
        with open(script, "w") as f:
            f.write(SCRIPT)
        out_vib, out_script = os.path.join(folder, "vib.csv"), os.path.join(folder, "script.csv")
        commands = {"vib": [*vib_command(), "spectrum", record, "-o", out_vib],
                    "script": [sys.executable, script, record, out_script]}
        times = wall_times(commands, runs)
        a = np.loadtxt(out_vib, delimiter=",", skiprows=1)
        b = np.loadtxt(out_script, delimiter=",", skiprows=1)
        assert a.shape == b.shape, (a.shape, b.shape)
        big = b[:, 1:] > 0.01 * b[:, 1:].max(axis=0)
        difference = float(np.max(np.abs(a[:, 1:][big] / b[:, 1:][big] - 1)))
        size = os.path.getsize(record) / 2**20
        print(f"record: {rows:,} rows × {len(CHANNELS)} channels, {size:.0f} MiB; PSDs differ by at most "
              f"{difference:.1e} (relative, bins above 1 % of the peak)")
        spread = ratio_spread(times, "vib", "script")
        median = {name: sorted(t)[len(t) // 2] for name, t in times.items()}
        print_table([(f"vib spectrum, {seconds:g} s at 10 kHz × 4, PSD to CSV", median["vib"],
                      "loadtxt + welch + savetxt", median["script"], "s", 1.2, spread)])


if __name__ == "__main__":
    args = one_thread_option(sys.argv[1:])
    seconds = 600.0
    if "--seconds" in args:
        i = args.index("--seconds")
        seconds = float(args[i + 1])
        del args[i:i + 2]
    main(int(args[0]) if args else 3, seconds)
