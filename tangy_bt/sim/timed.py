"""A base for simulated drivers whose only observable effect is how long they take."""

from __future__ import annotations

from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.runtime.stopping import StopsByCancelling


class TimedExecutor(StopsByCancelling):
    """Busy for ``duration(command)`` seconds of the robot's clock after ``start``."""

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self._entry: Any = None
        self._busy = False

    def duration(self, command: Command) -> float:
        raise NotImplementedError

    def start(self, command: Command) -> None:
        self.cancel()
        seconds = self.duration(command)
        if seconds > 0:
            self._busy = True
            self._entry = self.robot.clock.call_later(seconds, self._done)

    def _done(self) -> None:
        self._busy = False
        self._entry = None

    def busy(self) -> bool:
        return self._busy

    def cancel(self) -> None:
        self.robot.clock.cancel(self._entry)
        self._done()
