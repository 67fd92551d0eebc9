"""Simulated card camera: the activity state of the player the robot stands at, when that
player holds it where the camera can see it (ground truth; a vision driver replaces this)."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl


class SimCardView:
    def __init__(self, robot: Any) -> None:
        self.room = robot.env

    def read(self) -> dict[str, tuple[str, Any]]:
        at = self.room.user_at_robot()
        seen = at.visible_state() if at else None
        return {at.id: seen} if at and seen else {}


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="user_view", name="sim", factory=SimCardView)
