"""Run every benchmark and print one table: each figure beside its baseline and the ratio.

    python benchmarks/run_all.py
"""

from __future__ import annotations

import csv_writer
import large
import loads
import nonlinear
import response
import startup
import structural
import sweep
import whole
from _timing import print_table


def main() -> None:
    rows = []
    rows += startup.main()
    rows += csv_writer.main()
    rows += response.main()
    rows += large.main()
    rows += whole.main()
    rows += loads.main()
    rows += sweep.main()
    rows += structural.main()
    rows += nonlinear.main([])
    print_table(rows)


if __name__ == "__main__":
    main()
