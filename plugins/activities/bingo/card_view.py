"""Simulated card camera: the card of the player the robot stands at, when that player holds it
where the camera can see it (ground truth; the ``vision`` driver reads rendered frames instead)."""

from __future__ import annotations

from typing import Any

from tangy_bt.sim.simulated_room import simulated_room_of


class SimCardView:
    def __init__(self, robot: Any) -> None:
        self.room = simulated_room_of(robot, "user_view=sim")

    def read(self) -> dict[str, tuple[str, Any]]:
        at = self.room.player_at_robot()
        seen = self.room.group.resident(at.id).visible_state() if at else None
        return {at.id: seen} if at and seen else {}
