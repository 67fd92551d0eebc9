"""The world model W = {R, U, A} (paper Sect. 3.1.2) and the schema that turns it into features.

The learner never sees W itself: each activity declares a :class:`Schema` of named categorical
features and a function from W to one value per feature. Keeping the schema explicit is what lets
demonstrations, policies and coverage reports be checked against each other and rejected with a
message that names the offending feature and the values it allows.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from tangy_bt.errors import SchemaError

if TYPE_CHECKING:
    import numpy as np

Position = tuple[float, float]


@dataclass(frozen=True)
class Feature:
    """One categorical world-state feature and the values it may take."""

    name: str
    values: tuple[str, ...]
    description: str = ""
    #: The values are "none" and the schema's behaviors (R's b): a behavior a facility creates
    #: becomes one more value (:meth:`Schema.with_behaviors`).
    lists_behaviors: bool = False
    #: A short plain phrase per value for caregivers' screens ("the card can't be seen"), so a
    #: situation reads as words, not as programmers' names. Presentation only: two features that
    #: differ only in labels are the same feature, and policy files do not store them.
    labels: Mapping[str, str] = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        unknown = sorted(set(self.labels) - set(self.values))
        if unknown:
            raise ValueError(f"feature '{self.name}' labels value(s) it does not have: {', '.join(unknown)}")

    def label(self, value: str) -> str:
        """The value's phrase; without one, the feature and its value ("round: open"): a bare
        value ("open") would not say what is open."""
        return self.labels.get(value, f"{self.name.replace('_', ' ')}: {value.replace('_', ' ')}")

    def check(self, value: object) -> str:
        if value not in self.values:
            raise SchemaError(
                f"feature '{self.name}' has no value {value!r}; allowed: {', '.join(self.values)}"
            )
        return str(value)


@dataclass(frozen=True)
class Schema:
    """An activity's world-state features and behavior names, versioned with the activity."""

    activity: str
    version: int
    features: tuple[Feature, ...]
    behaviors: tuple[str, ...]

    def __post_init__(self) -> None:
        names = [f.name for f in self.features]
        if len(set(names)) != len(names):
            raise ValueError(f"schema for {self.activity} repeats a feature name: {names}")

    @property
    def feature_names(self) -> tuple[str, ...]:
        return tuple(f.name for f in self.features)

    def feature(self, name: str) -> Feature:
        for feature in self.features:
            if feature.name == name:
                return feature
        raise SchemaError(
            f"unknown feature '{name}' for {self.activity}; features are: "
            f"{', '.join(self.feature_names)}"
        )

    def check_behavior(self, behavior: object) -> str:
        if behavior not in self.behaviors:
            raise SchemaError(
                f"unknown behavior {behavior!r} for {self.activity}; behaviors are: "
                f"{', '.join(self.behaviors)}"
            )
        return str(behavior)

    def validate(self, state: Mapping[str, object]) -> dict[str, str]:
        """Return the state in schema order, or raise naming the first feature that is wrong."""
        for name, value in state.items():
            self.feature(name).check(value)
        missing = [name for name in self.feature_names if name not in state]
        if missing:
            raise SchemaError(f"world state for {self.activity} lacks feature(s): {', '.join(missing)}")
        return {f.name: f.check(state[f.name]) for f in self.features}

    def sentence(self, state: Mapping[str, str]) -> str:
        """A state in the activity's words, features in schema order: "After calling a number ·
        at the front · nobody is asking for help · the card can't be seen"."""
        said = " · ".join(f.label(state[f.name]) for f in self.features if f.name in state)
        return said[:1].upper() + said[1:]

    def key(self, state: Mapping[str, object]) -> tuple[str, ...]:
        """A hashable form of a valid state, in schema order."""
        valid = self.validate(state)
        return tuple(valid[name] for name in self.feature_names)

    @property
    def onehot_names(self) -> tuple[str, ...]:
        return tuple(f"{f.name}={v}" for f in self.features for v in f.values)

    def encode(self, states: Sequence[Mapping[str, object]]) -> np.ndarray:
        """One-hot encode states: categorical values carry no order, so none is implied."""
        import numpy as np

        widths = [len(f.values) for f in self.features]
        out = np.zeros((len(states), sum(widths)), dtype=np.float64)
        offsets = np.cumsum([0, *widths[:-1]]).tolist()
        for row, state in enumerate(states):
            valid = self.validate(state)
            for feature, offset in zip(self.features, offsets):
                out[row, offset + feature.values.index(valid[feature.name])] = 1.0
        return out

    def all_states(self) -> Iterator[dict[str, str]]:
        """Every combination of feature values (reachable or not)."""
        for values in itertools.product(*(f.values for f in self.features)):
            yield dict(zip(self.feature_names, values))

    def with_behaviors(self, added: Sequence[str], labels: Mapping[str, str] | None = None) -> Schema:
        """This schema with a facility's own behaviors added: to the behavior names, and to every
        feature that lists the behaviors (the robot's current behavior), with ``labels`` as those
        values' phrases there."""
        if not added:
            return self
        clash = sorted(set(added) & set(self.behaviors))
        if clash:
            raise SchemaError(f"{self.activity} already has a behavior named {clash[0]!r}")
        features = tuple(dataclasses.replace(f, values=(*f.values, *added), labels={**f.labels, **(labels or {})})
                         if f.lists_behaviors else f for f in self.features)
        return Schema(self.activity, self.version, features, (*self.behaviors, *added))

    def narrower(self, stored: Mapping[str, Any]) -> Schema | None:
        """The schema a policy or store recorded (``to_dict`` form), if it is this one or this one
        less some behaviors; None when it has other features or versions. Raises naming a
        behavior it has that this schema no longer has (a facility deleted it)."""
        if stored.get("activity") != self.activity or stored.get("version") != self.version:
            return None
        try:
            features = tuple(_stored_feature(f, self.feature(str(f["name"]))) for f in stored["features"])
            behaviors = tuple(str(b) for b in stored["behaviors"])
        except (KeyError, TypeError, SchemaError):
            return None
        gone = [b for b in behaviors if b not in self.behaviors]
        if gone:
            raise SchemaError(f"it names the behavior {gone[0]!r}, which this facility deleted")
        if tuple(f.name for f in features) != self.feature_names:
            return None
        for old, new in zip(features, self.features):
            if not set(old.values) <= set(new.values) or (set(new.values) - set(old.values)
                                                           and not new.lists_behaviors):
                return None
        return Schema(self.activity, self.version, features, behaviors)

    def to_dict(self) -> dict[str, Any]:
        return {
            "activity": self.activity,
            "version": self.version,
            "features": [
                {"name": f.name, "values": list(f.values), "description": f.description}
                for f in self.features
            ],
            "behaviors": list(self.behaviors),
        }


def _stored_feature(stored: Mapping[str, Any], current: Feature) -> Feature:
    """A feature as a policy or store recorded it, with the current feature's kind and phrases
    (files keep no phrases) for the values it has."""
    values = tuple(str(v) for v in stored["values"])
    return Feature(str(stored["name"]), values, str(stored.get("description", "")), current.lists_behaviors,
                   {v: p for v, p in current.labels.items() if v in values})


def robot_features(behaviors: Sequence[str], after: Mapping[str, str] | None = None) -> tuple[Feature, Feature]:
    """R = {b, l_r} as two features an activity's schema can start with: the behavior the robot
    is carrying out (or last carried out) and whether it is at the front or at a player's seat.
    ``after`` phrases the situation after each behavior ("after calling a number"); ``none``, before
    the first behavior, is phrased already (give it in ``after`` to change it)."""
    return (Feature("robot_behavior", ("none", *behaviors), "the behavior the robot is executing or last executed",
                    lists_behaviors=True, labels={"none": "before Tangy has done anything", **(after or {})}),
            Feature("robot_location", ("front", "at_user"),
                    "at the front of the room, or at the seat of the player it is helping",
                    labels={"front": "at the front", "at_user": "at a resident's seat"}))


@dataclass(frozen=True)
class RobotState:
    """R = {b, l_r}: the behavior the robot is executing (or last executed) and where it is.

    ``behavior`` is None before the first behavior (the ``robot_behavior`` feature then reads
    ``"none"``). ``player`` is the player whose seat the robot stands at, ``place`` a named place
    it is at (``"front"``); both None while it is between places.
    """

    behavior: str | None
    position: Position
    player: str | None = None
    place: str | None = None


@dataclass
class Console:
    """The facilitator's controls (emergency stop, pause); the ``console`` percept is a copy."""

    estop: bool = False
    paused: bool = False


@dataclass(frozen=True)
class PlayerState:
    """u = {ID, s_ua, s_h, l_u}, plus activity details a behavior may need (e.g. which numbers)."""

    id: str
    name: str
    activity_state: str | None
    help_since: float | None
    position: Position
    details: Mapping[str, Any] = field(default_factory=dict)

    @property
    def help_requested(self) -> bool:
        return self.help_since is not None


@dataclass(frozen=True)
class WorldState:
    """W = {R, U, A}, as the robot perceives it at one tick."""

    t: float
    robot: RobotState
    players: tuple[PlayerState, ...]
    activity: Mapping[str, Any] = field(default_factory=dict)
    #: Whom a teacher chose to go to: first in the help queue while they wait (teaching only).
    chosen: str | None = None

    def player(self, player_id: str) -> PlayerState:
        for player in self.players:
            if player.id == player_id:
                return player
        raise KeyError(player_id)

    @property
    def focus(self) -> PlayerState | None:
        """The player whose seat the robot stands at, if any."""
        return self.player(self.robot.player) if self.robot.player else None

    @property
    def help_queue(self) -> tuple[str, ...]:
        """Users requesting help, the longest-waiting first (the teacher's choice before them)."""
        waiting = [u for u in self.players if u.help_since is not None]
        return tuple(u.id for u in sorted(waiting, key=lambda u: (u.id != self.chosen, u.help_since, u.id)))
