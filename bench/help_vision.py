"""The infrared help detector on rendered IR frames of the room, in the default room and the
plain 2-D model side by side.

Run: python bench/help_vision.py [--frames 2000]

Frames alternate between 6 and 12 residents at the room's seats (the default room's first six
or all twelve; the plain model's rows of six), each pressing their button with probability 0.3,
with three to six round glints (glasses, watches) per frame. The device positions are the ones
the game's detector uses (``device_at``), so a seat the camera sees badly shows up here:

- recall: pressed buttons seen at the right seat;
- false requests: a seat seen asking that did not press (the robot would go to the wrong person).
"""

from __future__ import annotations

import argparse
import statistics
import time

import cv2
import numpy as np

from tangy_bt.navigation.floor_plan import default_room
from tangy_bt.sim.simulated_room import seat_positions
from tangy_plugins.sensors.ir_help import IR_SIZE, device_at, render_ir, seats_requesting

ROOMS = ("default", "plain")


def seats(players: int, room: str) -> list[tuple[float, float]]:
    return [s.at for s in default_room().seats[:players]] if room == "default" else seat_positions(players)


def frames(count: int, room: str, seed: int = 2026) -> dict[str, float]:
    cv2.setNumThreads(1)
    rng = np.random.default_rng(seed)
    devices = {n: {f"p{i + 1}": device_at(at) for i, at in enumerate(seats(n, room))} for n in (6, 12)}
    pressed = seen_right = false = 0
    seconds = []
    for index in range(count):
        players = 6 if index % 2 == 0 else 12
        lit = {u for u in devices[players] if rng.random() < 0.3}
        frame = render_ir(devices[players], lit, rng, IR_SIZE, glints=int(rng.integers(3, 7)))
        start = time.perf_counter()
        seen = seats_requesting(frame, devices[players])
        seconds.append(time.perf_counter() - start)
        pressed += len(lit)
        seen_right += len(seen & lit)
        false += len(seen - lit)
    return {"pressed": pressed, "recall": seen_right / pressed, "false": false,
            "ms": 1000 * statistics.median(seconds)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=2026, help="the frames' seed (both rooms get the same draws)")
    args = parser.parse_args()
    print(f"{'room':<8} {'pressed':>8} {'recall':>8} {'false requests':>15} {'ms/frame':>9}")
    for room in ROOMS:
        r = frames(args.frames, room, args.seed)
        print(f"{room:<8} {r['pressed']:>8} {r['recall']:>8.2%} {r['false']:>15} {r['ms']:>9.2f}")


if __name__ == "__main__":
    main()
