"""Games in a room with furniture: the base plans around tables and residents, every step within
its limits and clear of everything, and arriving takes the time the motion takes."""

from __future__ import annotations

import math

import pytest

from tangy_bt.navigation.grid import from_room
from tangy_bt.navigation.planner import GlobalPlanner
from tangy_bt.navigation.room import RESIDENT_RADIUS, default_room
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.safety import CONTROL_RATE_HZ

ROOM = default_room()


@pytest.fixture(scope="module")
def clearance():
    planner = GlobalPlanner(from_room(ROOM))
    return planner, planner.inflated()


def play(registry, activity_name: str, seed: int, clearance):
    planner, walls = clearance
    activity = registry.activity(activity_name)
    settings = SessionSettings(seed=seed, room=ROOM, drivers={"navigation": "planned"},
                               options={"questions": 5} if activity_name == "trivia" else {})
    steps: list[tuple[float, tuple, tuple]] = []
    with Session(activity, default_policy(activity), registry, settings) as session:
        session.env.motion_observers.append(lambda t, before, after: steps.append((t, before, after)))
        won = session.run()
        people = [p.position for p in session.game.players]
        trips = session.events.of_type("navigation")
    dt = 1.0 / CONTROL_RATE_HZ
    for _, before, after in steps:
        assert math.dist(before, after) / dt <= 0.5 + 1e-6
        assert walls[planner.grid.cell(*after)] > planner.radius, after  # walls and tables
        assert min(math.dist(after, p) for p in people) > RESIDENT_RADIUS + planner.radius, after
    return won, steps, trips


@pytest.mark.parametrize("seed", range(20))
def test_bingo_games_in_the_default_room_complete_clear_of_everything(registry, clearance, seed):
    won, steps, trips = play(registry, "bingo", seed, clearance)
    assert won and trips and steps  # every game goes to the winner at least
    for trip in trips:
        assert trip["status"] == "arrived" and trip["replans"] == 0
        assert trip["seconds"] >= trip["path_length"] / 0.5  # real motion time, at most 0.5 m/s


def test_a_trivia_game_in_the_default_room(registry, clearance):
    won, _, trips = play(registry, "trivia", 1, clearance)
    assert won and len(trips) == 6 and all(t["status"] == "arrived" for t in trips)
