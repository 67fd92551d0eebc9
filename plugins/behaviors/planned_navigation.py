"""The simulated base in a room with furniture (``tangy run --room``): plans a path on the
room's map around tables and seated residents, follows it by pure pursuit at the control rate
— every step through the safety limits — and turns to face the resident on arrival. Moving
takes the time the motion takes.

Each step the simulated laser looks ahead: the robot slows for anything in its way and stops
short of it; stopped for a second, it replans around what the laser sees that the map does
not; with no way at all it waits, says so in an event, and tries again every two seconds.
A navigation event at the end of each trip carries the distance driven, the time it took and
the replans.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.runtime.stopping import StopsByCancelling
from tangy_bt.safety import CONTROL_RATE_HZ

DT = 1.0 / CONTROL_RATE_HZ
REPLAN_AFTER = 1.0  # s stopped by something in the way before planning around it
RETRY_EVERY = 2.0  # s between tries while no way exists
GIVE_UP_AFTER = 120.0  # s of waiting before the trip is abandoned (the game goes on)


class PlannedNavigation(StopsByCancelling):
    def __init__(self, robot: Any) -> None:
        from tangy_bt.navigation.planner import GlobalPlanner
        from tangy_bt.navigation.room_grid import from_room
        from tangy_bt.sim.simulated_room import simulated_room_of

        self.robot = robot
        room = simulated_room_of(robot, "navigation=planned")
        if getattr(room, "plan", None) is None:
            raise TangyError("the planned navigation driver needs a room file: tangy run ... --room FILE|default")
        from tangy_bt.navigation.localization import ParticleFilter

        self.planner = GlobalPlanner(from_room(room.plan))
        self._map_clearance = self.planner.grid.clearance()
        self.rng = np.random.default_rng(20262)  # the laser's and the odometry's noise
        start = (*room.robot_position, room.robot_heading)
        self.filter = ParticleFilter(self.planner.grid, start, np.random.default_rng(20263))
        room.estimated_pose = self.filter.estimate()
        self.scan: Any = None  # the last scan, for localisation and for the people watching
        self.controller: Any = None
        self._goal: tuple[float, float, float] | None = None
        self._blocked_since: float | None = None
        self._waiting_since: float | None = None
        self._entry: Any = None
        self._trip: dict[str, Any] = {}
        self._speed = 0.0

    def start(self, command: Command) -> None:
        self.cancel()
        if command.destination is None:
            return
        room = self.robot.env
        goal = room.pose(command.destination)
        if math.dist(goal[:2], room.localised_position()) <= 0.01:
            return
        self._goal, self._command = goal, command
        self._trip = {"destination": command.player_name or command.destination, "length": 0.0,
                      "began": self.robot.clock.now(), "replans": 0}
        self._speed = 0.0
        if self._plan():
            self._schedule()

    def _plan(self, seen: list[tuple[float, float]] = ()) -> bool:
        """Plan from where the robot is; False (and a waiting event, then a retry) if no way exists."""
        from tangy_bt.navigation.controller import PurePursuit
        from tangy_bt.navigation.planner import NoPath

        room = self.robot.env
        seated = [p.position for p in room.players() if p.id != self._command.player]
        try:
            path = self.planner.plan(room.localised_position(), self._goal[:2],
                                     [*seated, *self._target_seat(self._command)], seen=list(seen))
        except NoPath as exc:
            now = self.robot.clock.now()
            if self._waiting_since is None:
                self._waiting_since = now
                self._event("waiting", destination=self._trip["destination"], reason=str(exc))
            if now - self._waiting_since >= GIVE_UP_AFTER:
                self._event("no_path", destination=self._trip["destination"], reason=str(exc))
                self.controller = None
                return False
            self.controller = _Waiting()
            self._entry = self.robot.clock.call_later(RETRY_EVERY, self._retry)
            return False
        self._waiting_since = None
        self.controller = PurePursuit(path, self.robot.limits, self._goal[2])
        return True

    def _retry(self) -> None:
        if isinstance(self.controller, _Waiting):
            self._look()  # a fresh scan: have they gone?
            if self._plan(self._unexplained()):
                self._schedule()

    def _look(self) -> tuple[float, float, float]:
        """Scan from where the robot really is; returns that (true) pose."""
        from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS
        from tangy_bt.navigation.laser import cast

        room = self.robot.env
        pose = (*room.robot_position, room.robot_heading)
        people = [p.position for p in room.players()] + room.walkers_at(self.robot.clock.now())
        self.scan = room.last_scan = cast(self.planner.grid, pose, people, RESIDENT_RADIUS, self.rng)
        return pose

    def _target_seat(self, command: Command) -> list[tuple[float, float]]:
        """The resident the robot goes to is an obstacle too: it stops beside them, not on them."""
        if command.player is None:
            return []
        return [self.robot.env.player(command.player).position]

    def _schedule(self) -> None:
        self._entry = self.robot.clock.call_later(DT, self._step)

    def _step(self) -> None:
        from tangy_bt.navigation.controller import STOP_DISTANCE, integrate

        if self.controller is None or isinstance(self.controller, _Waiting):
            return
        room, limits, now = self.robot.env, self.robot.limits, self.robot.clock.now()
        before = self._look()  # the truth: what the laser sees from
        self.filter.update(self.scan)
        believed = room.estimated_pose = self.filter.estimate()  # what the robot steers by
        self._sample(now, before)
        # the plan already keeps clear of the map and the seated: only the unforeseen slows the robot
        ahead = self.scan.free_ahead(self.planner.radius + self.planner.margin, self._surprises()) \
            - self.planner.radius
        command = self.controller.step(believed, DT, obstacle_ahead=ahead)
        if command.done:
            self.controller = None
            self._event("arrived", destination=self._trip["destination"], path_length=round(self._trip["length"], 2),
                        seconds=round(now - self._trip["began"], 2), replans=self._trip["replans"])
            return
        blocked = command.speed == 0.0 and self._speed == 0.0 and ahead <= STOP_DISTANCE + 0.05
        self._blocked_since = (self._blocked_since or now) if blocked else None
        if self._blocked_since is not None and now - self._blocked_since >= REPLAN_AFTER:
            self._blocked_since = None
            self._trip["replans"] += 1
            if not self._plan(self._unexplained()):
                return
        after = integrate(before, command, DT)
        self._speed = limits.check_base_motion(before, after, self._speed, DT)
        self._trip["length"] += math.dist(before[:2], after[:2])  # as driven, replans and all
        room.robot_heading = after[2]
        room.move_robot((after[0], after[1]))
        self._odometry(before, after)
        self._schedule()

    def _odometry(self, before: tuple[float, float, float], after: tuple[float, float, float]) -> None:
        """The wheels' account of the step, which drifts (seeded), moves the particles."""
        from tangy_bt.navigation.localization import odometry_step

        forward, sideways, turn = odometry_step(before, after)
        slip = 1.0 + self.rng.normal(0.0, 0.03)
        self.filter.predict(forward * slip, sideways, turn + self.rng.normal(0.0, 0.004) + 0.01 * forward)

    def _sample(self, now: float, truth: tuple[float, float, float]) -> None:
        room = self.robot.env
        if room.trace is not None:
            room.trace(now, truth, room.estimated_pose)

    def _unexplained(self) -> list[tuple[float, float]]:
        """Where the laser hit someone the map and the seated residents do not account for."""
        if self.scan is None:
            return []
        return [(float(x), float(y)) for x, y in self.scan.points()[self._surprises()]]

    def _surprises(self) -> np.ndarray:
        from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS

        seated = [p.position for p in self.robot.env.players()]
        return self.scan.unexplained(self.planner.grid, self._map_clearance, seated, RESIDENT_RADIUS)

    def _event(self, status: str, **fields: Any) -> None:
        events = getattr(self.robot, "events", None)
        if events is not None:
            events.emit(self.robot.clock.now(), "navigation", status=status, **fields)

    def busy(self) -> bool:
        return self.controller is not None  # waiting for a way counts: the behavior is not over

    def cancel(self) -> None:
        self.robot.clock.cancel(self._entry)
        self.controller = None


class _Waiting:
    """The controller's place while no way exists."""


@hookimpl
def tangy_register_executors(register: Any) -> None:
    register(modality="navigation", name="planned", factory=PlannedNavigation)
