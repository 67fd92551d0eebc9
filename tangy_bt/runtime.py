"""A facilitation session: one activity, one simulated room, one tree, ticked by py_trees.

Everything random comes from one seed: residents and cards from one stream, the selector's
draws from another, so a seed reproduces a game exactly. The forest has its own fixed seed,
so every game is played by the same policy.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import py_trees

from tangy_bt import policy_file
from tangy_bt.activity import Activity, Game
from tangy_bt.clock import Clock, SimClock, WallClock
from tangy_bt.events import EventLog, Sink
from tangy_bt.plugins import PluginRegistry
from tangy_bt.policy import ActivityPolicy, train
from tangy_bt.robot import Robot
from tangy_bt.safety import CONTROL_RATE_HZ, SafetyLimits
from tangy_bt.sim.room import SimRoom
from tangy_bt.unsure import DEFAULT_MIN_SUPPORT, AskCaregiver, SupportGuard
from tangy_trees.activity_tree import create_facilitation_root

REALTIME_TICK_MS = int(1000 / CONTROL_RATE_HZ)


def default_policy(activity: Activity) -> ActivityPolicy:
    """The policy a fresh install plays with: trained on the activity's default demonstrations."""
    return train(activity.default_demonstrations(), seed=0)


def load_policy(activity: Activity, path: Path | None) -> ActivityPolicy:
    return default_policy(activity) if path is None else policy_file.load(path, activity.schema)


@dataclass
class SessionSettings:
    players: int = 6
    seed: int = 0
    options: Mapping[str, str | None] = field(default_factory=dict)
    realtime: bool = False
    max_minutes: float = 180.0
    drivers: Mapping[str, str] = field(default_factory=dict)
    limits: SafetyLimits = field(default_factory=SafetyLimits)
    #: States demonstrated fewer times than this get the safe behavior (0: always trust the forest).
    min_support: int = DEFAULT_MIN_SUPPORT
    ask: AskCaregiver | None = None


class Session:
    """Everything one game needs, built and wired; :meth:`run` plays it to the end."""

    def __init__(self, activity: Activity, policy: ActivityPolicy, registry: PluginRegistry,
                 settings: SessionSettings, sinks: list[Sink] | None = None) -> None:
        activity.check_players(settings.players)
        options = activity.resolve_options(settings.options)
        self.activity = activity
        self.policy = policy
        self.settings = settings
        game_seed, selector_seed = np.random.SeedSequence(settings.seed).spawn(2)
        self.clock: Clock = WallClock() if settings.realtime else SimClock()
        self.events = EventLog(sinks)
        self.room = SimRoom(self.clock, settings.players)
        self.game: Game = activity.new_game(room=self.room, players=settings.players,
                                            rng=np.random.default_rng(game_seed), events=self.events,
                                            options=options)
        self.robot = Robot.from_registry(registry, clock=self.clock, env=self.room, percepts=activity.percepts,
                                         limits=settings.limits, choose=settings.drivers)
        py_trees.blackboard.Blackboard.clear()
        self.guard = SupportGuard(policy, activity, min_support=settings.min_support, ask=settings.ask)
        self.root = create_facilitation_root(activity, policy=self.guard, rng=np.random.default_rng(selector_seed))
        self.tree = py_trees.trees.BehaviourTree(self.root)
        self.tree.setup(robot=self.robot, game=self.game, events=self.events)
        self.timed_out = False

    def _after_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        """Let time pass only while the tree waits on something running.

        When a behavior has just finished, the next decision is taken at the same instant: a
        resident's reaction seconds later must not slip in between a behavior and the next.
        """
        if self.root.status != py_trees.common.Status.RUNNING:
            return
        if self.clock.now() > self.settings.max_minutes * 60:
            self.timed_out = True
            tree.interrupt()
            return
        tip = self.root.tip()
        if tip is not None and tip.status == py_trees.common.Status.RUNNING:
            self.clock.advance()

    def _why_unfinished(self) -> tuple[str, str]:
        if self.timed_out:
            return "timeout", f"stopped after {self.settings.max_minutes:g} minutes: {self.game.outcome}"
        if self.root.status == py_trees.common.Status.FAILURE:
            return "stalled", f"the robot found no behavior to carry out: {self.game.outcome}"
        return "stopped", f"stopped by the facilitator: {self.game.outcome}"  # Ctrl-C ends tick_tock

    def run(self) -> bool:
        """Tick until the activity ends or time runs out; True when the game succeeded."""
        period = REALTIME_TICK_MS if self.settings.realtime else 0
        self.tree.tick_tock(period_ms=period, stop_on_terminal_state=True, post_tick_handler=self._after_tick)
        if not self.game.finished:
            outcome, message = self._why_unfinished()
            self.events.emit(self.clock.now(), "end", outcome=outcome, message=message)
        return self.game.succeeded
