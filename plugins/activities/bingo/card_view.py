"""Simulated card camera: the card of the player the robot stands at, when that player holds it
where the camera can see it (ground truth; the ``vision`` driver reads rendered frames instead)."""

from __future__ import annotations

from typing import Any


class SimCardView:
    def __init__(self, robot: Any) -> None:
        self.room = robot.env

    def read(self) -> dict[str, tuple[str, Any]]:
        at = self.room.user_at_robot()
        seen = self.room.group.resident(at.id).visible_state() if at else None
        return {at.id: seen} if at and seen else {}
