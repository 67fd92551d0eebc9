"""What keeping a session costs: wall time of simulated Bingo games with and without the
session recorder (tangy_bt.sessions: events, tree changes, and in the default room with
navigation the base's pose and laser ten times a second), in the plain room and in that room.
The target is at most 5 % (issue 23). Also what a tree snapshot costs per tick.

Run: python bench/sessions.py [--games N]
Each seed is played with and without recording, alternately, so the machine's noise hits both
alike; prints the medians and their ratio, and the record's size.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from tangy_bt.navigation.room import default_room
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.sessions.recording import record_game
from tangy_bt.sessions.tree_snapshot import TreeSnapshots, snapshot


class Stopwatch:
    """Sums the time spent inside the callables it wraps: the recorder's own share of a game,
    measured directly (a ratio of two games' times drowns in a shared machine's noise)."""

    def __init__(self) -> None:
        self.seconds = 0.0

    def wrap(self, inner):  # noqa: ANN001, ANN201 - any callable
        def timed(*args):  # noqa: ANN002, ANN202
            start = time.perf_counter()
            try:
                return inner(*args)
            finally:
                self.seconds += time.perf_counter() - start
        return timed


def play(activity, policy, registry, settings: SessionSettings, facility: Path | None) -> tuple[float, float, float]:
    """Wall and CPU seconds of one game (CPU time is what 6 other agents on 2 cores disturb
    least), and the wall seconds spent inside the recorder."""
    start, cpu = time.perf_counter(), time.process_time()
    recorder, inside = None, Stopwatch()
    if facility is not None:
        recorder = record_game(facility, activity.name, settings, policy_file=None, policy=policy, who="bench",
                               warn=print)
    with Session(activity, policy, registry, settings, [inside.wrap(recorder)] if recorder else []) as session:
        if recorder is not None:
            recorder.attach(session.parts)
            handlers = session.tree.post_tick_handlers
            handlers[-1] = inside.wrap(handlers[-1])  # the tree snapshots
            if getattr(session.env, "trace", None) is not None:
                session.env.trace = inside.wrap(session.env.trace)  # the base's pose and laser
        assert session.run(), f"seed {settings.seed} did not finish"
    if recorder is not None:
        inside.wrap(recorder.close)()
    return time.perf_counter() - start, time.process_time() - cpu, inside.seconds


def tree_costs(activity, policy, registry) -> None:
    """Per tick: the signature check (every tick) and a full snapshot (only when it changed)."""
    with Session(activity, policy, registry, SessionSettings(seed=0)) as session:
        session.run()
        changes = TreeSnapshots(lambda shape: None, lambda change: None)
        changes(session.tree)  # the first call builds the node list
        repeat = 2000
        start = time.perf_counter()
        for _ in range(repeat):
            changes(session.tree)
        unchanged = (time.perf_counter() - start) / repeat
        start = time.perf_counter()
        for _ in range(repeat):
            snapshot(session.tree.root)
        full = (time.perf_counter() - start) / repeat
    print(f"tree snapshots: {unchanged * 1e6:.1f} us per tick when nothing changed, {full * 1e6:.0f} us for a "
          f"full snapshot (a panel drawn at 2 Hz: {full * 2 * 100:.2f} % of each second)")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--games", type=int, default=10)
    args = parser.parse_args()
    registry = load_plugins()
    bingo = registry.activity("bingo")
    policy = default_policy(bingo)
    play(bingo, policy, registry, SessionSettings(seed=99), None)  # warm: imports, planned gestures
    tree_costs(bingo, policy, registry)
    for name, room in (("plain room", None), ("default room, navigation", default_room())):
        drivers = {"navigation": "planned"} if room is not None else {}
        without, with_recording = [], []
        with tempfile.TemporaryDirectory() as folder:
            facility = Path(folder)
            for seed in range(args.games):
                settings = SessionSettings(seed=seed, room=room, drivers=drivers)
                without.append(play(bingo, policy, registry, settings, None))
                with_recording.append(play(bingo, policy, registry, settings, facility))
            sizes = [p.stat().st_size for p in (facility / "sessions").glob("*.jsonl")]
        print(f"{name}: {args.games} games, record median {statistics.median(sizes) / 1024:.0f} KB")
        for index, clock in ((0, "wall"), (1, "CPU")):
            plain = statistics.median(t[index] for t in without)
            kept = statistics.median(t[index] for t in with_recording)
            print(f"  {clock:4}: median {plain * 1000:.0f} ms without recording, {kept * 1000:.0f} ms with; "
                  f"ratio {kept / plain:.3f}")
        share = statistics.median(inside / wall for wall, _, inside in with_recording)
        print(f"  inside the recorder (direct): median {share:.1%} of a recorded game's wall time")


if __name__ == "__main__":
    main()
