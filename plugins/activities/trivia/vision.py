"""The ``paddles`` percept: which answer paddle each player holds up, as the robot's camera
sees it from the front of the room (from anywhere else it faces one player, not the group).

``sim`` is the simulation's ground truth. ``vision`` (``tangy run trivia --vision``) renders the
room as the camera would see it — seated residents, paddles at their angles, light, blur,
noise, hands and neighbours in the way — and reads it with the real paddle reader. A frame is
rendered when what the camera could see has changed, not on every tick.

On a robot over ROS whose profile maps ``paddles`` to a camera's image topic,
:class:`PaddleImages` reads the robot's images with the same reader, each new image once.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from tangy_bt.camera import CameraView, Found
from tangy_bt.sim.simulated_room import simulated_room_of


class SimPaddles:
    def __init__(self, robot: Any) -> None:
        self.room = simulated_room_of(robot, "paddles=sim")

    def read(self) -> dict[str, str]:
        return self.room.group.raised() if self.room.place_at_robot() == "front" else {}


def paddle_reader(players: Sequence[Any], camera: Any) -> Any:
    """The paddle reader for these players (their markers, and where the room camera sees each seat)."""
    from tangy_plugins.activities.trivia.paddle_reader import PaddleReader
    from tangy_plugins.activities.trivia.paddles import markers_for

    return PaddleReader(markers_for([p.id for p in players]),
                        zones={p.id: camera.seat_zone(i) for i, p in enumerate(players)})


def look(reader: Any, frame: np.ndarray, names: dict[str, str]) -> tuple[dict[str, str], CameraView]:
    """The answers in ``frame``, and the view with each answer's marker where it was seen."""
    view = reader.view(frame)
    seen = view.answers
    said = ", ".join(f"{names[u]} {letter}" for u, letter in sorted(seen.items()))
    found = tuple(Found(view.where[u], f"{names[u]} {letter}") for u, letter in sorted(seen.items()))
    return seen, CameraView("Room camera (paddles)", frame, f"Paddles up: {said or 'none'}", found)


class PaddleScenes:
    """The simulated room as the front camera sees it (also what the ROS test robot's camera
    publishes): a new frame when what it could see has changed."""

    def __init__(self, robot: Any) -> None:
        from tangy_plugins.activities.trivia.paddle_scenes import RoomCamera

        self.robot = robot
        self.room = robot.env
        self.rng = np.random.default_rng(20261)
        self.camera = RoomCamera([r.player.position for r in self.room.group.residents])
        self._last: tuple[Any, ...] | None = None

    def next_frame(self) -> tuple[np.ndarray | None] | None:
        """None when nothing changed; else the frame, or (None,) when the robot left the front."""
        if self.room.place_at_robot() != "front":
            gone, self._last = self._last is not None, None
            return (None,) if gone else None
        raised = {i: r.raised for i, r in enumerate(self.room.group.residents) if r.raised is not None}
        moment = (frozenset(raised.items()), self.robot.behaviors_started)
        if moment == self._last:
            return None
        self._last = moment
        return (self.camera.render(raised, self.rng)[0],)


class PaddleCamera:
    def __init__(self, robot: Any) -> None:
        self.room = simulated_room_of(robot, "paddles=vision")
        self.scenes = PaddleScenes(robot)
        residents = self.room.group.residents
        self.reader = paddle_reader(residents, self.scenes.camera)
        self.names = {r.id: r.name for r in residents}
        self._view: dict[str, str] = {}
        self.camera_view: CameraView | None = None

    def read(self) -> dict[str, str]:
        new = self.scenes.next_frame()
        if new is not None:
            frame, = new
            if frame is None:
                self._view = {}
            else:
                self._view, self.camera_view = look(self.reader, frame, self.names)
        return self._view


class PaddleImages:
    """The front camera on a robot over ROS: its images (``frames``, a
    :class:`tangy_bt.ros.images.CameraFrames`) read by the paddle reader, each new image once.
    Where each seat is in the frame comes from the same camera model as the simulated room's."""

    def __init__(self, robot: Any, frames: Any) -> None:
        from tangy_plugins.activities.trivia.paddle_scenes import RoomCamera

        players = robot.env.players()
        self.frames = frames
        self.reader = paddle_reader(players, RoomCamera([p.position for p in players]))
        self.names = {p.id: p.name for p in players}
        self._number = 0
        self._view: dict[str, str] = {}
        self.camera_view: CameraView | None = None

    def read(self) -> dict[str, str]:
        number, frame = self.frames.latest()
        if number != self._number:
            self._number = number
            if frame is None:  # an image that could not be decoded: the camera saw nothing
                self._view = {}
            else:
                self._view, self.camera_view = look(self.reader, frame, self.names)
        return self._view
