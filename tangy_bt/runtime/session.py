"""A facilitation session: one activity, one environment, one tree, ticked by py_trees.

The forest has its own fixed seed, so every game is played by the same policy; the seed of
the session reproduces the room and the robot's draws (:mod:`tangy_bt.runtime.parts`).

The facilitator's switches (emergency stop, pause) are the session's own: another thread sets
one and it holds at once — the tree's console percept is the room's switches or the session's,
so even a room that knows nothing of stopping is held still — then the robot's stop, release,
pause or resume runs as soon as the current tick is over (the clock and the drivers belong to
the tree's thread). Each returns the robot's :class:`~tangy_bt.runtime.stopping.Confirmation`;
one that did not confirm is tried again every second until it does or the switch changes.
"""

from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import py_trees

from tangy_bt.activity import Activity
from tangy_bt.errors import TangyError
from tangy_bt.events import Sink
from tangy_bt.learning.support_guard import DEFAULT_MIN_SUPPORT, AskCaregiver, SupportGuard
from tangy_bt.nodes.stochastic_selector import DistributionFn
from tangy_bt.registry import PluginRegistry
from tangy_bt.review import Review
from tangy_bt.runtime.parts import GameParts, GameSettings
from tangy_bt.runtime.stopping import Confirmation, Operation
from tangy_bt.safety import CONTROL_RATE_HZ
from tangy_bt.world import Console

if TYPE_CHECKING:
    from tangy_bt.learning.policy import ActivityPolicy, Policy

REALTIME_TICK_MS = int(1000 / CONTROL_RATE_HZ)
#: How long a stop waits for the current tick to end before it says the robot is not stopped yet.
TICK_WAIT_SECONDS = 0.5
#: How often an operation that did not confirm is tried again.
RETRY_SECONDS = 1.0
#: Each switch of the console, the operations that set and clear it, and their console events.
SWITCHES: dict[str, tuple[tuple[Operation, str], tuple[Operation, str]]] = {
    "estop": (("stop", "emergency_stop"), ("release", "release_stop")),
    "paused": (("pause", "pause"), ("resume", "resume")),
}


def default_policy(activity: Activity) -> ActivityPolicy:
    """The policy a fresh install plays with: trained on the activity's default demonstrations."""
    from tangy_bt.learning.policy import train

    return train(activity.default_demonstrations(), seed=0)


def load_policy(activity: Activity, path: Path | None) -> Policy:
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

    ``draw_from`` replaces the guarded forest as the source of distributions (a scripted teacher,
    an exploring policy); by default the forest decides, guarded by :class:`SupportGuard`.
    ``review`` supervises every draw before it starts (:mod:`tangy_bt.runtime.supervision`).
    A session is a context manager: leaving it closes the robot's drivers and the room.
    """

    def __init__(self, activity: Activity, policy: Policy | None, registry: PluginRegistry,
                 settings: SessionSettings, sinks: list[Sink] | None = None,
                 draw_from: DistributionFn | None = None, review: Review | None = None) -> None:
        if settings.limits.speed_factor != 1.0 or settings.staged:
            raise TangyError("faster motion and staged players are for teaching only, never with residents")
        if draw_from is None:
            if policy is None:
                raise ValueError("a session needs a policy or a draw_from function")
            draw_from = SupportGuard(policy, activity, min_support=settings.min_support, ask=settings.ask)
        self.activity = activity
        self.policy = policy
        self._guard = draw_from if isinstance(draw_from, SupportGuard) else None
        self.settings = settings
        self.parts = GameParts(activity, registry, settings, sinks)
        self.clock, self.events, self.env = self.parts.clock, self.parts.events, self.parts.env
        self.game, self.robot = self.parts.game, self.parts.robot
        self._switches = Console()
        console = self.robot.sensors.get("console")
        if console is not None:  # before the tree is set up: its sensing node keeps the driver it finds
            self.robot.sensors["console"] = _HeldConsole(console, self)
        trees = registry.trees()
        extra = {"review": review} if review is not None else {}  # a tree plugin without supervision still works
        self.root = trees.create_facilitation_root(activity, policy=draw_from, rng=self.parts.decider_rng, **extra)
        self.tree = self.parts.build_tree(self.root)
        self.timed_out = False
        self._between_ticks: queue.SimpleQueue[Callable[[], None]] = queue.SimpleQueue()
        self._stopping = False
        self._switch_lock = threading.Lock()
        #: Held while the tree ticks: a stop from another thread waits for the tick to end.
        self._tick_lock = threading.RLock()
        self._in_tick = False
        #: Each switch's last operation, its result and when it was tried (retried until confirmed).
        self.results: dict[str, tuple[Operation, Confirmation, float]] = {}

    def between_ticks(self, action: Callable[[], None]) -> None:
        """Run ``action`` in the tree's thread right after the current tick. Another thread (the
        app) changes the game only this way, so a tick never sees half a change."""
        self._between_ticks.put(action)

    def use_policy(self, policy: ActivityPolicy, then: Callable[[], None] | None = None) -> None:
        """Decide with ``policy`` from the next draw on (a policy refitted while supervised). It is
        swapped in between ticks, so no tick sees half a change and none waits for it; a draw
        is only made when a behavior ends, so the swap always falls between behaviors. ``then``
        runs right after the swap, in the tree's thread."""
        if self._guard is None:
            raise TangyError("this game does not decide with a policy, so it cannot take a new one")
        guard = self._guard

        def swap() -> None:
            self.policy = guard.policy = policy
            if then is not None:
                then()
        self.between_ticks(swap)

    def stop(self) -> None:
        """End the game from another thread (the app's "End game"): after the current tick the
        running behavior is cancelled the usual way (logged as interrupted) and the tree stops."""
        def stop_now() -> None:
            self._stopping = True
        self.between_ticks(stop_now)

    # the facilitator's switches: from any thread, acting at once -----------------------------
    @property
    def switches(self) -> Console:
        """The session's console switches as they are now (a copy)."""
        return replace(self._switches)

    def emergency_stop(self) -> Confirmation:
        return self._switch("estop", True)

    def release_stop(self) -> Confirmation:
        return self._switch("estop", False)

    def pause(self, reason: str | None = None, by: str | None = None) -> Confirmation:
        """Hold the game; ``reason`` and ``by`` go into the console event (the app's dead man's
        switch pauses with why)."""
        return self._switch("paused", True, reason=reason, by=by)

    def resume(self) -> Confirmation:
        return self._switch("paused", False)

    def _switch(self, name: str, on: bool, **why: str | None) -> Confirmation:
        """Set a switch now (the next tick holds on it), then run the robot's operation between
        ticks. A console event is logged when the switch changes, with whether it confirmed."""
        operation, action = SWITCHES[name][0 if on else 1]
        with self._switch_lock:
            changed = getattr(self._switches, name) != on
            setattr(self._switches, name, on)
        result = self._operate(name, operation)
        if changed:
            fields: dict[str, str | list[str]] = {k: v for k, v in why.items() if v}
            if not result.confirmed:
                fields["unconfirmed"] = list(result.unconfirmed)
            self.events.emit(self.clock.now(), "console", action=action, confirmed=result.confirmed, **fields)
        return result

    def _operate(self, name: str, operation: Operation) -> Confirmation:
        if self._tick_lock.acquire(timeout=TICK_WAIT_SECONDS):
            try:
                result = self.robot.operate(operation)
            finally:
                self._tick_lock.release()
            self.results[name] = (operation, result, time.monotonic())
        else:  # the switch holds the tree already; right after this tick the drivers are asked
            result = Confirmation.no(f"the robot's thread is busy: its drivers were not asked within "
                                     f"{TICK_WAIT_SECONDS:g} s")
            self.results[name] = (operation, result, 0.0)
        return result

    def result(self, name: str) -> Confirmation | None:
        """The last result of the switch ``name`` (``estop``, ``paused``), None if never used."""
        found = self.results.get(name)
        return found[1] if found is not None else None

    def _retry_unconfirmed(self) -> None:
        """In the tree's thread, after a tick: ask again what did not confirm."""
        for name, (operation, result, tried) in list(self.results.items()):
            if not result.confirmed and time.monotonic() - tried >= RETRY_SECONDS:
                self.results[name] = (operation, self.robot.operate(operation), time.monotonic())

    def _before_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        self._tick_lock.acquire()
        self._in_tick = True

    def _end_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        try:
            self._after_tick(tree)
        finally:
            self._release_tick()

    def _release_tick(self) -> None:
        if self._in_tick:
            self._in_tick = False
            self._tick_lock.release()

    def _after_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        self._retry_unconfirmed()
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
            minutes = self.settings.max_minutes
            return "timeout", f"stopped after {minutes:g} minute{'' if minutes == 1 else 's'}: {self.game.outcome}"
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
            self.tree.tick_tock(period_ms=period, stop_on_terminal_state=True, pre_tick_handler=self._before_tick,
                                post_tick_handler=self._end_tick)
        finally:
            self._release_tick()  # a tick that raised never reached its post-tick handler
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


class _HeldConsole:
    """The console percept the tree holds on: the room's own switches, or the session's."""

    def __init__(self, driver: Any, session: Session) -> None:
        self.driver = driver
        self.session = session

    def read(self) -> Console:
        room, own = self.driver.read(), self.session.switches
        return Console(estop=bool(getattr(room, "estop", False)) or own.estop,
                       paused=bool(getattr(room, "paused", False)) or own.paused)

    def close(self) -> None:
        close = getattr(self.driver, "close", None)
        if close is not None:
            close()
