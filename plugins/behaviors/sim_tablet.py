"""Simulated chest tablet: shows the command's text in the room at once."""

from __future__ import annotations

from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.runtime.stopping import StopsByCancelling


class SimTablet(StopsByCancelling):
    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def start(self, command: Command) -> None:
        self.robot.env.tablet = command.tablet

    def busy(self) -> bool:
        return False

    def cancel(self) -> None:
        self.robot.env.tablet = ""


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="tablet", name="sim", factory=SimTablet)
