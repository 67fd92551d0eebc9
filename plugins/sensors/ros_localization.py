"""Where a ROS robot is (``robot_location=ros``): its localisation's pose (``/amcl_pose``),
and whose seat or which place that is, by the same rule as in the simulated room."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros import environment


class RosLocalization:
    def __init__(self, robot: Any) -> None:
        self.env = environment.of(robot)

    def read(self) -> dict[str, Any]:
        position = self.env.robot_position()
        if position is None:  # nothing heard yet: the robot has not said where it is
            return {"position": None, "user": None, "place": None}
        at = self.env.user_at(position)
        return {"position": position, "user": at.id if at else None, "place": self.env.place_at(position)}


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="robot_location", name="ros", factory=RosLocalization)
