"""Simulated residents for Trivia: seeded people who know some answers, take their time, guess,
do better after a hint, sometimes do not answer at all, and now and then ask for help.

Each resident has an ability (how often they know an answer) that varies by category, a
willingness to answer, and a reaction time; a hint makes knowing likelier and answering
quicker, and someone who had guessed may change their paddle. They hold a paddle up until the
answer is revealed. The robot's camera (``paddles`` percept) sees what they hold up.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from tangy_bt.activity import Game, Player
from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError
from tangy_bt.help_requests import helped_player
from tangy_bt.sim.players import Scenario, SimulatedGroup
from tangy_plugins.activities.trivia.questions import LETTERS, Question

if TYPE_CHECKING:
    from tangy_bt.sim.simulated_room import SimulatedRoom
    from tangy_plugins.activities.trivia.game import TriviaGame

HINT_BOOST = 0.3  # how much likelier a resident knows the answer once the hint is given
MIN_DELAY, MAX_DELAY = 3.0, 40.0


@dataclass(frozen=True)
class TriviaProfile:
    ability: float  # chance of knowing an answer, before the category is taken into account
    favourite: str  # a category they know better
    willingness: float  # chance of answering at all without a hint
    pace: float  # median seconds to hold up a paddle
    help_rate: float  # chance per question of asking for help (did not hear, cannot read it)

    @classmethod
    def draw(cls, rng: np.random.Generator, categories: Sequence[str]) -> TriviaProfile:
        return cls(ability=float(rng.uniform(0.35, 0.85)), favourite=str(rng.choice(list(categories))),
                   willingness=float(rng.uniform(0.75, 0.98)), pace=float(rng.uniform(6, 16)),
                   help_rate=float(rng.choice([0.0, 0.0, 0.04, 0.08])))

    def knows(self, question: Question, hint: bool) -> float:
        base = self.ability + (0.15 if question.category == self.favourite else -0.05)
        return float(np.clip(base + (HINT_BOOST if hint else 0.0), 0.05, 0.97))


class TriviaResident:
    def __init__(self, player: Player, profile: TriviaProfile, rng: np.random.Generator, room: SimulatedRoom,
                 autonomous: bool) -> None:
        self.player, self.id, self.name = player, player.id, player.name
        self.profile = profile
        self.rng = rng
        self.room = room
        self.autonomous = autonomous  # False while a teacher stages what this resident does
        self.raised: str | None = None  # the paddle held up
        self.knew = False  # the paddle held up is the answer they knew, not a guess
        self._pending: Any = None  # a scheduled paddle

    def _schedule(self, question: Question, hint: bool, *, faster: float = 1.0) -> None:
        self.room.clock.cancel(self._pending)
        delay = float(np.clip(self.rng.lognormal(np.log(self.profile.pace / faster), 0.45), MIN_DELAY, MAX_DELAY))
        knows = self.rng.random() < self.profile.knows(question, hint)
        letter = question.correct if knows else str(self.rng.choice(LETTERS))  # a guess is right 1 time in 4
        self._pending = self.room.clock.call_later(delay, lambda: self.hold_up(letter, knows))

    def hold_up(self, letter: str, knew: bool = False) -> None:
        self._pending = None
        self.raised, self.knew = letter, knew

    def put_down(self) -> None:
        self.room.clock.cancel(self._pending)
        self._pending = None
        self.raised, self.knew = None, False

    # reacting to the robot ------------------------------------------------------------
    def question_asked(self, question: Question) -> None:
        self.put_down()
        if not self.autonomous:
            return
        if self.rng.random() < self.profile.help_rate:
            self.room.clock.call_later(float(self.rng.uniform(2, 6)), lambda: self.room.press_help(self.id))
        elif self.rng.random() < self.profile.willingness:
            self._schedule(question, hint=False)

    def hint_heard(self, question: Question) -> None:
        """Those still thinking may now know it; someone who guessed may change their paddle."""
        if not self.autonomous or self.id in self.room.help_since:
            return
        if self.raised is None and self._pending is None:
            if self.rng.random() < 0.7:
                self._schedule(question, hint=True, faster=1.5)
        elif self.raised is None or (not self.knew and self.rng.random() < 0.5):
            self._schedule(question, hint=True, faster=1.5)

    def question_repeated(self, question: Question, hint: bool) -> None:
        if self.autonomous and self.raised is None and self._pending is None and self.rng.random() < 0.4:
            self._schedule(question, hint=hint)

    def helped(self, question: Question | None, hint: bool) -> None:
        """The robot came over and helped: the light goes off, and now they can answer."""
        self.room.clear_help(self.id)
        if self.autonomous and question is not None and self.raised is None and self._pending is None:
            self._schedule(question, hint=hint, faster=1.5)


class TriviaResidents(SimulatedGroup):
    """Everyone at the tables, each holding paddles A-D."""

    scenarios = {
        "answer_right": Scenario("the player holds up the paddle with the right answer"),
        "answer_wrong": Scenario("the player holds up a paddle with a wrong answer"),
        "nobody_answers": Scenario("nobody else answers and the time for the question runs out", takes_player=False),
        "ask_for_help": Scenario("the player presses the help button (did not hear the question, cannot read it)"),
        "help_given": Scenario("the player's question is answered: help light off"),
    }

    def __init__(self, *, players: int, rng: np.random.Generator, staged: bool, categories: Sequence[str]) -> None:
        self.count, self.rng, self.staged, self.categories = players, rng, staged, list(categories)
        self.residents: list[TriviaResident] = []
        self.game: TriviaGame | None = None
        self.room: SimulatedRoom | None = None

    def take_seats(self, room: SimulatedRoom) -> Sequence[Player]:
        self.room = room
        for player in room.people:
            self.residents.append(TriviaResident(player, TriviaProfile.draw(self.rng, self.categories), self.rng,
                                                 room, autonomous=not self.staged))
        return [r.player for r in self.residents]

    def join(self, game: Game) -> None:
        self.game = game  # type: ignore[assignment]

    def resident(self, user_id: str) -> TriviaResident:
        return next(r for r in self.residents if r.id == user_id)

    def raised(self) -> dict[str, str]:
        """The paddles held up: what a perfect camera at the front would see."""
        return {r.id: r.raised for r in self.residents if r.raised is not None}

    def robot_completed(self, command: Command) -> None:
        game = self.game
        assert game is not None
        question, name = game.question, command.behavior
        if name == "ask_question" and question is not None:
            for resident in self.residents:
                resident.question_asked(question)
        elif name == "reveal_answer":
            for resident in self.residents:
                resident.put_down()
        elif question is None:
            return
        elif name == "give_hint":
            for resident in self.residents:
                resident.hint_heard(question)
        elif name == "repeat_question" and command.player is None:
            for resident in self.residents:
                resident.question_repeated(question, game.hint_given)
        helped = helped_player(command, self.room.help_since)  # type: ignore[union-attr]
        if helped is not None:
            self.resident(helped).helped(question if game.phase == "open" else None, game.hint_given)

    # teaching -------------------------------------------------------------------------
    def stage(self, scenario: str, user: str | None = None) -> None:
        game, room = self.game, self.room
        assert game is not None and room is not None
        if scenario == "nobody_answers":
            if game.phase != "open" or game.asked_at is None:
                raise TangyError("ask a question first: nobody can answer when no question is open")
            skip = getattr(room.clock, "skip", None)
            if skip is None:
                raise TangyError("time can be skipped only in simulated time; let the robot wait instead")
            skip(max(0.0, game.asked_at + game.seconds - room.clock.now()))
            return
        assert user is not None  # the teaching session checked it: every other scenario takes a player
        resident = self.resident(user)
        question = game.question
        if scenario in ("answer_right", "answer_wrong"):
            if question is None or game.phase != "open":
                raise TangyError("ask a question first: answers come while a question is open")
            wrong = [letter for letter in LETTERS if letter != question.correct]
            resident.hold_up(question.correct if scenario == "answer_right" else wrong[int(self.rng.integers(3))])
        elif scenario == "ask_for_help":
            room.press_help(resident.id)
        else:
            room.clear_help(resident.id)
