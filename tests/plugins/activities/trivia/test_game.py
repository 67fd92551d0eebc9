"""The Trivia engine on its own: what each behavior needs, when answers count, the scores."""

from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.activity import NotApplicable, Player
from tangy_bt.behavior import Command
from tangy_bt.events import EventLog
from tangy_bt.runtime.clock import SimClock
from tangy_bt.world import RobotState
from tangy_plugins.activities.trivia.game import TriviaGame, names
from tangy_plugins.activities.trivia.questions import Question

ROSTER = [Player("p1", "Ada", 1, (-1.0, 2.5)), Player("p2", "Bert", 2, (0.0, 2.5)), Player("p3", "Cleo", 3, (1.0, 2.5))]
QUESTIONS = [Question("q1", "food", "Which is a fruit?", ("Leek", "Apple", "Kale", "Oats"), "B", "It keeps the doctor away"),
             Question("q2", "music", "Who sang Jolene?", ("Dolly Parton", "Cher", "Adele", "Bjork"), "A", "")]
FRONT = RobotState(behavior=None, position=(0.0, 0.0), place="front")


@pytest.fixture
def game(registry):
    behaviors = {b.name: b for b in registry.activity("trivia").behaviors()}
    return TriviaGame(players=ROSTER, rng=np.random.default_rng(0), events=EventLog(), clock=SimClock(),
                      questions=QUESTIONS, seconds=45.0, behaviors=behaviors)


def world(game: TriviaGame, paddles: dict[str, str] | None = None, help_since: dict[str, float] | None = None,
          robot: RobotState = FRONT, t: float = 0.0):
    w = game.world_state(t, robot, {"help_requests": help_since or {}, "paddles": paddles or {}})
    game.observe(w)
    return w


def do(game: TriviaGame, behavior: str, w=None) -> Command:
    command = game.bind(behavior, w if w is not None else world(game))
    game.started(command)
    game.completed(command)
    return command


def test_asking_fills_the_question_its_answers_and_the_tablet(game):
    command = do(game, "ask_question")
    assert command.speech.startswith("Question 1, about food. Which is a fruit? Is it A: Leek? B: Apple?")
    assert command.tablet.splitlines() == ["Which is a fruit?", "A Leek", "B Apple", "C Kale", "D Oats"]
    assert game.phase == "open"


@pytest.mark.parametrize("behavior", ["wait_for_answers", "give_hint", "repeat_question", "reveal_answer",
                                      "praise_correct", "say_goodbye", "navigate_to_player", "navigate_to_front"])
def test_behaviors_whose_situation_has_not_come_are_not_applicable(game, behavior):
    with pytest.raises(NotApplicable):
        game.bind(behavior, world(game))


def test_a_hint_is_given_once_and_a_question_without_a_hint_has_none(game):
    do(game, "ask_question")
    assert do(game, "give_hint").speech == "Here is a hint: It keeps the doctor away"
    with pytest.raises(NotApplicable, match="the hint was given"):
        game.bind("give_hint", world(game))
    do(game, "reveal_answer")
    do(game, "ask_question")
    with pytest.raises(NotApplicable, match="no hint"):
        game.bind("give_hint", world(game))


def test_answers_count_until_the_reveal_starts_and_praise_names_who_was_right(game):
    do(game, "ask_question")
    world(game, {"p1": "B", "p2": "C"})
    world(game, {"p2": "B"})  # Bert changes his mind while the question is open
    reveal = game.bind("reveal_answer", world(game))
    game.started(reveal)
    world(game, {"p3": "B"})  # Cleo holds up B after hearing "The answer is B": too late
    game.completed(reveal)
    assert reveal.speech == "The answer is B: Apple!"
    assert game.scores == {"p1": 1, "p2": 1, "p3": 0}
    assert do(game, "praise_correct").speech == "Well done, Ada and Bert! You got it right."
    assert [e["letter"] for e in game.events.of_type("answer")] == ["B", "C", "B"]


def test_nobody_right_means_no_praise_and_the_world_state_says_so(game, registry):
    trivia = registry.activity("trivia")
    do(game, "ask_question")
    w = world(game, {"p1": "A", "p2": "A", "p3": "D"})
    assert trivia.features(w)["answers"] == "all" and trivia.features(w)["correct"] == "no"
    do(game, "reveal_answer")
    with pytest.raises(NotApplicable, match="nobody got the last answer right"):
        game.bind("praise_correct", world(game))


def test_time_since_the_question_is_early_then_late_then_up(game, registry):
    trivia = registry.activity("trivia")
    do(game, "ask_question")
    times = [trivia.features(world(game, t=t))["time"] for t in (0, 10, 23, 44, 45, 90)]
    assert times == ["early", "early", "late", "late", "up", "up"]


def test_a_new_answer_or_a_hand_up_changes_what_the_wait_watches(game):
    do(game, "ask_question")
    quiet = game.watch(world(game))
    assert game.watch(world(game)) == quiet
    assert game.watch(world(game, {"p1": "A"})) != quiet
    assert game.watch(world(game, help_since={"p3": 1.0})) != game.watch(world(game))


def test_goodbye_comes_after_the_last_answer_with_the_scores_best_first(game):
    for letters in ({"p1": "B", "p3": "B"}, {"p3": "A"}):
        do(game, "ask_question")
        world(game, letters)
        do(game, "reveal_answer")
    with pytest.raises(NotApplicable, match="every question has been asked"):
        game.bind("ask_question", world(game))
    goodbye = do(game, "say_goodbye")
    assert "Cleo got 2 right, Ada 1 and Bert 0." in goodbye.speech
    assert game.finished and game.succeeded
    assert game.events.of_type("end")[-1]["scores"] == {"Ada": 1, "Bert": 0, "Cleo": 2}


def test_going_to_a_player_who_asked_for_help_and_helping_them_there(game):
    do(game, "ask_question")
    go = game.bind("navigate_to_player", world(game, help_since={"p2": 3.0}))
    assert (go.destination, go.player) == ("p2", "p2")
    at_bert = RobotState(behavior="navigate_to_player", position=(0.0, 1.8), player="p2")
    repeat = game.bind("repeat_question", world(game, help_since={"p2": 3.0}, robot=at_bert))
    assert repeat.player == "p2" and repeat.speech.startswith("Let me read it again. Which is a fruit?")


def test_names_are_joined_the_way_they_are_said():
    assert [names(n) for n in (["Ada"], ["Ada", "Bert"], ["Ada", "Bert", "Cleo"])] == \
        ["Ada", "Ada and Bert", "Ada, Bert and Cleo"]


def test_a_game_ended_early_says_how_far_it_got_not_that_it_is_still_going(game):
    """The app said "Trivia: over. stopped by the facilitator: the game is still going: 0 of 10 questions asked"."""
    assert game.outcome == "0 of 2 questions asked; not finished yet"
