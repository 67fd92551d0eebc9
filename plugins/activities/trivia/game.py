"""The Trivia engine: the questions of this game, the answers seen, the scores.

As in every activity, the engine never decides what the robot does; it fills a chosen behavior
in (the next question, the hint, who got it right) and applies its effect once the robot has
carried it out. Answers come from the robot's percepts (the paddles its camera sees held up),
so the same engine runs in the simulated room and in a real one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from tangy_bt.activity import Game, NotApplicable, Player
from tangy_bt.behavior import BehaviorSpec, Command
from tangy_bt.events import EventLog
from tangy_bt.help_requests import HelpRequests
from tangy_bt.runtime.clock import Clock
from tangy_bt.world import PlayerState, RobotState, WorldState
from tangy_plugins.activities.trivia.behaviors import JOKES
from tangy_plugins.activities.trivia.questions import Question, category_title

#: The rounds of a game, as the world state names them.
NOT_STARTED, OPEN, REVEALED, LAST_REVEALED = "not_started", "open", "revealed", "last_revealed"
PHASES = (NOT_STARTED, OPEN, REVEALED, LAST_REVEALED)
#: Behaviors that only make sense while a question is open.
NEEDS_OPEN_QUESTION = ("wait_for_answers", "give_hint", "repeat_question", "reveal_answer")


def names(people: Sequence[str]) -> str:
    """``Ada``, ``Ada and Bert``, ``Ada, Bert and Cleo``."""
    return people[0] if len(people) == 1 else ", ".join(people[:-1]) + " and " + people[-1]


class TriviaGame(Game):
    def __init__(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 questions: Sequence[Question], seconds: float, behaviors: Mapping[str, BehaviorSpec]) -> None:
        self.players = list(players)
        self.events = events
        self.clock = clock
        self.questions = list(questions)
        self.seconds = seconds
        self.behaviors = dict(behaviors)
        self.rng = rng
        self.asked = 0  # questions asked so far; the open (or last) one is questions[asked - 1]
        self.phase = NOT_STARTED
        self.asked_at: float | None = None
        self.hint_given = False
        self.answers: dict[str, str] = {}  # the latest letter each player held up for this question
        self.accepting = False  # answers count from the question until the robot starts revealing
        self.right: list[str] = []  # who answered the last revealed question correctly
        self.scores = {p.id: 0 for p in self.players}
        self.goodbye_said = False
        self.help = HelpRequests(events, self.players)
        self._jokes = [int(i) for i in rng.permutation(len(JOKES))]

    def player(self, user_id: str) -> Player:
        return next(p for p in self.players if p.id == user_id)

    @property
    def question(self) -> Question | None:
        """The open question, or the one whose answer was just revealed."""
        return self.questions[self.asked - 1] if self.asked else None

    # outcome ---------------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        return self.goodbye_said

    @property
    def succeeded(self) -> bool:
        return self.goodbye_said and self.phase == LAST_REVEALED

    def scoreboard(self) -> str:
        """The scores as the robot says them, best first: "Ada got 4 right, Bert 3 and Cleo 0."."""
        ranked = sorted(self.players, key=lambda p: (-self.scores[p.id], p.seat))
        if not ranked:
            return ""
        first, rest = ranked[0], ranked[1:]
        said = [f"{first.name} got {self.scores[first.id]} right"] + [f"{p.name} {self.scores[p.id]}" for p in rest]
        return names(said) + "."

    @property
    def outcome(self) -> str:
        told = f"{self.asked} of {len(self.questions)} questions asked"
        if self.goodbye_said:
            return f"{told}; goodbye said with the scores: {self.scoreboard()}"
        return f"{told}; not finished yet"  # read after "stopped by the facilitator: ", too

    # perception ------------------------------------------------------------------------
    def world_state(self, t: float, robot: RobotState, percepts: Mapping[str, Any]) -> WorldState:
        """Help lights (``help_requests``) and the paddles held up (``paddles``: player → letter).
        A paddle held up while a question is open is that player's answer until another is."""
        raised = percepts["paddles"]
        answers = dict(self.answers)
        if self.accepting:
            answers.update({pid: letter for pid, letter in raised.items() if pid in self.scores})
        users = tuple(PlayerState(id=p.id, name=p.name, activity_state=answers.get(p.id),
                                help_since=self.help.since(percepts, p.id), position=p.position,
                                details={"raised": raised.get(p.id), "score": self.scores[p.id]})
                      for p in self.players)
        question = self.question
        return WorldState(t=t, robot=robot, players=users, activity={
            "phase": self.phase, "asked": self.asked, "total": len(self.questions), "hint_given": self.hint_given,
            "since_question": None if self.asked_at is None or self.phase != OPEN else t - self.asked_at,
            "seconds": self.seconds, "correct": question.correct if question else None})

    def observe(self, world: WorldState) -> None:
        self.help.observe(world)
        for user in world.players:
            letter = user.activity_state
            if self.accepting and letter is not None and self.answers.get(user.id) != letter:
                self.answers[user.id] = letter
                self.events.emit(world.t, "answer", user=user.id, name=user.name, letter=letter,
                                 question=self.asked)

    def watch(self, world: WorldState) -> Any:
        """A new answer, or a hand up for help, ends a wait at once."""
        return (frozenset((u.id, u.activity_state) for u in world.players if u.activity_state), world.help_queue)

    # behaviors -------------------------------------------------------------------------
    def bind(self, behavior: str, world: WorldState) -> Command:
        spec = self.behaviors[behavior]
        if (helping := self.help.bind(behavior, spec, world)) is not None:
            return helping
        focus = world.focus
        at = {"player": focus.id, "player_name": focus.name} if focus is not None else {}
        if behavior in NEEDS_OPEN_QUESTION and self.phase != OPEN:
            raise NotApplicable("no question is open")
        question = self.question
        if behavior == "ask_question":
            if self.phase == OPEN:
                raise NotApplicable("a question is open: reveal its answer first")
            if self.asked == len(self.questions):
                raise NotApplicable("every question has been asked")
            return Command.from_spec(spec, values=self._asking(self.questions[self.asked]))
        if behavior == "give_hint":
            assert question is not None
            if self.hint_given or not question.hint:
                raise NotApplicable("the hint was given" if self.hint_given else "this question has no hint")
            return Command.from_spec(spec, values={"hint": question.hint}, **at)
        if behavior in ("repeat_question", "reveal_answer", "wait_for_answers"):
            assert question is not None
            return Command.from_spec(spec, values={**self._asking(question), "letter": question.correct,
                                                   "answer": question.correct_answer}, **at)
        if behavior == "praise_correct":
            if self.phase not in (REVEALED, LAST_REVEALED) or not self.right:
                raise NotApplicable("nobody got the last answer right")
            return Command.from_spec(spec, values={"names": names([self.player(u).name for u in self.right])})
        if behavior == "say_goodbye":
            if self.phase != LAST_REVEALED:
                raise NotApplicable("questions are left")
            return Command.from_spec(spec, values={"scores": self.scoreboard()})
        if behavior == "tell_joke":
            return Command.from_spec(spec, values={"joke": JOKES[self._jokes[0]]}, **at)
        return Command.from_spec(spec, **at)

    def _asking(self, question: Question) -> dict[str, Any]:
        a, b, c, d = question.answers
        return {"number": self.asked + (0 if self.phase == OPEN else 1), "total": len(self.questions),
                "category": category_title(question.category), "question": question.text, "a": a, "b": b, "c": c,
                "d": d, "question_id": question.id}

    def started(self, command: Command) -> None:
        if command.behavior == "reveal_answer":
            self.accepting = False  # a paddle changed after hearing the answer does not count
        elif command.behavior == "ask_question":
            question = self.questions[self.asked]
            self.events.emit(self.clock.now(), "question", number=self.asked + 1, total=len(self.questions),
                             id=question.id, category=question.category, text=question.text)

    def interrupted(self, command: Command) -> None:
        if command.behavior == "reveal_answer":
            self.accepting = True  # not heard: the question is still open

    def completed(self, command: Command) -> None:
        now = self.clock.now()
        name = command.behavior
        if name == "ask_question":
            self.asked += 1
            self.phase, self.asked_at, self.hint_given = OPEN, now, False
            self.answers, self.right, self.accepting = {}, [], True
        elif name == "give_hint":
            self.hint_given = True
        elif name == "reveal_answer":
            self._close(now)
        elif name == "tell_joke":
            self._jokes.append(self._jokes.pop(0))
        elif name == "say_goodbye":
            self.goodbye_said = True
            self.events.emit(now, "end", outcome="completed", asked=self.asked, message=self.outcome,
                             scores={self.player(u).name: s for u, s in self.scores.items()})

    def _close(self, now: float) -> None:
        question = self.question
        assert question is not None
        self.right = [u for u, letter in self.answers.items() if letter == question.correct]
        for user in self.right:
            self.scores[user] += 1
        self.phase = LAST_REVEALED if self.asked == len(self.questions) else REVEALED
        self.events.emit(now, "reveal", number=self.asked, letter=question.correct, answer=question.correct_answer,
                         right=[self.player(u).name for u in self.right], answered=len(self.answers))
