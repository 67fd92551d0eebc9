"""An activity with the behaviors a facility created in its behavior set.

A created behavior ("sing a song") is one more behavior of the schema for that facility: it
gets a teach button, it can be demonstrated and learned, and the policy can choose it. The
activity's own game knows nothing of it, so the runtime binds created behaviors itself with
:func:`bind_created` — say the words, do the gesture, go where the caregiver said — and hands
every other behavior to the activity's game (the tree's
:class:`~tangy_bt.nodes.execute_behavior.ExecuteBehavior` leaves). A created behavior changes
nothing in the game, only the robot's state R (its last behavior), so teachers can teach what
comes after it.
"""

from __future__ import annotations

import copy
import functools
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tangy_bt.activity import Activity, Game, NotApplicable, Player
from tangy_bt.behavior import BehaviorSpec, Command
from tangy_bt.events import EventLog
from tangy_bt.help_requests import visit_next_asking_for_help
from tangy_bt.world import WorldState

if TYPE_CHECKING:
    import numpy as np

    from tangy_bt.learning.demonstrations import Demonstrations
    from tangy_bt.runtime.clock import Clock


def bind_created(spec: BehaviorSpec, world: WorldState) -> Command:
    """``front``: to the front (if not there), speaking to everyone; ``user``: to the player the
    robot is with, else the one waiting longest for help; none: here, to whoever it is with."""
    focus = world.focus
    if spec.location == "front":
        return Command.from_spec(spec, destination=None if world.robot.place == "front" else "front")
    if spec.location == "user" and focus is None:
        if not world.help_queue:
            raise NotApplicable("nobody to go to: the robot is at the front and nobody asks for help")
        return visit_next_asking_for_help(spec, world)
    return Command.from_spec(spec, player=focus.id if focus else None, player_name=focus.name if focus else None)


class _WithCreated(Activity):
    """Mixed in before the plugin's own activity class: only what created behaviors change."""

    base: Activity
    created: dict[str, BehaviorSpec]

    def behaviors(self) -> Sequence[BehaviorSpec]:
        return (*super().behaviors(), *self.created.values())

    def default_demonstrations(self) -> Demonstrations:
        from tangy_bt.learning.demonstrations import Demonstrations

        return Demonstrations.from_pairs(self.schema, super().default_demonstrations().canonical())

    def new_game(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 options: Mapping[str, Any], behaviors: Mapping[str, BehaviorSpec],
                 facility: Path | None = None) -> Game:
        """The activity's own game, given its own behaviors: the runtime binds the created ones
        (:func:`created_binders`)."""
        own = {name: spec for name, spec in behaviors.items() if name not in self.created}
        return super().new_game(players=players, rng=rng, events=events, clock=clock, options=options,
                                behaviors=own, facility=facility)


@functools.cache
def _facility_class(plugin_class: type[Activity]) -> type[Activity]:
    return type(f"{plugin_class.__name__}WithCreated", (_WithCreated, plugin_class), {"__module__": __name__})


def with_created(activity: Activity, created: Mapping[str, BehaviorSpec]) -> Activity:
    """The plugin's activity with ``created`` in its behavior set, ``activity`` itself when the
    facility created nothing (so nothing changes for it).

    It is a copy of the plugin's own object whose class is the plugin's class with
    :class:`_WithCreated` before it: every method the plugin has, or the activity API gains
    later, is the plugin's own by inheritance, so none can be left behind by a hand-written
    delegator; only the behavior set, the default demonstrations' schema and the behaviors
    handed to the game differ.
    """
    base = plugin_activity(activity)
    if not created:
        return base
    facility = copy.copy(base)
    facility.__class__ = _facility_class(type(base))
    facility.base = base  # type: ignore[attr-defined]
    facility.created = dict(created)  # type: ignore[attr-defined]
    facility.schema = base.schema.with_behaviors(tuple(created),
                                                 {n: f"after “{s.label}”" for n, s in created.items()})
    return facility


def plugin_activity(activity: Activity) -> Activity:
    """The plugin's own activity behind a facility's."""
    return activity.base if isinstance(activity, _WithCreated) else activity


def created_binders(activity: Activity, behaviors: Mapping[str, BehaviorSpec]
                    ) -> dict[str, Callable[[WorldState], Command]]:
    """How the runtime binds each created behavior itself (the game knows nothing of them), as
    the facility has it now (``behaviors``: the facility's customised specs)."""
    if not isinstance(activity, _WithCreated):
        return {}
    return {name: functools.partial(bind_created, behaviors.get(name, spec)) for name, spec in activity.created.items()}
