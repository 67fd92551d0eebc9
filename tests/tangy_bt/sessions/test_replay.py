"""A kept session at any moment, from its record alone: the room, the tablet, the transcript,
the last decision, the tree, and the moments worth jumping to."""

from __future__ import annotations

import math

import pytest

from tangy_bt.cli.main import main
from tangy_bt.sessions.archive import SessionArchive, SessionRecord
from tangy_bt.sessions.replay import EMERGENCY_STOP, HELP, SUPERVISION, Replay
from tangy_bt.sessions.tree_snapshot import replay as tree_replay


@pytest.fixture(scope="module")
def game(tmp_path_factory):
    """Seed 3's game: Harold asks for help at 278.8 s and Tangy drives to him at 280.6 s."""
    facility = tmp_path_factory.mktemp("replay") / "facility"
    assert main(["run", "bingo", "--seed", "3", "--quiet", "--facility", str(facility)]) == 0
    [kept] = SessionArchive(facility).summaries()
    return SessionArchive(facility).read(kept.id)


def test_a_help_request_is_a_mark_and_the_robot_is_seen_going_to_that_resident(game):
    replay = Replay(game)
    [help_mark] = [m for m in replay.marks if m.kind == HELP]
    assert help_mark.label == "Harold asks for help"
    asked = replay.at(help_mark.t)
    assert asked.asking == ("p2",) and asked.robot_at == "at the front"
    drive = next(e for e in game.events if e["type"] == "behavior" and e["t"] > help_mark.t)
    assert drive["name"] == "navigate_to_player"
    arrives = next(e["t"] for e in game.events if e["type"] == "behavior" and e["t"] > drive["t"])
    front, harold = game.scene["places"]["front"], game.scene["places"]["p2"]
    halfway = replay.at((drive["t"] + arrives) / 2)
    assert halfway.robot_at == "on its way to Harold"
    # the default room: the base drove round the tables, and the replay shows it where it drove
    driven = [p["truth"][:2] for p in game.poses if p.get("truth") and drive["t"] <= p["t"] <= arrives]
    assert min(math.dist(halfway.robot, p) for p in driven) < 0.05
    assert min(math.dist(halfway.robot, front), math.dist(halfway.robot, harold)) > 0.3
    assert halfway.decision is drive and halfway.asking == ("p2",)
    there = replay.at(arrives)
    assert there.robot_at == "at Harold's seat" and math.dist(there.robot, driven[-1]) < 0.05
    assert math.dist(there.robot, harold) < math.dist(front, harold) / 2
    assert there.asking == ()  # attended: Tangy celebrates with him


def test_the_transcript_tablet_decision_and_tree_are_those_of_that_moment(game, registry):
    replay = Replay(game, registry.activity("bingo").format_event)
    call = [e for e in game.events if e["type"] == "behavior" and e["name"] == "call_number"][3]
    frame = replay.at(call["t"] + 0.01)
    assert frame.tablet == call["tablet"] and frame.decision is call
    whole = replay.at(replay.duration).transcript
    assert call["speech"] in frame.transcript[-1]
    assert frame.transcript == whole[:len(frame.transcript)] and len(whole) > len(frame.transcript)
    expected = [snap for t, snap in tree_replay(game.tree_shape, game.trees) if t <= frame.t][-1]
    assert frame.tree == expected
    assert replay.at(-5).t == 0.0 and replay.at(10**6).t == replay.duration == game.outcome["game_seconds"]


def _record(events, poses=()) -> SessionRecord:
    scene = {"record": "scene", "players": [{"id": "p1", "name": "Ada", "seat": 1, "position": [1.0, 2.0]}],
             "places": {"front": [0.0, 0.0], "p1": [1.0, 1.3]}}
    return SessionRecord(header={"id": "x"}, scene=scene, events=list(events), poses=list(poses),
                         outcome={"game_seconds": 20.0})


def _behavior(t, name, to=None, destination=None, tablet=""):
    return {"t": t, "type": "behavior", "name": name, "state": {}, "probabilities": None, "source": "policy",
            "speech": "", "to": to, "destination": destination, "tablet": tablet}


def test_supervision_picks_and_emergency_stops_are_marks_and_a_stop_blanks_the_tablet():
    replay = Replay(_record([
        _behavior(0.0, "call", tablet="B-1"),
        {"t": 2.0, "type": "supervision", "drawn": "joke", "caregiver": "Bea", "verdict": "pick", "picked": "call"},
        {"t": 4.0, "type": "console", "action": "emergency_stop", "confirmed": True},
        {"t": 4.0, "type": "interrupted", "name": "call", "reason": "emergency stop"},
        {"t": 6.0, "type": "console", "action": "release_stop", "confirmed": True},
    ]))
    assert [(m.t, m.kind, m.label) for m in replay.marks] == [
        (2.0, SUPERVISION, "Bea picked call instead of joke"), (4.0, EMERGENCY_STOP, "The emergency stop was pressed")]
    assert replay.at(3.0).tablet == "B-1" and not replay.at(3.0).stopped
    assert replay.at(5.0).stopped and replay.at(5.0).tablet == ""
    assert replay.at(3.0).interrupted is None and replay.at(5.0).interrupted["reason"] == "emergency stop"
    assert not replay.at(7.0).stopped


def test_pose_samples_place_the_robot_when_the_base_drove():
    replay = Replay(_record([_behavior(0.0, "go", to="Ada", destination="Ada")],
                            poses=[{"t": 0.0, "truth": [0.0, 0.0, 0.0]}, {"t": 10.0, "truth": [2.0, 4.0, 1.0]}]))
    assert replay.at(5.0).robot == pytest.approx((1.0, 2.0))
    assert replay.at(15.0).robot == (2.0, 4.0)
    assert replay.at(5.0).robot_at == "on its way to Ada"  # no arrival event: until the next behavior (none)


def test_the_marks_name_behaviors_as_caregivers_see_them():
    """History's buttons read "Bea skipped call_number" beside a transcript saying "Call a number"."""
    replay = Replay(_record([
        _behavior(0.0, "call"),
        {"t": 2.0, "type": "supervision", "drawn": "joke", "caregiver": "Bea", "verdict": "pick", "picked": "call"},
        {"t": 3.0, "type": "supervision", "drawn": "call", "caregiver": "Bea", "verdict": "skip"},
    ]), labels={"call": "Call a number", "joke": "Tell a joke"})
    assert [m.label for m in replay.marks] == ["Bea picked Call a number instead of Tell a joke",
                                               "Bea skipped Call a number"]
