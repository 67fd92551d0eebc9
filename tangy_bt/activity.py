"""What an activity plugin provides, and all the core asks of it (``docs/architecture.md``).

The core knows no activity. An activity declares its schema, percepts, options and behaviors;
each tick the core hands the game the latest percepts and the robot's state and gets back W;
the activity encodes W as the schema's features for the policy, binds each chosen behavior to
the situation, and hears when the behavior started, completed or was interrupted. Nothing here
is about simulation: simulated players live in :mod:`tangy_bt.sim`, so a deployment on a
real robot needs only this module.
"""

from __future__ import annotations

import abc
import math
from collections.abc import Hashable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tangy_bt.behavior import BehaviorSpec, Command
from tangy_bt.errors import TangyError
from tangy_bt.events import Event, EventLog
from tangy_bt.world import Position, RobotState, Schema, WorldState

if TYPE_CHECKING:
    import numpy as np

    from tangy_bt.learning.demonstrations import Demonstrations
    from tangy_bt.runtime.clock import Clock
    from tangy_bt.sim.players import SimulatedGroup

#: Percepts every game gets, whatever the activity: where the robot is, and the facilitator's
#: console (emergency stop, pause). An activity lists the others it needs in ``percepts``.
CORE_PERCEPTS: tuple[str, ...] = ("robot_location", "console")

_TYPES: dict[str, type] = {"text": str, "int": int, "float": float}


@dataclass(frozen=True)
class Option:
    """A choice a facilitator makes when launching the activity (e.g. Bingo's winning pattern).

    ``kind`` is ``text``, ``int`` or ``float``; ``choices`` (text) or ``minimum``/``maximum``
    (numbers) bound the allowed values. A list option (``many=True``) takes values separated
    by commas, each checked. ``words`` say what it is in a few words ("number of questions"):
    the app's label and every message about a bad value use them, so nobody reads the code's
    name ("option questions"); without them, the name's words.
    """

    name: str
    help: str
    default: Any
    kind: str = "text"
    choices: tuple[str, ...] = ()
    minimum: float | None = None
    maximum: float | None = None
    many: bool = False
    words: str = ""

    @property
    def what(self) -> str:
        return self.words or self.name.replace("_", " ")

    def __post_init__(self) -> None:
        if self.kind not in _TYPES:
            raise ValueError(f"option {self.name}: kind must be one of {', '.join(_TYPES)}")

    def allowed(self) -> str:
        if self.choices:
            return ", ".join(self.choices)
        if self.kind == "text":
            return "any text"
        low = "" if self.minimum is None else f"{self.minimum:g}"
        high = "" if self.maximum is None else f"{self.maximum:g}"
        return f"a {'whole ' if self.kind == 'int' else ''}number" + (f" from {low} to {high}" if low and high else "")

    def _one(self, text: str) -> Any:
        try:
            value = _TYPES[self.kind](text)
        except ValueError:
            raise TangyError(f"{self.what} must be {self.allowed()}, not {text!r}") from None
        if self.choices and value not in self.choices:
            raise TangyError(f"unknown {self.name} {text!r}; choose one of: {self.allowed()}")
        if (self.kind == "float" and not math.isfinite(value)) or (self.minimum is not None and value < self.minimum) \
                or (self.maximum is not None and value > self.maximum):
            raise TangyError(f"{self.what} must be {self.allowed()}, not {text}")
        return value

    def parse(self, value: Any) -> Any:
        """The value from the command line (text) or from Python; raises naming the option."""
        if self.many:
            items = [v.strip() for v in value.split(",")] if isinstance(value, str) else list(value)
            if not items or not all(str(v) for v in items):
                raise TangyError(f"{self.what}: give one or more of {self.allowed()}, separated by commas")
            return tuple(self._one(str(v)) for v in items)
        return self._one(str(value))

    def describe(self) -> dict[str, Any]:
        return {"name": self.name, "words": self.what, "kind": self.kind, "default": self.default,
                "choices": list(self.choices), "minimum": self.minimum, "maximum": self.maximum, "many": self.many,
                "help": self.help}


class NotApplicable(Exception):
    """A behavior that cannot be carried out in this situation (celebrating a card that has not
    won, going to a player when nobody asked). The selector then draws again among the rest."""


@dataclass(frozen=True)
class Player:
    """Someone taking part: who, at which seat, where that seat is in the room."""

    id: str
    name: str
    seat: int
    position: Position


class Game(abc.ABC):
    """One run of an activity with a group of players: the activity's state and its rules."""

    players: Sequence[Player]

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
    def world_state(self, t: float, robot: RobotState, percepts: Mapping[str, Any]) -> WorldState:
        """Identification of world-state parameters (paper Sect. 3.2.1): this tick's percepts
        (every name in :data:`CORE_PERCEPTS` and ``Activity.percepts``) and the robot's state
        become W = {R, U, A}."""

    def observe(self, world: WorldState) -> None:
        """Called every tick with the new W; emit events for what changed (a hand went up)."""

    def watch(self, world: WorldState) -> Hashable:
        """What in the room should cut short an interruptible behavior when it changes (an
        answer buzzer, a raised hand). The default, None, never interrupts."""
        return None

    @abc.abstractmethod
    def bind(self, behavior: str, world: WorldState) -> Command:
        """Fill a behavior in for the current situation (which number, which player).

        Raises :class:`NotApplicable` when the behavior's preconditions do not hold: these are
        facts about the behavior (it needs a winning card to celebrate), never a choice between
        behaviors, which is the policy's alone.

        A bind changes nothing in the game (draw the ball in :meth:`started`, not here): a
        supervised game binds a behavior to check it can be done before the caregiver sees it,
        and she may skip it.
        """

    def started(self, command: Command) -> None:
        """The robot began ``command``."""

    def completed(self, command: Command) -> None:
        """The robot finished ``command``; apply its effect on the game."""

    def interrupted(self, command: Command) -> None:
        """The robot was stopped during ``command`` (emergency stop, pause, a change it watches)."""


class Activity(abc.ABC):
    """A group activity the robot can be taught and can facilitate."""

    name: str
    title: str
    schema: Schema
    #: The percepts this activity's world state needs beyond :data:`CORE_PERCEPTS`, each filled
    #: by a sensor driver registered for that name (``tangy_register_sensors``).
    percepts: tuple[str, ...] = ()
    #: Executor modalities beyond speech, gesture, tablet and navigation that the behaviors use
    #: (``Command.extras`` carries what each should do); a driver must be installed for each.
    modalities: tuple[str, ...] = ()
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
        """What to do in a state the teachers did not demonstrate enough (see support_guard)."""

    @abc.abstractmethod
    def default_demonstrations(self) -> Demonstrations:
        """The demonstrations a fresh install learns from."""

    @abc.abstractmethod
    def new_game(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 options: Mapping[str, Any], behaviors: Mapping[str, BehaviorSpec],
                 facility: Path | None = None) -> Game:
        """Start a game with these players; ``options`` are resolved (every declared option has
        a checked value) and ``behaviors`` are the facility's (customised) behavior specs.
        ``facility`` is the facility's folder, for content it added to the activity (Trivia's
        imported questions); None means the activity's own content only."""

    def option_choices(self, name: str, facility: Path | None = None) -> Mapping[str, str] | None:
        """The values option ``name`` can take in this facility, each in the words a caregiver
        chooses by, when they depend on the facility's content (Trivia's categories, from its
        question bank); None: the option's own ``choices``, or a value typed in."""
        return None

    def simulated_group(self, *, players: int, rng: np.random.Generator, staged: bool) -> SimulatedGroup | None:
        """Simulated players for the simulated room (None: the activity cannot be simulated).

        ``staged`` participants do nothing on their own: a teacher sets up each scenario, as
        the caregivers did in the paper's teaching sessions.
        """
        return None

    def format_event(self, event: Event) -> str | None:
        """The transcript line for one of this activity's own events (None: shown generically)."""
        return None

    def scripted_teacher(self) -> Path | None:
        """A teacher model file the activity ships for ``tangy teach --auto`` (None: none)."""
        return None

    def option(self, name: str) -> Option:
        for option in self.options:
            if option.name == name:
                return option
        known = ", ".join(o.name for o in self.options) or "none"
        raise TangyError(f"{self.title} has no option {name!r}; its options: {known}")

    def resolve_options(self, given: Mapping[str, Any]) -> dict[str, Any]:
        """Every declared option with a checked value: the given ones parsed, the rest defaults."""
        chosen = {o.name: o.default for o in self.options}
        for name, value in given.items():
            if value is not None:
                chosen[name] = self.option(name).parse(value)
        return chosen

    def check_players(self, players: int) -> int:
        if not self.min_players <= players <= self.max_players:
            raise TangyError(
                f"{self.title} needs {self.min_players} to {self.max_players} players, not {players}"
            )
        return players
