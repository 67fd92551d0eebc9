"""Where the app's heavy jobs should run: the event loop's worst stall while a job runs on it, in
one of the app's threads, or in its process pool (``tangy_bt/app/workers.py`` decides per job
from figures like these).

A 5 ms ticker runs on an asyncio loop, as the web server's loop answers a stop; its lateness is
the stall. Jobs: rebuilding a Bingo policy file of ``--demonstrations`` demonstrations (the
issue's 32 s stop was one of 1 000 000), learning a gesture from a motion-capture clip, and
drawing a resident's Trivia paddles.

Run: python bench/job_placement.py [--demonstrations 100000] [--runs 1]
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from tangy_bt.app.workers import Workers
from tangy_bt.learning import policy_file
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import ActivityPolicy
from tangy_bt.registry import load_plugins

TICK = 0.005
CLIP = Path(__file__).resolve().parent.parent / "tests" / "data" / "mocap" / "wave_hello.bvh"


async def stalls_while(run: Callable[[], Any]) -> tuple[float, float]:
    """(job seconds, the loop's worst lateness in ms) while ``run()`` is awaited."""
    late: list[float] = []
    running = True

    async def tick() -> None:
        while running:
            start = time.perf_counter()
            await asyncio.sleep(TICK)
            late.append(time.perf_counter() - start - TICK)

    ticker = asyncio.create_task(tick())
    await asyncio.sleep(0.05)
    started = time.perf_counter()
    result = run()
    if asyncio.iscoroutine(result):
        await result
    took = time.perf_counter() - started
    running = False
    await ticker
    return took, max(late) * 1000


def large_policy(folder: Path, demonstrations: int) -> tuple[Path, Any]:
    bingo = load_plugins().activity("bingo")
    base = bingo.default_demonstrations()
    times = max(1, demonstrations // len(base))
    taught = [(s, b, c * times) for s, b, c in base.canonical()]
    policy = ActivityPolicy(bingo.schema).fit(Demonstrations.from_pairs(bingo.schema, taught))
    path = folder / "bingo.json"
    policy_file.save(policy, path)
    return path, bingo.schema


def learn_gesture_job() -> Any:
    from tangy_bt.motion.body import planning_body
    from tangy_bt.motion.learn import learn_gesture

    clip = load_plugins().skeleton_reader(CLIP)(CLIP, None)
    body = planning_body()
    return lambda: learn_gesture(clip, "wave", body=body)


def paddles_job(folder: Path) -> Any:
    from tangy_bt.sim.simulated_room import default_residents
    from tangy_plugins.activities.trivia.paddles import make_paddles

    return lambda: make_paddles(default_residents(1), folder / "paddles")


async def main(args: argparse.Namespace) -> None:
    workers = Workers()
    workers.start()
    await workers.in_process(int)  # the worker started and warm, as the app's is
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        path, schema = large_policy(folder, args.demonstrations)
        gesture, paddles = learn_gesture_job(), paddles_job(folder)
        jobs: list[tuple[str, str, Callable[[], Any]]] = [
            ("policy file", "on the loop", lambda: policy_file.load(path, schema)),
            ("policy file", "thread", lambda: workers.in_thread(policy_file.load, path, schema)),
            ("policy file", "process", lambda: workers.in_process(policy_file.load, path, schema)),
            ("gesture", "on the loop", gesture),
            ("gesture", "thread", lambda: workers.in_thread(gesture)),
            ("paddles", "on the loop", paddles),
            ("paddles", "thread", lambda: workers.in_thread(paddles)),
        ]
        print(f"{'job':<12} {'where':<12} {'seconds':>8} {'worst stall ms':>15}")
        for name, where, run in jobs:
            figures = [await stalls_while(run) for _ in range(args.runs)]
            print(f"{name:<12} {where:<12} {statistics.median(f[0] for f in figures):8.2f} "
                  f"{max(f[1] for f in figures):15.0f}")
    workers.stop()


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--demonstrations", type=int, default=100_000)
    parser.add_argument("--runs", type=int, default=1)
    asyncio.run(main(parser.parse_args()))
