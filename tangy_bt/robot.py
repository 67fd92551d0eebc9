"""The robot as the tree sees it: behavior executors, sensor drivers, a clock and safety limits.

Drivers come from plugins (:mod:`tangy_bt.hookspecs`), one per modality and percept, so the
simulated and the real robot differ only in which drivers were chosen. Behavior leaves start a
command on every executor at once (speech, gesture, tablet and navigation run together) and the
behavior lasts until the last of them is done.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Protocol

from tangy_bt.behavior import Command
from tangy_bt.clock import Clock
from tangy_bt.errors import PluginError
from tangy_bt.plugins import MODALITIES, PluginRegistry
from tangy_bt.safety import SafetyLimits

#: A behavior takes at least this long (s): the pause a person leaves between two acts.
MIN_BEHAVIOR_SECONDS = 1.0


class Executor(Protocol):
    """Carries out one modality of a command (speech, gesture, tablet or navigation)."""

    def start(self, command: Command) -> None: ...

    def busy(self) -> bool: ...

    def cancel(self) -> None: ...


class Sensor(Protocol):
    """Reads one percept; must not block (a background thread may fill a cache)."""

    def read(self) -> Any: ...


class Robot:
    """The drivers for one session, handed to the tree with ``tree.setup(robot=...)``."""

    def __init__(self, *, clock: Clock, env: Any, limits: SafetyLimits | None = None, name: str = "Tangy") -> None:
        self.clock = clock
        self.env = env
        self.limits = limits or SafetyLimits()
        self.name = name
        self.executors: dict[str, Executor] = {}
        self.sensors: dict[str, Sensor] = {}
        self.behavior: str | None = None
        self.behaviors_started = 0  # lets a camera driver know a new moment has come
        self._beat_until = 0.0

    @classmethod
    def from_registry(
        cls,
        registry: PluginRegistry,
        *,
        clock: Clock,
        env: Any,
        percepts: Sequence[str],
        limits: SafetyLimits | None = None,
        choose: Mapping[str, str] | None = None,
    ) -> Robot:
        """Build the robot from installed drivers; ``choose`` maps a modality or percept to a name."""
        robot = cls(clock=clock, env=env, limits=limits)
        choose = dict(choose or {})
        for modality in MODALITIES:
            found = registry.driver("executor", modality, choose.pop(modality, None))
            robot.executors[modality] = found.value(robot)
        for percept in percepts:
            found = registry.driver("sensor", percept, choose.pop(percept, None))
            robot.sensors[percept] = found.value(robot)
        if choose:
            raise PluginError(
                f"--driver names unknown slot(s) {', '.join(choose)}; slots: "
                f"{', '.join([*MODALITIES, *percepts])}"
            )
        return robot

    def start(self, command: Command) -> None:
        self.behaviors_started += 1
        if command.sets_robot_state:
            self.behavior = command.behavior
        self._beat_until = self.clock.now() + MIN_BEHAVIOR_SECONDS
        self.clock.call_at(self._beat_until, lambda: None)
        for executor in self.executors.values():
            executor.start(command)

    def busy(self) -> bool:
        return self.clock.now() < self._beat_until or any(e.busy() for e in self.executors.values())

    def cancel(self) -> None:
        self._beat_until = self.clock.now()
        for executor in self.executors.values():
            executor.cancel()
