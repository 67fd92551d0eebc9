"""The console of a robot on ROS (``console=ros``): its own emergency stop or bumper
(``std_msgs/Bool``), and the pause that holds the game while the link is down and until the
caregiver resumes. When the e-stop goes on, every goal is cancelled and the base gets a zero
velocity at once; what happens to the link, and the e-stop going on and off ("The robot:
EMERGENCY STOP (its own emergency stop, on /estop)", a ``console`` event), go into the transcript."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros import environment
from tangy_bt.ros.latest import Latest
from tangy_bt.world import Console


class RosConsole:
    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.env = environment.of(robot)
        topic = self.env.profile.percepts.get("console")
        self.estop = Latest(self.env.link, topic, lambda m: bool(m.get("data")), False) if topic else None
        if self.estop is not None:
            self.estop.listen(self._estop_heard)
        self._pressed = False  # the robot's e-stop as the transcript last said it

    def _estop_heard(self, pressed: bool) -> None:
        if pressed:  # on the transport's thread: stop now, not at the next tick
            for tracker in list(self.env.trackers):
                tracker.abandon()
            self.env.zero_velocity()

    def read(self) -> Console:
        for news, up in self.env.link_news():
            if self.robot.events is not None:
                self.robot.events.emit(self.robot.clock.now(), "link", message=news, connected=up)
        for news in self.env.sensor_news():
            if self.robot.events is not None:
                self.robot.events.emit(self.robot.clock.now(), "sensor", message=news)
        estop = bool(self.estop.get()) if self.estop is not None else False
        if estop != self._pressed:  # said as the facilitator's console stop is, by the robot
            self._pressed = estop
            if self.robot.events is not None:
                self.robot.events.emit(self.robot.clock.now(), "console",
                                       action="emergency_stop" if estop else "release_stop", by="The robot",
                                       reason=f"its own emergency stop, on {self.estop.endpoint.name}")
        return Console(estop=estop, paused=self.env.held)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="console", name="ros", factory=RosConsole)
