"""A facilitation session: one activity, one environment, one tree, ticked by py_trees.

The forest has its own fixed seed, so every game is played by the same policy; the seed of
the session reproduces the room and the robot's draws (:mod:`tangy_bt.runtime.parts`).
"""

from __future__ import annotations

import queue
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import py_trees

from tangy_bt.activity import Activity
from tangy_bt.errors import TangyError
from tangy_bt.events import Sink
from tangy_bt.learning.support_guard import DEFAULT_MIN_SUPPORT, AskCaregiver, SupportGuard
from tangy_bt.nodes.stochastic_selector import DistributionFn, Review
from tangy_bt.registry import PluginRegistry
from tangy_bt.runtime.parts import GameParts, GameSettings
from tangy_bt.safety import CONTROL_RATE_HZ

if TYPE_CHECKING:
    from tangy_bt.learning.policy import ActivityPolicy

REALTIME_TICK_MS = int(1000 / CONTROL_RATE_HZ)


def default_policy(activity: Activity) -> ActivityPolicy:
    """The policy a fresh install plays with: trained on the activity's default demonstrations."""
    from tangy_bt.learning.policy import train

    return train(activity.default_demonstrations(), seed=0)


def load_policy(activity: Activity, path: Path | None) -> ActivityPolicy:
    from tangy_bt.learning import policy_file

    return default_policy(activity) if path is None else policy_file.load(path, activity.schema)


@dataclass
class SessionSettings(GameSettings):
    max_minutes: float = 180.0
    #: States demonstrated fewer times than this get the safe behavior (0: always trust the forest).
    min_support: int = DEFAULT_MIN_SUPPORT
    ask: AskCaregiver | None = None


class Session:
    """A facilitated game, built and wired; :meth:`run` plays it to the end.

    ``decide`` replaces the guarded forest as the source of distributions (a scripted teacher,
    an exploring policy); by default the forest decides, guarded by :class:`SupportGuard`.
    ``review`` supervises every draw before it starts (:mod:`tangy_bt.runtime.supervision`).
    A session is a context manager: leaving it closes the robot's drivers and the room.
    """

    def __init__(self, activity: Activity, policy: ActivityPolicy | None, registry: PluginRegistry,
                 settings: SessionSettings, sinks: list[Sink] | None = None,
                 decide: DistributionFn | None = None, review: Review | None = None) -> None:
        if settings.limits.speed_factor != 1.0 or settings.staged:
            raise TangyError("faster motion and staged players are for teaching only, never with residents")
        if decide is None:
            if policy is None:
                raise ValueError("a session needs a policy or a decide function")
            decide = SupportGuard(policy, activity, min_support=settings.min_support, ask=settings.ask)
        self.activity = activity
        self.policy = policy
        self.settings = settings
        self.parts = GameParts(activity, registry, settings, sinks)
        self.clock, self.events, self.env = self.parts.clock, self.parts.events, self.parts.env
        self.game, self.robot = self.parts.game, self.parts.robot
        trees = registry.trees()
        extra = {"review": review} if review is not None else {}  # a tree plugin without supervision still works
        self.root = trees.create_facilitation_root(activity, policy=decide, rng=self.parts.decider_rng, **extra)
        self.tree = self.parts.build_tree(self.root)
        self.timed_out = False
        self._between_ticks: queue.SimpleQueue[Callable[[], None]] = queue.SimpleQueue()
        self._stopping = False

    def between_ticks(self, action: Callable[[], None]) -> None:
        """Run ``action`` in the tree's thread right after the current tick. Another thread (the
        app) changes the game only this way, so a tick never sees half a change."""
        self._between_ticks.put(action)

    def stop(self) -> None:
        """End the game from another thread (the app's "End game"): after the current tick the
        running behavior is cancelled the usual way (logged as interrupted) and the tree stops."""
        def stop_now() -> None:
            self._stopping = True
        self.between_ticks(stop_now)

    def _after_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        while not self._between_ticks.empty():
            self._between_ticks.get()()
        if self._stopping:
            tree.root.stop(py_trees.common.Status.INVALID)
            tree.interrupt()
            return
        if self.root.status != py_trees.common.Status.RUNNING:
            return
        if self.clock.now() > self.settings.max_minutes * 60:
            self.timed_out = True
            tree.interrupt()
            return
        self.parts.advance_if_waiting(self.root)

    def _why_over(self) -> tuple[str, str]:
        if self.game.finished:
            return ("succeeded" if self.game.succeeded else "finished"), self.game.outcome
        if self.timed_out:
            return "timeout", f"stopped after {self.settings.max_minutes:g} minutes: {self.game.outcome}"
        if self.root.status == py_trees.common.Status.FAILURE:
            return "stalled", f"the robot found no behavior to carry out: {self.game.outcome}"
        return "stopped", f"stopped by the facilitator: {self.game.outcome}"  # Ctrl-C ends tick_tock

    def run(self) -> bool:
        """Tick until the activity ends or time runs out; True when the game succeeded.

        The event log always ends with one ``end`` event: the activity's own if it emitted
        one, else the session's.
        """
        period = REALTIME_TICK_MS if self.settings.realtime else 0
        try:
            self.tree.tick_tock(period_ms=period, stop_on_terminal_state=True, post_tick_handler=self._after_tick)
        finally:
            if not self.events.of_type("end"):
                outcome, message = self._why_over()
                self.events.emit(self.clock.now(), "end", outcome=outcome, message=message)
        return self.game.succeeded

    def close(self) -> None:
        self.parts.close()

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
