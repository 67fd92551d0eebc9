"""Localising a ROS robot on the laptop: its ``sensor_msgs/LaserScan`` and ``nav_msgs/Odometry``
into the same particle filter the simulated room's base uses (:mod:`tangy_bt.navigation.localization`),
against the room's map (``--room``). For a robot with a laser but no localisation of its own
(Pepper's lasers, a custom base); a robot running AMCL gives its pose as ``/amcl_pose`` instead.

The robot starts at the room's front, facing the residents, as in the simulated room. The
odometry's frame does not matter: only the motion between two odometry poses moves the
particles. The laser is taken to be at the base's centre, facing forward. Messages are kept
as they come (on the transport's thread); the filter moves on the tick that asks where the
robot is, once per new odometry pose and once per new scan.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from tangy_bt.errors import TangyError
from tangy_bt.navigation.laser import MAX_RANGE, Scan
from tangy_bt.ros.latest import Latest
from tangy_bt.ros.messages import planar_pose

if TYPE_CHECKING:
    from tangy_bt.ros.environment import RosEnvironment

#: Beams kept from a scan: the filter reads every fifth of the simulated laser's 121, and a real
#: laser's 700+ beams would cost the tick for no better fix.
MAX_BEAMS = 121


def scan_of(msg: dict[str, Any], pose: tuple[float, float, float]) -> Scan | None:
    """The scan as the filter takes it (beams with no return at :data:`MAX_RANGE`), or None for
    a message that is not a usable scan."""
    ranges, start, step = msg.get("ranges"), msg.get("angle_min"), msg.get("angle_increment")
    if not isinstance(ranges, list) or not ranges or not all(isinstance(v, int | float) for v in (start, step)):
        return None
    low, high = msg.get("range_min", 0.0), msg.get("range_max", MAX_RANGE)
    values = np.array([v if isinstance(v, int | float) else math.inf for v in ranges], dtype=float)
    angles = start + step * np.arange(len(values))
    keep = np.linspace(0, len(values) - 1, min(len(values), MAX_BEAMS)).round().astype(int)
    values, angles = values[keep], angles[keep]
    no_return = ~np.isfinite(values) | (values < low) | (values >= min(high, MAX_RANGE))
    return Scan(pose, angles, np.where(no_return, MAX_RANGE, values))


class LaserLocaliser:
    def __init__(self, env: RosEnvironment, rng: np.random.Generator) -> None:
        from tangy_bt.navigation.localization import ParticleFilter
        from tangy_bt.navigation.room_grid import from_room

        profile = env.profile
        if env.plan is None:
            raise TangyError("robot_location=laser localises the robot on the room's map: run with --room FILE "
                             "or --room default")
        if profile.laser is None or profile.odometry is None:
            raise TangyError("robot_location=laser needs the robot's [laser] (sensor_msgs/LaserScan) and "
                             "[odometry] (nav_msgs/Odometry) in its profile")
        x, y, heading = env.plan.front
        self.filter = ParticleFilter(from_room(env.plan), (x, y, math.radians(heading)), rng)
        self.scans = Latest(env.link, profile.laser)
        self.odometry = Latest(env.link, profile.odometry, planar_pose)
        self._odometry_at: tuple[float, float, float] | None = None
        self._scans_used = 0

    def pose(self) -> tuple[float, float, float]:
        """Where the robot is now, by the filter: (x, y, heading) in the room."""
        from tangy_bt.navigation.localization import odometry_step

        at = self.odometry.get()
        if at is not None and at != self._odometry_at:
            if self._odometry_at is not None:
                self.filter.predict(*odometry_step(self._odometry_at, at))
            self._odometry_at = at
        msg = self.scans.get()
        if self.scans.heard != self._scans_used:
            self._scans_used = self.scans.heard
            scan = scan_of(msg, self.filter.estimate())
            if scan is not None:
                self.filter.update(scan)
        return self.filter.estimate()
