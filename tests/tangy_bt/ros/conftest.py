"""The fake robot (:mod:`tangy_bt.ros.fake_robot`) that the bridge's tests play against."""

from __future__ import annotations

import pytest

from tangy_bt.ros import fake_robot


@pytest.fixture(scope="session")
def rosbridge_robot():
    """The module: SimulatedRobot, RosbridgeServer, standalone_room."""
    return fake_robot


@pytest.fixture
def robot(rosbridge_robot, bingo):
    """A ROS 2 robot alone on the wire, a four-player Bingo room behind it, on its own clock."""
    robot = rosbridge_robot.SimulatedRobot(ros=2)
    robot.start()
    robot.attach(rosbridge_robot.standalone_room(bingo))
    yield robot
    robot.close()
