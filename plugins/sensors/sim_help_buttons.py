"""Plain help buttons, for setups without the IR camera: the state of each seat's digital
input (here, the simulated room's), and since when it has been pressed."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl


class SimHelpButtons:
    def __init__(self, robot: Any) -> None:
        self.room = robot.env

    def read(self) -> dict[str, float]:
        return dict(self.room.help_since)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="help_requests", name="sim", factory=SimHelpButtons)
