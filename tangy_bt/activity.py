"""What an activity plugin provides: schema, engine, default behaviors and demonstrations,
and simulated participants (DESIGN.md "Core concepts").

The core knows nothing about Bingo. It builds W from percepts, asks the activity for the
features the policy sees, and asks the game to bind and account for each behavior.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from tangy_bt.behavior import BehaviorSpec, Command
from tangy_bt.errors import TangyError
from tangy_bt.events import EventLog
from tangy_bt.world import Position, Schema, WorldState

if TYPE_CHECKING:
    from tangy_bt.demonstrations import Demonstrations
    from tangy_bt.sim.room import SimRoom


@dataclass(frozen=True)
class Option:
    """A choice a facilitator makes when launching the activity (e.g. the winning pattern)."""

    name: str
    choices: tuple[str, ...]
    default: str
    help: str

    def check(self, value: str) -> str:
        if value not in self.choices:
            raise TangyError(f"unknown {self.name} {value!r}; choose one of: {', '.join(self.choices)}")
        return value


class NotApplicable(Exception):
    """A behavior that cannot be carried out in this situation (celebrating a card that has not
    won, going to a player when nobody asked). The selector then draws again among the rest."""


class Participant(abc.ABC):
    """A simulated person at a seat. The room asks it what the robot's sensors would see."""

    id: str
    name: str
    seat: int
    position: Position

    @abc.abstractmethod
    def visible_state(self) -> tuple[str, Mapping[str, Any]] | None:
        """The activity state the robot sees when it stands at this seat (None: occluded)."""


class Game(abc.ABC):
    """One run of an activity with a group of participants."""

    participants: Sequence[Participant]

    @property
    @abc.abstractmethod
    def finished(self) -> bool:
        """The activity is over (e.g. goodbye said)."""

    @property
    @abc.abstractmethod
    def succeeded(self) -> bool:
        """The activity reached its goal (e.g. a win celebrated, then goodbye)."""

    @property
    @abc.abstractmethod
    def outcome(self) -> str:
        """One sentence for the facilitator saying how the game went."""

    @abc.abstractmethod
    def activity_state(self) -> Mapping[str, Any]:
        """A: the activity's own state (numbers called, pattern, ...)."""

    @abc.abstractmethod
    def observe(self, world: WorldState) -> None:
        """Called every tick with the perceived world; emits events for what changed."""

    @abc.abstractmethod
    def bind(self, behavior: str, world: WorldState) -> Command:
        """Fill a behavior in for the current situation (which number, which player).

        Raises :class:`NotApplicable` when the behavior's preconditions do not hold: these are
        facts about the behavior (it needs a winning card to celebrate), never a choice between
        behaviors, which is the policy's alone.
        """

    @abc.abstractmethod
    def started(self, command: Command) -> None:
        """The robot began ``command``."""

    @abc.abstractmethod
    def completed(self, command: Command) -> None:
        """The robot finished ``command``; apply its effect on the game and the people."""

    def interrupted(self, command: Command) -> None:
        """The robot was stopped during ``command`` (emergency stop, pause)."""

    #: Scenarios a teacher can stage, by name, with what each does.
    scenarios: Mapping[str, str] = {}

    def stage(self, scenario: str, user: str | None = None) -> None:
        """Set up a teaching scenario (a player presses help, hides the card, ...)."""
        raise TangyError(f"this activity has no scenario {scenario!r} to stage")


class Activity(abc.ABC):
    """A group activity the robot can be taught and can facilitate."""

    name: str
    title: str
    schema: Schema
    #: The percepts the activity's world state needs, each provided by a sensor driver.
    percepts: tuple[str, ...] = ("robot_location", "help_requests", "user_view", "console")
    options: tuple[Option, ...] = ()
    min_players: int = 1
    max_players: int = 12

    @abc.abstractmethod
    def behaviors(self) -> Sequence[BehaviorSpec]:
        """The default behaviors (Table 1 for Bingo), one per schema behavior."""

    @abc.abstractmethod
    def features(self, world: WorldState) -> dict[str, str]:
        """Encode W as the schema's feature values: what the policy decides on."""

    @abc.abstractmethod
    def safe_behavior(self, state: Mapping[str, str]) -> str:
        """What to do in a state the teachers did not demonstrate enough (see tangy_bt.unsure)."""

    @abc.abstractmethod
    def default_demonstrations(self) -> Demonstrations:
        """The demonstrations a fresh install learns from."""

    @abc.abstractmethod
    def new_game(
        self, *, room: SimRoom, players: int, rng: np.random.Generator, events: EventLog,
        options: Mapping[str, str], staged: bool = False, behaviors: Mapping[str, BehaviorSpec] | None = None,
    ) -> Game:
        """Seat simulated participants in ``room`` and start a game.

        ``staged`` participants do nothing on their own: a teacher sets up each scenario with
        :meth:`Game.stage`, as the caregivers did in the paper's teaching sessions. ``behaviors``
        (a facility's customised ones) replace :meth:`behaviors`.
        """

    def scripted_teacher(self) -> Path | None:
        """A teacher model file the activity ships for ``tangy teach --auto`` (None: none)."""
        return None

    def option(self, name: str) -> Option:
        for option in self.options:
            if option.name == name:
                return option
        raise TangyError(f"{self.name} has no option {name!r}")

    def resolve_options(self, given: Mapping[str, str | None]) -> dict[str, str]:
        chosen = {o.name: o.default for o in self.options}
        for name, value in given.items():
            if value is not None:
                chosen[name] = self.option(name).check(value)
        return chosen

    def check_players(self, players: int) -> int:
        if not self.min_players <= players <= self.max_players:
            raise TangyError(
                f"{self.title} needs {self.min_players} to {self.max_players} players, not {players}"
            )
        return players
