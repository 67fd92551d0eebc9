"""Arm gestures on Tangy's pybullet body (the default ``gesture`` driver, named ``sim``): each
gesture becomes a trajectory that ruckig has time-parameterised within the joint speed limit and
that was checked for joint limits and self-collision at every control step; the driver is busy
for its duration. It also says what the arms went through in each gesture that ended
(:meth:`BodyGesture.played`), which the session record keeps as the arms' joint states.

Trajectories depend only on the gesture and the limits, so they are planned once per process,
on the process's one planning body (:func:`tangy_bt.motion.body.planning_body`); a game opens
no pybullet client of its own. pybullet, scipy and ruckig are imported on the first gesture.
"""

from __future__ import annotations

import json
import math
from typing import TYPE_CHECKING, Any

import numpy as np

from tangy_bt.behavior import ARM_JOINTS, Command, Gesture
from tangy_bt.hookspecs import hookimpl
from tangy_bt.runtime.stopping import StopsByCancelling
from tangy_bt.safety import SafetyLimits

if TYPE_CHECKING:
    from tangy_bt.motion.time_parameterisation import JointTrajectory

_PLANNED: dict[tuple[str, SafetyLimits], JointTrajectory] = {}


def planned(gesture: Gesture, limits: SafetyLimits, start: tuple[float, ...] | None = None) -> JointTrajectory:
    """``start``: where a real arm is (radians, ARM_JOINTS order). A start away from rest is
    planned each time (a measured pose never repeats, so caching it would only grow)."""
    from tangy_bt.motion.body import planning_body
    from tangy_bt.motion.learn import gesture_trajectory

    if start is not None and any(abs(v) > 1e-9 for v in start):
        return gesture_trajectory(gesture, planning_body(), limits, start)
    key = (json.dumps([gesture.name, gesture.keyframes], sort_keys=True), limits)
    if key not in _PLANNED:
        _PLANNED[key] = gesture_trajectory(gesture, planning_body(), limits)
    return _PLANNED[key]


REST = tuple(0.0 for _ in ARM_JOINTS)


class BodyGesture(StopsByCancelling):
    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.trajectory: JointTrajectory | None = None
        self._entry: Any = None
        #: What was played and not yet read by :meth:`played`, oldest first:
        #: ``[start, end or None, trajectory, where the arms rested after it]``.
        self._played: list[list[Any]] = []

    def start(self, command: Command) -> None:
        self.cancel()
        if command.gesture is None:
            return
        self.trajectory = planned(command.gesture, self.robot.limits)
        self._played.append([self.robot.clock.now(), None, self.trajectory, REST])
        self._entry = self.robot.clock.call_later(self.trajectory.duration, self._done)

    def _done(self) -> None:
        self._end(tuple(float(v) for v in self.trajectory.positions[-1]) if self.trajectory is not None else REST)

    def _end(self, rest: tuple[float, ...]) -> None:
        if self.trajectory is not None and self._played and self._played[-1][1] is None:
            self._played[-1][1], self._played[-1][3] = self.robot.clock.now(), rest
        self.trajectory = None

    def busy(self) -> bool:
        return self.trajectory is not None

    def cancel(self) -> None:
        """Stop (in this model every gesture starts from rest)."""
        self.robot.clock.cancel(self._entry)
        self._end(REST)

    def played(self) -> list[tuple[float, float, float, np.ndarray, tuple[float, ...]]]:
        """The gestures that ended (finished or stopped) since the last call, oldest first: when
        each started and ended on the game clock, its sample period, the arm angles it went
        through up to its end (radians, rows in ``ARM_JOINTS`` order), and where the arms rested
        after it. Asked after a tick, so a clock that jumped past a whole gesture loses nothing."""
        done = [p for p in self._played if p[1] is not None]
        self._played = [p for p in self._played if p[1] is None]
        found = []
        for start, end, trajectory, after in done:
            rows = min(len(trajectory.positions), math.floor((end - start) / trajectory.dt + 1e-9) + 1)
            found.append((start, end, trajectory.dt, trajectory.positions[:rows], after))
        return found


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="gesture", name="sim", factory=BodyGesture)
