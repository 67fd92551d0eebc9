"""A robot's LaserScan as the particle filter takes it, and the one-line refusals of
``robot_location=laser`` without a map or without the robot's laser and odometry."""

from __future__ import annotations

import math
import tomllib
from types import SimpleNamespace

import numpy as np
import pytest

from tangy_bt.errors import TangyError
from tangy_bt.navigation.floor_plan import default_room
from tangy_bt.navigation.laser import MAX_RANGE
from tangy_bt.ros import profile
from tangy_bt.ros.laser import MAX_BEAMS, LaserLocaliser, scan_of


def test_beams_with_no_return_or_out_of_range_count_as_nothing_hit():
    msg = {"angle_min": -1.0, "angle_increment": 0.5, "range_min": 0.1, "range_max": 30.0,
           "ranges": [1.0, None, 0.05, 12.0, "nan"]}
    scan = scan_of(msg, (0.0, 0.0, 0.0))
    assert np.allclose(scan.angles, [-1.0, -0.5, 0.0, 0.5, 1.0])
    assert list(scan.ranges) == [1.0, MAX_RANGE, MAX_RANGE, MAX_RANGE, MAX_RANGE]


def test_a_dense_laser_is_thinned_to_the_beams_the_filter_reads_ends_kept():
    msg = {"angle_min": -2.0, "angle_increment": 4.0 / 719, "range_max": 10.0, "ranges": [2.0] * 720}
    scan = scan_of(msg, (0.0, 0.0, 0.0))
    assert len(scan.ranges) == MAX_BEAMS and scan.angles[0] == -2.0 and math.isclose(scan.angles[-1], 2.0)


@pytest.mark.parametrize("msg", [{}, {"ranges": [], "angle_min": 0.0, "angle_increment": 0.1},
                                 {"ranges": [1.0], "angle_min": "a", "angle_increment": 0.1}])
def test_a_message_that_is_no_scan_is_left_out(msg):
    assert scan_of(msg, (0.0, 0.0, 0.0)) is None


def env(plan, **tables):
    data = tomllib.loads(profile.TEMPLATE)
    data.update(tables)
    return SimpleNamespace(profile=profile.parse(data), plan=plan, link=None)


@pytest.mark.parametrize(("plan", "tables", "message"), [
    (None, {"laser": {"topic": "/scan", "type": "sensor_msgs/msg/LaserScan"},
            "odometry": {"topic": "/odom", "type": "nav_msgs/msg/Odometry"}}, "run with --room FILE"),
    (default_room(), {"laser": {"topic": "/scan", "type": "sensor_msgs/msg/LaserScan"}},
     "robot_location=laser needs the robot's [laser] (sensor_msgs/LaserScan) and [odometry]"),
])
def test_laser_localisation_without_a_map_or_its_topics_is_one_line(plan, tables, message):
    with pytest.raises(TangyError, match=message.replace("[", r"\[").replace("(", r"\(").replace(")", r"\)")):
        LaserLocaliser(env(plan, **tables), np.random.default_rng(0))


def test_a_laser_topic_of_another_type_is_refused_when_the_profile_is_read():
    with pytest.raises(TangyError, match="laser.type must be sensor_msgs/LaserScan or sensor_msgs/msg/LaserScan"):
        env(None, laser={"topic": "/scan", "type": "sensor_msgs/msg/PointCloud2"})
