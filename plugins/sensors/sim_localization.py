"""Simulated localization: the robot's position in the room and whose seat it stands at."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl


class SimLocalization:
    def __init__(self, robot: Any) -> None:
        self.room = robot.env

    def read(self) -> dict[str, Any]:
        at = self.room.user_at_robot()
        return {"position": self.room.robot_position, "user": at.id if at else None,
                "place": self.room.place_at_robot()}


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="robot_location", name="sim", factory=SimLocalization)
