"""Memory of many games in one long-lived process (a robot facilitating all week, the app).

Run: python bench/memory.py [--games 1000] [--activity bingo]
Prints the resident set size after a warm-up of 20 games and after all of them, and the growth.
Each game is a ``Session`` used as a context manager, as the CLI and the app use it; nothing
calls ``gc.collect()`` by hand.
"""

from __future__ import annotations

import argparse
import time

from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy

WARM_UP = 20


def rss_mib() -> float:
    with open("/proc/self/status", encoding="ascii") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--games", type=int, default=1000)
    parser.add_argument("--activity", default="bingo")
    args = parser.parse_args()
    registry = load_plugins()
    activity = registry.activity(args.activity)
    policy = default_policy(activity)
    start = time.perf_counter()
    after_warm_up = 0.0
    for index in range(args.games):
        with Session(activity, policy, registry, SessionSettings(seed=index)) as session:
            session.run()
        if index + 1 == WARM_UP:
            after_warm_up = rss_mib()
        if (index + 1) % 100 == 0:
            print(f"  {index + 1:5d} games: {rss_mib():7.1f} MiB", flush=True)
    end = rss_mib()
    print(f"{args.games} {activity.title} games in one process, {time.perf_counter() - start:.0f} s")
    print(f"resident memory after {WARM_UP} games: {after_warm_up:.1f} MiB; after {args.games}: {end:.1f} MiB; "
          f"growth {end - after_warm_up:+.1f} MiB (goal: under 50 MiB)")


if __name__ == "__main__":
    main()
