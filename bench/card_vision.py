"""The card reader on a generated, labelled set: confusion matrix, per-number marker accuracy,
frames per second for 1280x720 input on one core.

Run: python bench/card_vision.py [--images 1000] [--games 20]
Distortions drawn per image: perspective up to 45 degrees, rotation, blur, sensor noise, uneven
light, markers off-centre or over a line, and in 15 % of images a hand over part of the card
(whose truth is 'occluded').

``--games N`` then plays N seeded Bingo games with ``--vision`` in the default room and in the
plain 2-D model, side by side: how many cards the robot's camera saw (it sees one only once it
stands at the resident), how many it read, and any read that disagrees with the card's truth.
"""

from __future__ import annotations

import argparse
import collections
import statistics
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from tangy_bt.roster import RosterEntry
from tangy_plugins.activities.bingo.card import CARD_STATES, read_card
from tangy_plugins.activities.bingo.card_reader import CardReader, Registry
from tangy_plugins.activities.bingo.card_scenes import Distortion, scene
from tangy_plugins.activities.bingo.patterns import PATTERNS
from tangy_plugins.activities.bingo.printed_cards import make_cards


class CardTally:
    """Watches one game's card camera: each card it frames, whether the reader read it, and
    whether what it read is the card's true state."""

    def __init__(self, camera: object) -> None:
        self.seen = self.read = self.wrong = 0
        self._framed: list[object] = []
        self._next_frame, self._read = camera.scenes.next_frame, camera.read
        camera.scenes.next_frame, camera.read = self.next_frame, self.look

    def next_frame(self) -> object:
        new = self._next_frame()
        if new is not None and new[1] is not None:
            self._framed.append(new[0])
        return new

    def look(self) -> dict:
        view = self._read()
        for resident in self._framed:
            truth = read_card(resident.card, resident.marked, resident.game.called, resident.game.pattern)
            self.seen += 1
            if resident.id in view:
                self.read += 1
                self.wrong += view[resident.id][0] != truth.state
        self._framed.clear()
        return view


def games(count: int, room_name: str) -> dict[str, int]:
    """Cards the camera saw in ``count`` seeded games, read or not, and reads that were wrong."""
    from tangy_bt.navigation.floor_plan import for_game
    from tangy_bt.registry import load_plugins
    from tangy_bt.runtime.session import Session, SessionSettings, default_policy

    registry = load_plugins()
    bingo = registry.activity("bingo")
    policy, room = default_policy(bingo), for_game(room_name)
    totals = collections.Counter(games=count)
    for seed in range(count):
        settings = SessionSettings(seed=seed, drivers=registry.vision_drivers(bingo), room=room)
        with Session(bingo, policy, registry, settings) as session:
            tally = CardTally(session.robot.sensors["user_view"])
            totals["completed"] += session.run()
        totals.update(seen=tally.seen, read=tally.read, wrong=tally.wrong)
    return totals


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--images", type=int, default=1000)
    parser.add_argument("--games", type=int, default=0, help="whole Bingo games with --vision per room (0: none)")
    args = parser.parse_args()
    cv2.setNumThreads(1)
    line = PATTERNS["line"]
    with tempfile.TemporaryDirectory() as folder:
        registry = Registry.load(make_cards([RosterEntry(f"Player {i}", i + 1) for i in range(12)], Path(folder)))
    reader = CardReader(registry)
    rng = np.random.default_rng(2026)
    confusion: collections.Counter[tuple[str, str]] = collections.Counter()
    numbers_right = numbers_seen = 0
    seconds = []
    for _ in range(args.images):
        card = registry.cards[int(rng.integers(0, len(registry.cards)))]
        called = {int(x) for x in rng.choice(np.arange(1, 76), size=int(rng.integers(5, 55)), replace=False)}
        on = [n for row in card.card.grid for n in row if n]
        marked = ({n for n in on if n in called and rng.random() > 0.15}
                  | {n for n in on if n not in called and rng.random() < 0.05})
        distortion = Distortion(tilt=float(rng.uniform(0, 45)), turn=float(rng.uniform(-25, 25)),
                                blur=float(rng.uniform(0, 2.5)), noise=float(rng.uniform(0, 12)),
                                light=float(rng.uniform(0, 0.6)), hand=bool(rng.random() < 0.15))
        image = scene(card.card, card.card_id, card.player, marked, distortion, rng)
        truth = "occluded" if distortion.hand else read_card(card.card, marked, called, line).state
        start = time.perf_counter()
        view = reader.read(image, called, line)
        seconds.append(time.perf_counter() - start)
        confusion[(truth, view.state)] += 1
        if view.state != "occluded":
            numbers_seen += len(on)
            numbers_right += sum((n in marked) == (n in view.marked) for n in on)
    right = sum(n for (t, v), n in confusion.items() if t == v)
    wrong_states = sum(n for (t, v), n in confusion.items() if t != v and v != "occluded")
    false_wins = sum(n for (t, v), n in confusion.items() if v == "bingo" and t != "bingo")
    print(f"{args.images} images: card state accuracy {right / args.images:.2%}; failures that were not "
          f"'occluded': {wrong_states}; false bingos: {false_wins}")
    print(f"per-number marker accuracy on cards read: {numbers_right / max(numbers_seen, 1):.2%} "
          f"({numbers_seen} numbers)")
    print(f"speed, 1280x720, one thread: median {statistics.median(seconds) * 1e3:.1f} ms "
          f"= {1 / statistics.median(seconds):.0f} frames/s")
    print("confusion (rows: truth, columns: read)")
    print(" " * 19 + "".join(f"{s[:12]:>13}" for s in CARD_STATES))
    for truth in CARD_STATES:
        print(f"{truth:>19}" + "".join(f"{confusion[(truth, read)]:>13}" for read in CARD_STATES))
    if args.games:
        print(f"{'room':<8} {'games won':>10} {'cards seen':>11} {'read':>6} {'wrong reads':>12}")
        for room in ("default", "plain"):
            r = games(args.games, room)
            print(f"{room:<8} {r['completed']:>4}/{r['games']:<5} {r['seen']:>11} {r['read']:>6} {r['wrong']:>12}")


if __name__ == "__main__":
    main()
