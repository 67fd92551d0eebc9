"""Geometric inverse kinematics from a demonstrator's arms to Tangy's (paper Sect. 3.1.3, [20]).

Each frame, the demonstrator's upper-arm and forearm directions are expressed in their own
body frame (left = right shoulder → left shoulder, up = hips → neck, forward = left × up),
so only directions matter: a short or a tall teacher gives the same gesture. Tangy's arm then
takes the shoulder pitch and roll that point its upper arm the same way, the shoulder yaw that
puts the elbow's bend in the same plane, and the same elbow angle:

    upper arm = Rx(-pitch) · Rz(m·roll) · (0, -1, 0)     (x left, y up, z forward;
                                                          m = -1 right arm, +1 left arm)

Where an angle is undefined (arm straight out sideways, elbow straight), the previous frame's
value is kept, which keeps the motion continuous.
"""

from __future__ import annotations

import numpy as np

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.motion.skeleton import SkeletonClip

SINGULAR = 1e-3
PITCH_LIMITS = (-0.8, 3.05)  # as in tangy.urdf
ROLL_LIMITS = (-0.35, 2.6)


def _outside(value: float, limits: tuple[float, float]) -> float:
    return max(0.0, limits[0] - value, value - limits[1])
STRAIGHT_ELBOW = np.radians(8)


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 1e-12)


def body_frames(clip: SkeletonClip) -> np.ndarray:
    """frames x 3 x 3: rows are the demonstrator's left, up and forward axes (right-handed)."""
    p = clip.positions
    left = _unit(p["left_shoulder"] - p["right_shoulder"])
    up = p["neck"] - p["hips"]
    up = _unit(up - np.sum(up * left, axis=1, keepdims=True) * left)
    forward = np.cross(left, up)
    return np.stack([left, up, forward], axis=1)


def _rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def arm_angles(upper: np.ndarray, fore: np.ndarray, side: str, previous: np.ndarray) -> np.ndarray:
    """(pitch, roll, yaw, elbow) in radians for unit directions in Tangy's frame.

    The chain (see tangy.urdf): F = Rx(-pitch) · Rz(m·roll) points the upper arm, yaw turns it
    about itself, and the forearm bends from the upper arm towards F · Ry(-m·yaw) · z, where m is
    -1 for the right arm and +1 for the left.
    """
    m = -1.0 if side == "right" else 1.0
    pitch, roll, yaw, _ = previous
    roll = float(np.arcsin(np.clip(m * upper[0], -1, 1)))
    if np.hypot(upper[1], upper[2]) > SINGULAR:
        pitch = float(np.arctan2(upper[2], -upper[1]))
    # (pitch + pi, pi - roll) points the upper arm the same way: take the one the joints allow,
    # nearest the previous frame.
    flipped = (float(np.angle(np.exp(1j * (pitch + np.pi)))), float(np.pi - roll))
    pitch, roll = min(((pitch, roll), flipped), key=lambda pr: (
        _outside(pr[0], PITCH_LIMITS) + _outside(pr[1], ROLL_LIMITS),
        abs(pr[0] - previous[0]) + abs(pr[1] - previous[1])))
    elbow = float(np.arccos(np.clip(upper @ fore, -1, 1)))
    if elbow > STRAIGHT_ELBOW:
        frame = _rx(-pitch) @ _rz(m * roll)
        bend = _unit(fore - (fore @ upper) * upper)
        yaw = float(np.arctan2(-m * (bend @ frame[:, 0]), bend @ frame[:, 2]))
    return np.array([pitch, roll, yaw, elbow])


def retarget(clip: SkeletonClip) -> np.ndarray:
    """frames x 8 joint angles (radians) in the order of :data:`tangy_bt.behavior.ARM_JOINTS`."""
    frames = body_frames(clip)
    p = clip.positions
    out = np.zeros((clip.frames, len(ARM_JOINTS)))
    previous = {"left": np.zeros(4), "right": np.zeros(4)}
    for i in range(clip.frames):
        to_body = frames[i]
        for side, offset in (("left", 0), ("right", 4)):
            upper = _unit(to_body @ (p[f"{side}_elbow"][i] - p[f"{side}_shoulder"][i]))
            fore = _unit(to_body @ (p[f"{side}_wrist"][i] - p[f"{side}_elbow"][i]))
            previous[side] = arm_angles(upper, fore, side, previous[side])
            out[i, offset:offset + 4] = previous[side]
    return out
