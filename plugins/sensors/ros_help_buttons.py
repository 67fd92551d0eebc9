"""Help buttons on a ROS robot (``help_requests=ros``): a ``std_msgs/Bool`` topic per seat, or
one ``std_msgs/String`` topic of JSON ``{"seat": 3, "pressed": true}``. Each press is timed on
the session's clock when it is first seen."""

from __future__ import annotations

import json
import threading
from typing import Any

from tangy_bt.help_requests import HELP_PERCEPT
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros import environment
from tangy_bt.ros.latest import Latest


class RosHelpButtons:
    def __init__(self, robot: Any) -> None:
        self.env = environment.of(robot)
        self.clock = robot.clock
        profile = self.env.profile
        self.by_seat = {p.seat: p.id for p in self.env.players()}
        self._pressed: dict[int, bool] = {}
        self._lock = threading.Lock()
        self.topics = [Latest(self.env.link, topic, self._seat_message(seat))
                       for seat, topic in profile.seat_topics.get("help_requests", {}).items()]
        if "help_requests" in profile.percepts:
            self.topics.append(Latest(self.env.link, profile.percepts["help_requests"], self._json_message))
        self.since: dict[str, float] = {}

    def _seat_message(self, seat: int) -> Any:
        def heard(msg: dict[str, Any]) -> None:
            self._press(seat, bool(msg.get("data")))
        return heard

    def _json_message(self, msg: dict[str, Any]) -> None:
        try:
            data = json.loads(msg.get("data", ""))
            self._press(int(data["seat"]), bool(data["pressed"]))
        except (ValueError, KeyError, TypeError):
            pass  # not a help button's message: the robot's other nodes may share the topic

    def _press(self, seat: int, pressed: bool) -> None:
        with self._lock:
            self._pressed[seat] = pressed

    def read(self) -> dict[str, float]:
        self.env.link.look()
        with self._lock:
            lit = {self.by_seat[s] for s, on in self._pressed.items() if on and s in self.by_seat}
        now = self.clock.now()
        self.since = {user: self.since.get(user, now) for user in sorted(lit)}
        return dict(self.since)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept=HELP_PERCEPT, name="ros", factory=RosHelpButtons)
