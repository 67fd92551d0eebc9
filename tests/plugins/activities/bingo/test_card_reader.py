"""The card reader on rendered camera frames with the distortions a care-home room has."""

from __future__ import annotations

import collections

import numpy as np
import pytest

from tangy_bt.roster import RosterEntry
from tangy_plugins.activities.bingo.card import read_card
from tangy_plugins.activities.bingo.card_reader import CardReader, Registry
from tangy_plugins.activities.bingo.card_scenes import Distortion, scene
from tangy_plugins.activities.bingo.patterns import PATTERNS
from tangy_plugins.activities.bingo.printed_cards import make_cards

LINE = PATTERNS["line"]


@pytest.fixture(scope="module")
def registry(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cards")
    return Registry.load(make_cards([RosterEntry(f"Player {i}", i + 1) for i in range(6)], folder, seed=3))


@pytest.fixture(scope="module")
def reader(registry):
    return CardReader(registry)


def random_case(registry, rng, hand_rate=0.15):
    card = registry.cards[int(rng.integers(0, len(registry.cards)))]
    called = {int(x) for x in rng.choice(np.arange(1, 76), size=int(rng.integers(5, 50)), replace=False)}
    on = [n for row in card.card.grid for n in row if n]
    marked = {n for n in on if n in called and rng.random() > 0.15} | {n for n in on if n not in called and rng.random() < 0.05}
    distortion = Distortion(tilt=float(rng.uniform(0, 45)), turn=float(rng.uniform(-25, 25)),
                            blur=float(rng.uniform(0, 2.5)), noise=float(rng.uniform(0, 12)),
                            light=float(rng.uniform(0, 0.6)), hand=bool(rng.random() < hand_rate))
    image = scene(card.card, card.card_id, card.player, marked, distortion, rng)
    truth = "occluded" if distortion.hand else read_card(card.card, marked, called, LINE).state
    return card, called, marked, image, truth


def test_cards_of_every_state_under_distortion_are_read_or_fall_back_to_occluded(registry, reader):
    rng = np.random.default_rng(11)
    outcomes = collections.Counter()
    for _ in range(120):
        card, called, marked, image, truth = random_case(registry, rng)
        view = reader.read(image, called, LINE)
        outcomes[(truth, view.state)] += 1
        if view.state != "occluded":
            assert view.state == truth, (truth, view.why)
            assert view.card_id == card.card_id and view.player == card.player
            assert set(view.marked) == marked
        assert not (view.state == "bingo" and truth != "bingo"), "never a false win"
    read = sum(n for (t, v), n in outcomes.items() if t == v)
    assert read / 120 >= 0.97, outcomes
    assert {t for t, _ in outcomes} >= {"bingo", "incorrectly_marked", "missing_numbers", "occluded"}


def test_a_card_at_45_degrees_with_off_centre_markers_is_read(registry, reader):
    rng = np.random.default_rng(5)
    card = registry.cards[2]
    called = {n for row in card.card.grid for n in row if n}
    marked = set(list(sorted(called))[:9])
    image = scene(card.card, 2, card.player, marked, Distortion(tilt=45, turn=15, jitter=0.3), rng)
    view = reader.read(image, called, LINE)
    assert view.state != "occluded", view.why
    assert set(view.marked) == marked


@pytest.mark.parametrize("bad", [None, "card.png", np.zeros((0, 0, 3), np.uint8), np.zeros((720, 1280), np.uint8),
                                 np.zeros((10, 10, 3), np.uint8), np.full((720, 1280, 3), 255, np.uint8),
                                 np.zeros((720, 1280, 3), np.float32)])
def test_bad_frames_are_occluded_never_an_exception(reader, bad):
    assert reader.read(bad, set(), LINE).state == "occluded"
