"""The rosbridge robot for tests (``rosbridge_robot.py``), loaded by path (tests are not a package)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent


def _load() -> object:
    if "rosbridge_robot" not in sys.modules:
        spec = importlib.util.spec_from_file_location("rosbridge_robot", HERE / "rosbridge_robot.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules["rosbridge_robot"] = module
        spec.loader.exec_module(module)
    return sys.modules["rosbridge_robot"]


@pytest.fixture(scope="session")
def rosbridge_robot():
    """The module: SimulatedRobot, RosbridgeServer, standalone_room."""
    return _load()


@pytest.fixture
def robot(rosbridge_robot, bingo):
    """A ROS 2 robot alone on the wire, a four-player Bingo room behind it, on its own clock."""
    robot = rosbridge_robot.SimulatedRobot(ros=2)
    robot.start()
    robot.attach(rosbridge_robot.standalone_room(bingo))
    yield robot
    robot.close()
