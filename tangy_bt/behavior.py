"""Robot behaviors as data: π_b = {speech, arm gesture, location} plus tablet content (Sect. 3.1.2).

A :class:`BehaviorSpec` is what a caregiver edits: the words, the gesture, where to go. An
activity binds a spec to the current world (which number, which player) and gets a
:class:`Command`, which the behavior executors carry out. Speech and tablet text are templates
so that an edited sentence still says the right number.
"""

from __future__ import annotations

import difflib
import re
import string
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from tangy_bt.errors import TangyError

#: Joint names of Tangy's arms (3-DOF shoulders, 1-DOF elbows, Sect. 4.2).
ARM_JOINTS: tuple[str, ...] = (
    "left_shoulder_pitch", "left_shoulder_roll", "left_shoulder_yaw", "left_elbow",
    "right_shoulder_pitch", "right_shoulder_roll", "right_shoulder_yaw", "right_elbow",
)


@dataclass(frozen=True)
class Gesture:
    """An arm gesture as key poses (degrees per joint); unnamed joints stay at rest (0)."""

    name: str
    keyframes: tuple[Mapping[str, float], ...]

    def __post_init__(self) -> None:
        # A misspelt joint would otherwise stay at rest without a word: the move silently shrinks.
        for pose in self.keyframes:
            for joint in pose:
                if joint not in ARM_JOINTS:
                    near = difflib.get_close_matches(joint, ARM_JOINTS, n=1)
                    hint = f" (did you mean {near[0]}?)" if near else f"; its joints are {', '.join(ARM_JOINTS)}"
                    raise TangyError(f"gesture {self.name!r} moves {joint!r}, which Tangy does not have{hint}")

    def poses(self) -> list[tuple[float, ...]]:
        """Rest, each key pose, rest: a gesture always starts and ends with the arms down."""
        rest = tuple(0.0 for _ in ARM_JOINTS)
        frames = [tuple(float(k.get(j, 0.0)) for j in ARM_JOINTS) for k in self.keyframes]
        return [rest, *frames, rest]


@dataclass(frozen=True)
class BehaviorSpec:
    """One behavior a caregiver can teach with or customise.

    ``location`` is ``"front"`` or ``"user"`` for behaviors that move the robot, else None.
    ``speech`` and ``tablet`` may use ``{number}``, ``{numbers}`` and ``{name}``.
    ``to_group`` behaviors address everyone even when the robot stands at one player's seat.
    ``sets_robot_state`` is False for a behavior that only repeats the robot's current step
    (asking to see a card again): the robot's state R keeps the behavior it had.
    ``wait`` makes the behavior last at least that many seconds, the robot watching the room;
    an ``interruptible`` behavior ends at the next tick after something the game watches
    changes (:meth:`tangy_bt.activity.Game.watch`). ``extras`` carries what executors of
    modalities beyond the four built-in ones should do, by modality name.
    """

    name: str
    label: str
    speech: str = ""
    gesture: Gesture | None = None
    tablet: str = ""
    location: str | None = None
    to_group: bool = False
    sets_robot_state: bool = True
    wait: float = 0.0
    interruptible: bool = False
    extras: Mapping[str, Any] = field(default_factory=dict)
    with_player: bool = False
    gesture_by: str | None = None
    gestures: Mapping[str, Gesture] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.gestures and not (self.gesture_by and self.gesture_by.isidentifier()):
            raise TangyError(f"behavior {self.name!r} has gestures per item but no gesture_by naming the value "
                             f"that picks one, e.g. gesture_by=\"exercise\"")

    @property
    def items(self) -> tuple[str, ...]:
        """The items that have a move of their own (the values of ``gesture_by``), in order."""
        return tuple(self.gestures)

    def gesture_for(self, values: Mapping[str, Any]) -> Gesture | None:
        """The move for what the game bound: the item's own, else the default ``gesture``."""
        if self.gesture_by is None:
            return self.gesture
        return self.gestures.get(str(values.get(self.gesture_by, "")), self.gesture)

    @property
    def names_a_player(self) -> bool:
        """Bound with a player every time: it goes to one, or its game requires one."""
        return not self.to_group and (self.with_player or self.location == "user")


def waiting(name: str, label: str, seconds: float, **more: Any) -> BehaviorSpec:
    """A behavior that says nothing and watches the room for at most ``seconds``, ended early
    by any change the game watches: how a facilitator waits for answers or a raised hand."""
    return BehaviorSpec(name, label, wait=seconds, interruptible=True, **more)


def placeholders(template: str) -> list[str]:
    """The ``{placeholders}`` a template uses, or one line naming what is not a plain one.

    Only plain names: a format spec (``{number:>99999999}``), a conversion (``{number!r}``) or
    an attribute or index (``{name.upper}``) would hand a caregiver's words to ``str.format``'s
    machinery at play time, where a spec can hang the game, exhaust memory or fail every game
    that follows.
    """
    try:
        parsed = list(string.Formatter().parse(template))
    except ValueError:
        raise TangyError("the speech has a '{' or '}' that is not part of a {placeholder}; write placeholders "
                         "like {name}, and {{ or }} for a brace itself") from None
    found = []
    for _, name, spec, conversion in parsed:
        if name is None:
            continue
        if not name.isidentifier():
            raise TangyError(f"{{{name}}} is not a placeholder: write a plain name in braces, like {{name}}, "
                             f"without '.', '[' or numbers")
        if conversion:
            raise TangyError(f"{{{name}!{conversion}...}} has a conversion after '!'; write plain {{{name}}}")
        if spec:
            raise TangyError(f"{{{name}:{spec}}} has a format after ':'; write plain {{{name}}}")
        found.append(name)
    return found


def render(template: str, values: Mapping[str, Any]) -> str:
    """Each placeholder replaced by its value (empty when there is none), by our own hand: a
    value is inserted as it is, and nothing in the template is ever interpreted."""
    placeholders(template)
    return "".join(literal + ("" if name is None else str(values.get(name, "")))
                   for literal, name, _, _ in string.Formatter().parse(template))


#: Where one sentence of a template ends and the next begins (the space kept: a tablet's lines).
SENTENCE_END = re.compile(r"(?<=[.!?])(\s+)")


def fill(template: str, values: Mapping[str, Any]) -> str:
    """Fill a caregiver's template, leaving out each sentence with a placeholder the situation has
    no value for: Tangy never says a sentence with a hole in it ("{name}, well done! Keep going!"
    with nobody in particular: "Keep going!")."""
    placeholders(template)
    parts = SENTENCE_END.split(template.strip())
    text = ""
    for sentence, space in zip(parts[::2], [*parts[1::2], ""]):
        if all(str(values.get(name, "")).strip() for name in placeholders(sentence)):
            text += render(sentence, values) + space
    return text.strip()


@dataclass(frozen=True)
class Command:
    """A behavior bound to the situation: what to say and show, where to go, to whom.

    ``destination`` is a place the environment knows: ``"front"``, or a player's id (the
    robot goes beside that player's seat).
    """

    behavior: str
    speech: str = ""
    gesture: Gesture | None = None
    tablet: str = ""
    destination: str | None = None
    player: str | None = None
    player_name: str | None = None
    details: Mapping[str, Any] = field(default_factory=dict)
    sets_robot_state: bool = True
    wait: float = 0.0
    interruptible: bool = False
    extras: Mapping[str, Any] = field(default_factory=dict)

    @classmethod
    def from_spec(
        cls,
        spec: BehaviorSpec,
        *,
        values: Mapping[str, Any] | None = None,
        destination: str | None = None,
        player: str | None = None,
        player_name: str | None = None,
    ) -> Command:
        """The command ``Game.bind`` returns: ``spec`` filled for this moment of the game.

        ``values`` fill the speech's and tablet's placeholders (``{number}``) and pick a per-item
        gesture (``gesture_by``); they are also kept as ``details``, where the game reads them
        back when the behavior completes (``command.details["number"]``). ``{name}`` is filled
        from ``player_name``, the player the behavior is for (``player``, an id); a behavior
        ``to_group`` is for nobody. ``destination`` is where the robot goes (``"front"`` or a
        player's id) for a behavior with a location.
        """
        values = dict(values or {})
        if spec.to_group:
            player = player_name = None
        values.setdefault("name", player_name or "")
        return cls(
            behavior=spec.name,
            speech=fill(spec.speech, values),
            gesture=spec.gesture_for(values),
            tablet=fill(spec.tablet, values),
            destination=destination,
            player=player,
            player_name=player_name,
            details=values,
            sets_robot_state=spec.sets_robot_state,
            wait=spec.wait,
            interruptible=spec.interruptible,
            extras=spec.extras,
        )


def join_labels(labels: Sequence[str]) -> str:
    """Labels as one spoken list, or ``none``: an empty list said aloud must still be a word."""
    return ", ".join(labels) if labels else "none"
