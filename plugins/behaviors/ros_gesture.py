"""Arm gestures on a ROS robot (``gesture=ros``): the same ruckig-timed trajectory the simulated
body plays (never faster than the joint speed limit, the lower of Tangy's and the robot's),
mapped onto the robot's joints by the profile and sent as a ``control_msgs/FollowJointTrajectory``
goal; busy until its result."""

from __future__ import annotations

import dataclasses
from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros.executor import ActionExecutor
from tangy_bt.ros.messages import joint_trajectory
from tangy_plugins.behaviors.pybullet_gesture import planned


class RosGesture(ActionExecutor):
    modality = "gesture"

    def start(self, command: Command) -> None:
        self.goals.cancel()
        if command.gesture is None:
            return
        limits = dataclasses.replace(self.robot.limits, joint_speed=min(self.robot.limits.joint_speed,
                                                                        self.profile.limits.joint_speed))
        trajectory = planned(command.gesture, limits)
        self.goals.send(joint_trajectory(trajectory.dt, trajectory.positions, self.profile.joints, self.profile.ros),
                        expected=trajectory.duration)


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="gesture", name="ros", factory=RosGesture)
