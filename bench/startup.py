"""Start-up of the command line, as ratios to a bare interpreter start (the machine is noisy).

Run: python bench/startup.py [--runs 9]
Prints the median wall time of ``python -c pass``, ``tangy --help`` and ``tangy schema bingo``
(each in a fresh process) and their ratios; goals: --help under 10x, schema under 15x.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time

COMMANDS = {
    "python -c pass": [sys.executable, "-c", "pass"],
    "tangy --help": [sys.executable, "-m", "tangy_bt.cli", "--help"],
    "tangy schema bingo": [sys.executable, "-m", "tangy_bt.cli", "schema", "bingo"],
}
GOALS = {"tangy --help": 10, "tangy schema bingo": 15}


def median_seconds(command: list[str], runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=9)
    args = parser.parse_args()
    medians = {name: median_seconds(command, args.runs) for name, command in COMMANDS.items()}
    bare = medians["python -c pass"]
    for name, seconds in medians.items():
        goal = f"  (goal: under {GOALS[name]}x)" if name in GOALS else ""
        print(f"{name:22} {seconds * 1000:7.1f} ms  {seconds / bare:5.1f}x{goal}")


if __name__ == "__main__":
    main()
