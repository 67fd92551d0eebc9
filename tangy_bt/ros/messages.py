"""Tangy's commands as ROS messages (rosbridge JSON), for ROS 1 and ROS 2 spellings."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.errors import TangyError
from tangy_bt.ros.profile import JointMap


def duration(seconds: float, ros: int) -> dict[str, int]:
    whole = int(math.floor(seconds))
    part = int(round((seconds - whole) * 1e9))
    return {"secs": whole, "nsecs": part} if ros == 1 else {"sec": whole, "nanosec": part}


def seconds(value: dict[str, int]) -> float:
    return value.get("sec", value.get("secs", 0)) + value.get("nanosec", value.get("nsecs", 0)) / 1e9


def joint_trajectory(dt: float, positions: np.ndarray, joints: Sequence[JointMap], ros: int) -> dict[str, Any]:
    """A ``control_msgs/FollowJointTrajectory`` goal: Tangy's samples (every ``dt`` s, in
    :data:`ARM_JOINTS` order) mapped onto the robot's joints; joints the profile does not map
    are left out (the robot has no such joint)."""
    columns = [ARM_JOINTS.index(j.tangy) for j in joints if j.tangy in ARM_JOINTS]
    mapped = [j for j in joints if j.tangy in ARM_JOINTS]
    points = [{"positions": [m.to_robot(float(row[c])) for m, c in zip(mapped, columns)],
               "time_from_start": duration(i * dt, ros)} for i, row in enumerate(positions)]
    return {"trajectory": {"joint_names": [m.robot for m in mapped], "points": points}}


ZERO_TWIST = {"linear": {"x": 0.0, "y": 0.0, "z": 0.0}, "angular": {"x": 0.0, "y": 0.0, "z": 0.0}}


def zero_velocity(stamped: bool, ros: int, now: float) -> dict[str, Any]:
    """The stop's zero velocity: a ``Twist``, or a ``TwistStamped`` stamped ``now`` (wall-clock
    seconds), so a controller that drops stale commands does not drop the stop."""
    if not stamped:
        return ZERO_TWIST
    return {"header": {"stamp": duration(now, ros), "frame_id": ""}, "twist": ZERO_TWIST}


def pose_stamped(pose: tuple[float, float, float], frame: str) -> dict[str, Any]:
    x, y, heading = pose
    return {"header": {"frame_id": frame},
            "pose": {"position": {"x": x, "y": y, "z": 0.0},
                     "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(heading / 2), "w": math.cos(heading / 2)}}}


def navigation_goal(pose: tuple[float, float, float], frame: str, ros: int) -> dict[str, Any]:
    """``nav2_msgs/NavigateToPose`` (ROS 2) or ``move_base_msgs/MoveBase`` (ROS 1)."""
    stamped = pose_stamped(pose, frame)
    return {"target_pose": stamped} if ros == 1 else {"pose": stamped, "behavior_tree": ""}


def planar_pose(msg: dict[str, Any]) -> tuple[float, float, float]:
    """x, y and heading from a ``PoseWithCovarianceStamped`` (or a ``PoseStamped``)."""
    pose = msg.get("pose", {})
    pose = pose.get("pose", pose)
    p, q = pose.get("position", {}), pose.get("orientation", {})
    heading = math.atan2(2 * (q.get("w", 1.0) * q.get("z", 0.0) + q.get("x", 0.0) * q.get("y", 0.0)),
                         1 - 2 * (q.get("y", 0.0) ** 2 + q.get("z", 0.0) ** 2))
    return (float(p.get("x", 0.0)), float(p.get("y", 0.0)), heading)


def occupancy_grid(msg: dict[str, Any], where: str) -> Any:
    """A ``nav_msgs/OccupancyGrid`` as the room's map (a
    :class:`tangy_bt.navigation.grid.OccupancyGrid`): -1 unknown, and ROS's 0-100 occupancy
    through map_saver's thresholds. ``where`` names the topic in the one-line refusal."""
    from tangy_bt.navigation.grid import (
        FREE,
        FREE_THRESH,
        MAX_MAP_CELLS,
        OCCUPIED,
        OCCUPIED_THRESH,
        UNKNOWN,
        OccupancyGrid,
    )

    info = msg.get("info") if isinstance(msg.get("info"), dict) else {}
    width, height, resolution = info.get("width"), info.get("height"), info.get("resolution")
    data = msg.get("data")
    if not (isinstance(width, int) and isinstance(height, int) and width > 0 and height > 0):
        raise TangyError(f"{where}: the map has no width and height")
    if width * height > MAX_MAP_CELLS:
        raise TangyError(f"{where}: the map is {width} x {height} cells; a map may have at most {MAX_MAP_CELLS}")
    if not isinstance(resolution, int | float) or not 0 < resolution <= 10:
        raise TangyError(f"{where}: the map's resolution must be metres per cell above 0 (at most 10), "
                         f"not {resolution!r}")
    if not isinstance(data, list) or len(data) != width * height:
        raise TangyError(f"{where}: the map's data is not its {width} x {height} cells")
    try:
        values = np.array(data, dtype=float).reshape(height, width)
    except (TypeError, ValueError):
        raise TangyError(f"{where}: the map's cells are not numbers") from None
    cells = np.full(values.shape, UNKNOWN, dtype=np.int8)
    cells[values >= OCCUPIED_THRESH * 100] = OCCUPIED
    cells[(values >= 0) & (values <= FREE_THRESH * 100)] = FREE
    x, y, heading = planar_pose({"pose": info.get("origin", {})})
    return OccupancyGrid(cells, float(resolution), (x, y, heading))
