"""Timing-only arms: a gesture lasts as long as its key poses take at the joint speed limit,
with nothing moving (``--driver gesture=timed``); and no arms at all (``gesture=none``) for
demonstrations where only the choice of behavior matters."""

from __future__ import annotations

from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.sim.timed import TimedExecutor


class SimGesture(TimedExecutor):
    def duration(self, command: Command) -> float:
        if command.gesture is None:
            return 0.0
        poses = command.gesture.poses()
        return sum(self.robot.limits.joint_move_time(a, b) for a, b in zip(poses, poses[1:]))


class NoGesture(TimedExecutor):
    """Arms stay still: for demonstrations where only the choice of behavior matters."""

    def duration(self, command: Command) -> float:
        return 0.0


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="gesture", name="timed", factory=SimGesture)
    register(modality="gesture", name="none", factory=NoGesture)
