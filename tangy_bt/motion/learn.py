"""Learning a gesture from a demonstration: the whole pipeline, one call."""

from __future__ import annotations

import math

import numpy as np

from tangy_bt.behavior import ARM_JOINTS, Gesture
from tangy_bt.motion.body import Body, planning_body
from tangy_bt.motion.collision import repair
from tangy_bt.motion.filtering import clean
from tangy_bt.motion.retarget import retarget
from tangy_bt.motion.skeleton import SkeletonClip
from tangy_bt.motion.time_parameterisation import JointTrajectory, key_poses, time_parameterise
from tangy_bt.safety import ARM_CONTROL_RATE_HZ, SafetyLimits


def resample(clip: SkeletonClip, fps: float, start: float = 0.0, end: float | None = None) -> SkeletonClip:
    """The clip between ``start`` and ``end`` seconds, linearly resampled to ``fps``."""
    times = np.arange(clip.frames) / clip.fps
    stop = times[-1] if end is None else min(end, times[-1])
    wanted = np.arange(max(0.0, start), stop + 1e-9, 1.0 / fps)
    if len(wanted) < 2:
        wanted = np.array([times[0], times[-1]])
    positions = {k: np.stack([np.interp(wanted, times, v[:, d]) for d in range(3)], axis=1)
                 for k, v in clip.positions.items()}
    return SkeletonClip(fps, positions)


def retargeted_poses(clip: SkeletonClip, body: Body, *, start: float = 0.0, end: float | None = None) -> np.ndarray:
    """Per control step: filtered, retargeted to Tangy, within joint limits, collision-free."""
    cleaned = resample(clean(clip), ARM_CONTROL_RATE_HZ, start, end)
    return repair(body, np.array([body.clip(q) for q in retarget(cleaned)]))


def learn_gesture(clip: SkeletonClip, name: str, *, body: Body | None = None, limits: SafetyLimits | None = None,
                  start: float = 0.0, end: float | None = None) -> tuple[Gesture, JointTrajectory]:
    """A gesture (key poses, degrees) and the checked trajectory the arms will execute."""
    body = body or planning_body()
    poses = retargeted_poses(clip, body, start=start, end=end)
    keys = [poses[i] for i in key_poses(poses)]
    gesture = Gesture(name, tuple({j: round(math.degrees(v), 2) for j, v in zip(ARM_JOINTS, q)} for q in keys))
    return gesture, gesture_trajectory(gesture, body, limits)


def gesture_trajectory(gesture: Gesture, body: Body, limits: SafetyLimits | None = None) -> JointTrajectory:
    """From rest, through the gesture's key poses, back to rest: checked at every control step."""
    keys = [np.radians(np.array(p)) for p in gesture.poses()]
    return time_parameterise(keys, body, limits)
