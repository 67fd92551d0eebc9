"""The robot as the tree sees it: behavior executors, sensor drivers, a clock and safety limits.

Drivers come from plugins (:mod:`tangy_bt.hookspecs`), one per modality and percept, so the
simulated and the real robot differ only in which drivers were chosen. Behavior leaves start a
command on every executor at once (speech, gesture, tablet and navigation run together, and
any modality a plugin adds) and the behavior lasts until the last of them is done.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Protocol

from tangy_bt.behavior import Command
from tangy_bt.camera import CameraView
from tangy_bt.errors import PluginError
from tangy_bt.registry import BUILTIN_MODALITIES, PluginRegistry
from tangy_bt.runtime.clock import Clock
from tangy_bt.runtime.environment import Environment
from tangy_bt.runtime.stopping import Confirmation, Operation, environment_operation, executor_operation
from tangy_bt.safety import SafetyLimits

#: A behavior takes at least this long (s): the pause a person leaves between two acts.
MIN_BEHAVIOR_SECONDS = 1.0


class Executor(Protocol):
    """Carries out one modality of a command (speech, gesture, tablet, navigation, ...).

    ``close()``, when an executor has it, is called once when the session ends. ``failure()``,
    when it has it, returns why the command it was given did not complete (a goal the robot
    rejected or aborted, a result that never came) or None; the behavior then ends as failed.

    Stopping is part of the contract (:mod:`tangy_bt.runtime.stopping`): ``stop()`` halts what
    runs now (a hardware driver with its stop profile), ``pause()`` holds still, ``release()``
    and ``resume()`` undo them; each returns a :class:`Confirmation`, confirmed only when the
    modality is really still. They are called between ticks, never during one. An executor that
    has only ``start``, ``busy`` and ``cancel`` still works: it is stopped and paused by
    ``cancel()``, confirmed when ``busy()`` is then False
    (:class:`~tangy_bt.runtime.stopping.StopsByCancelling`, which the simulated drivers use).
    """

    def start(self, command: Command) -> None: ...

    def busy(self) -> bool: ...

    def cancel(self) -> None: ...

    def stop(self) -> Confirmation: ...

    def release(self) -> Confirmation: ...

    def pause(self) -> Confirmation: ...

    def resume(self) -> Confirmation: ...


class Sensor(Protocol):
    """Reads one percept; must not block (a background thread may fill a cache). A camera
    driver may also keep its last frame in ``camera_view`` (:class:`tangy_bt.camera.CameraView`)."""

    def read(self) -> Any: ...


class Robot:
    """The drivers for one session, handed to the tree with ``tree.setup(robot=...)``."""

    def __init__(self, *, clock: Clock, env: Environment, limits: SafetyLimits | None = None,
                 name: str = "Tangy") -> None:
        self.clock = clock
        self.env = env
        self.limits = limits or SafetyLimits()
        self.name = name
        self.executors: dict[str, Executor] = {}
        self.sensors: dict[str, Sensor] = {}
        self.behavior: str | None = None
        self.behaviors_started = 0  # lets a camera driver know a new moment has come
        #: The session's event log, for drivers that report what happened (a trip's length).
        self.events: Any = None
        self._beat_until = 0.0
        self._beat: Any = None

    @classmethod
    def from_registry(
        cls,
        registry: PluginRegistry,
        *,
        clock: Clock,
        env: Environment,
        percepts: Sequence[str],
        modalities: Sequence[str] = (),
        limits: SafetyLimits | None = None,
        choose: Mapping[str, str] | None = None,
    ) -> Robot:
        """Build the robot from installed drivers; ``choose`` maps a modality or percept to a name.

        The robot gets the built-in modalities, those the activity needs, and any other
        installed modality named in ``choose`` (a second screen for this game).
        """
        robot = cls(clock=clock, env=env, limits=limits)
        choose = dict(choose or {})
        installed = {p.slot for p in registry.of_kind("executor")}
        wanted = list(dict.fromkeys([*BUILTIN_MODALITIES, *modalities, *(m for m in choose if m in installed)]))
        for modality in wanted:
            found = registry.driver("executor", modality, choose.pop(modality, None))
            robot.executors[modality] = found.value(robot)
        for percept in percepts:
            found = registry.driver("sensor", percept, choose.pop(percept, None))
            robot.sensors[percept] = found.value(robot)
        if choose:
            raise PluginError(
                f"--driver names unknown slot(s) {', '.join(choose)}; slots: "
                f"{', '.join([*wanted, *percepts])}"
            )
        return robot

    def start(self, command: Command) -> None:
        self.behaviors_started += 1
        if command.sets_robot_state:
            self.behavior = command.behavior
        self._beat_until = self.clock.now() + max(MIN_BEHAVIOR_SECONDS, command.wait)
        self._beat = self.clock.call_at(self._beat_until, lambda: None)
        for executor in self.executors.values():
            executor.start(command)
        self.env.robot_started(command)

    def busy(self) -> bool:
        busy = [e.busy() for e in self.executors.values()]  # each looks, so each can notice its timeout
        return self.clock.now() < self._beat_until or any(busy)

    def failure(self) -> str | None:
        """Why an executor could not carry out the current command, or None (executors without
        ``failure()`` never fail)."""
        for modality, executor in self.executors.items():
            reason = getattr(executor, "failure", lambda: None)()
            if reason is not None:
                return f"{modality}: {reason}"
        return None

    def completed(self, command: Command) -> None:
        self.env.robot_completed(command)

    def cancel(self, command: Command | None = None) -> None:
        self._beat_until = self.clock.now()
        self.clock.cancel(self._beat)
        for executor in self.executors.values():
            executor.cancel()
        if command is not None:
            self.env.robot_interrupted(command)

    def operate(self, operation: Operation) -> Confirmation:
        """Stop, release, pause or resume the whole robot: the room first (its switch is what
        the tree holds on), then every executor; confirmed only when all of them confirmed."""
        results = [environment_operation(self.env, operation)]
        results += [executor_operation(name, e, operation) for name, e in list(self.executors.items())]
        return Confirmation.joined(results)

    def camera_views(self) -> dict[str, CameraView]:
        """Each camera's last frame, by percept: what the sensor views of the app show."""
        views = {}
        for percept, sensor in list(self.sensors.items()):
            view = getattr(sensor, "camera_view", None)
            if isinstance(view, CameraView):
                views[percept] = view
        return views

    def close(self) -> None:
        """End of the session: drivers release what they hold."""
        for driver in [*self.executors.values(), *self.sensors.values()]:
            close = getattr(driver, "close", None)
            if close is not None:
                close()
        self.executors.clear()
        self.sensors.clear()
