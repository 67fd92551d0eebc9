"""Behavior preconditions: facts about a behavior, not choices between behaviors.

The game is built here as a real room would build it: players from a roster, no simulation.
"""

from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.activity import NotApplicable, Player
from tangy_bt.events import EventLog
from tangy_bt.runtime.clock import SimClock
from tangy_bt.world import PlayerState, RobotState, WorldState

ROSTER = [Player("p1", "Ada", 1, (-1.0, 2.5)), Player("p2", "Bert", 2, (0.0, 2.5)), Player("p3", "Cleo", 3, (1.0, 2.5))]


@pytest.fixture
def game(bingo):
    return bingo.new_game(players=ROSTER, rng=np.random.default_rng(0), events=EventLog(), clock=SimClock(),
                          options=bingo.resolve_options({}), behaviors={b.name: b for b in bingo.behaviors()})


def world(game, *, at=None, card=None, details=None, help_for=()):
    users = tuple(
        PlayerState(r.id, r.name, card if r.id == at else None, 1.0 if r.id in help_for else None, r.position,
                  (details or {}) if r.id == at else {})
        for r in game.players)
    position = (0.5, 1.8) if at else (0.0, 0.0)
    return WorldState(0.0, RobotState("navigate_to_player", position, at, None if at else "front"), users)


def test_celebrating_needs_a_winning_card_in_view(game):
    with pytest.raises(NotApplicable):
        game.bind("celebrate", world(game, at="p1", card="missing_numbers", details={"missing": ["B-1"]}))
    command = game.bind("celebrate", world(game, at="p1", card="bingo"))
    assert command.player == "p1" and command.speech == "Congratulations, you won Bingo!"


def test_goodbye_waits_for_a_win(game):
    with pytest.raises(NotApplicable, match="nobody has won"):
        game.bind("say_goodbye", world(game))


def test_the_missing_numbers_are_said_and_shown(game):
    command = game.bind("ask_mark_missing", world(game, at="p2", card="missing_numbers",
                                                  details={"missing": ["B-1", "G-50"], "wrong": []}))
    assert command.speech.endswith("Can you place markers on the following spots? B-1, G-50")
    assert command.tablet == "B-1, G-50"


def test_navigating_to_a_player_goes_to_the_longest_waiting_one(game):
    w = world(game, help_for=("p3",))
    command = game.bind("navigate_to_player", w)
    assert command.player == "p3" and command.destination == "p3"
    with pytest.raises(NotApplicable):
        game.bind("navigate_to_player", world(game))


def call(game) -> int:
    command = game.bind("call_number", world(game))
    game.started(command)
    return command.details["value"]


def test_calling_draws_each_ball_once(game):
    numbers = [call(game) for _ in range(75)]
    assert sorted(numbers) == list(range(1, 76))
    with pytest.raises(NotApplicable, match="all 75"):
        game.bind("call_number", world(game))


def test_binding_a_call_draws_nothing_until_the_call_starts(game):
    """Supervision binds to check a behavior can be done before showing it; a skip loses no ball."""
    first = game.bind("call_number", world(game)).details["value"]
    assert game.bind("call_number", world(game)).details["value"] == first and len(game.balls) == 75
    assert call(game) == first and len(game.balls) == 74


def test_the_result_counts_each_number_heard_once_a_call_cut_short_too(game):
    """A call a pause cuts short was heard: it counts, and once, when it is called again."""
    call(game)
    cut = game.bind("call_number", world(game))
    game.started(cut)
    game.interrupted(cut)
    assert game.outcome == "nobody had won yet, after 2 numbers"
    assert call(game) == cut.details["value"]  # called again, to the end
    assert game.outcome == "nobody had won yet, after 2 numbers"


def test_group_behaviors_address_everyone_even_at_a_seat(game):
    assert game.bind("call_number", world(game, at="p1")).player is None
