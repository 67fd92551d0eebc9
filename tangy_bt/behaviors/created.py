"""An activity with the behaviors a facility created in its behavior set.

A created behavior ("sing a song") is one more behavior of the schema for that facility: it
gets a teach button, it can be demonstrated and learned, and the policy can choose it. The
activity's own game knows nothing of it, so the game the tree plays binds created behaviors
here — say the words, do the gesture, go where the caregiver said — and hands every other
behavior to the activity. A created behavior changes nothing in the game, only the robot's
state R (its last behavior), so teachers can teach what comes after it.
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tangy_bt.activity import Activity, Game, NotApplicable, Player, visit_next_asking_for_help
from tangy_bt.behavior import BehaviorSpec, Command
from tangy_bt.events import Event, EventLog
from tangy_bt.world import RobotState, WorldState

if TYPE_CHECKING:
    import numpy as np

    from tangy_bt.learning.demonstrations import Demonstrations
    from tangy_bt.runtime.clock import Clock
    from tangy_bt.sim.participants import SimulatedGroup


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
    return Command.from_spec(spec, user=focus.id if focus else None, user_name=focus.name if focus else None)


class FacilityActivity(Activity):
    """``base`` (the plugin's activity) plus ``created`` behaviors, by name."""

    def __init__(self, base: Activity, created: Mapping[str, BehaviorSpec]) -> None:
        self.base = base
        self.created = dict(created)
        self.name, self.title = base.name, base.title
        self.schema = base.schema.with_behaviors(tuple(self.created))
        self.percepts, self.modalities, self.options = base.percepts, base.modalities, base.options
        self.min_players, self.max_players = base.min_players, base.max_players

    def behaviors(self) -> Sequence[BehaviorSpec]:
        return (*self.base.behaviors(), *self.created.values())

    def features(self, world: WorldState) -> dict[str, str]:
        return self.base.features(world)

    def safe_behavior(self, state: Mapping[str, str]) -> str:
        return self.base.safe_behavior(state)

    def default_demonstrations(self) -> Demonstrations:
        from tangy_bt.learning.demonstrations import Demonstrations

        return Demonstrations.from_pairs(self.schema, self.base.default_demonstrations().canonical())

    def new_game(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 options: Mapping[str, Any], behaviors: Mapping[str, BehaviorSpec],
                 facility: Path | None = None) -> Game:
        """The activity's own game, given its own behaviors: :func:`playing` adds the rest."""
        own = {name: spec for name, spec in behaviors.items() if name not in self.created}
        return self.base.new_game(players=players, rng=rng, events=events, clock=clock, options=options,
                                  behaviors=own, facility=facility)

    def simulated_group(self, *, players: int, rng: np.random.Generator, staged: bool) -> SimulatedGroup | None:
        return self.base.simulated_group(players=players, rng=rng, staged=staged)

    def format_event(self, event: Event) -> str | None:
        return self.base.format_event(event)

    def scripted_teacher(self) -> Path | None:
        return self.base.scripted_teacher()


def with_created(activity: Activity, created: Mapping[str, BehaviorSpec]) -> Activity:
    """``activity`` itself when the facility created nothing, so nothing changes for it."""
    base = activity.base if isinstance(activity, FacilityActivity) else activity
    return FacilityActivity(base, created) if created else base


def plugin_activity(activity: Activity) -> Activity:
    """The plugin's own activity behind a facility's."""
    return activity.base if isinstance(activity, FacilityActivity) else activity


class PlayingGame(Game):
    """The game the tree plays: created behaviors bound here, all else the activity's game."""

    def __init__(self, game: Game, created: Mapping[str, BehaviorSpec]) -> None:
        self.game = game
        self.created = dict(created)
        self.players = game.players

    @property
    def finished(self) -> bool:
        return self.game.finished

    @property
    def succeeded(self) -> bool:
        return self.game.succeeded

    @property
    def outcome(self) -> str:
        return self.game.outcome

    def world_state(self, t: float, robot: RobotState, percepts: Mapping[str, Any]) -> WorldState:
        return self.game.world_state(t, robot, percepts)

    def observe(self, world: WorldState) -> None:
        self.game.observe(world)

    def watch(self, world: WorldState) -> Hashable:
        return self.game.watch(world)

    def bind(self, behavior: str, world: WorldState) -> Command:
        spec = self.created.get(behavior)
        return bind_created(spec, world) if spec is not None else self.game.bind(behavior, world)

    def started(self, command: Command) -> None:
        if command.behavior not in self.created:
            self.game.started(command)

    def completed(self, command: Command) -> None:
        if command.behavior not in self.created:
            self.game.completed(command)

    def interrupted(self, command: Command) -> None:
        if command.behavior not in self.created:
            self.game.interrupted(command)


def playing(game: Game, activity: Activity, behaviors: Mapping[str, BehaviorSpec]) -> Game:
    """What the tree drives: ``game`` itself unless ``activity`` has created behaviors."""
    if not isinstance(activity, FacilityActivity):
        return game
    return PlayingGame(game, {name: behaviors.get(name, spec) for name, spec in activity.created.items()})
