"""Following a planned path: pure pursuit (Coulter 1992) for a differential-drive base.

Each control step the controller aims at the point one look-ahead distance along the path,
slows so it can stop at the goal (v ≤ √(2·a·d)) and for anything its laser sees ahead, then
turns in place to the approach heading. What it asks for always goes through
:meth:`tangy_bt.safety.SafetyLimits.base_command`, and every step the base takes is checked
by :meth:`~tangy_bt.safety.SafetyLimits.check_base_motion`: the limits live in one place.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tangy_bt.navigation.planner import Path
from tangy_bt.safety import Pose, SafetyLimits

LOOKAHEAD = 0.45  # m
ARRIVED = 0.04  # m from the goal
ALIGNED = math.radians(4.0)
#: Anything the laser sees ahead nearer than this (m, from the robot's edge) stops the robot;
#: within SLOW_DOWN it slows in proportion.
STOP_DISTANCE, SLOW_DOWN = 0.35, 1.2
#: What lies this far beyond the goal (the resident the robot goes to) does not slow it down.
BEYOND_GOAL = 0.1


@dataclass
class Command:
    speed: float  # m/s forward
    turn: float  # rad/s, positive to the left
    done: bool = False


class PurePursuit:
    def __init__(self, path: Path, limits: SafetyLimits, heading: float | None = None,
                 lookahead: float = LOOKAHEAD) -> None:
        self.points = list(path.points)
        self.limits = limits
        self.heading = heading  # the approach heading to turn to at the goal (radians), if any
        self.lookahead = lookahead
        self.leg = 0
        self.speed = 0.0

    def remaining(self, pose: Pose) -> float:
        """Distance left along the path from the robot's projection on its current leg."""
        x, y, _ = pose
        left = math.dist((x, y), self.points[self.leg + 1]) if self.leg + 1 < len(self.points) else 0.0
        return left + sum(math.dist(a, b) for a, b in zip(self.points[self.leg + 1:], self.points[self.leg + 2:]))

    def _target(self, pose: Pose) -> tuple[float, float]:
        x, y, _ = pose
        while self.leg + 2 < len(self.points) and math.dist((x, y), self.points[self.leg + 1]) < self.lookahead:
            self.leg += 1
        goal = self.points[self.leg + 1]
        a = self.points[self.leg]
        dx, dy = goal[0] - a[0], goal[1] - a[1]
        length = math.hypot(dx, dy) or 1.0
        along = ((x - a[0]) * dx + (y - a[1]) * dy) / length  # the robot's projection on the leg
        reach = min(length, max(0.0, along) + self.lookahead)
        return (a[0] + dx / length * reach, a[1] + dy / length * reach)

    def step(self, pose: Pose, dt: float, obstacle_ahead: float | None = None) -> Command:
        """The next control step's command; ``obstacle_ahead``: free distance (m) in front of
        the robot's edge along its heading, from the laser."""
        x, y, theta = pose
        goal = self.points[-1]
        if math.dist((x, y), goal) <= ARRIVED:
            wanted_speed, wanted_turn = 0.0, 0.0
            if self.heading is not None:
                error = math.remainder(self.heading - theta, math.tau)
                wanted_turn = 0.0 if abs(error) <= ALIGNED else error / dt
            speed, turn = self.limits.base_command(wanted_speed, wanted_turn, self.speed, dt)
            self.speed = speed
            return Command(speed, turn, done=speed == 0.0 and turn == 0.0)
        tx, ty = self._target(pose)
        bearing = math.remainder(math.atan2(ty - y, tx - x) - theta, math.tau)
        distance = math.dist((x, y), (tx, ty)) or 1e-6
        curvature = 2.0 * math.sin(bearing) / distance
        stopping = math.sqrt(2 * self.limits.base_acceleration * self.limits.speed_factor * self.remaining(pose))
        wanted = min(self.limits.max_base_speed, stopping)
        if abs(bearing) > math.radians(60):
            wanted = 0.0  # turn towards the path before driving on
        if obstacle_ahead is not None and obstacle_ahead - self.remaining(pose) < BEYOND_GOAL:
            # something in the way before the goal: slow in time to stop STOP_DISTANCE short of it
            room_left = max(0.0, obstacle_ahead - STOP_DISTANCE)
            room_left = 0.0 if room_left < 0.01 else room_left  # stop, rather than creep for ever
            wanted = min(wanted, math.sqrt(2 * self.limits.base_acceleration * self.limits.speed_factor * room_left),
                         wanted * min(1.0, (obstacle_ahead - STOP_DISTANCE) / (SLOW_DOWN - STOP_DISTANCE)))
        turn_limit = self.limits.base_turn_rate * self.limits.speed_factor
        speed, turn = self.limits.base_command(wanted, wanted * curvature if wanted > 0 else
                                               math.copysign(turn_limit, bearing), self.speed, dt)
        if speed > 0 and abs(turn) >= turn_limit - 1e-9 and abs(curvature * speed) > turn_limit:
            speed = min(speed, max(self.speed - self.limits.base_acceleration * dt, turn_limit / abs(curvature)))
        self.speed = speed
        return Command(speed, turn)


def integrate(pose: Pose, command: Command, dt: float) -> Pose:
    """Where a differential-drive base ends after one step of ``command`` (exact arc)."""
    x, y, theta = pose
    if abs(command.turn) < 1e-9:
        return (x + command.speed * dt * math.cos(theta), y + command.speed * dt * math.sin(theta), theta)
    radius = command.speed / command.turn
    new_theta = theta + command.turn * dt
    return (x + radius * (math.sin(new_theta) - math.sin(theta)), y - radius * (math.cos(new_theta) - math.cos(theta)),
            new_theta)
