"""Tangy's arm joints as a gesture author needs them — name, limits, speed and which way is
positive — read from ``tangy.urdf``, so the table in ``docs/robot.md`` is generated, never
copied (a test checks the two agree).

Which way is positive is worked out from each joint's axis, not written by hand: at rest (arms
hanging, every joint at 0) a positive turn moves the hand the way ``axis × arm`` points (the
forearm bent forward for the shoulder's yaw, which turns about the hanging arm). Tangy's frame:
x to its left, y up, z forward.

    python -m tangy_bt.motion.joints     # prints the table for docs/robot.md
"""

from __future__ import annotations

import math
from importlib import resources
from xml.etree import ElementTree

import numpy as np

from tangy_bt.behavior import ARM_JOINTS

#: Where each direction of Tangy's frame points, in words.
_DIRECTIONS = {(1, 0, 0): "to Tangy's left", (-1, 0, 0): "to Tangy's right", (0, 1, 0): "up",
               (0, -1, 0): "down", (0, 0, 1): "forward", (0, 0, -1): "backward"}
_HANGING, _FORWARD = np.array([0.0, -1.0, 0.0]), np.array([0.0, 0.0, 1.0])


def _direction(vector: np.ndarray) -> str:
    return _DIRECTIONS[tuple(int(round(v)) for v in vector / np.linalg.norm(vector))]


def joint_rows() -> list[tuple[str, float, float, float, str]]:
    """Each arm joint gestures use: name, lower and upper limit (degrees), top speed (degrees
    per second), and where a positive angle moves the hand from rest."""
    urdf = ElementTree.fromstring((resources.files("tangy_bt.robot_model") / "tangy.urdf").read_text())
    joints = {j.get("name"): j for j in urdf.iter("joint")}
    rows = []
    for name in ARM_JOINTS:
        joint = joints[name]
        limit = joint.find("limit")
        axis = np.array([float(v) for v in joint.find("axis").get("xyz").split()])  # type: ignore[union-attr]
        arm = _FORWARD if name.endswith("_yaw") else _HANGING
        moves = _direction(np.cross(axis, arm))
        rows.append((name, math.degrees(float(limit.get("lower"))), math.degrees(float(limit.get("upper"))),  # type: ignore[union-attr,arg-type]
                     math.degrees(float(limit.get("velocity"))),  # type: ignore[union-attr,arg-type]
                     f"the hand {moves}" + (" (forearm bent forward)" if name.endswith("_yaw") else "")))
    return rows


def joint_table() -> str:
    """The Markdown table of :func:`joint_rows`, as ``docs/robot.md`` has it."""
    lines = ["| joint | from ° | to ° | at most °/s | a positive angle moves |", "|---|---|---|---|---|"]
    lines += [f"| `{name}` | {low:.0f} | {high:.0f} | {speed:.0f} | {moves} |"
              for name, low, high, speed, moves in joint_rows()]
    return "\n".join(lines)


if __name__ == "__main__":
    print(joint_table())
