"""The Trivia activity plugin: a question bank, answer paddles read by the robot's camera,
simulated residents, starter demonstrations and ``tangy trivia``.

Each hook imports what it provides only when called, so loading plugins costs nothing here;
OpenCV is imported on the first paddle read.
"""

from collections.abc import Callable
from typing import Any

from tangy_bt.hookspecs import hookimpl


@hookimpl
def tangy_register_activities(register: Callable[[Any], None]) -> None:
    from tangy_plugins.activities.trivia.activity import TriviaActivity

    register(TriviaActivity())


def _sim_paddles(robot: Any) -> Any:
    from tangy_plugins.activities.trivia.vision import SimPaddles

    return SimPaddles(robot)


def _paddle_camera(robot: Any) -> Any:
    from tangy_plugins.activities.trivia.vision import PaddleCamera

    return PaddleCamera(robot)


def _ros_paddles(robot: Any) -> Any:
    frames = robot.env.camera("paddles")
    if frames is None:  # the robot's own reader node publishes the paddles it sees as JSON
        return robot.env.percept("paddles")
    from tangy_plugins.activities.trivia.vision import PaddleImages

    return PaddleImages(robot, frames)


@hookimpl
def tangy_register_sensors(register: Callable[..., None]) -> None:
    register(percept="paddles", name="sim", factory=_sim_paddles)
    register(percept="paddles", name="vision", factory=_paddle_camera)
    # on a robot over ROS: its camera's images, or its own reader's JSON (see docs/robot.md)
    register(percept="paddles", name="ros", factory=_ros_paddles)


@hookimpl
def tangy_register_commands(register: Callable[..., None]) -> None:
    from tangy_plugins.activities.trivia import cli

    register(name="trivia", help="import or list Trivia questions, print answer paddles, or read a photo of them",
             configure=cli.configure, run=cli.run)


@hookimpl
def tangy_register_app_pages(register: Callable[..., None]) -> None:
    from tangy_plugins.activities.trivia import app_page

    register(name="questions", title="Questions", activity="trivia", build=app_page.build)
