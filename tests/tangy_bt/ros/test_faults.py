"""Faults on the wire end behaviors as failed with a reason (the tree draws again), never a hang;
a dropped link pauses the game until the caregiver resumes it; the e-stop cancels every goal."""

from __future__ import annotations

import threading
import time

import pytest

from tangy_bt.runtime.session import Session, SessionSettings, default_policy

pytest.importorskip("roslibpy")

GESTURE, NAVIGATION, SPEECH = "/arm_controller/follow_joint_trajectory", "/navigate_to_pose", "/say"


def bridged_session(rosbridge_robot, robot, activity, *, seed=3, players=4, max_minutes=60.0):
    registry = rosbridge_robot.bridged_registry(robot, robot.profile_toml())
    settings = SessionSettings(players=players, seed=seed, environment="ros-fixture", max_minutes=max_minutes,
                               drivers=rosbridge_robot.ros_drivers(activity))
    return Session(activity, default_policy(activity), registry, settings)


@pytest.fixture
def lockstep_robot(rosbridge_robot):
    robot = rosbridge_robot.SimulatedRobot(ros=2, lockstep=True)
    robot.start()
    yield robot
    robot.close()


@pytest.mark.parametrize(("action", "fault", "reason"), [
    (GESTURE, "reject", "gesture: /arm_controller/follow_joint_trajectory: the robot rejected the goal: Goal was rejected"),
    (NAVIGATION, "abort", "navigation: /navigate_to_pose: the goal ended aborted"),
    (SPEECH, "silence", "speech: /say: no result within"),
    (GESTURE, "stall", "gesture: /arm_controller/follow_joint_trajectory: no feedback for 10 s"),
])
def test_a_goal_that_fails_on_the_robot_fails_its_behavior_and_the_tree_draws_again(
        rosbridge_robot, lockstep_robot, bingo, action, fault, reason):
    lockstep_robot.fault(action, fault)
    with bridged_session(rosbridge_robot, lockstep_robot, bingo, max_minutes=20) as session:
        session.run()  # returns: no hang
        events = session.events.events
    failed = [e for e in events if e["type"] == "behavior_failed"]
    assert failed and failed[0]["reason"].startswith(reason)
    after = events[events.index(failed[0]) + 1:]
    redrawn = [e for e in after if e["type"] == "behavior"]
    assert not redrawn or failed[0]["name"] in redrawn[0]["redrawn_after"]
    assert events[-1]["type"] == "end"


def test_a_dropped_link_pauses_the_game_until_the_caregiver_resumes_and_the_robot_is_stopped(
        rosbridge_robot, lockstep_robot, bingo):
    robot = lockstep_robot
    with bridged_session(rosbridge_robot, robot, bingo) as session:
        env = session.env

        def caregiver() -> None:
            while len(robot.behaviors) < 12:
                time.sleep(0.005)
            robot.server.drop()
            time.sleep(0.3)
            dropped_at = len(robot.cmd_vel)
            robot.server.restore()
            while not any(e["type"] == "link" and e["connected"] for e in list(session.events.events)):
                time.sleep(0.005)
            assert len(robot.cmd_vel) > dropped_at  # stopped as soon as the link came back
            env.resume()
        helper = threading.Thread(target=caregiver, daemon=True)
        helper.start()
        succeeded = session.run()
        helper.join(5)
        events = session.events.events
    links = [e for e in events if e["type"] == "link"]
    assert [e["connected"] for e in links] == [False, True]
    assert "paused" in links[0]["message"] and "told to stop" in links[1]["message"]
    assert robot.cmd_vel[-1] == {"linear": {"x": 0.0, "y": 0.0, "z": 0.0}, "angular": {"x": 0.0, "y": 0.0, "z": 0.0}}
    assert succeeded, events[-1]
    assert [e["type"] for e in events].count("end") == 1


def test_the_robots_emergency_stop_cancels_every_goal_and_zeroes_the_base(rosbridge_robot, lockstep_robot, bingo):
    robot = lockstep_robot
    running = []

    def press(action: str) -> None:  # someone presses the robot's e-stop as it sets off for the first time
        if action == NAVIGATION and not running:
            running.extend(robot.goals)
            robot.room.console.estop = True
    robot.on_goal = press
    with bridged_session(rosbridge_robot, robot, bingo, max_minutes=5) as session:
        session.run()
    cancelled = {m["id"] for _, m in robot.server.received if m["op"] == "cancel_action_goal"}
    assert running and cancelled >= set(running)  # every goal that was running, the base's among them
    assert not robot.goals
    assert robot.cmd_vel[-1]["linear"] == {"x": 0.0, "y": 0.0, "z": 0.0}


@pytest.mark.parametrize(("fault", "reason"), [
    ("reject", "navigation: /move_base: the robot rejected the goal: Goal was rejected"),
    ("abort", "navigation: /move_base: the goal ended aborted"),
])
def test_ros1_actionlib_faults_fail_the_behavior_too(rosbridge_robot, bingo, fault, reason):
    robot = rosbridge_robot.SimulatedRobot(ros=1, lockstep=True, speech_topic=True)
    robot.start()
    try:
        robot.fault("/move_base", fault)
        with bridged_session(rosbridge_robot, robot, bingo, max_minutes=10) as session:
            session.run()
            failed = [e for e in session.events.events if e["type"] == "behavior_failed"]
    finally:
        robot.close()
    assert failed and failed[0]["reason"] == reason


def test_a_stop_with_nothing_running_says_what_it_did(robot, bingo):
    import tomllib

    import numpy as np

    from tangy_bt.ros.environment import connect
    from tangy_bt.ros.profile import parse
    from tangy_bt.runtime.clock import WallClock
    from tangy_bt.runtime.environment import EnvironmentRequest

    request = EnvironmentRequest(activity=bingo, players=4, rng=np.random.default_rng(0), clock=WallClock())
    env = connect(request, parse(tomllib.loads(robot.profile_toml())))
    try:
        stopped = env.stop()
    finally:
        env.close()
    assert stopped.words() == "confirmed (no goal was running; a zero velocity sent on /cmd_vel)"


def test_the_robots_own_emergency_stop_going_on_and_off_is_in_the_events_and_the_transcript(
        rosbridge_robot, lockstep_robot, bingo):
    import io

    from tangy_bt.events import TranscriptSink

    robot = lockstep_robot

    def press(action: str) -> None:  # pressed as the base first sets off, released a few goals later
        if action == NAVIGATION and not robot.room.console.estop:
            robot.room.clock.call_later(0.5, lambda: setattr(robot.room.console, "estop", True))
            robot.room.clock.call_later(8.0, lambda: setattr(robot.room.console, "estop", False))
            robot.on_goal = lambda action: None
    robot.on_goal = press
    with bridged_session(rosbridge_robot, robot, bingo, max_minutes=3) as session:
        session.run()
        events = session.events.events
    stops = [e for e in events if e["type"] == "console"]
    assert [(e["action"], e["by"]) for e in stops] == [("emergency_stop", "The robot"), ("release_stop", "The robot")]
    out = io.StringIO()
    transcript = TranscriptSink(out)
    assert [transcript.format(e) for e in stops] == [
        "The robot: EMERGENCY STOP (its own emergency stop, on /estop)",
        "The robot: emergency stop released (its own emergency stop, on /estop)"]
    assert stops[0]["t"] < stops[1]["t"]
