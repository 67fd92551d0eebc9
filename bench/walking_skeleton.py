"""Wall time of simulated Bingo games, and one policy query: forest vs the compiled table.

Run: python bench/walking_skeleton.py [--games N]
Prints medians (the machine is shared and noisy; compare ratios measured in one run).
"""

from __future__ import annotations

import argparse
import statistics
import time

from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy

STATE = {"robot_behavior": "call_number", "robot_location": "front", "help": "not_requested", "card": "occluded"}


def timed(fn, repeat: int) -> list[float]:
    out = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        out.append(time.perf_counter() - start)
    return out


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--games", type=int, default=20)
    args = parser.parse_args()
    registry = load_plugins()
    bingo = registry.activity("bingo")

    train_s = timed(lambda: default_policy(bingo), 3)
    policy = default_policy(bingo)
    forest_s = timed(lambda: policy.forest_.predict_proba(bingo.schema.encode([STATE])), 50)
    policy.distribution(STATE)
    memo_s = timed(lambda: policy.distribution(STATE), 2000)
    worst = 0.0
    for state in bingo.schema.all_states():
        raw = policy.forest_.predict_proba(bingo.schema.encode([state]))[0]
        fast = policy.distribution(state)
        worst = max(worst, *(abs(fast[b] - p) for b, p in zip(policy.forest_.classes_, raw)))

    walls, sims, ticks, behaviors = [], [], [], []
    for seed in range(args.games):
        session = Session(bingo, policy, registry, SessionSettings(seed=seed))
        count = [0]

        def counted(tree, count=count):
            count[0] += 1

        session.tree.add_post_tick_handler(counted)
        start = time.perf_counter()
        assert session.run(), f"seed {seed} did not finish"
        walls.append(time.perf_counter() - start)
        sims.append(session.clock.now())
        ticks.append(count[0])
        behaviors.append(len(session.events.of_type("behavior")))

    med = statistics.median
    print(f"policy training (Table 3, 400 pairs, 100 trees): median {med(train_s) * 1e3:.0f} ms")
    print(f"one policy query, forest predict_proba:            median {med(forest_s) * 1e3:.2f} ms")
    print(f"one policy query, compiled table the tree ticks with: median {med(memo_s) * 1e6:.2f} us"
          f"  ({med(forest_s) / med(memo_s):.0f}x faster; max |difference| over all "
          f"{len(list(bingo.schema.all_states()))} states {worst:.1e})")
    print(f"one simulated game (6 players, line), {args.games} seeds:  median wall {med(walls) * 1e3:.0f} ms, "
          f"median game time {med(sims) / 60:.1f} min, {med(sims) / med(walls):.0f}x faster than real time")
    print(f"  median ticks per game {med(ticks):.0f}, behaviors per game {med(behaviors):.0f}, "
          f"wall per tick {med(walls) / med(ticks) * 1e6:.0f} us")


if __name__ == "__main__":
    main()
