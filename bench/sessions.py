"""What keeping a session costs: wall time of simulated Bingo games with and without the
session recorder (tangy_bt.sessions: events, tree changes, the arms' joint states, and in the default room with
navigation the base's pose and laser ten times a second), in the plain room, in that room, and with vision
(Bingo's card and help cameras, Trivia's room and help cameras: their frames kept as JPEGs with what their
readers found).
The target is at most 5 % (issue 23). Also what a tree snapshot costs per tick, what the app's
Tree panel costs (the game's thread: keeping the last tree line; the page: drawing it, at most
4 times a second), and what a History replay costs (indexing a record, one moment).

Run: python bench/sessions.py [--games N] [--only 'trivia, plain room, vision']
Each seed is played with and without recording, alternately, so the machine's noise hits both
alike; prints the medians and their ratio, and the record's size.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from tangy_bt.navigation.floor_plan import default_room
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.sessions.camera_frames import frames_folder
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
            handlers = session.tree.post_tick_handlers
            before = len(handlers)
            recorder.attach(session.parts)
            handlers[before:] = [inside.wrap(h) for h in handlers[before:]]  # the tree snapshots, the arms' states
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


def _per_call(job, repeat: int) -> float:
    start = time.perf_counter()
    for _ in range(repeat):
        job()
    return (time.perf_counter() - start) / repeat


def panel_and_replay_costs(activity, policy, registry) -> None:
    """The Tree panel and the History replay, on one recorded game."""
    from tangy_bt.app.tree_view import PANEL_SECONDS, tree_html
    from tangy_bt.sessions.archive import SessionArchive
    from tangy_bt.sessions.live_tree import LiveTree
    from tangy_bt.sessions.replay import Replay

    with tempfile.TemporaryDirectory() as folder:
        play(activity, policy, registry, SessionSettings(seed=0), Path(folder))
        [kept] = SessionArchive(Path(folder)).summaries()
        start = time.perf_counter()
        record = SessionArchive(Path(folder)).read(kept.id)
        read = time.perf_counter() - start
    tree = LiveTree()
    tree({"record": "tree_shape", "tree": record.tree_shape})
    lines = [{"record": "tree", **line} for line in record.trees]
    observe = _per_call(lambda: [tree(line) for line in lines], 50) / len(lines)
    draw = _per_call(lambda: tree_html(tree.snapshot()), 500)
    start = time.perf_counter()
    replay = Replay(record, activity.format_event)
    index = time.perf_counter() - start
    moment = _per_call(lambda: replay.at(replay.duration * 0.9), 200)
    print(f"tree panel: {observe * 1e6:.1f} us on the game's thread per tree line; a redraw (expand + HTML) "
          f"{draw * 1e3:.2f} ms on the page's loop, polled every {PANEL_SECONDS} s "
          f"({1 / PANEL_SECONDS:.0f} Hz: {draw / PANEL_SECONDS:.2%} of the loop)")
    print(f"replay of a {replay.duration:.0f} s game ({len(record.events)} events, {len(lines)} tree lines): "
          f"read {read * 1e3:.0f} ms, index {index * 1e3:.0f} ms, one moment {moment * 1e3:.2f} ms")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--games", type=int, default=10)
    parser.add_argument("--only", help="time only this configuration (e.g. 'plain room, vision')")
    args = parser.parse_args()
    registry = load_plugins()
    bingo = registry.activity("bingo")
    policy = default_policy(bingo)
    play(bingo, policy, registry, SessionSettings(seed=99), None)  # warm: imports, planned gestures
    if not args.only:
        tree_costs(bingo, policy, registry)
        panel_and_replay_costs(bingo, policy, registry)
    trivia = registry.activity("trivia")
    configurations = (("plain room", bingo, None, {}),
                      ("default room, navigation", bingo, default_room(), {"navigation": "planned"}),
                      ("plain room, vision", bingo, None, registry.vision_drivers(bingo)),
                      ("trivia, plain room, vision", trivia, None, registry.vision_drivers(trivia)))
    if args.only:
        configurations = tuple(c for c in configurations if c[0] == args.only)
    for name, activity, room, drivers in configurations:
        policy = default_policy(activity)
        without, with_recording = [], []
        with tempfile.TemporaryDirectory() as folder:
            facility = Path(folder)
            for seed in range(args.games):
                settings = SessionSettings(seed=seed, room=room, drivers=drivers)
                without.append(play(activity, policy, registry, settings, None))
                with_recording.append(play(activity, policy, registry, settings, facility))
            sessions = facility / "sessions"
            sizes = [p.stat().st_size + sum(f.stat().st_size for f in frames_folder(p).glob("*"))
                     for p in sessions.glob("*.jsonl")]
            frames = sum(1 for _ in sessions.glob("*.frames/*.jpg"))
        print(f"{name}: {args.games} games, record median {statistics.median(sizes) / 1024:.0f} KB"
              + (f" with its frames ({frames / args.games:.0f} a game)" if frames else ""))
        for index, clock in ((0, "wall"), (1, "CPU")):
            plain = statistics.median(t[index] for t in without)
            kept = statistics.median(t[index] for t in with_recording)
            print(f"  {clock:4}: median {plain * 1000:.0f} ms without recording, {kept * 1000:.0f} ms with; "
                  f"ratio {kept / plain:.3f}")
        share = statistics.median(inside / wall for wall, _, inside in with_recording)
        print(f"  inside the recorder (direct): median {share:.1%} of a recorded game's wall time")


if __name__ == "__main__":
    main()
