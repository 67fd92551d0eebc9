"""Gestures on a real arm start where the arm is (its /joint_states), never at a rest pose the
arm may not be in: a controller told to start elsewhere jumps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tangy_bt.runtime.session import Session, SessionSettings, default_policy

pytest.importorskip("roslibpy")
from tangy_bt.ros import fake_robot  # noqa: E402  (needs websockets, from the ros extra)
from tangy_bt.ros.messages import seconds  # noqa: E402

#: The robot's right shoulder pitch and elbow, left away from rest (robot radians: Tangy's 40° and 30°).
AWAY = {"robot_right_shoulder_pitch": fake_robot.ARM_OFFSET - math.radians(40),
        "robot_right_elbow": fake_robot.ARM_OFFSET - math.radians(30)}


def first_gestures(activity, *, arm=None, **profile_tables):
    """The trajectories the robot was sent in the first minutes of a Bingo game, and the game's events."""
    robot = fake_robot.SimulatedRobot(ros=2, lockstep=True)
    robot.start()
    robot.arm.update(arm or {})
    try:
        registry = fake_robot.bridged_registry(robot, robot.profile_toml(**profile_tables))
        settings = SessionSettings(players=4, seed=3, environment="ros-fixture", max_minutes=2.0,
                                   drivers=fake_robot.ros_drivers(activity))
        with Session(activity, default_policy(activity), registry, settings) as session:
            session.run()
            return robot.trajectories, session.events.events
    finally:
        robot.close()


def test_an_arm_left_away_from_rest_gets_a_first_segment_from_where_it_is_never_faster_than_the_limit(bingo):
    trajectories, _ = first_gestures(bingo, arm=AWAY)
    assert trajectories, "no gesture was sent"
    sent = trajectories[0]
    first = dict(zip(sent["joint_names"], sent["points"][0]["positions"]))
    assert seconds(sent["points"][0]["time_from_start"]) == 0.0
    for name, where in AWAY.items():
        assert first[name] == pytest.approx(where, abs=1e-9)
    times = np.array([seconds(p["time_from_start"]) for p in sent["points"]])
    positions = np.array([p["positions"] for p in sent["points"]])
    speeds = np.degrees(np.abs(np.diff(positions, axis=0))) / np.diff(times)[:, np.newaxis]
    assert speeds.max() <= 15.0 + 1e-6  # every point of it, the move from where it was included
    assert positions[-1] == pytest.approx([fake_robot.ARM_OFFSET] * positions.shape[1])  # back to rest


def test_without_a_joint_state_the_gesture_is_refused_not_guessed(bingo):
    trajectories, events = first_gestures(bingo, arm=AWAY, joint_states="")
    assert trajectories == []
    failed = [e for e in events if e["type"] == "behavior_failed"]
    assert failed and "the arm's position is unknown and the gesture was not sent" in failed[0]["reason"]


def test_a_profile_that_says_the_arm_starts_at_rest_sends_from_rest(bingo):
    trajectories, _ = first_gestures(bingo, joint_states="", gesture=(
        'action = "/arm_controller/follow_joint_trajectory"\n'
        'type = "control_msgs/action/FollowJointTrajectory"\nstarts_at_rest = true'))
    assert trajectories
    assert trajectories[0]["points"][0]["positions"] == pytest.approx([fake_robot.ARM_OFFSET] * 8)


TWO_ARMS = "\n".join(f'[gesture.{arm}]\naction = "{action}"\ntype = "control_msgs/action/FollowJointTrajectory"'
                     for arm, action in fake_robot.SimulatedRobot.ARM_GESTURES.items())


def test_a_robot_with_a_controller_per_arm_gets_each_arm_its_part_of_the_same_trajectory(bingo):
    trajectories, events = first_gestures(bingo, arm=AWAY, gesture=TWO_ARMS)
    assert not [e for e in events if e["type"] == "behavior_failed"]
    left, right = trajectories[:2]
    assert {n.split("_")[1] for n in left["joint_names"]} | {n.split("_")[1] for n in right["joint_names"]} \
        == {"left", "right"}
    assert all(len({n.split("_")[1] for n in t["joint_names"]}) == 1 for t in (left, right))
    assert [p["time_from_start"] for p in left["points"]] == [p["time_from_start"] for p in right["points"]]
    first_right = dict(zip(right["joint_names"], right["points"][0]["positions"]))
    assert first_right["robot_right_shoulder_pitch"] == pytest.approx(AWAY["robot_right_shoulder_pitch"])


def test_a_gesture_moving_joints_the_profile_does_not_map_says_so_once(bingo, capfd):
    only_elbow = {f"joints.{j}": "" for j in fake_robot.ARM_JOINTS if j != "right_elbow"}
    only_elbow["joints.right_elbow"] = f'name = "robot_right_elbow"\nsign = -1\noffset = {fake_robot.ARM_OFFSET}'
    trajectories, _ = first_gestures(bingo, **only_elbow)
    assert trajectories and all(t["joint_names"] == ["robot_right_elbow"] for t in trajectories)
    warnings = [line for line in capfd.readouterr().err.splitlines() if "does not map" in line]
    assert warnings and len(warnings) == len(set(warnings))
    assert "wave moves right_shoulder_roll, right_shoulder_yaw" in warnings[0]


def test_the_robots_own_joint_range_narrows_every_point_sent(bingo):
    # the robot's shoulder roll may go 25° out from rest, though Tangy's may go 149° (robot = -tangy + 0.1)
    lower, upper = fake_robot.ARM_OFFSET - math.radians(25), fake_robot.ARM_OFFSET + math.radians(20)
    narrowed = (f'name = "robot_right_shoulder_roll"\nsign = -1\noffset = {fake_robot.ARM_OFFSET}\n'
                f'lower = {lower}\nupper = {upper}')
    trajectories, _ = first_gestures(bingo, **{"joints.right_shoulder_roll": narrowed})
    assert trajectories
    rolls = [p["positions"][t["joint_names"].index("robot_right_shoulder_roll")]
             for t in trajectories for p in t["points"]]
    assert lower - 1e-9 <= min(rolls) and max(rolls) <= upper + 1e-9
    assert min(rolls) < fake_robot.ARM_OFFSET - math.radians(20)  # the wave still raises it, as far as it may
