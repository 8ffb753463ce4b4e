"""Start-up: `vib modes --format csv` on the default system vs `python -c "import numpy"`.

Shell loops call vib hundreds of times, so its whole-process wall time should stay
close to the cost of importing numpy alone.  Median of N interleaved runs (default 15;
the target asks for at least 10).

    python benchmarks/startup.py [RUNS]
"""

from __future__ import annotations

import sys

from _timing import median_wall_time, print_table, vib_command


def main(runs: int = 15) -> list[tuple[str, float, str, float, str]]:
    med = median_wall_time({
        "vib": [*vib_command(), "modes", "--format", "csv"],
        "numpy": [sys.executable, "-c", "import numpy"],
        "table": [*vib_command(), "modes"],
    }, runs)
    return [
        ("vib modes --format csv (median wall time)", med["vib"], 'python -c "import numpy"',
         med["numpy"], "s"),
        ("vib modes (rich table)", med["table"], 'python -c "import numpy"', med["numpy"], "s"),
    ]


if __name__ == "__main__":
    print_table(main(int(sys.argv[1]) if len(sys.argv) > 1 else 15))
