"""The base on a ROS robot (``navigation=ros``): a ``nav2_msgs/NavigateToPose`` goal (ROS 2) or a
``move_base_msgs/MoveBase`` one (ROS 1) to the pose the room gives for the destination (beside a
resident's seat, or the front). The robot's own planner drives, within its own limits; the
outcome becomes a ``navigation`` event, as the simulated planner's trips do."""

from __future__ import annotations

import math
from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros.executor import ActionExecutor
from tangy_bt.ros.messages import navigation_goal

ARRIVED = 0.01  # m: already there, no goal sent


class RosNavigation(ActionExecutor):
    modality = "navigation"

    def __init__(self, robot: Any) -> None:
        super().__init__(robot)
        self._trip: dict[str, Any] | None = None

    def start(self, command: Command) -> None:
        self.cancel()
        if command.destination is None:
            return
        goal = self.env.pose(command.destination)
        here = self.env.robot_position()
        if here is not None and math.dist(here, goal[:2]) <= ARRIVED:
            return
        self._trip = {"destination": command.player_name or command.destination, "began": self.robot.clock.now()}
        distance = math.dist(here, goal[:2]) if here is not None else 0.0
        self.goals.send(navigation_goal(goal, self.profile.frame, self.profile.ros),
                        expected=distance / self.profile.limits.max_base_speed)

    def busy(self) -> bool:
        busy = super().busy()
        if not busy and self._trip is not None:
            trip, self._trip = self._trip, None
            seconds = round(self.robot.clock.now() - trip["began"], 2)
            failure = self.failure()
            if failure is None:
                self._event("arrived", destination=trip["destination"], seconds=seconds)
            else:
                self._event("failed", destination=trip["destination"], seconds=seconds, reason=failure)
        return busy

    def cancel(self) -> None:
        self._trip = None
        super().cancel()

    def _event(self, status: str, **fields: Any) -> None:
        if self.robot.events is not None:
            self.robot.events.emit(self.robot.clock.now(), "navigation", status=status, **fields)


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="navigation", name="ros", factory=RosNavigation)
