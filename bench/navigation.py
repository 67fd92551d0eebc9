"""Global planning speed and quality on a large activity room.

A 20 m × 15 m room at 5 cm (400 × 300 cells) with five rows of tables and 40 seated residents;
plans from random free starts to residents' approach poses. Prints the median and worst plan
time (goal: ≤ 10 ms median) and each smoothed path's length against the 8-connected grid
optimum through the same inflated grid.

Then plays seeded Bingo games in the default room (``--games``) and prints how far the particle
filter's estimate was from the true pose, over every control step of the base.

Run: python bench/navigation.py [--plans 200] [--seed 0] [--games 10]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from tangy_bt.navigation.floor_plan import parse
from tangy_bt.navigation.planner import GlobalPlanner, NoPath, approach_pose
from tangy_bt.navigation.room_grid import from_room


def big_room() -> dict:
    tables, seats = [], []
    for row in range(5):
        y = 2.0 + row * 2.4
        for side in (-1, 1):
            tables.append({"centre": [side * 4.5, y], "size": [6.2, 0.7]})
            for k in range(4):
                seats.append({"number": len(seats) + 1, "at": [side * 4.5 + (k - 1.5) * 1.4, y + 0.65]})
    return {"name": "Large hall", "origin": [-10.0, -1.0], "size": [20.0, 15.0], "front": [0.0, 0.0, 90],
            "tables": tables, "seats": seats, "doors": [{"at": [9.0, 14.0], "width": 1.2}]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plans", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--games", type=int, default=10)
    args = parser.parse_args()
    room = parse(big_room(), "bench room")
    grid = from_room(room)
    planner = GlobalPlanner(grid)
    people = [s.at for s in room.seats]
    free = np.argwhere(planner.inflated(people) >= planner.radius + planner.margin + 0.2)
    rng = np.random.default_rng(args.seed)
    planner.plan(room.front[:2], approach_pose(room.seats[0], room)[:2], people)  # warm up the imports
    times, ratios, failures = [], [], 0
    for _ in range(args.plans):
        start = grid.centre(*free[rng.integers(len(free))])
        goal = approach_pose(room.seats[int(rng.integers(len(room.seats)))], room)[:2]
        began = time.perf_counter()
        try:
            path = planner.plan(start, goal, people)
        except NoPath:
            failures += 1
            continue
        times.append(1000 * (time.perf_counter() - began))
        if len(ratios) < 40:  # the exact optimum is slow: a sample is enough
            ratios.append(path.length / planner.grid_optimum(start, goal, people))
    print(f"room {room.size[0]:g} m x {room.size[1]:g} m at {grid.resolution} m: {grid.shape[1]} x {grid.shape[0]} "
          f"cells, {len(people)} residents, robot radius {planner.radius} m + {planner.margin} m margin")
    print(f"{len(times)} plans ({failures} without a path): median {statistics.median(times):.2f} ms, "
          f"90th percentile {np.percentile(times, 90):.2f} ms, worst {max(times):.2f} ms; goal <= 10 ms median")
    print(f"smoothed length / grid optimum over {len(ratios)} plans: median {statistics.median(ratios):.3f}, "
          f"min {min(ratios):.3f}, max {max(ratios):.3f} (below 1: any-angle legs beat the 8-connected grid)")
    localisation(args.games)


def localisation(games: int) -> None:
    import math

    from tangy_bt.navigation.floor_plan import default_room
    from tangy_bt.registry import load_plugins
    from tangy_bt.runtime.session import Session, SessionSettings, default_policy

    registry = load_plugins()
    bingo = registry.activity("bingo")
    policy = default_policy(bingo)
    errors: list[float] = []
    heading: list[float] = []
    for seed in range(games):
        settings = SessionSettings(seed=seed, room=default_room(), drivers={"navigation": "planned"})
        with Session(bingo, policy, registry, settings) as session:
            def sample(t, truth, estimate):
                errors.append(math.dist(truth[:2], estimate[:2]))
                heading.append(abs(math.degrees(math.remainder(truth[2] - estimate[2], math.tau))))
            session.env.trace = sample
            session.run()
    print(f"localisation over {games} Bingo games ({len(errors)} base steps): position error median "
          f"{100 * statistics.median(errors):.1f} cm, 95th percentile {100 * np.percentile(errors, 95):.1f} cm, "
          f"worst {100 * max(errors):.1f} cm (goal < 15 cm); heading median {statistics.median(heading):.1f} deg, "
          f"worst {max(heading):.1f} deg")


if __name__ == "__main__":
    main()
