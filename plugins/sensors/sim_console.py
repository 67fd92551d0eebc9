"""Simulated facilitator console: the emergency stop and pause switches of the room."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl
from tangy_bt.world import Console


class SimConsole:
    def __init__(self, robot: Any) -> None:
        from tangy_bt.sim.simulated_room import simulated_room_of  # numpy: only when chosen

        self.room = simulated_room_of(robot, "console=sim")

    def read(self) -> Console:
        console = self.room.console
        return Console(estop=console.estop, paused=console.paused)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="console", name="sim", factory=SimConsole)
