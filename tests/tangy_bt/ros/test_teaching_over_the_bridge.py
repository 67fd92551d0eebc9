"""Teaching on a robot over ROS when the link drops: the robot is told to stop when it comes
back, the teacher's commands are refused while it holds, and ``resume`` at the teaching prompt
lets teaching go on, with nothing lost from the store."""

from __future__ import annotations

import io
import time
from contextlib import contextmanager

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.teaching.prompt import TeachPrompt
from tangy_bt.teaching.session import TeachingSession, TeachingSettings

pytest.importorskip("roslibpy")
ZERO = {"linear": {"x": 0.0, "y": 0.0, "z": 0.0}, "angular": {"x": 0.0, "y": 0.0, "z": 0.0}}


def wait_for(condition, seconds=20.0) -> None:
    deadline = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.01)


@contextmanager
def teaching_over_the_bridge(rosbridge_robot, bingo, tmp_path):
    """A teaching session on the ROS 2 test robot (in lockstep), its store, and the robot."""
    robot = rosbridge_robot.SimulatedRobot(ros=2, lockstep=True)
    robot.start()
    try:
        bridged = rosbridge_robot.bridged_registry(robot, robot.profile_toml())
        settings = TeachingSettings(players=4, seed=3, environment="ros-fixture",
                                    drivers=rosbridge_robot.ros_drivers(bingo))
        with DemonstrationStore(tmp_path / "home.db") as store, \
                TeachingSession(bingo, bridged, store, teacher="ann", session="s1", settings=settings) as session:
            yield robot, store, session
    finally:
        robot.close()


def test_a_link_dropped_while_teaching_holds_the_robot_until_resume_at_the_prompt(rosbridge_robot, bingo, tmp_path):
    with teaching_over_the_bridge(rosbridge_robot, bingo, tmp_path) as (robot, store, session):
        session.command("greet")
        link = session.parts.env.link
        robot.server.drop()
        wait_for(lambda: not link.connected)
        robot.server.restore()
        wait_for(lambda: link.connected)
        wait_for(lambda: robot.cmd_vel and robot.cmd_vel[-1] == ZERO)  # told to stop as the link came back
        with pytest.raises(TangyError, match="call_number cannot be done now: the robot is paused .*'resume'"):
            session.command("call_number")
        out = io.StringIO()
        TeachPrompt(session, stdin=io.StringIO("resume\ndo call_number\n"), stdout=out).cmdloop()
        said = out.getvalue()
        links = [e["connected"] for e in session.parts.events.events if e["type"] == "link"]
        pairs = [p.behavior for p in store.pairs("bingo")]
    assert "resume: confirmed" in said and "saved #2: call_number" in said, said
    assert links == [False, True] and pairs == ["greet", "call_number"]


def test_the_prompt_says_when_the_link_drops_and_comes_back_and_that_scenarios_are_simulation_only(
        rosbridge_robot, bingo, tmp_path):
    with teaching_over_the_bridge(rosbridge_robot, bingo, tmp_path) as (robot, _, session):
        out = io.StringIO()
        prompt = TeachPrompt(session, stdin=io.StringIO("scenarios\n"), stdout=out)
        robot.server.drop()
        wait_for(lambda: "dropped" in out.getvalue())  # at the prompt, with no command typed
        robot.server.restore()
        wait_for(lambda: "is back" in out.getvalue())
        prompt.cmdloop()
        said = out.getvalue().splitlines()
    assert said[:2] == ["! the link to the robot dropped: the game is paused",
                        "! the link to the robot is back: the robot was told to stop; resume when ready"], said
    assert "teach> ! scenarios are staged in simulation; in a real room, set the scene yourself" in said
