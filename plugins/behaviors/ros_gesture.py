"""Arm gestures on a ROS robot (``gesture=ros``): the same ruckig-timed trajectory the simulated
body plays (never faster than the joint speed limit, the lower of Tangy's and the robot's, and
within the robot's own joint ranges), mapped onto the robot's joints by the profile and sent as
a ``control_msgs/FollowJointTrajectory`` goal; busy until its result. Each trajectory starts
where the robot's arm is (its joint states), with a timed move to rest first when the arm is
elsewhere. A robot with a controller per arm (``[gesture.left]``, ``[gesture.right]``) gets each
arm its part of the same trajectory, and the parts are cancelled together."""

from __future__ import annotations

import dataclasses
import sys
from typing import Any

from tangy_bt.behavior import ARM_JOINTS, Command, Gesture
from tangy_bt.errors import TangyError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros.actions import GoalGroup, GoalTracker
from tangy_bt.ros.executor import ActionExecutor
from tangy_bt.ros.messages import joint_trajectory
from tangy_plugins.behaviors.pybullet_gesture import planned


class RosGesture(ActionExecutor):
    modality = "gesture"

    def __init__(self, robot: Any) -> None:
        super().__init__(robot)
        first, *others = arms = self.profile.arms
        trackers = {first: self.goals}
        for arm in others:
            trackers[arm] = GoalTracker(self.env.link, arms[arm], timeout=self.goals.timeout,
                                        stall=self.goals.stall, on_feedback=self.heard)
            self.env.trackers.append(trackers[arm])
        self.goals = GoalGroup(trackers)  # type: ignore[assignment]
        self._warned: set[str] = set()

    def start(self, command: Command) -> None:
        self.goals.cancel()
        if command.gesture is None:
            return
        self._warn_of_unmapped_joints(command.gesture)
        limits = dataclasses.replace(self.robot.limits, joint_speed=min(self.robot.limits.joint_speed,
                                                                        self.profile.limits.joint_speed),
                                     arm_ranges=self.profile.limits.arm_ranges)
        try:  # from where the arm is: a trajectory from elsewhere makes the controller jump
            trajectory = planned(command.gesture, limits, self.env.arm_angles())
        except TangyError as refused:
            self.goals.refuse(str(refused))
            return
        goals = {arm: joint_trajectory(trajectory.dt, trajectory.positions, self.profile.arm_joints(arm),
                                       self.profile.ros) for arm in self.profile.arms}
        self.goals.send(goals, expected=trajectory.duration)

    def _warn_of_unmapped_joints(self, gesture: Gesture) -> None:
        """One line, once per gesture: a robot that lacks joints a gesture moves plays less of it."""
        if gesture.name in self._warned:
            return
        self._warned.add(gesture.name)
        unmapped = unmapped_joints(gesture, self.profile)
        if unmapped:
            print(f"tangy: warning: gesture {gesture.name} moves {', '.join(unmapped)}, which the robot profile "
                  "does not map: the robot plays it without them", file=sys.stderr)


def unmapped_joints(gesture: Gesture, profile: Any) -> list[str]:
    """The arm joints ``gesture`` moves that ``profile`` maps to none of the robot's."""
    mapped = {j.tangy for j in profile.joints}
    moved = {j for pose in gesture.keyframes for j, v in pose.items() if v}
    return [j for j in ARM_JOINTS if j in moved and j not in mapped]


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="gesture", name="ros", factory=RosGesture)
