"""The simulated base in a room with furniture (``tangy run --room``): plans a path on the
room's map around tables and seated residents, follows it by pure pursuit at the control rate
— every step through the safety limits — and turns to face the resident on arrival. Moving
takes the time the motion takes.

A navigation event at the end of each trip carries the path's length, the time it took and
the replans; when no way exists (the room is blocked), the robot stays and the event says so.
"""

from __future__ import annotations

import math
from typing import Any

from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.safety import CONTROL_RATE_HZ

DT = 1.0 / CONTROL_RATE_HZ


class PlannedNavigation:
    def __init__(self, robot: Any) -> None:
        from tangy_bt.navigation.grid import from_room
        from tangy_bt.navigation.planner import GlobalPlanner

        self.robot = robot
        room = robot.env
        if getattr(room, "plan", None) is None:
            raise TangyError("the planned navigation driver needs a room file: tangy run ... --room FILE|default")
        self.planner = GlobalPlanner(from_room(room.plan))
        self.controller: Any = None
        self._entry: Any = None
        self._trip: dict[str, Any] = {}
        self._speed = 0.0

    def start(self, command: Command) -> None:
        from tangy_bt.navigation.controller import PurePursuit
        from tangy_bt.navigation.planner import NoPath

        self.cancel()
        if command.destination is None:
            return
        room = self.robot.env
        x, y, heading = room.pose(command.destination)
        if math.dist((x, y), room.robot_position) <= 0.01:
            return
        others = [p.position for p in room.players() if p.id != command.user]
        try:
            path = self.planner.plan(room.robot_position, (x, y), [*others, *self._target_seat(command)])
        except NoPath as exc:
            self._event("no_path", destination=command.user_name or command.destination, reason=str(exc))
            return
        self.controller = PurePursuit(path, self.robot.limits, heading)
        self._trip = {"destination": command.user_name or command.destination, "length": round(path.length, 2),
                      "began": self.robot.clock.now(), "replans": 0}
        self._speed = 0.0
        self._schedule()

    def _target_seat(self, command: Command) -> list[tuple[float, float]]:
        """The resident the robot goes to is an obstacle too: it stops beside them, not on them."""
        if command.user is None:
            return []
        return [self.robot.env.player(command.user).position]

    def _schedule(self) -> None:
        self._entry = self.robot.clock.call_later(DT, self._step)

    def _step(self) -> None:
        from tangy_bt.navigation.controller import integrate

        if self.controller is None:
            return
        room, limits = self.robot.env, self.robot.limits
        before = (*room.robot_position, room.robot_heading)
        command = self.controller.step(before, DT)
        if command.done:
            self.controller = None
            self._event("arrived", destination=self._trip["destination"], path_length=self._trip["length"],
                        seconds=round(self.robot.clock.now() - self._trip["began"], 2), replans=self._trip["replans"])
            return
        after = integrate(before, command, DT)
        self._speed = limits.check_base_motion(before, after, self._speed, DT)
        room.robot_heading = after[2]
        room.move_robot((after[0], after[1]))
        self._schedule()

    def _event(self, status: str, **fields: Any) -> None:
        events = getattr(self.robot, "events", None)
        if events is not None:
            events.emit(self.robot.clock.now(), "navigation", status=status, **fields)

    def busy(self) -> bool:
        return self.controller is not None

    def cancel(self) -> None:
        self.robot.clock.cancel(self._entry)
        self.controller = None


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="navigation", name="planned", factory=PlannedNavigation)
