"""Plain help buttons, for setups without the IR camera: the state of each seat's digital
input (here, the simulated room's), and since when it has been pressed."""

from __future__ import annotations

from typing import Any

from tangy_bt.help_requests import HELP_PERCEPT
from tangy_bt.hookspecs import hookimpl


class SimHelpButtons:
    def __init__(self, robot: Any) -> None:
        from tangy_bt.sim.simulated_room import simulated_room_of  # numpy: only when chosen

        self.room = simulated_room_of(robot, f"{HELP_PERCEPT}=sim")

    def read(self) -> dict[str, float]:
        return dict(self.room.help_since)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept=HELP_PERCEPT, name="sim", factory=SimHelpButtons)
