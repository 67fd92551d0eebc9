"""Help requests are the core's: any game gets the events, the binding and the features from
tangy_bt.help_requests without writing them."""

from __future__ import annotations

import io

import pytest

from tangy_bt.activity import NotApplicable, Player
from tangy_bt.behavior import BehaviorSpec, Command
from tangy_bt.events import EventLog, TranscriptSink
from tangy_bt.help_requests import (
    BACK_TO_FRONT,
    GO_TO_HELP,
    HELP_PERCEPT,
    HelpRequests,
    help_behaviors,
    helped_player,
    robot_and_help_values,
)
from tangy_bt.world import PlayerState, RobotState, WorldState

PLAYERS = [Player("p1", "Ada", 1, (1.0, 0.0)), Player("p2", "Bert", 2, (2.0, 0.0))]
GO, BACK = help_behaviors()


def world(asking: dict[str, float], *, at: str | None = None, place: str | None = "front") -> WorldState:
    percepts = {HELP_PERCEPT: asking}
    users = tuple(PlayerState(p.id, p.name, None, HelpRequests.since(percepts, p.id), p.position) for p in PLAYERS)
    return WorldState(t=10.0, robot=RobotState("greet", (0.0, 0.0), player=at, place=None if at else place),
                      players=users)


def test_a_new_request_is_one_help_event_with_the_seat_and_the_transcript_says_it():
    events = EventLog()
    help_requests = HelpRequests(events, PLAYERS)
    help_requests.observe(world({"p2": 3.0}))
    help_requests.observe(world({"p2": 3.0}))  # still asking: not a new request
    help_requests.observe(world({}))
    help_requests.observe(world({"p2": 9.0}))  # asking again
    assert [(e["user"], e["seat"]) for e in events.of_type("help")] == [("p2", 2), ("p2", 2)]
    assert TranscriptSink(io.StringIO()).format(events.of_type("help")[0]) == "Bert (seat 2) pressed the help button"


def test_the_two_help_behaviors_bind_to_the_longest_waiting_player_and_back_to_the_front():
    assert (GO.name, BACK.name) == (GO_TO_HELP, BACK_TO_FRONT)
    going = HelpRequests.bind(GO_TO_HELP, GO, world({"p1": 5.0, "p2": 2.0}))
    assert (going.destination, going.player, going.player_name) == ("p2", "p2", "Bert")
    assert HelpRequests.bind(BACK_TO_FRONT, BACK, world({}, at="p2")).destination == "front"
    assert HelpRequests.bind("greet", BehaviorSpec("greet", "Greet"), world({})) is None
    with pytest.raises(NotApplicable, match="nobody else is asking"):
        HelpRequests.bind(GO_TO_HELP, GO, world({"p2": 2.0}, at="p2"))
    with pytest.raises(NotApplicable, match="already at the front"):
        HelpRequests.bind(BACK_TO_FRONT, BACK, world({}))


def test_the_features_see_the_player_the_robot_is_with_or_at_the_front_anyone():
    assert robot_and_help_values(world({"p1": 1.0})) == {"robot_behavior": "greet", "robot_location": "front",
                                                          "help": "requested"}
    assert robot_and_help_values(world({"p1": 1.0}, at="p2"))["help"] == "not_requested"


def test_a_player_is_helped_by_what_the_robot_does_at_their_seat_not_by_its_arriving():
    asking = {"p1"}
    assert helped_player(Command("explain", player="p1"), asking) == "p1"
    assert helped_player(Command(GO_TO_HELP, destination="p1", player="p1"), asking) is None
    assert helped_player(Command("explain", player="p2"), asking) is None
    assert helped_player(Command("explain"), asking) is None
