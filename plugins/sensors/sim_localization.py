"""Simulated localization: the robot's position in the room and whose seat it stands at —
from its particle filter's estimate when the base localises itself (``--room``), else the
simulation's ground truth."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl


class SimLocalization:
    def __init__(self, robot: Any) -> None:
        from tangy_bt.sim.simulated_room import simulated_room_of  # numpy: only when chosen

        self.room = simulated_room_of(robot, "robot_location=sim")

    def read(self) -> dict[str, Any]:
        position = self.room.localised_position()
        at = self.room.player_at_robot(position)
        return {"position": position, "user": at.id if at else None, "place": self.room.place_at_robot(position)}


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="robot_location", name="sim", factory=SimLocalization)
