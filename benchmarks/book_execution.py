"""Time the execution of every chapter notebook against the book's budget (60 s in total).

Run from the repository root::

    .venv/bin/python benchmarks/book_execution.py [--repeat 3]

Each notebook is executed in a fresh kernel (as ``make book`` and nbval do),
without writing it back; the table gives the median wall time of each, kernel
start-up included, and the total.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

BUDGET = 60.0  # s, all notebooks together


def execute(path: Path) -> float:
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(
        notebook,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
    )
    start = time.perf_counter()
    client.execute()
    return time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--repeat", type=int, default=1, help="runs per notebook (the median is shown)"
    )
    args = parser.parse_args()
    notebooks = sorted(Path("book").glob("*.ipynb"))
    total = 0.0
    print(f"{'notebook':<28} {'median (s)':>10}")
    for path in notebooks:
        median = statistics.median(execute(path) for _ in range(args.repeat))
        total += median
        print(f"{path.name:<28} {median:>10.1f}")
    verdict = "within" if total <= BUDGET else "OVER"
    print(f"{'total':<28} {total:>10.1f}   (budget {BUDGET:.0f} s: {verdict})")
    return 0 if total <= BUDGET else 1


if __name__ == "__main__":
    sys.exit(main())
