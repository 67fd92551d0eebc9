"""``tangy robot`` and ``tangy run --environment ros`` as an engineer bringing up a robot meets them."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("roslibpy")
HERE = Path(__file__).resolve().parents[1] / "ros"


def tangy(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True, timeout=120)


@pytest.fixture
def test_robot(bingo):
    spec = importlib.util.spec_from_file_location("rosbridge_robot_cli", HERE / "rosbridge_robot.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    robot = module.SimulatedRobot(ros=2)
    robot.start()
    robot.attach(module.standalone_room(bingo))
    yield robot
    robot.close()


def test_template_writes_a_profile_and_never_overwrites(tmp_path):
    out = tmp_path / "robot.toml"
    assert tangy("robot", "template", "--out", str(out)).returncode == 0
    again = tangy("robot", "template", "--out", str(out))
    assert again.returncode == 2 and "nothing was overwritten" in again.stderr


def test_check_lists_what_the_robot_has_and_what_it_lacks(tmp_path, test_robot):
    good = tmp_path / "robot.toml"
    good.write_text(test_robot.profile_toml())
    found = tangy("robot", "check", str(good))
    assert found.returncode == 0, found.stdout + found.stderr
    assert "ok navigation: action /navigate_to_pose (nav2_msgs/action/NavigateToPose)" in found.stdout
    wrong = tmp_path / "wrong.toml"
    wrong.write_text(test_robot.profile_toml(**{
        "tablet": 'topic = "/amcl_pose"\ntype = "std_msgs/String"',
        "navigation": 'action = "/drive"\ntype = "nav2_msgs/action/NavigateToPose"'}))
    found = tangy("robot", "check", str(wrong))
    assert found.returncode == 1
    assert ("wrong type tablet: topic /amcl_pose (std_msgs/String): the robot's topic is a "
            "geometry_msgs/msg/PoseWithCovarianceStamped") in found.stdout
    assert "missing navigation: action /drive (nav2_msgs/action/NavigateToPose): the robot has no such action server" \
        in found.stdout


def test_run_refuses_a_robot_that_does_not_fit_its_profile_before_anything_moves(tmp_path, test_robot):
    wrong = tmp_path / "wrong.toml"
    wrong.write_text(test_robot.profile_toml(tablet='topic = "/amcl_pose"\ntype = "std_msgs/String"'))
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(wrong))
    assert ran.returncode == 2
    assert ran.stderr.strip().splitlines() == [
        "tangy: error: the robot does not fit its profile: wrong type tablet: topic /amcl_pose (std_msgs/String): "
        "the robot's topic is a geometry_msgs/msg/PoseWithCovarianceStamped; see 'tangy robot check'"]
    assert not [m for _, m in test_robot.server.received if m["op"] in ("send_action_goal", "publish")]


def test_run_with_a_joint_tangy_lacks_is_one_line_and_connects_to_nothing(tmp_path):
    bad = tmp_path / "robot.toml"
    assert tangy("robot", "template", "--out", str(bad)).returncode == 0
    bad.write_text(bad.read_text().replace("[joints.right_elbow]", "[joints.right_wrist]"))
    ran = tangy("run", "bingo", "--environment", "ros", "--robot", str(bad))
    assert ran.returncode == 2 and len(ran.stderr.strip().splitlines()) == 1
    assert "joints.right_wrist: Tangy's URDF has no joint 'right_wrist'" in ran.stderr
