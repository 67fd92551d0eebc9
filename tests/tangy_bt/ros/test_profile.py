"""The robot profile is checked when it is read: one line naming the key, before anything moves."""

from __future__ import annotations

import math
import tomllib

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.ros import profile
from tangy_bt.safety import SafetyLimits


def template(**changes):
    data = tomllib.loads(profile.TEMPLATE)
    for key, value in changes.items():
        table, _, field = key.partition("__")
        target = data
        for part in table.split("."):
            target = target.setdefault(part, {})
        target[field] = value
    return data


def test_the_template_parses_with_its_comments_saying_what_each_part_is():
    robot = profile.parse(template())
    assert robot.ros == 2 and robot.navigation.type == "nav2_msgs/action/NavigateToPose"
    assert robot.joints[1].to_robot(0.5) == pytest.approx(-0.5)
    assert robot.limits.base_speed == 0.4 and robot.limits.joint_speed <= SafetyLimits().joint_speed


@pytest.mark.parametrize(("changes", "message"), [
    ({"joints.right_wrist__name": "wrist"}, "joints.right_wrist: Tangy's URDF has no joint 'right_wrist'"),
    ({"joints.right_elbow__sign": 2}, "joints.right_elbow.sign must be 1 or -1, not 2"),
    ({"joints.right_elbow__offset": math.inf}, "joints.right_elbow.offset must be a finite number"),
    ({"limits__joint_speed": 20}, "limits.joint_speed = 20 is above Tangy's safety limit 15"),
    ({"limits__base_speed": -1}, "limits.base_speed must be a positive number"),
    ({"bridge__ros": 3}, "bridge.ros must be 1 or 2, not 3"),
    ({"bridge__url": "http://robot"}, "bridge.url must be a ws:// or wss:// address"),
    ({"navigation__type": "move_base_msgs/MoveBaseAction"}, "navigation.type must be nav2_msgs/action/NavigateToPose"),
    ({"tablet__type": "sensor_msgs/Image"}, "tablet.type must be std_msgs/String or std_msgs/msg/String"),
    ({"tablet__topic": "tablet"}, "tablet.topic must be an absolute ROS name"),
    ({"percepts.robot_location__type": "nav_msgs/Odometry"}, "percepts.robot_location.type must be"),
    ({"timeouts__speech": 0}, "timeouts.speech must be a positive number"),
    ({"speech__foo": 1}, "speech.foo: no such key in a robot profile; speech takes: topic, action, type"),
    ({"joints.right_elbow__controller": "arm"}, "joints.right_elbow.controller: no such key"),
    ({"tablett__topic": "/tablet"}, "[tablett]: no such table in a robot profile; tables: bridge, speech"),
    ({"timeouts__gesturee": 5}, "timeouts.gesturee: no such key"),
    ({"bridge__port": 9090}, "bridge.port: no such key"),
    ({"joints.right_elbow__offset": 90}, "joints.right_elbow.offset = 90 is beyond ±2π: offsets are radians "
                                         "(90° would be 1.5708)"),
    ({"joints.right_elbow__name": "arm_1_joint"},
     "joints.right_elbow: joints.right_shoulder_pitch already maps onto the robot's joint 'arm_1_joint'"),
])
def test_a_profile_mistake_is_one_line_naming_the_key(changes, message):
    with pytest.raises(TangyError) as caught:
        profile.parse(template(**changes))
    assert str(caught.value).startswith(message) and "\n" not in str(caught.value)


def test_ros1_actions_are_spelled_the_ros1_way():
    data = template(bridge__ros=1, navigation__action="/move_base", navigation__type="move_base_msgs/MoveBaseAction",
                    gesture__type="control_msgs/FollowJointTrajectoryAction")
    assert profile.parse(data).navigation.name == "/move_base"


def test_a_missing_or_broken_file_is_one_line(tmp_path):
    with pytest.raises(TangyError, match="no robot profile at .*tangy robot template"):
        profile.load(tmp_path / "robot.toml")
    (tmp_path / "robot.toml").write_text("[bridge\n")
    with pytest.raises(TangyError, match="not valid TOML"):
        profile.load(tmp_path / "robot.toml")


def test_a_tts_goal_can_put_the_text_in_a_nested_field_beside_fixed_ones():
    data = template(speech__text_field="rawtext.text")
    data["speech"]["goal"] = {"rawtext": {"lang_id": "en_GB"}, "speakerName": ""}
    speech = profile.parse(data).speech
    assert speech.goal_for("B 12") == {"rawtext": {"lang_id": "en_GB", "text": "B 12"}, "speakerName": ""}
    assert speech.goal_for("N 40")["rawtext"]["text"] == "N 40"  # each goal is a fresh copy


def test_a_device_given_as_the_profile_is_not_read(tmp_path):
    """/dev/zero was read until the kernel killed the process."""
    (tmp_path / "robot.toml").symlink_to("/dev/zero")
    with pytest.raises(TangyError, match="is not a regular file"):
        profile.load(tmp_path / "robot.toml")


def test_an_activity_percept_may_be_a_camera_image_topic_which_tangy_reads_itself():
    data = template()
    data["percepts"]["user_view"] = {"topic": "/camera/color/image_raw/compressed",
                                     "type": "sensor_msgs/msg/CompressedImage"}
    data["percepts"]["paddles"] = {"topic": "/tangy/paddles", "type": "std_msgs/msg/String"}
    robot = profile.parse(data)
    assert robot.carries_images("user_view") and not robot.carries_images("paddles")
    data["percepts"]["user_view"]["type"] = "sensor_msgs/msg/PointCloud2"
    with pytest.raises(TangyError, match="percepts.user_view.type must be std_msgs/String or .*sensor_msgs/Image"):
        profile.parse(data)


def test_a_stamped_velocity_topic_takes_the_stop_and_gets_a_stamped_zero():
    from tangy_bt.ros.messages import zero_velocity

    robot = profile.parse(template(stop__type="geometry_msgs/msg/TwistStamped"))
    assert robot.stop_stamped
    zero = zero_velocity(robot.stop_stamped, robot.ros, 1700000000.25)
    assert zero["header"]["stamp"] == {"sec": 1700000000, "nanosec": 250000000}
    assert zero["twist"]["linear"] == {"x": 0.0, "y": 0.0, "z": 0.0}
    assert not profile.parse(template()).stop_stamped


def test_the_template_leaves_the_behavior_topic_out_since_only_tangy_publishes_it():
    assert profile.parse(template()).behavior_topic is None
    assert "# [behavior_topic]" in profile.TEMPLATE
def test_every_profile_snippet_in_the_robot_docs_parses():
    import re
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[3] / "docs" / "robot.md").read_text()
    blocks = re.findall(r"```toml\n(.*?)```", doc, re.S)
    assert len(blocks) >= 3
    for block in blocks:
        data = tomllib.loads('[bridge]\nurl = "ws://robot:9090"\nros = 2\n' + block)
        if "joints" in data:
            data["gesture"] = {"action": "/arm", "type": "control_msgs/action/FollowJointTrajectory"}
        profile.parse(data)


def test_a_joint_range_upside_down_is_one_line():
    data = tomllib.loads(profile.TEMPLATE.replace("# lower = -2.3\n# upper = 0.0", "lower = 0.5\nupper = -0.5"))
    with pytest.raises(TangyError, match=r"joints.right_elbow: lower \(0.5\) must be below upper \(-0.5\)"):
        profile.parse(data)
