"""Gestures of a sensible length: a human's seconds become the robot's seconds, not minutes.

At 15 °/s a person's wave, done at the speed people wave, takes the robot 20–45 times as long.
A learned gesture therefore gets a time budget — twice its demonstrated segment, or 10 s if that
is longer, unless the caregiver asks otherwise — and is fitted to it two ways:

* keep fewer key poses, the ones that matter most (the order in which Ramer–Douglas–Peucker
  would add them: the pose farthest from the path drawn so far comes first);
* scale the kept poses toward the rest pose (all joints 0), which shortens every move.

Dropping a pose loses a detail; shrinking loses the whole gesture's size. So poses go first,
until keeping the rest would need them shrunk below half their size; then the amplitude gives.
How far the result strays from the retargeted demonstration is measured for the caregiver
(mean and worst joint-angle difference, pose by pose). Durations are estimated from ruckig's
own rest-to-rest profile (phase-synchronised joints all share one limit, so a segment's time is
a function of its largest joint move alone); the caller plans the chosen poses for real.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from ruckig import InputParameter, Ruckig, Trajectory

from tangy_bt.motion.bounds import MIN_GESTURE_SECONDS as MIN_SECONDS
from tangy_bt.safety import JOINT_ACCELERATION, JOINT_JERK, SafetyLimits

#: A pose closer than this to the path through the others is not a key pose (largest joint deviation).
KEY_TOLERANCE = math.radians(8.0)
#: Poses are dropped before the amplitude falls below this share of what was shown.
MIN_AMPLITUDE = 0.5
_TABLE_STEP = math.radians(0.25)
_TABLE_RANGE = math.radians(400.0)


def budget(demonstrated: float, max_seconds: float | None = None) -> float:
    """How long the robot's gesture may last: ``max_seconds`` if asked, else 2× the demonstrated
    segment or 10 s, whichever is longer."""
    if max_seconds is not None:
        return max(MIN_SECONDS, max_seconds)
    return max(10.0, 2.0 * demonstrated)


@lru_cache(maxsize=8)
def _segment_table(speed: float, acceleration: float, jerk: float) -> tuple[np.ndarray, np.ndarray]:
    """Rest-to-rest time for a one-joint move of each distance (radians), from ruckig."""
    otg, distances = Ruckig(1), np.arange(0.0, _TABLE_RANGE, _TABLE_STEP)
    times = np.zeros_like(distances)
    for i, d in enumerate(distances[1:], start=1):
        inp = InputParameter(1)
        inp.current_position, inp.target_position = [0.0], [float(d)]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = [speed], [acceleration], [jerk]
        trajectory = Trajectory(1)
        otg.calculate(inp, trajectory)
        times[i] = trajectory.duration
    return distances, times


def duration(keys: np.ndarray, limits: SafetyLimits | None = None) -> float:
    """Seconds to move through ``keys`` (rows of joint angles, radians), stopping at each."""
    limits = limits or SafetyLimits()
    distances, times = _segment_table(math.radians(limits.planning_joint_speed),
                                      math.radians(JOINT_ACCELERATION) * limits.speed_factor,
                                      math.radians(JOINT_JERK) * limits.speed_factor)
    moves = np.max(np.abs(np.diff(keys, axis=0)), axis=1)
    return float(np.sum(np.interp(moves[moves > 1e-9], distances, times)))


def ranked_poses(path: np.ndarray, tolerance: float = KEY_TOLERANCE) -> list[int]:
    """Indices of ``path``'s key poses, most important first. The robot's gesture starts and ends
    at rest, so importance is measured from there: first the pose farthest from rest (largest
    joint deviation), then each time the pose farthest from the straight lines through rest and
    the poses chosen so far (Ramer–Douglas–Peucker's order), until every pose left is within
    ``tolerance`` of those lines."""
    padded = np.vstack([np.zeros((1, path.shape[1])), path, np.zeros((1, path.shape[1]))])
    ranked: list[int] = []
    heap: list[tuple[float, int, int, int]] = []

    def push(a: int, b: int) -> None:
        if b - a < 2:
            return
        t = np.linspace(0, 1, b - a + 1)[1:-1, None]
        deviation = np.max(np.abs(padded[a + 1:b] - (padded[a] + t * (padded[b] - padded[a]))), axis=1)
        worst = int(np.argmax(deviation))
        heapq.heappush(heap, (-float(deviation[worst]), a + 1 + worst, a, b))

    push(0, len(padded) - 1)
    while heap:
        deviation, middle, a, b = heapq.heappop(heap)
        if ranked and -deviation <= tolerance:
            break  # the rest lie on the lines already drawn: no stop of the arm is worth them
        ranked.append(middle - 1)
        push(a, middle)
        push(middle, b)
    return ranked


@dataclass(frozen=True)
class Fitted:
    """The key poses chosen (indices into the demonstration), the amplitude scale (1: as shown),
    and how far the result strays from the retargeted demonstration (degrees, over every
    joint of every pose)."""

    indices: tuple[int, ...]
    scale: float
    estimated_seconds: float
    mean_error: float
    worst_error: float


def errors(path: np.ndarray, indices: list[int], scale: float) -> tuple[float, float]:
    """Joint-angle difference, pose by pose, between the demonstration and the path the arm
    takes: from rest, along straight joint-space lines through the scaled key poses, to rest."""
    frames = np.arange(len(path))
    xp = [-1, *indices, len(path)]
    approx = np.stack([np.interp(frames, xp, [0.0, *(scale * path[indices, j]), 0.0])
                       for j in range(path.shape[1])], axis=1)
    error = np.degrees(np.abs(approx - path))
    return float(error.mean()), float(error.max())


def _largest_scale(keys: np.ndarray, seconds: float, limits: SafetyLimits | None) -> float:
    """The largest amplitude scale (≤ 1) at which rest → keys → rest fits in ``seconds``."""
    rest = np.zeros((1, keys.shape[1]))

    def fits(scale: float) -> bool:
        return duration(np.vstack([rest, scale * keys, rest]), limits) <= seconds

    if fits(1.0):
        return 1.0
    low, high = 0.0, 1.0
    for _ in range(30):
        middle = (low + high) / 2
        low, high = (middle, high) if fits(middle) else (low, middle)
    return low


def fit(path: np.ndarray, seconds: float, limits: SafetyLimits | None = None) -> Fitted:
    """The version of ``path`` (retargeted poses, radians) that lasts ``seconds`` rest to rest:
    as many of the most important poses as fit at no less than :data:`MIN_AMPLITUDE` of the
    shown amplitude (all of them at full amplitude if they fit); if even the single most
    important pose needs more shrinking than that, that pose, scaled to fit."""
    ranked = ranked_poses(path)
    rest = np.zeros((1, path.shape[1]))

    def scale_for(count: int) -> float:
        return _largest_scale(path[sorted(ranked[:count])], seconds, limits)

    if scale_for(len(ranked)) >= 1.0:
        count = len(ranked)
    else:  # the scale needed falls as poses are added: find the most that keep MIN_AMPLITUDE
        low, high = 1, len(ranked)
        while low < high:
            middle = (low + high + 1) // 2
            low, high = (middle, high) if scale_for(middle) >= MIN_AMPLITUDE else (low, middle - 1)
        count = low
    indices = sorted(ranked[:count])
    scale = scale_for(count)
    mean, worst = errors(path, indices, scale)
    return Fitted(tuple(indices), scale, duration(np.vstack([rest, scale * path[indices], rest]), limits), mean, worst)
