"""A percept's topic that never sends anything is named once in the transcript, rather than the
game looping on what looks like residents not playing."""

from __future__ import annotations

import io

import pytest

from tangy_bt.events import TranscriptSink
from tangy_bt.runtime.session import Session, SessionSettings, default_policy

pytest.importorskip("roslibpy")


def test_a_camera_topic_that_sends_nothing_is_named_once(rosbridge_robot, bingo):
    robot = rosbridge_robot.SimulatedRobot(ros=2, lockstep=True)  # no camera behind its image topic
    robot.start()
    out = io.StringIO()
    try:
        silent = 'topic = "/camera/user_view/compressed"\ntype = "sensor_msgs/msg/CompressedImage"'
        registry = rosbridge_robot.bridged_registry(robot, robot.profile_toml(**{"percepts.user_view": silent}))
        settings = SessionSettings(players=4, seed=3, environment="ros-fixture", max_minutes=1.0,
                                   drivers=rosbridge_robot.ros_drivers(bingo))
        with Session(bingo, default_policy(bingo), registry, settings,
                     [TranscriptSink(out, formatter=bingo.format_event)]) as session:
            session.run()
            warned = session.events.of_type("sensor")
    finally:
        robot.close()
    assert len(warned) == 1
    assert warned[0]["message"].startswith("nothing has come on /camera/user_view/compressed "
                                           "(sensor_msgs/msg/CompressedImage, for user_view) in the game's first 10 s")
    assert out.getvalue().count("The robot: nothing has come on /camera/user_view/compressed") == 1
    assert "/amcl_pose" not in out.getvalue()  # the pose did come
