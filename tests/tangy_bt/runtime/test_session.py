"""Whole simulated games through the real tree, policy, plugins and drivers."""

from __future__ import annotations

import math
from collections import Counter

import py_trees
import pytest

from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.safety import CONTROL_RATE_HZ
from tangy_bt.speech_audio import speech_seconds


@pytest.fixture
def session_for(registry, bingo, table3_policy):
    def make(seed: int = 0, **settings) -> Session:
        return Session(bingo, table3_policy, registry, SessionSettings(seed=seed, **settings))
    return make


@pytest.fixture(scope="module")
def hundred_games(registry, bingo, table3_policy):
    """100 games, seeds 0-99, with every base step recorded, in the plain room: what they check is
    the game and the base's straight drive; the default room's hundred games, planned trips and all,
    are tests/plugins/behaviors/test_planned_navigation.py's (ten times slower a game)."""
    games = []
    for seed in range(100):
        session = Session(bingo, table3_policy, registry, SessionSettings(seed=seed, room=None))
        steps = []
        session.env.motion_observers.append(lambda t, a, b, steps=steps: steps.append((t, a, b)))
        succeeded = session.run()
        games.append((session, succeeded, steps))
    py_trees.blackboard.Blackboard.clear()
    return games


def test_a_hundred_games_all_end_with_a_win_celebrated_and_goodbye_said(hundred_games):
    outcomes = Counter(s.events.of_type("end")[-1]["outcome"] for s, _, _ in hundred_games)
    assert outcomes == {"win": 100}
    for session, succeeded, _ in hundred_games:
        assert succeeded
        names = [e["name"] for e in session.events.of_type("behavior")]
        assert names[-2:] == ["celebrate", "say_goodbye"]
        assert names[0] == "greet"
        assert len(session.events.of_type("win")) == 1


def test_at_the_front_with_no_help_the_robot_calls_encourages_and_jokes_as_the_caregivers_did(hundred_games):
    counts = Counter(
        e["name"]
        for session, _, _ in hundred_games
        for e in session.events.of_type("behavior")
        if e["state"]["robot_location"] == "front" and e["state"]["help"] == "not_requested"
    )
    everything = sum(counts.values())  # includes the greeting
    for behavior, paper in (("call_number", 0.82), ("encourage", 0.15), ("tell_joke", 0.03)):
        assert counts[behavior] / everything == pytest.approx(paper, abs=0.03), counts


def test_every_base_control_step_in_every_game_stays_within_the_speed_limit(hundred_games):
    dt = 1.0 / CONTROL_RATE_HZ
    total = 0
    for session, _, steps in hundred_games:
        assert steps, "every game sends the robot to at least one player"
        limit = session.robot.limits.max_base_speed
        previous_t = None
        for t, before, after in steps:
            assert math.dist(before, after) <= limit * dt + 1e-9
            if previous_t is not None:
                assert t - previous_t >= dt - 1e-9
            previous_t = t
        total += len(steps)
    assert total > 1000


def test_help_episodes_cover_the_paper_scenarios(hundred_games):
    seen = Counter(e["name"] for s, _, _ in hundred_games for e in s.events.of_type("behavior"))
    for behavior in ("navigate_to_player", "ask_mark_missing", "ask_remove_markers", "ask_show_card",
                     "navigate_to_front", "celebrate"):
        assert seen[behavior] > 0, behavior


def test_a_seed_reproduces_a_game_exactly_and_another_seed_changes_it(session_for):
    def transcript(seed):
        session = session_for(seed)
        session.run()
        return [(e["t"], e["type"], e.get("name"), e.get("number")) for e in session.events.events]

    assert transcript(11) == transcript(11)
    assert transcript(11) != transcript(12)


def test_a_behavior_runs_for_its_duration_before_the_next_is_chosen(session_for):
    session = session_for(0)
    session.run()
    behaviors = session.events.of_type("behavior")
    greet, after = behaviors[0], behaviors[1]
    assert greet["name"] == "greet"
    assert after["t"] - greet["t"] >= speech_seconds(greet["speech"])


def tick_until(session: Session, condition, limit: int = 10_000) -> None:
    for _ in range(limit):
        session.tree.tick()
        if condition():
            return
        session._after_tick(session.tree)
    raise AssertionError("condition never met")


def test_the_emergency_stop_preempts_the_running_behavior_and_the_game_then_goes_on(session_for):
    session = session_for(2)
    tick_until(session, lambda: len(session.events.of_type("call")) == 3 and session.robot.busy())
    running = session.root.tip()
    assert running.name == session.robot.behavior and running.status == py_trees.common.Status.RUNNING
    session.env.console.estop = True
    session.tree.tick()
    assert running.status == py_trees.common.Status.INVALID
    assert not session.robot.busy()
    cut = session.events.events[-1]
    assert cut["type"] == "interrupted" and cut["reason"] == "emergency stop"  # it said "preempted"
    behaviors_before = len(session.events.of_type("behavior"))
    for _ in range(50):
        session._after_tick(session.tree)
        session.tree.tick()
    assert len(session.events.of_type("behavior")) == behaviors_before, "nothing new while stopped"
    assert session.root.tip().name == "Hold still"
    session.env.console.estop = False
    assert session.run()


def test_an_interrupted_call_is_not_counted_as_called(session_for):
    session = session_for(2)
    tick_until(session, lambda: session.robot.behavior == "call_number" and session.robot.busy())
    number = session.events.of_type("call")[-1]["value"]
    session.env.console.paused = True
    session.tree.tick()
    assert session.events.events[-1]["reason"] == "paused"
    assert number not in session.game.called
    session.env.console.paused = False
    assert session.run()
    assert number in session.game.called or session.game.winner is not None


def test_navigation_takes_distance_over_half_a_metre_per_second(session_for):
    session = session_for(0)
    session.run()
    events = session.events.events
    go = next(i for i, e in enumerate(events) if e["type"] == "behavior" and e["name"] == "navigate_to_player")
    target = next(p for p in session.env.players() if p.name == events[go]["to"])
    distance = math.dist((0.0, 0.0), session.env.place(target.id))
    arrived = next(e for e in events[go + 1:] if e["type"] == "behavior")
    assert arrived["t"] - events[go]["t"] >= distance / 0.5 - 1e-6


def test_a_game_that_cannot_finish_in_time_reports_a_timeout(session_for):
    session = session_for(0, max_minutes=1)
    assert session.run() is False
    assert session.events.of_type("end")[-1]["outcome"] == "timeout"


def test_a_game_given_no_room_plays_in_the_default_room_and_plans_its_trips(session_for):
    session = session_for(0)
    assert session.env.plan.name == "Default activity room"
    assert type(session.robot.executors["navigation"]).__name__ == "PlannedNavigation"
    assert session.run()
    assert session.events.of_type("navigation"), "each trip planned and reported"


def test_the_plain_room_is_still_there_by_asking_for_it(session_for):
    session = session_for(0, room=None)
    assert session.env.plan is None
    assert type(session.robot.executors["navigation"]).__name__ != "PlannedNavigation"
    assert session.run()
    assert not session.events.of_type("navigation")


def test_a_robot_in_a_room_keeps_its_own_navigation_and_a_named_driver_wins():
    from tangy_bt.navigation.floor_plan import default_room

    assert SessionSettings(environment="ros", drivers={"navigation": "ros"}).chosen_drivers() == {"navigation": "ros"}
    assert SessionSettings(environment="ros").chosen_drivers() == {}
    assert SessionSettings(room=default_room(), drivers={"navigation": "sim"}).chosen_drivers() == {"navigation": "sim"}
