"""Simulated base: drives straight to the target, one control step at a time, each step
taken through the safety limits."""

from __future__ import annotations

from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.runtime.stopping import StopsByCancelling
from tangy_bt.safety import CONTROL_RATE_HZ
from tangy_bt.world import Position


class SimNavigation(StopsByCancelling):
    def __init__(self, robot: Any) -> None:
        from tangy_bt.sim.simulated_room import simulated_room_of

        simulated_room_of(robot, "navigation=sim")
        self.robot = robot
        self.target: Position | None = None
        self._entry: Any = None

    def start(self, command: Command) -> None:
        self.cancel()
        if command.destination is None:
            return
        target = self.robot.env.place(command.destination)
        if target != self.robot.env.robot_position:
            self.target = target
            self._schedule()

    def _schedule(self) -> None:
        self._entry = self.robot.clock.call_later(1.0 / CONTROL_RATE_HZ, self._step)

    def _step(self) -> None:
        if self.target is None:
            return
        dt = 1.0 / CONTROL_RATE_HZ
        room, limits = self.robot.env, self.robot.limits
        before = room.robot_position
        after = limits.base_step(before, self.target, dt)
        limits.check_base_step(before, after, dt)
        room.move_robot(after)
        if after == self.target:
            self.target = None
        else:
            self._schedule()

    def busy(self) -> bool:
        return self.target is not None

    def cancel(self) -> None:
        self.robot.clock.cancel(self._entry)
        self.target = None


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="navigation", name="sim", factory=SimNavigation)
