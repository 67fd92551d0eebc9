"""A facilitation session: one activity, one simulated room, one tree, ticked by py_trees.

Everything random comes from one seed: residents and cards from one stream, the selector's
draws from another, so a seed reproduces a game exactly. The forest has its own fixed seed,
so every game is played by the same policy.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import py_trees

from tangy_bt import policy_file
from tangy_bt.activity import Activity
from tangy_bt.errors import TangyError
from tangy_bt.events import Sink
from tangy_bt.nodes.stochastic_selector import DistributionFn
from tangy_bt.plugins import PluginRegistry
from tangy_bt.policy import ActivityPolicy, train
from tangy_bt.safety import CONTROL_RATE_HZ
from tangy_bt.simulation import Simulation, WorldSettings
from tangy_bt.unsure import DEFAULT_MIN_SUPPORT, AskCaregiver, SupportGuard
from tangy_trees.activity_tree import create_facilitation_root

REALTIME_TICK_MS = int(1000 / CONTROL_RATE_HZ)


def default_policy(activity: Activity) -> ActivityPolicy:
    """The policy a fresh install plays with: trained on the activity's default demonstrations."""
    return train(activity.default_demonstrations(), seed=0)


def load_policy(activity: Activity, path: Path | None) -> ActivityPolicy:
    return default_policy(activity) if path is None else policy_file.load(path, activity.schema)


@dataclass
class SessionSettings(WorldSettings):
    max_minutes: float = 180.0
    #: States demonstrated fewer times than this get the safe behavior (0: always trust the forest).
    min_support: int = DEFAULT_MIN_SUPPORT
    ask: AskCaregiver | None = None


class Session:
    """A facilitated game, built and wired; :meth:`run` plays it to the end.

    ``decide`` replaces the guarded forest as the source of distributions (a scripted teacher,
    an exploring policy); by default the forest decides, guarded by :class:`SupportGuard`.
    """

    def __init__(self, activity: Activity, policy: ActivityPolicy | None, registry: PluginRegistry,
                 settings: SessionSettings, sinks: list[Sink] | None = None,
                 decide: DistributionFn | None = None) -> None:
        if settings.limits.speed_factor != 1.0 or settings.staged:
            raise TangyError("faster motion and staged players are for teaching only, never with residents")
        self.activity = activity
        self.policy = policy
        self.settings = settings
        self.sim = Simulation(activity, registry, settings, sinks)
        self.clock, self.events, self.room = self.sim.clock, self.sim.events, self.sim.room
        self.game, self.robot = self.sim.game, self.sim.robot
        if decide is None:
            if policy is None:
                raise ValueError("a session needs a policy or a decide function")
            decide = SupportGuard(policy, activity, min_support=settings.min_support, ask=settings.ask)
        self.root = create_facilitation_root(activity, policy=decide, rng=self.sim.decider_rng)
        self.tree = self.sim.tree(self.root)
        self.timed_out = False

    def _after_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        if self.root.status != py_trees.common.Status.RUNNING:
            return
        if self.clock.now() > self.settings.max_minutes * 60:
            self.timed_out = True
            tree.interrupt()
            return
        self.sim.advance_if_waiting(self.root)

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
