"""``tangy robot`` and ``tangy run --environment ros`` as an engineer bringing up a robot meets them."""

from __future__ import annotations

import subprocess
import sys

import pytest

pytest.importorskip("roslibpy")


def tangy(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True, timeout=120)


@pytest.fixture
def test_robot(bingo):
    from tangy_bt.ros import fake_robot as module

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
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(wrong), "--room", "default")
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



def test_a_robot_without_a_room_file_is_refused_in_one_line_before_it_connects(tmp_path, test_robot):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml())
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(profile),
                "--facility", str(tmp_path / "empty"))
    assert ran.returncode == 2 and len(ran.stderr.strip().splitlines()) == 1, ran.stderr
    assert "room.toml" in ran.stderr and "tangy room import-map" in ran.stderr
    assert not test_robot.server.received


@pytest.mark.parametrize("extra", [["--room", "default"], ["--room", "default", "--driver", "robot_location=laser"]])
def test_room_on_a_robot_starts_the_game_on_the_robots_own_navigation(tmp_path, test_robot, extra):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml())
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(profile),
                "--facility", str(tmp_path / "empty"), "--max-minutes", "0.05", *extra)
    assert ran.returncode == 1 and "stopped after 0.05 minutes" in ran.stderr, ran.stderr
    assert "Hi! My name is Tangy" in ran.stdout


@pytest.mark.parametrize("driver", ["navigation=sim", "navigation=planned", "robot_location=sim", "user_view=sim"])
def test_a_simulation_only_driver_on_a_robot_is_refused_in_one_line_naming_it(tmp_path, test_robot, driver):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml())
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(profile),
                "--room", "default", "--driver", driver, "--max-minutes", "0.05")
    assert ran.returncode == 2 and len(ran.stderr.strip().splitlines()) == 1, ran.stderr
    assert f"--driver {driver} works only in the simulated room" in ran.stderr


def test_check_with_the_activity_names_the_percept_it_lacks_and_a_swapped_one_is_not_asked_for(tmp_path, test_robot):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml(**{"percepts.user_view": ""}))
    found = tangy("robot", "check", str(profile), "--activity", "bingo")
    assert found.returncode == 1
    assert "missing percepts.user_view: Bingo reads it from the robot; add [percepts.user_view] to robot.toml" \
        in found.stdout
    swapped = tangy("robot", "check", str(profile), "--activity", "bingo", "--driver", "user_view=vision")
    assert swapped.returncode == 0 and "user_view" not in swapped.stdout, swapped.stdout
    # run honours the same swap: the profile's coverage lets it by, the driver says it is the simulation's
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(profile),
                "--room", "default", "--driver", "user_view=vision")
    assert ran.returncode == 2 and "--driver user_view=vision works only in the simulated room" in ran.stderr


def test_check_finds_the_joints_the_robot_lacks_and_action_types_it_has_not_installed(tmp_path, test_robot):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml(**{
        "joints.right_elbow": 'name = "elbow_flex_joint"',
        "speech": 'action = "/say"\ntype = "tangy_msgs/action/Speak"'}))
    found = tangy("robot", "check", str(profile))
    assert found.returncode == 1
    assert "missing joints.right_elbow: the robot's /joint_states has no joint 'elbow_flex_joint'" in found.stdout
    assert "wrong type speech: action /say (tangy_msgs/action/Speak): the robot has no interface " \
           "tangy_msgs/action/Speak installed" in found.stdout


def test_a_rosbridge_without_rosapi_says_to_start_it(tmp_path, test_robot):
    del test_robot.server.services["/rosapi/topics"]
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml())
    found = tangy("robot", "check", str(profile))
    assert found.returncode == 2 and len(found.stderr.strip().splitlines()) == 1, found.stderr
    assert "rosapi_node" in found.stderr


def test_a_web_server_on_the_port_is_one_line_without_the_librarys_log(tmp_path):
    import http.server
    import threading

    server = http.server.HTTPServer(("127.0.0.1", 0), http.server.SimpleHTTPRequestHandler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        profile = tmp_path / "robot.toml"
        assert tangy("robot", "template", "--out", str(profile)).returncode == 0
        profile.write_text(profile.read_text().replace("ws://robot.local:9090", f"ws://127.0.0.1:{server.server_port}"))
        found = tangy("robot", "check", str(profile))
    finally:
        server.shutdown()
    assert found.returncode == 2
    assert found.stderr.strip().splitlines() == [
        f"tangy: error: no rosbridge answers at ws://127.0.0.1:{server.server_port} "
        "(is rosbridge_server running on the robot?)"]


def test_run_refuses_a_profile_joint_the_robot_lacks_with_the_checks_line_before_the_game_starts(tmp_path, test_robot):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml(**{"joints.right_elbow": 'name = "robot_right_elbo"'}))
    found = tangy("robot", "check", str(profile), "--activity", "bingo")
    assert found.returncode == 1
    line = next(x for x in found.stdout.splitlines() if x.startswith("missing joints.right_elbow"))
    assert "has no joint 'robot_right_elbo'" in line
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(profile), "--room", "default",
                "--max-minutes", "0.5")
    assert ran.returncode == 2 and ran.stderr.strip().splitlines() == [
        f"tangy: error: the robot does not fit its profile: {line}; see 'tangy robot check'"], ran.stderr
    assert "Hi!" not in ran.stdout
    assert not [m for _, m in test_robot.server.received if m["op"] == "send_action_goal"]


def test_check_with_the_activity_says_the_game_needs_speech_as_run_does(tmp_path, test_robot):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml(speech=""))
    found = tangy("robot", "check", str(profile), "--activity", "bingo")
    assert found.returncode == 1, found.stdout
    line = ("missing speech: Bingo needs the robot's speech; add [speech] to robot.toml, or choose another speech "
            "driver with --driver speech=NAME")
    assert line in found.stdout.splitlines()
    ran = tangy("run", "bingo", "--players", "4", "--environment", "ros", "--robot", str(profile), "--room", "default")
    assert ran.returncode == 2 and ran.stderr.strip().splitlines() == [
        f"tangy: error: the robot profile does not cover the activity: {line}"], ran.stderr
    swapped = tangy("robot", "check", str(profile), "--activity", "bingo", "--driver", "speech=sim")
    assert swapped.returncode == 0 and "speech" not in swapped.stdout, swapped.stdout


def test_room_plain_on_a_robot_says_the_simulations_room_is_not_a_robots(tmp_path, test_robot):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml())
    ran = tangy("run", "bingo", "--environment", "ros", "--robot", str(profile), "--room", "plain")
    assert ran.returncode == 2 and len(ran.stderr.strip().splitlines()) == 1, ran.stderr
    assert "--room plain is the simulation's room without a map, not a robot's room" in ran.stderr
    assert not test_robot.server.received  # refused before it connects


def test_teaching_without_motion_on_a_robot_needs_no_gesture_table(tmp_path, test_robot):
    profile = tmp_path / "robot.toml"
    profile.write_text(test_robot.profile_toml(gesture=""))
    command = [sys.executable, "-m", "tangy_bt.cli", "teach", "bingo", "--store", str(tmp_path / "t.db"),
               "--teacher-id", "Robo", "--environment", "ros", "--robot", str(profile), "--room", "default"]
    refused = subprocess.run(command, input="quit\n", capture_output=True, text=True, timeout=120)
    assert refused.returncode == 2 and "missing gesture: Bingo needs the robot's gesture" in refused.stderr
    taught = subprocess.run([*command, "--skip-motion"], input="quit\n", capture_output=True, text=True, timeout=120)
    assert taught.returncode == 0, taught.stderr
