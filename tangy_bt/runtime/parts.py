"""The parts of one game: clock, events, environment, game, robot — built, wired and closed.

Facilitating and teaching build the same parts; only the deciding node of the tree differs.
Everything random comes from one seed: the room's people and the game from one stream, the
tree's draws from another, so a seed reproduces a game exactly.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import py_trees

from tangy_bt.activity import Activity, Game
from tangy_bt.behaviors.created import created_binders
from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.events import EventLog, Sink
from tangy_bt.nodes.sensing import all_percepts
from tangy_bt.registry import PluginRegistry
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.clock import Clock, SimClock, WallClock
from tangy_bt.runtime.environment import Environment, EnvironmentRequest
from tangy_bt.runtime.robot import Robot
from tangy_bt.safety import SafetyLimits


def default_game_room() -> Any:
    """The room of a game that names none: the default room (two tables of six)."""
    from tangy_bt.navigation.floor_plan import default_room  # imported where used: it loads OpenCV

    return default_room()


@dataclass
class GameSettings:
    players: int = 6
    seed: int = 0
    options: Mapping[str, Any] = field(default_factory=dict)
    realtime: bool = False
    drivers: Mapping[str, str] = field(default_factory=dict)
    limits: SafetyLimits = field(default_factory=SafetyLimits)
    #: Participants act only when a teacher stages something (teaching), not on their own.
    staged: bool = False
    #: The facility whose customised behaviors to use (None: the activity's defaults).
    facility: Path | None = None
    #: Where the game runs: ``sim`` (the simulated room) or an installed hardware environment.
    environment: str = "sim"
    #: Who takes part by name and seat (the facility's residents); None: ``players`` default ones.
    residents: Sequence[RosterEntry] | None = None
    #: The activity room to seat them in and navigate (``tangy run --room``): the default room
    #: unless one is given; None: the plain 2-D model, no furniture (``--room plain``).
    room: Any = field(default_factory=default_game_room)
    #: The robot's profile (``--robot FILE``) for a hardware environment such as ``ros``.
    robot: Any = None

    @property
    def player_count(self) -> int:
        return len(self.residents) if self.residents else self.players

    def chosen_drivers(self) -> dict[str, str]:
        """The drivers by slot. In a simulated room with furniture the base plans its way around
        it (``planned``) unless another navigation driver is named; a robot navigates itself."""
        planned = {"navigation": "planned"} if self.room is not None and self.environment == "sim" else {}
        return {**planned, **self.drivers}


class GameParts:
    """Builds and holds the pieces; ``decider_rng`` is the stream left for the tree's draws.

    Use as a context manager (or call :meth:`close`): the robot's drivers and the environment
    release what they hold when the game is over.
    """

    def __init__(self, activity: Activity, registry: PluginRegistry, settings: GameSettings,
                 sinks: list[Sink] | None = None) -> None:
        activity.check_players(settings.player_count)
        options = activity.resolve_options(settings.options)
        game_seed, decider_seed = np.random.SeedSequence(settings.seed).spawn(2)
        rng = np.random.default_rng(game_seed)
        self.activity = activity
        self.registry = registry
        self.options = options
        self.clock: Clock = WallClock() if settings.realtime else SimClock()
        self.events = EventLog(sinks)
        request = EnvironmentRequest(activity=activity, players=settings.player_count, rng=rng, clock=self.clock,
                                     staged=settings.staged, residents=settings.residents, room=settings.room,
                                     robot=settings.robot, facility=settings.facility)
        self.env: Environment = registry.environment(settings.environment)(request)
        library = BehaviorLibrary(activity, settings.facility) if settings.facility is not None else None
        behaviors = ({name: library.get(name) for name in activity.schema.behaviors} if library
                     else {b.name: b for b in activity.behaviors()})
        self.game: Game = activity.new_game(players=list(self.env.players()), rng=rng, events=self.events,
                                            clock=self.clock, options=options, behaviors=behaviors,
                                            facility=settings.facility)
        self.env.begin(self.game)
        #: The facility's created behaviors, bound by the runtime: the game binds all others.
        self.created = created_binders(activity, behaviors)
        self.robot = Robot.from_registry(registry, clock=self.clock, env=self.env, percepts=all_percepts(activity),
                                         modalities=activity.modalities, limits=settings.limits,
                                         choose=settings.chosen_drivers())
        self.robot.events = self.events
        self.decider_rng = np.random.default_rng(decider_seed)
        self.tree: py_trees.trees.BehaviourTree | None = None

    def build_tree(self, root: py_trees.behaviour.Behaviour) -> py_trees.trees.BehaviourTree:
        """A tree over these parts, set up with the robot, the game, the event log and how to bind
        the created behaviors."""
        py_trees.blackboard.Blackboard.clear()
        self.tree = py_trees.trees.BehaviourTree(root)
        self.tree.setup(robot=self.robot, game=self.game, events=self.events, created=self.created)
        return self.tree

    def advance_if_waiting(self, root: py_trees.behaviour.Behaviour) -> None:
        """Let time pass only while the tree waits on something running.

        When a behavior has just finished, the next decision is taken at the same instant: a
        resident's reaction seconds later must not slip in between a behavior and the next.
        """
        tip = root.tip()
        if tip is not None and tip.status == py_trees.common.Status.RUNNING:
            self.clock.advance()

    def close(self) -> None:
        """Stop whatever still runs, release drivers and the room, and break the reference
        cycles (tree ↔ nodes, robot ↔ drivers) so a long-lived process frees each game at once."""
        if self.tree is not None:
            self.tree.interrupt()
            self.tree.shutdown()
            self.tree = None
        self.robot.close()
        self.env.close()
        py_trees.blackboard.Blackboard.clear()

    def __enter__(self) -> GameParts:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
