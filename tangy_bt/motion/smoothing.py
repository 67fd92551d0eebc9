"""Time-parameterisation within the joint limits, with ruckig (community edition).

The open-source ruckig has no intermediate waypoints, so the path is reduced to key poses
(Ramer-Douglas-Peucker in joint space) and a state-to-state segment is computed between each
pair: each segment starts and ends at rest and is time-optimal under the velocity (15 deg/s),
acceleration and jerk limits, with all joints synchronised. The result is sampled at the arm
control rate, and every sample is checked against the safety limits, the joint limits and
self-collision; a sample that collides becomes a key pose of its own (repaired) and the
segments are computed again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from ruckig import InputParameter, Result, Ruckig, Trajectory

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.errors import TangyError
from tangy_bt.motion.body import Body
from tangy_bt.motion.collision import nearest_free
from tangy_bt.safety import ARM_CONTROL_RATE_HZ, JOINT_ACCELERATION, JOINT_JERK, SafetyLimits

KEY_TOLERANCE = math.radians(8.0)
MAX_REPAIRS = 40


@dataclass(frozen=True)
class JointTrajectory:
    """Arm positions (radians) sampled every ``dt`` seconds, in ARM_JOINTS order."""

    dt: float
    positions: np.ndarray

    @property
    def duration(self) -> float:
        return self.dt * (len(self.positions) - 1)

    def to_json(self) -> dict[str, object]:
        return {"joints": list(ARM_JOINTS), "dt": self.dt,
                "positions": [[round(float(v), 6) for v in row] for row in self.positions]}


def key_poses(path: np.ndarray, tolerance: float = KEY_TOLERANCE) -> list[int]:
    """Indices of the poses that keep the path within ``tolerance`` (max over joints)."""
    keep = {0, len(path) - 1}
    stack = [(0, len(path) - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        t = np.linspace(0, 1, b - a + 1)[1:-1, None]
        chord = path[a] + t * (path[b] - path[a])
        deviation = np.max(np.abs(path[a + 1:b] - chord), axis=1)
        worst = int(np.argmax(deviation))
        if deviation[worst] > tolerance:
            keep.add(a + 1 + worst)
            stack += [(a, a + 1 + worst), (a + 1 + worst, b)]
    return sorted(keep)


def _segments(keys: list[np.ndarray], limits: SafetyLimits, dt: float) -> tuple[np.ndarray, list[int]]:
    """Samples every dt through the keys, and for each sample the segment it belongs to."""
    dofs = len(keys[0])
    otg = Ruckig(dofs)
    samples = [keys[0]]
    segment_of = [0]
    vmax = math.radians(limits.max_joint_speed)
    for segment, (start, end) in enumerate(zip(keys, keys[1:])):
        if np.allclose(start, end):
            continue
        inp = InputParameter(dofs)
        inp.current_position, inp.target_position = list(start), list(end)
        inp.current_velocity = inp.current_acceleration = [0.0] * dofs
        inp.target_velocity = inp.target_acceleration = [0.0] * dofs
        inp.max_velocity = [vmax] * dofs
        inp.max_acceleration = [math.radians(JOINT_ACCELERATION) * limits.speed_factor] * dofs
        inp.max_jerk = [math.radians(JOINT_JERK) * limits.speed_factor] * dofs
        trajectory = Trajectory(dofs)
        if otg.calculate(inp, trajectory) not in (Result.Working, Result.Finished):
            raise TangyError("ruckig could not plan a segment of the gesture")
        steps = max(1, math.ceil(trajectory.duration / dt - 1e-9))
        for k in range(1, steps + 1):
            samples.append(np.array(trajectory.at_time(min(k * dt, trajectory.duration))[0]))
            segment_of.append(segment)
    return np.array(samples), segment_of


def first_unsafe_step(trajectory: JointTrajectory, body: Body, limits: SafetyLimits) -> int | None:
    """The first control step outside the joint limits or colliding; a step faster than the
    joint speed limit raises :class:`tangy_bt.safety.SafetyViolation` (ruckig never plans one)."""
    previous = trajectory.positions[0]
    for i, q in enumerate(trajectory.positions):
        limits.check_joint_step(previous, q, trajectory.dt)
        if not body.within_limits(q) or body.collides(q):
            return i
        previous = q
    return None


def time_parameterise(keys: list[np.ndarray], body: Body, limits: SafetyLimits | None = None,
                      rate: float = ARM_CONTROL_RATE_HZ) -> JointTrajectory:
    """A checked trajectory through key poses, starting and ending at rest."""
    limits = limits or SafetyLimits()
    dt = 1.0 / rate
    keys = [body.clip(k) for k in keys]
    for _ in range(MAX_REPAIRS):
        samples, segment_of = _segments(keys, limits, dt)
        trajectory = JointTrajectory(dt, samples)
        bad = first_unsafe_step(trajectory, body, limits)
        if bad is None:
            return trajectory
        # the segment's interpolation passes through the body: go round via the nearest free pose
        fixed = nearest_free(body, samples[bad], samples[max(0, bad - 1)])
        where = segment_of[bad] + 1
        keys = [*keys[:where], fixed, *keys[where:]]
    raise TangyError("could not find a collision-free way through the gesture's poses")
