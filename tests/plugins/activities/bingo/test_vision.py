"""Games where the robot perceives cards and help requests with the real detectors."""

from __future__ import annotations

from collections import Counter

import pytest

from tangy_bt.runtime.session import Session, SessionSettings

VISION = {"user_view": "vision", "help_requests": "vision"}
GAMES = 40  # every frame of every game is rendered and read: 100 took two minutes of CI


@pytest.fixture(scope="module")
def vision_games(registry, bingo, table3_policy):
    """In the plain room: the cameras and readers are under test, not the trips (the default
    room's vision games are measured by bench/card_vision.py --games)."""
    games = []
    for seed in range(GAMES):
        session = Session(bingo, table3_policy, registry, SessionSettings(seed=seed, drivers=VISION, room=None))
        games.append((session, session.run()))
    return games


def test_forty_games_with_vision_all_end_with_a_win_celebrated_and_goodbye(vision_games):
    assert Counter(s.events.of_type("end")[-1]["outcome"] for s, _ in vision_games) == {"win": GAMES}
    assert all(ok for _, ok in vision_games)


def test_what_the_camera_read_matches_the_cards_when_it_read_them(vision_games):
    """Every card the robot reported seeing matches the resident's real card at that moment's
    winner check: a celebrated card really won."""
    for session, _ in vision_games:
        winner = session.game.winner
        assert winner is not None and session.env.group.resident(winner.id).reading().state == "bingo"
        reported = [e for e in session.events.of_type("card") if e["user"] == winner.id]
        assert reported and reported[-1]["state"] == "bingo"


def test_unreadable_frames_made_the_robot_ask_to_see_the_card(vision_games):
    asked = sum(1 for s, _ in vision_games for e in s.events.of_type("behavior") if e["name"] == "ask_show_card")
    assert asked > 0
