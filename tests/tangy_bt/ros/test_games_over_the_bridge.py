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
    """In the plain room on both sides: the story compared is the bridge's, and the simulated
    base's planned trips in the default room take times the test robot's base does not."""
    settings = SessionSettings(players=players, seed=seed, environment=environment, drivers=drivers or {},
                               room=None)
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


@pytest.mark.parametrize(("name", "percept", "seed"), [("bingo", "user_view", 3), ("trivia", "paddles", 5)])
def test_a_whole_game_whose_cards_or_paddles_are_read_from_the_robots_camera_images(
        rosbridge_robot, registry, name, percept, seed):
    """The robot publishes its camera's JPEGs (the simulated room's rendered scenes); Tangy's own
    reader reads them (no reader node on the robot) and the game reaches its goal."""
    from tangy_bt.runtime.session import default_policy
    from tangy_plugins.activities.bingo.vision import CardImages, CardScenes
    from tangy_plugins.activities.trivia.vision import PaddleImages, PaddleScenes

    scenes, reader = {"user_view": (CardScenes, CardImages), "paddles": (PaddleScenes, PaddleImages)}[percept]
    activity = registry.activity(name)
    robot = rosbridge_robot.SimulatedRobot(ros=2, lockstep=True, cameras={percept: scenes})
    robot.start()
    seen = []
    try:
        bridged = rosbridge_robot.bridged_registry(robot, robot.profile_toml())
        settings = SessionSettings(players=4, seed=seed, environment="ros-fixture",
                                   drivers=rosbridge_robot.ros_drivers(activity))
        with Session(activity, default_policy(activity), bridged, settings) as session:
            camera = session.robot.sensors[percept]
            session.events.sinks.append(lambda event: seen.append(camera.read()) if event["type"] == "behavior" else None)
            succeeded = session.run()
            view = camera.camera_view
    finally:
        robot.close()
    assert succeeded
    assert isinstance(camera, reader)
    assert robot.images_published[percept] >= 5 and any(seen)  # frames crossed the wire and were read
    assert view is not None and view.image.shape == (720, 1280, 3)


def test_a_whole_game_localised_on_the_laptop_from_the_robots_laser_and_odometry(rosbridge_robot, registry):
    """``robot_location=laser``: no /amcl_pose is read; the particle filter on the laptop follows
    the robot from its LaserScans against the default room's map, and the game reaches its goal."""
    import math as m

    from tangy_bt.navigation.floor_plan import default_room
    from tangy_bt.runtime.session import default_policy

    activity = registry.activity("bingo")
    robot = rosbridge_robot.SimulatedRobot(ros=2, lockstep=True)
    robot.start()
    errors = []
    try:
        bridged = rosbridge_robot.bridged_registry(robot, robot.profile_toml())
        drivers = {**rosbridge_robot.ros_drivers(activity), "robot_location": "laser"}
        settings = SessionSettings(players=4, seed=3, environment="ros-fixture", drivers=drivers, room=default_room())
        with Session(activity, default_policy(activity), bridged, settings) as session:
            localiser = session.env.localiser
            pose = localiser.pose

            def watched():
                found = pose()
                errors.append(m.dist(found[:2], robot.room.robot_position))
                return found
            localiser.pose = watched
            succeeded = session.run()
    finally:
        robot.close()
    assert succeeded
    assert robot.scans > 50 and localiser._scans_used > 50
    print(f"laser localisation: {len(errors)} fixes, median error {sorted(errors)[len(errors) // 2]:.3f} m, "
          f"worst {max(errors):.3f} m")
    assert max(errors) < 0.15 and sorted(errors)[len(errors) // 2] < 0.05
