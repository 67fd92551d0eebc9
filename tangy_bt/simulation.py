"""The simulated world one session runs in: clock, room, participants, robot drivers, events.

Facilitating and teaching build the same world; only the deciding node of the tree differs.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import py_trees

from tangy_bt.activity import Activity, Game
from tangy_bt.behavior import BehaviorSpec
from tangy_bt.behavior_library import BehaviorLibrary
from tangy_bt.clock import Clock, SimClock, WallClock
from tangy_bt.events import EventLog, Sink
from tangy_bt.plugins import PluginRegistry
from tangy_bt.robot import Robot
from tangy_bt.safety import SafetyLimits
from tangy_bt.sim.room import SimRoom


@dataclass
class WorldSettings:
    players: int = 6
    seed: int = 0
    options: Mapping[str, str | None] = field(default_factory=dict)
    realtime: bool = False
    drivers: Mapping[str, str] = field(default_factory=dict)
    limits: SafetyLimits = field(default_factory=SafetyLimits)
    #: Participants act only when a teacher stages something (teaching), not on their own.
    staged: bool = False
    #: The facility whose customised behaviors to use (None: the activity's defaults).
    facility: Path | None = None


class Simulation:
    """Builds and holds the pieces; ``decider_rng`` is the stream left for the tree's draws."""

    def __init__(self, activity: Activity, registry: PluginRegistry, settings: WorldSettings,
                 sinks: list[Sink] | None = None) -> None:
        activity.check_players(settings.players)
        options = activity.resolve_options(settings.options)
        game_seed, decider_seed = np.random.SeedSequence(settings.seed).spawn(2)
        self.activity = activity
        self.clock: Clock = WallClock() if settings.realtime else SimClock()
        self.events = EventLog(sinks)
        self.room = SimRoom(self.clock, settings.players)
        self.game: Game = activity.new_game(room=self.room, players=settings.players,
                                            rng=np.random.default_rng(game_seed), events=self.events,
                                            options=options, staged=settings.staged,
                                            behaviors=self._behaviors(activity, settings.facility))
        self.robot = Robot.from_registry(registry, clock=self.clock, env=self.room, percepts=activity.percepts,
                                         limits=settings.limits, choose=settings.drivers)
        self.decider_rng = np.random.default_rng(decider_seed)

    @staticmethod
    def _behaviors(activity: Activity, facility: Path | None) -> dict[str, BehaviorSpec] | None:
        return None if facility is None else BehaviorLibrary(activity, facility).behaviors()

    def tree(self, root: py_trees.behaviour.Behaviour) -> py_trees.trees.BehaviourTree:
        """A tree over this world, set up with its robot, game and event log."""
        py_trees.blackboard.Blackboard.clear()
        tree = py_trees.trees.BehaviourTree(root)
        tree.setup(robot=self.robot, game=self.game, events=self.events)
        return tree

    def advance_if_waiting(self, root: py_trees.behaviour.Behaviour) -> None:
        """Let time pass only while the tree waits on something running.

        When a behavior has just finished, the next decision is taken at the same instant: a
        resident's reaction seconds later must not slip in between a behavior and the next.
        """
        tip = root.tip()
        if tip is not None and tip.status == py_trees.common.Status.RUNNING:
            self.clock.advance()
