"""The Bingo activity plugin (paper Sect. 4): 75 balls, seeded cards, configurable patterns,
Table 1's behaviors, Table 3's demonstrations, simulated residents, the card camera,
``tangy cards`` and the app's Cards page.

Each hook imports what it provides only when called, so loading plugins (``tangy --help``)
costs nothing here; OpenCV is imported on the first card read.
"""

from collections.abc import Callable
from typing import Any

from tangy_bt.hookspecs import hookimpl


@hookimpl
def tangy_register_activities(register: Callable[[Any], None]) -> None:
    from tangy_plugins.activities.bingo.activity import BingoActivity

    register(BingoActivity())


def _sim_card_view(robot: Any) -> Any:
    from tangy_plugins.activities.bingo.card_view import SimCardView

    return SimCardView(robot)


def _card_camera(robot: Any) -> Any:
    from tangy_plugins.activities.bingo.vision import CardCamera

    return CardCamera(robot)


def _ros_card_view(robot: Any) -> Any:
    frames = robot.env.camera("user_view")
    if frames is None:  # the robot's own reader node publishes the card's state as JSON
        return robot.env.percept("user_view")
    from tangy_plugins.activities.bingo.vision import CardImages

    return CardImages(robot, frames)


@hookimpl
def tangy_register_sensors(register: Callable[..., None]) -> None:
    register(percept="user_view", name="sim", factory=_sim_card_view)
    register(percept="user_view", name="vision", factory=_card_camera)
    # on a robot over ROS: its camera's images, or its own reader's JSON (see docs/robot.md)
    register(percept="user_view", name="ros", factory=_ros_card_view)


@hookimpl
def tangy_register_commands(register: Callable[..., None]) -> None:
    from tangy_plugins.activities.bingo import cli

    register(name="cards", help="print Bingo cards for the players, or read a photo of one",
             configure=cli.configure, run=cli.run)


@hookimpl
def tangy_register_app_pages(register: Callable[..., None]) -> None:
    from tangy_plugins.activities.bingo import app_page

    register(name="cards", title="Cards", activity="bingo", build=app_page.build)
