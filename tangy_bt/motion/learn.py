"""Learning a gesture from a demonstration: the whole pipeline, one call."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tangy_bt.behavior import ARM_JOINTS, Gesture
from tangy_bt.errors import TangyError
from tangy_bt.motion.body import Body, planning_body
from tangy_bt.motion.bounds import check_segment
from tangy_bt.motion.collision import repair
from tangy_bt.motion.filtering import clean
from tangy_bt.motion.fit_length import Fitted, budget, errors, fit
from tangy_bt.motion.retarget import retarget
from tangy_bt.motion.skeleton import SkeletonClip
from tangy_bt.motion.time_parameterisation import JointTrajectory, first_unsafe_step, time_parameterise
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


@dataclass(frozen=True)
class LearnedGesture:
    """What a demonstration became, and what the caregiver is shown about it: how long the
    demonstrated segment was, the robot's length and its budget, and how faithful it stayed."""

    gesture: Gesture
    trajectory: JointTrajectory
    #: The retargeted demonstration at the arm control rate (radians): what the robot was shown.
    demonstration: np.ndarray
    demonstrated_seconds: float
    budget_seconds: float
    fitted: Fitted

    @property
    def seconds(self) -> float:
        return self.trajectory.duration

    def summary(self) -> str:
        kept = f"{len(self.fitted.indices)} key poses"
        amplitude = "" if self.fitted.scale >= 0.999 else f", {self.fitted.scale:.0%} of the shown amplitude"
        return (f"{self.seconds:.1f} s on Tangy for {self.demonstrated_seconds:.1f} s shown (at most "
                f"{self.budget_seconds:.0f} s): {kept}{amplitude}; joint angles within {self.fitted.mean_error:.0f}° "
                f"of the demonstration on average, {self.fitted.worst_error:.0f}° at worst")


def learn_gesture(clip: SkeletonClip, name: str, *, body: Body | None = None, limits: SafetyLimits | None = None,
                  start: float = 0.0, end: float | None = None, max_seconds: float | None = None) -> LearnedGesture:
    """A gesture (key poses, degrees) fitted to its time budget (:mod:`tangy_bt.motion.fit_length`),
    and the checked trajectory the arms will execute."""
    start, end = check_segment((clip.frames - 1) / clip.fps, clip.fps, start, end, max_seconds)
    body = body or planning_body()
    poses = retargeted_poses(clip, body, start=start, end=end)
    shown = (len(poses) - 1) / ARM_CONTROL_RATE_HZ
    seconds = budget(shown, max_seconds)
    fitted = fit(poses, seconds - _SAMPLING_MARGIN, limits)
    scale = fitted.scale
    for _ in range(_REPLANS):
        gesture = _gesture(name, [scale * poses[i] for i in fitted.indices])
        trajectory = gesture_trajectory(gesture, body, limits)
        if trajectory.duration <= seconds:
            break
        scale *= 0.95 * seconds / trajectory.duration  # a detour round the body made it longer
    else:
        raise TangyError(f"could not fit the gesture into {seconds:.0f} s; ask for longer")
    if scale != fitted.scale:
        mean, worst = errors(poses, list(fitted.indices), scale)
        fitted = dataclasses.replace(fitted, scale=scale, mean_error=mean, worst_error=worst)
    return LearnedGesture(gesture, trajectory, poses, shown, seconds, fitted)


_REPLANS = 8
#: Planned samples fall on the control period, a little after the estimate's exact end.
_SAMPLING_MARGIN = 0.25


def _gesture(name: str, keys: list[np.ndarray]) -> Gesture:
    return Gesture(name, tuple({j: round(math.degrees(float(v)), 2) for j, v in zip(ARM_JOINTS, q)} for q in keys))


def gesture_trajectory(gesture: Gesture, body: Body, limits: SafetyLimits | None = None,
                       start: Sequence[float] | None = None) -> JointTrajectory:
    """From rest, through the gesture's key poses, back to rest: checked at every control step;
    a refusal names the gesture, whose key poses are numbered from 1 (0 is the rest before them).

    ``start`` (radians, ARM_JOINTS order): where a real arm is now, when that is not rest. The
    trajectory then begins exactly there, with a move to rest timed like every other segment
    (a controller told to begin elsewhere would jump). An arm outside the joint limits or in
    collision is refused rather than clipped, since clipping would be that jump."""
    keys = [np.radians(np.array(p)) for p in gesture.poses()]
    if start is not None:
        here = np.asarray(start, dtype=float)
        if first_unsafe_step(JointTrajectory(1.0, here[np.newaxis]), body, limits or SafetyLimits()) is not None:
            raise TangyError("the arm is outside its joint limits or against the body ("
                             + ", ".join(f"{j} {math.degrees(v):.0f}°" for j, v in zip(ARM_JOINTS, here))
                             + "): move it back towards rest before a gesture")
        keys = [here, *keys]
    try:
        return time_parameterise(keys, body, limits)
    except TangyError as exc:
        raise TangyError(f"gesture {gesture.name!r}: {exc}") from None
