"""Where a ROS robot is, and whose seat or which place that is, by the same rule as in the
simulated room: ``robot_location=ros`` takes its own localisation's pose (``/amcl_pose``);
``robot_location=laser`` localises it on the laptop from its laser and odometry against the
room's map (:mod:`tangy_bt.ros.laser`)."""

from __future__ import annotations

from typing import Any

import numpy as np

from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros import environment


class RosLocalization:
    def __init__(self, robot: Any) -> None:
        self.env = environment.of(robot)

    def read(self) -> dict[str, Any]:
        position = self.env.robot_position()
        if position is None:  # nothing heard yet: the robot has not said where it is
            return {"position": None, "user": None, "place": None}
        at = self.env.player_at(position)
        return {"position": position, "user": at.id if at else None, "place": self.env.place_at(position)}


def laser_localization(robot: Any) -> RosLocalization:
    """The room's position of the robot (and so its navigation's distances) from then on comes
    from the laptop's particle filter."""
    from tangy_bt.ros.laser import LaserLocaliser

    env = environment.of(robot)
    env.localiser = LaserLocaliser(env, np.random.default_rng(20263))
    return RosLocalization(robot)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="robot_location", name="ros", factory=RosLocalization)
    register(percept="robot_location", name="laser", factory=laser_localization)
