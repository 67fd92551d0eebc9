"""Simulated residents: right more often after a hint, sometimes silent, slower or quicker
by person, and the scenarios a teacher stages."""

from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.activity import Player
from tangy_bt.errors import TangyError
from tangy_bt.runtime.clock import SimClock
from tangy_bt.teaching.session import TeachingSession, TeachingSettings
from tangy_plugins.activities.trivia.questions import Question
from tangy_plugins.activities.trivia.residents import TriviaProfile, TriviaResident

QUESTION = Question("q", "music", "Who sang Jolene?", ("Cher", "Dolly Parton", "Adele", "Bjork"), "B", "Her name rhymes")


class Room:
    def __init__(self) -> None:
        self.clock = SimClock()
        self.help_since: dict[str, float] = {}

    def press_help(self, user: str) -> None:
        self.help_since.setdefault(user, self.clock.now())

    def clear_help(self, user: str) -> None:
        self.help_since.pop(user, None)


def answers(hint: bool, people: int = 400, seed: int = 0) -> tuple[float, float, list[float]]:
    """Share who answered, share right among them, and when they held their paddle up."""
    rng = np.random.default_rng(seed)
    room = Room()
    residents = [TriviaResident(Player(f"p{i}", f"P{i}", i, (0.0, 2.5)), TriviaProfile.draw(rng, ["music", "food"]),
                                rng, room, autonomous=True) for i in range(people)]
    for resident in residents:
        resident.question_asked(QUESTION)
    if hint:
        for resident in residents:
            resident.hint_heard(QUESTION)
    times: list[float] = []
    while room.clock.next_deadline() is not None:
        before = sum(1 for r in residents if r.raised)
        room.clock.advance()
        times += [room.clock.now()] * (sum(1 for r in residents if r.raised) - before)
    up = [r for r in residents if r.raised]
    return len(up) / people, sum(r.raised == QUESTION.correct for r in up) / len(up), times


def test_a_hint_makes_right_answers_likelier_and_some_never_answer():
    answered, right, _ = answers(hint=False)
    answered_hint, right_hint, _ = answers(hint=True)
    assert 0.75 < answered < 0.97  # some residents do not answer at all
    assert right_hint > right + 0.1
    assert answered_hint >= answered


def test_residents_take_seconds_not_instants_to_hold_a_paddle_up():
    _, _, times = answers(hint=False)
    assert min(times) >= 3.0 and np.median(times) > 6.0 and max(times) <= 40.0


def test_a_teacher_stages_right_and_wrong_answers_help_and_the_time_running_out(registry, tmp_path):
    from tangy_bt.learning.store import DemonstrationStore

    trivia = registry.activity("trivia")
    with DemonstrationStore(tmp_path / "s.db") as store, TeachingSession(
            trivia, registry, store, teacher="Ann", settings=TeachingSettings(players=3, skip_motion=True)) as teach:
        assert set(teach.scenarios) == {"answer_right", "answer_wrong", "nobody_answers", "ask_for_help", "help_given"}
        with pytest.raises(TangyError, match="ask a question first"):
            teach.stage("answer_right", "p1")
        teach.command("greet")
        teach.command("ask_question")
        assert teach.state()["answers"] == "none" and teach.state()["time"] == "early"
        assert teach.stage("answer_wrong", "p2")["correct"] == "no"
        state = teach.stage("answer_right", "p1")
        assert (state["answers"], state["correct"]) == ("some", "yes")
        assert teach.stage("nobody_answers")["time"] == "up"
        assert teach.stage("ask_for_help", "p3")["help"] == "requested"
        assert teach.stage("help_given", "p3")["help"] == "not_requested"
        teach.command("reveal_answer")
        assert teach.state()["question"] == "revealed"
        assert teach.parts.game.scores == {"p1": 1, "p2": 0, "p3": 0}
