"""The chest tablet on a ROS robot (``tablet=ros``): the command's text on a ``std_msgs/String``
topic when the behavior starts, an empty one when it is interrupted."""

from __future__ import annotations

from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros import environment
from tangy_bt.ros.environment import reached
from tangy_bt.runtime.stopping import Confirmation


class RosTablet:
    def __init__(self, robot: Any) -> None:
        self.env = environment.of(robot)
        self.topic = self.env.profile.tablet
        if self.topic is None:
            raise TangyError("the robot profile has no [tablet]: add it, or choose --driver tablet=NAME")

    def start(self, command: Command) -> None:
        self._show(command.tablet)

    def _show(self, text: str) -> bool:
        return self.env.link.publish(self.topic.name, self.topic.type, {"data": text})

    def busy(self) -> bool:
        return False

    def cancel(self) -> None:
        self._show("")

    def stop(self) -> Confirmation:
        return reached(self._show(""))

    def pause(self) -> Confirmation:
        return reached(self.env.link.connected)

    resume = pause

    def release(self) -> Confirmation:
        return Confirmation.yes()


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="tablet", name="ros", factory=RosTablet)
