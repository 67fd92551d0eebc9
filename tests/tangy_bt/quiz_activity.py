"""A buzzer quiz: a test activity written only against the core's public API, as a third party
would. It brings its own percept (``buzzer``), its own executor modality (``buzzer_light``),
its own events (``buzz``, and a ``mystery`` event it does not format), an option (``rounds``),
an interruptible wait, simulated players and a staged scenario. It is loaded as an installed
plugin by ``test_activity.py``; nothing in the core names it.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from tangy_bt.activity import Activity, Game, NotApplicable, Option, Player
from tangy_bt.behavior import BehaviorSpec, Command, waiting
from tangy_bt.events import Event, EventLog
from tangy_bt.hookspecs import hookimpl
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.runtime.clock import Clock
from tangy_bt.sim.players import Scenario, SimulatedGroup
from tangy_bt.world import Feature, PlayerState, RobotState, Schema, WorldState

BEHAVIORS = (
    BehaviorSpec("ask", "Ask a question", "Question {round}: who knows?", extras={"buzzer_light": "on"}),
    waiting("wait", "Wait for someone to buzz", 30.0),
    BehaviorSpec("praise", "Praise whoever buzzed", "Well done, {name}!", extras={"buzzer_light": "off"}),
    BehaviorSpec("goodbye", "Say goodbye", "That's all, thank you!"),
)
SCHEMA = Schema("quiz", 1, (
    Feature("asked", ("yes", "no")),
    Feature("buzzed", ("yes", "no")),
    Feature("rounds_left", ("some", "none")),
), tuple(b.name for b in BEHAVIORS))


class QuizGame(Game):
    def __init__(self, players: Sequence[Player], events: EventLog, clock: Clock, rounds: int) -> None:
        self.players, self.events, self.clock, self.rounds = list(players), events, clock, rounds
        self.asked = 0
        self.open = False
        self.done = False
        self._seen: set[str] = set()

    finished = property(lambda self: self.done)
    succeeded = property(lambda self: self.done and self.asked == self.rounds)
    outcome = property(lambda self: f"{self.asked} of {self.rounds} questions asked")

    def world_state(self, t: float, robot: RobotState, percepts: Mapping[str, Any]) -> WorldState:
        buzzed = percepts["buzzer"]
        users = tuple(PlayerState(p.id, p.name, "buzzed" if p.id in buzzed else None, None, p.position)
                      for p in self.players)
        return WorldState(t, robot, users, {"open": self.open, "left": self.rounds - self.asked})

    def observe(self, world: WorldState) -> None:
        for user in world.players:
            if user.activity_state == "buzzed" and user.id not in self._seen:
                self._seen.add(user.id)
                self.events.emit(world.t, "buzz", name=user.name)
                self.events.emit(world.t, "mystery", detail=42)

    def watch(self, world: WorldState) -> Any:
        return frozenset(u.id for u in world.players if u.activity_state == "buzzed")

    def bind(self, behavior: str, world: WorldState) -> Command:
        spec = next(b for b in BEHAVIORS if b.name == behavior)
        assert not os.environ.get("QUIZ_HAS_A_BUG"), "a bug in bind"  # for the test that a bug is named
        first = next((u for u in world.players if u.activity_state == "buzzed"), None)
        if behavior == "praise":
            if first is None:
                raise NotApplicable("nobody buzzed")
            return Command.from_spec(spec, player=first.id, player_name=first.name)
        if behavior == "goodbye" and self.asked < self.rounds:
            raise NotApplicable("questions are left")
        return Command.from_spec(spec, values={"round": self.asked + 1})

    def completed(self, command: Command) -> None:
        if command.behavior == "ask":
            self.asked += 1
            self.open = True
        elif command.behavior == "praise":
            self.open = False
            self._seen.clear()
        elif command.behavior == "goodbye":
            self.done = True


class QuizPlayers(SimulatedGroup):
    scenarios = {"buzz": Scenario("the player presses the buzzer")}

    def __init__(self, players: int, rng: np.random.Generator, staged: bool) -> None:
        self.count, self.rng, self.staged = players, rng, staged
        self.buzzed: dict[str, float] = {}

    def take_seats(self, room: Any) -> Sequence[Player]:
        self.room = room
        self.players = [Player(f"q{i + 1}", f"Quizzer {i + 1}", i + 1, room.seats[i]) for i in range(self.count)]
        return self.players

    def robot_completed(self, command: Command) -> None:
        if command.behavior == "ask" and not self.staged:
            who = self.players[int(self.rng.integers(len(self.players)))]
            self.room.clock.call_later(float(self.rng.uniform(3, 20)), lambda: self.press(who.id))
        elif command.behavior == "praise":
            self.buzzed.clear()

    def press(self, user: str) -> None:
        self.buzzed.setdefault(user, self.room.clock.now())

    def stage(self, scenario: str, user: str | None = None) -> None:
        assert user is not None  # checked by the teaching session
        self.press(user)


class QuizActivity(Activity):
    name = "quiz"
    title = "Buzzer quiz"
    schema = SCHEMA
    percepts = ("buzzer",)
    modalities = ("buzzer_light",)
    options = (Option("rounds", "how many questions", default=3, kind="int", minimum=1, maximum=10),)

    def behaviors(self) -> Sequence[BehaviorSpec]:
        return BEHAVIORS

    def features(self, world: WorldState) -> dict[str, str]:
        if os.environ.get("QUIZ_BREAKS_ITS_SCHEMA"):  # for the test that a faulty plugin is named
            return {"asked": "maybe", "buzzed": "no", "rounds_left": "some"}
        buzzed = any(u.activity_state == "buzzed" for u in world.players)
        return {"asked": "yes" if world.activity["open"] else "no", "buzzed": "yes" if buzzed else "no",
                "rounds_left": "some" if world.activity["left"] > 0 else "none"}

    def safe_behavior(self, state: Mapping[str, str]) -> str:
        return "wait"

    def default_demonstrations(self) -> Demonstrations:
        def state(asked: str, buzzed: str, left: str) -> dict[str, str]:
            return {"asked": asked, "buzzed": buzzed, "rounds_left": left}
        return Demonstrations.from_pairs(SCHEMA, [
            (state("no", "no", "some"), "ask", 3), (state("yes", "no", "some"), "wait", 3),
            (state("yes", "no", "none"), "wait", 3), (state("yes", "yes", "some"), "praise", 3),
            (state("yes", "yes", "none"), "praise", 3), (state("no", "no", "none"), "goodbye", 3),
        ])

    def new_game(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 options: Mapping[str, Any], behaviors: Mapping[str, BehaviorSpec],
                 facility: Any = None) -> QuizGame:
        return QuizGame(players, events, clock, options["rounds"])

    def simulated_group(self, *, players: int, rng: np.random.Generator, staged: bool) -> QuizPlayers:
        return QuizPlayers(players, rng, staged)

    def format_event(self, event: Event) -> str | None:
        return f"{event['name']} buzzes in" if event["type"] == "buzz" else None


class Buzzer:
    """The ``buzzer`` percept: who has pressed, since when (here, the simulated players)."""

    def __init__(self, robot: Any) -> None:
        self.room = robot.env

    def read(self) -> dict[str, float]:
        return dict(self.room.group.buzzed)


class BuzzerLight:
    """The ``buzzer_light`` modality: what every command asked the lights to do."""

    shown: list[str] = []

    def __init__(self, robot: Any) -> None:
        pass

    def start(self, command: Command) -> None:
        if "buzzer_light" in command.extras:
            BuzzerLight.shown.append(command.extras["buzzer_light"])

    def busy(self) -> bool:
        return False

    def cancel(self) -> None:
        pass


@hookimpl
def tangy_register_activities(register: Any) -> None:
    register(QuizActivity())


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="buzzer", name="sim", factory=Buzzer)


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="buzzer_light", name="sim", factory=BuzzerLight)
