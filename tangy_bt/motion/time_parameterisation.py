"""Time-parameterisation within the joint limits, with ruckig (community edition).

The open-source ruckig has no intermediate waypoints, so a path is given as key poses
(:mod:`tangy_bt.motion.fit_length` chooses them) and a state-to-state segment is computed between each
pair: each segment starts and ends at rest and is time-optimal under the velocity (15 deg/s),
acceleration and jerk limits, with the joints phase-synchronised so that the arm moves along
the straight joint-space line between the two poses. Those lines are checked for
self-collision before planning: one that passes through the body goes round through the
nearest free pose of its middle, or, failing that, the key pose is left out; the way back to
rest retraces the path taken if need be, which is known to be free. The result is sampled at
the arm control rate and every sample is checked again: speed, joint limits, collisions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from ruckig import InputParameter, Result, Ruckig, RuckigError, Synchronization, Trajectory

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.errors import TangyError
from tangy_bt.motion.body import PLANNING_MARGIN, Body
from tangy_bt.motion.collision import nearest_free
from tangy_bt.safety import ARM_CONTROL_RATE_HZ, JOINT_ACCELERATION, JOINT_JERK, SafetyLimits

CHECK_STEP = math.radians(2.0)  # collision checks along a segment, at most this far apart
DETOUR_DEPTH = 3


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
                "positions": [[float(v) for v in row] for row in self.positions]}


def _segments(keys: list[np.ndarray], limits: SafetyLimits, dt: float) -> np.ndarray:
    """Samples every dt through the keys, each segment rest to rest along a straight line."""
    dofs = len(keys[0])
    otg = Ruckig(dofs)
    samples = [keys[0]]
    vmax = math.radians(limits.planning_joint_speed)
    for start, end in zip(keys, keys[1:]):
        if np.allclose(start, end):
            continue
        inp = InputParameter(dofs)
        inp.current_position, inp.target_position = list(start), list(end)
        inp.current_velocity = inp.current_acceleration = [0.0] * dofs
        inp.target_velocity = inp.target_acceleration = [0.0] * dofs
        inp.max_velocity = [vmax] * dofs
        inp.max_acceleration = [math.radians(JOINT_ACCELERATION) * limits.speed_factor] * dofs
        inp.max_jerk = [math.radians(JOINT_JERK) * limits.speed_factor] * dofs
        trajectory = _plan(otg, inp, dofs)
        steps = max(1, math.ceil(trajectory.duration / dt - 1e-9))
        for k in range(1, steps + 1):
            samples.append(np.array(trajectory.at_time(min(k * dt, trajectory.duration))[0]))
    return np.array(samples)


def _plan(otg: Ruckig, inp: InputParameter, dofs: int) -> Trajectory:
    """Phase-synchronised, so the arm moves along a straight line in joint space. Ruckig's
    numerics refuse a few such inputs outright (it raises "error in step 1"); the same move
    with its positions rounded to a nanoradian, far below any joint's resolution, plans."""
    exact = (list(inp.current_position), list(inp.target_position))
    for synchronization, digits in ((Synchronization.Phase, None), (Synchronization.Phase, 9),
                                    (Synchronization.Time, 9)):
        inp.synchronization = synchronization
        if digits is not None:
            inp.current_position, inp.target_position = ([round(v, digits) for v in q] for q in exact)
        trajectory = Trajectory(dofs)
        try:
            if otg.calculate(inp, trajectory) in (Result.Working, Result.Finished):
                return trajectory
        except RuckigError:
            otg = Ruckig(dofs)  # its state after a failed calculation is not to be trusted
    raise TangyError("the arms' planner (ruckig) could not plan a move of the gesture; "
                     "try a shorter part of the recording")


def segment_is_free(body: Body, a: np.ndarray, b: np.ndarray) -> bool:
    steps = max(1, math.ceil(float(np.max(np.abs(b - a))) / CHECK_STEP))
    return not any(body.collides(a + (b - a) * k / steps, PLANNING_MARGIN) for k in range(1, steps + 1))


def _detour(body: Body, a: np.ndarray, b: np.ndarray, depth: int) -> list[np.ndarray] | None:
    """Free poses leading from a to b (b included), or None."""
    if segment_is_free(body, a, b):
        return [b]
    if depth == 0:
        return None
    middle = nearest_free(body, (a + b) / 2, a)
    first = _detour(body, a, middle, depth - 1)
    second = _detour(body, middle, b, depth - 1) if first is not None else None
    return None if first is None or second is None else first + second


def free_path(body: Body, keys: list[np.ndarray]) -> list[np.ndarray]:
    """Key poses whose straight segments are all collision-free, from keys[0] to keys[-1]."""
    path = [keys[0]]
    for key in keys[1:-1]:
        if body.collides(key, PLANNING_MARGIN):
            continue
        way = _detour(body, path[-1], key, DETOUR_DEPTH)
        if way is not None:
            path += way
    way = _detour(body, path[-1], keys[-1], DETOUR_DEPTH)
    return path + way if way is not None else path + path[-2::-1]


def first_unsafe_step(trajectory: JointTrajectory, body: Body, limits: SafetyLimits) -> int | None:
    """The first control step outside the joint limits (Tangy's URDF's, and a real robot's own
    when ``limits`` has them) or colliding; a step faster than the
    joint speed limit raises :class:`tangy_bt.safety.SafetyViolation` (ruckig never plans one)."""
    previous = trajectory.positions[0]
    for i, q in enumerate(trajectory.positions):
        limits.check_joint_step(previous, q, trajectory.dt)
        if not body.within_limits(q) or not limits.arm_within_ranges(q) or body.collides(q):
            return i
        previous = q
    return None


#: How far (radians) a key pose may stray past a joint's range and be brought back within it:
#: learned key poses are kept to hundredths of a degree, so rounding may carry one a hair past.
KEY_POSE_TOLERANCE = math.radians(0.01)


def refuse_out_of_range(keys: list[np.ndarray], body: Body) -> None:
    """One line naming the first key pose that puts a joint outside its range: clamped without a
    word, a gesture asking for an elbow at -40 degrees would silently do nothing."""
    for number, key in enumerate(keys):
        for joint, angle, low, high in zip(ARM_JOINTS, key, body.arm_lower, body.arm_upper):
            if not low - KEY_POSE_TOLERANCE <= angle <= high + KEY_POSE_TOLERANCE:
                raise TangyError(f"key pose {number} puts {joint} at {math.degrees(angle):g}°, outside its range "
                                 f"{math.degrees(low):.0f}° to {math.degrees(high):.0f}° (docs/robot.md, "
                                 f"\"Tangy's joints\")")


def time_parameterise(keys: list[np.ndarray], body: Body, limits: SafetyLimits | None = None,
                      rate: float = ARM_CONTROL_RATE_HZ) -> JointTrajectory:
    """A checked trajectory through key poses (the first and last must be free, e.g. rest); a key
    pose outside the joint limits is refused (:func:`refuse_out_of_range`)."""
    limits = limits or SafetyLimits()
    refuse_out_of_range(keys, body)  # Tangy's own ranges: a key pose beyond them is a mistake
    keys = [body.clip(limits.clip_arm(k)) for k in keys]  # a robot's narrower ones: its arm, clipped
    trajectory = JointTrajectory(1.0 / rate, _segments(free_path(body, keys), limits, 1.0 / rate))
    bad = first_unsafe_step(trajectory, body, limits)
    if bad is not None:
        raise TangyError(f"step {bad} of the planned gesture is unsafe")  # a bug, never a guess
    return trajectory
