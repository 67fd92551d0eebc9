"""Whole seeded games over the bridge: Tangy's ros drivers on one side, the test robot with the
simulated room on the other, in lockstep on the session's simulated clock. Each reaches its goal
and tells the same story as the same seed in the simulated room."""

from __future__ import annotations

import math

import pytest

from tangy_bt.runtime.session import Session, SessionSettings

pytest.importorskip("roslibpy")

#: Fields that only say when or how long, and events only a robot's own base reports.
TIMING = {"t", "seconds"}
ROBOT_ONLY = {"navigation"}


def story(events):
    return [{k: v for k, v in e.items() if k not in TIMING} for e in events if e["type"] not in ROBOT_ONLY]


def play(activity, policy, registry, *, seed, players, environment="sim", drivers=None):
    settings = SessionSettings(players=players, seed=seed, environment=environment, drivers=drivers or {})
    with Session(activity, policy, registry, settings) as session:
        succeeded = session.run()
        return succeeded, list(session.events.events)


@pytest.mark.parametrize(("name", "seed", "players", "ros", "speech_topic"), [
    ("bingo", 3, 4, 2, False), ("trivia", 5, 4, 2, False),
    ("bingo", 4, 3, 1, True),  # ROS 1: actionlib over topics, speech on a say topic with a done topic
])
def test_a_whole_game_over_the_bridge_reaches_its_goal_and_tells_the_sim_rooms_story(
        rosbridge_robot, registry, name, seed, players, ros, speech_topic):
    from tangy_bt.runtime.session import default_policy

    activity = registry.activity(name)
    policy = default_policy(activity)
    in_sim = play(activity, policy, registry, seed=seed, players=players)
    robot = rosbridge_robot.SimulatedRobot(ros=ros, lockstep=True, speech_topic=speech_topic)
    robot.start()
    try:
        bridged = rosbridge_robot.bridged_registry(robot, robot.profile_toml())
        over_ros = play(activity, policy, bridged, seed=seed, players=players, environment="ros-fixture",
                        drivers=rosbridge_robot.ros_drivers(activity))
    finally:
        robot.close()
    assert in_sim[0] and over_ros[0]
    assert story(over_ros[1]) == story(in_sim[1])
    assert robot.joint_names[:2] == ["robot_right_shoulder_pitch", "robot_right_shoulder_roll"]
    assert robot.trajectories and max(map(fastest_joint, robot.trajectories)) <= 15.0 + 1e-6


def fastest_joint(trajectory) -> float:
    """The fastest any joint moves between two points of a trajectory the robot got, in deg/s."""
    from tangy_bt.ros.messages import seconds

    points = trajectory["points"]
    return max(math.degrees(abs(b - a)) / (seconds(q["time_from_start"]) - seconds(p["time_from_start"]))
               for p, q in zip(points, points[1:]) for a, b in zip(p["positions"], q["positions"]))
