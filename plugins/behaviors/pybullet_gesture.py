"""Arm gestures on Tangy's pybullet body (the default ``gesture`` driver, named ``sim``): each
gesture becomes a trajectory that ruckig has time-parameterised within the joint speed limit and
that was checked for joint limits and self-collision at every control step; the driver is busy
for its duration.

Trajectories depend only on the gesture and the limits, so they are planned once per process,
on the process's one planning body (:func:`tangy_bt.motion.body.planning_body`); a game opens
no pybullet client of its own. pybullet, scipy and ruckig are imported on the first gesture.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

from tangy_bt.behavior import Command, Gesture
from tangy_bt.hookspecs import hookimpl
from tangy_bt.runtime.stopping import StopsByCancelling
from tangy_bt.safety import SafetyLimits

if TYPE_CHECKING:
    from tangy_bt.motion.time_parameterisation import JointTrajectory

_PLANNED: dict[tuple[str, SafetyLimits], JointTrajectory] = {}


def planned(gesture: Gesture, limits: SafetyLimits) -> JointTrajectory:
    key = (json.dumps([gesture.name, gesture.keyframes], sort_keys=True), limits)
    if key not in _PLANNED:
        from tangy_bt.motion.body import planning_body
        from tangy_bt.motion.learn import gesture_trajectory

        _PLANNED[key] = gesture_trajectory(gesture, planning_body(), limits)
    return _PLANNED[key]


class BodyGesture(StopsByCancelling):
    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.trajectory: JointTrajectory | None = None
        self._entry: Any = None

    def start(self, command: Command) -> None:
        self.cancel()
        if command.gesture is None:
            return
        self.trajectory = planned(command.gesture, self.robot.limits)
        self._entry = self.robot.clock.call_later(self.trajectory.duration, self._done)

    def _done(self) -> None:
        self.trajectory = None

    def busy(self) -> bool:
        return self.trajectory is not None

    def cancel(self) -> None:
        """Stop (in this model every gesture starts from rest)."""
        self.robot.clock.cancel(self._entry)
        self.trajectory = None


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="gesture", name="sim", factory=BodyGesture)
