"""The paddle reader on rendered frames of the room, and whole Trivia games read by the camera.

Run: python bench/paddle_vision.py [--frames 1000] [--games 100] [--room default|plain]

Frames alternate between a room of 6 (one table row) and of 12 (two rows), each resident
holding up a paddle with probability 0.7, at their own angle and height, with hands, the
occasional neighbour's arm across a paddle, a glare, uneven light, blur and noise. Each frame's
ground truth says how much of every paddle's marker and white margin nothing covers:

- accuracy: paddles whose marker and margin are fully in view (what any camera can read),
  read with the right letter;
- recall: all paddles held up, read with the right letter (partly covered ones included);
- wrong credits: a player credited with a letter they did not hold up, or a paddle that was
  not up (the error that matters most: it scores the wrong answer for a resident). The reader
  takes only exactly decoded markers, and only near their owner's seat (``seat_zone``).

Reading speed is one thread, 1280x720 BGR input, the median over all frames. Both rooms are
measured, one after the other, unless ``--room`` names one: the default room (where every game
plays unless told otherwise; residents at its first six seats, or all twelve: the back row 2.35 m
behind the first) and the plain 2-D model (``--room plain``: rows 1.6 m apart).
"""

from __future__ import annotations

import argparse
import statistics
import time

import cv2
import numpy as np

from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.sim.simulated_room import seat_positions
from tangy_plugins.activities.trivia.paddle_reader import PaddleReader
from tangy_plugins.activities.trivia.paddle_scenes import OUT_H, OUT_W, RoomCamera
from tangy_plugins.activities.trivia.paddles import markers_for

READABLE = 0.995


def seats(players: int, room: object | None) -> list[tuple[float, float]]:
    return seat_positions(players) if room is None else [s.at for s in room.seats[:players]]


def frames(count: int, room: object | None = None) -> dict[str, float]:
    cv2.setNumThreads(1)
    rng = np.random.default_rng(2026)
    cameras = {n: RoomCamera(seats(n, room)) for n in (6, 12)}
    readers = {n: PaddleReader(markers_for(range(n)),
                               zones={i: cameras[n].seat_zone(i) for i in range(n)}) for n in (6, 12)}
    readable = read_readable = raised_total = read_all = wrong = 0
    seconds = []
    for index in range(count):
        players = 6 if index % 2 == 0 else 12
        raised = {i: "ABCD"[int(rng.integers(4))] for i in range(players) if rng.random() < 0.7}
        frame, truth = cameras[players].render(raised, rng)
        start = time.perf_counter()
        got = readers[players].read(frame)
        seconds.append(time.perf_counter() - start)
        wrong += sum(1 for i, letter in got.items() if truth.get(i) is None or truth[i].letter != letter)
        for i, seen in truth.items():
            raised_total += 1
            read_all += got.get(i) == seen.letter
            if seen.visible >= READABLE:
                readable += 1
                read_readable += got.get(i) == seen.letter
    median = statistics.median(seconds)
    return {"frames": count, "paddles_up": raised_total, "readable": readable,
            "accuracy": read_readable / readable, "recall": read_all / raised_total, "wrong_credits": wrong,
            "ms_per_frame": 1000 * median, "fps": 1 / median}


def games(count: int, room: object | None = None) -> tuple[int, int]:
    registry = load_plugins()
    trivia = registry.activity("trivia")
    policy = default_policy(trivia)
    completed = 0
    for seed in range(count):
        settings = SessionSettings(seed=seed, drivers={"paddles": "vision", "help_requests": "vision"}, room=room)
        with Session(trivia, policy, registry, settings) as session:
            completed += session.run() and session.game.asked == len(session.game.questions)
    return completed, count


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=1000)
    parser.add_argument("--games", type=int, default=100, help="whole games with --vision (0: none)")
    parser.add_argument("--room", choices=["default", "plain"], help="measure one room only (default: both)")
    args = parser.parse_args()
    from tangy_bt.navigation.floor_plan import for_game

    for name in [args.room] if args.room else ["default", "plain"]:
        room = for_game(name)
        result = frames(args.frames, room)
        print(f"{name} room: {result['frames']} frames ({OUT_W}x{OUT_H}), {result['paddles_up']} paddles held up, "
              f"{result['readable']} fully in view")
        print(f"  accuracy on paddles in view: {result['accuracy']:.2%}; recall on all held up: "
              f"{result['recall']:.2%}; wrong credits: {result['wrong_credits']}")
        print(f"  reading: {result['ms_per_frame']:.1f} ms per frame (median) = {result['fps']:.0f} frames/s, "
              f"one thread")
        if args.games:
            started = time.perf_counter()
            done, count = games(args.games, room)
            print(f"  tangy run trivia --vision --room {name}: {done}/{count} seeded games completed with every "
                  f"question asked ({time.perf_counter() - started:.0f} s)")


if __name__ == "__main__":
    main()
