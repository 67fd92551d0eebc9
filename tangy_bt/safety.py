"""The robot's safety limits, enforced here and only here (paper Sect. 5.4.1).

Around residents Tangy's arm joints move at no more than 15 deg/s and its base at no more
than 0.5 m/s. Every driver that moves the robot asks this module for its next step, so a limit
changes in one place and a test can watch every control step go through it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from tangy_bt.world import Position

#: A base pose: x, y (m) and heading (radians).
Pose = tuple[float, float, float]

#: Control rate of the simulated base (Hz).
CONTROL_RATE_HZ = 10.0
#: Control rate of the arms (Hz): a gesture trajectory is sampled and checked at this rate.
ARM_CONTROL_RATE_HZ = 30.0
#: Acceleration and jerk limits of the arm joints (deg/s², deg/s³), for smooth starts and stops.
JOINT_ACCELERATION = 60.0
JOINT_JERK = 400.0


class SafetyViolation(RuntimeError):
    """A motion step that would exceed a limit; raised rather than executed."""


@dataclass(frozen=True)
class SafetyLimits:
    """Limits for one session. ``speed_factor`` > 1 is allowed only while teaching."""

    base_speed: float = 0.5  # m/s
    joint_speed: float = 15.0  # deg/s
    speed_factor: float = 1.0
    #: How fast the base may speed up or slow down (m/s²) and turn (rad/s) among residents.
    base_acceleration: float = 0.5
    base_turn_rate: float = 1.0
    #: A real robot's own arm joint ranges (radians, in Tangy's joints' order and frame), each
    #: within Tangy's URDF's: what its profile gives; empty: Tangy's URDF's alone.
    arm_ranges: tuple[tuple[float, float], ...] = ()

    def __post_init__(self) -> None:
        if min(self.base_speed, self.joint_speed, self.speed_factor, self.base_acceleration,
               self.base_turn_rate) <= 0:
            raise ValueError("safety limits must be positive")

    @property
    def max_base_speed(self) -> float:
        return self.base_speed * self.speed_factor

    @property
    def max_joint_speed(self) -> float:
        return self.joint_speed * self.speed_factor

    @property
    def planning_joint_speed(self) -> float:
        """What planners aim for: a hair under the limit, so rounding never shows a violation."""
        return self.max_joint_speed * 0.999

    def base_step(self, position: Position, target: Position, dt: float) -> Position:
        """The next base position towards ``target`` within one control step of ``dt`` s."""
        dx, dy = target[0] - position[0], target[1] - position[1]
        distance = math.hypot(dx, dy)
        reach = self.max_base_speed * dt
        if distance <= reach:
            return target
        scale = reach / distance
        return (position[0] + dx * scale, position[1] + dy * scale)

    def check_base_step(self, before: Position, after: Position, dt: float) -> None:
        speed = math.hypot(after[0] - before[0], after[1] - before[1]) / dt
        if speed > self.max_base_speed + 1e-9:
            raise SafetyViolation(f"base speed {speed:.3f} m/s exceeds {self.max_base_speed} m/s")

    def base_command(self, speed: float, turn: float, current_speed: float, dt: float) -> tuple[float, float]:
        """The wanted forward speed (m/s, never backwards) and turn rate (rad/s), clamped to the
        base's speed, acceleration and turn-rate limits for one control step from ``current_speed``."""
        change = self.base_acceleration * self.speed_factor * dt
        speed = min(max(speed, current_speed - change, 0.0), current_speed + change, self.max_base_speed)
        limit = self.base_turn_rate * self.speed_factor
        return speed, min(max(turn, -limit), limit)

    def check_base_motion(self, before: Pose, after: Pose, speed_before: float, dt: float) -> float:
        """Refuse a base step (x, y, heading in radians) beyond the speed, acceleration or turn
        limits; returns the step's speed (the next step's ``speed_before``)."""
        speed = math.hypot(after[0] - before[0], after[1] - before[1]) / dt
        turn = abs(math.remainder(after[2] - before[2], math.tau)) / dt
        tolerance = 1e-6
        if speed > self.max_base_speed + tolerance:
            raise SafetyViolation(f"base speed {speed:.3f} m/s exceeds {self.max_base_speed} m/s")
        # speeds are measured along the chord of each step's arc: a hair under the speed driven
        if abs(speed - speed_before) / dt > self.base_acceleration * self.speed_factor * 1.02:
            raise SafetyViolation(f"base acceleration {abs(speed - speed_before) / dt:.3f} m/s² exceeds "
                                  f"{self.base_acceleration * self.speed_factor} m/s²")
        if turn > self.base_turn_rate * self.speed_factor + tolerance:
            raise SafetyViolation(f"base turn rate {turn:.3f} rad/s exceeds {self.base_turn_rate * self.speed_factor}")
        return speed

    def arm_within_ranges(self, q: Sequence[float], tolerance: float = 1e-9) -> bool:
        """Whether an arm pose is within the robot's own joint ranges (Tangy's URDF's are the body's)."""
        return all(low - tolerance <= v <= high + tolerance for v, (low, high) in zip(q, self.arm_ranges))

    def clip_arm(self, q: Sequence[float]) -> list[float]:
        """A key pose brought within the robot's own joint ranges."""
        ranges = self.arm_ranges or [(-math.inf, math.inf)] * len(q)
        return [min(max(v, low), high) for v, (low, high) in zip(q, ranges)]

    def check_joint_step(self, before: Sequence[float], after: Sequence[float], dt: float) -> None:
        """Refuse an arm or neck step faster than the joint speed limit (angles in radians)."""
        fastest = math.degrees(max(abs(b - a) for a, b in zip(before, after))) / dt
        if fastest > self.max_joint_speed + 1e-6:
            raise SafetyViolation(f"joint speed {fastest:.2f} deg/s exceeds {self.max_joint_speed} deg/s")

    def joint_move_time(self, start: tuple[float, ...], end: tuple[float, ...]) -> float:
        """Shortest time (s) to move every joint from start to end without exceeding the limit."""
        largest = max((abs(b - a) for a, b in zip(start, end)), default=0.0)
        return largest / self.max_joint_speed
