"""What the app's *Robot* choice says after checking the facility's robot: ready, the first
thing missing, or why it cannot be reached — in one sentence each."""

from __future__ import annotations

import pytest

from tangy_bt.ros.check import in_words

pytest.importorskip("roslibpy")


def test_a_robot_with_all_its_profile_names_is_ready(robot, tmp_path):
    profile = tmp_path / "robot.toml"
    profile.write_text(robot.profile_toml())
    ready, words = in_words(profile)
    assert ready and words.startswith("The robot is ready: all ") and "topics and actions" in words


def test_a_robot_lacking_a_topic_says_the_first_thing_missing(robot, tmp_path):
    profile = tmp_path / "robot.toml"
    profile.write_text(robot.profile_toml(tablet='topic = "/no_tablet"\ntype = "std_msgs/msg/String"',
                                          stop='topic = "/no_cmd_vel"\ntype = "geometry_msgs/msg/Twist"'))
    ready, words = in_words(profile)
    assert not ready
    assert words.startswith("The robot is not ready: missing tablet: topic /no_tablet (std_msgs/msg/String): the "
                            "robot has no such topic (and 1 more; 'tangy robot check' lists them).")


def test_no_rosbridge_or_a_bad_profile_is_said_too(tmp_path, free_port):
    port = free_port()  # nothing listens on it
    profile = tmp_path / "robot.toml"
    profile.write_text(f'[bridge]\nurl = "ws://127.0.0.1:{port}"\nros = 2\n')
    ready, words = in_words(profile, timeout=0.5)
    assert not ready and words == (f"The robot cannot be used: no rosbridge answers at ws://127.0.0.1:{port} "
                                   "(is rosbridge_server running on the robot?).")
    profile.write_text('[bridge]\nurl = "http://robot"\nros = 2\n')
    assert in_words(profile)[1].startswith(f"The robot cannot be used: {profile}: bridge.url must be a ws://")
