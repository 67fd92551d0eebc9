"""The ``paddles`` percept: which answer paddle each player holds up, as the robot's camera
sees it from the front of the room (from anywhere else it faces one player, not the group).

``sim`` is the simulation's ground truth. ``vision`` (``tangy run trivia --vision``) renders the
room as the camera would see it — seated residents, paddles at their angles, light, blur,
noise, hands and neighbours in the way — and reads it with the real paddle reader. A frame is
rendered when what the camera could see has changed, not on every tick.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tangy_bt.camera import CameraView


class SimPaddles:
    def __init__(self, robot: Any) -> None:
        self.room = robot.env

    def read(self) -> dict[str, str]:
        return self.room.group.raised() if self.room.place_at_robot() == "front" else {}


class PaddleCamera:
    def __init__(self, robot: Any) -> None:
        from tangy_plugins.activities.trivia.paddle_reader import PaddleReader
        from tangy_plugins.activities.trivia.paddles import markers_for
        from tangy_plugins.activities.trivia.paddle_scenes import RoomCamera

        self.robot = robot
        self.room = robot.env
        self.rng = np.random.default_rng(20261)
        residents = self.room.group.residents
        self.camera = RoomCamera([r.player.position for r in residents])
        self.reader = PaddleReader(markers_for([r.id for r in residents]),
                                   zones={r.id: self.camera.seat_zone(i) for i, r in enumerate(residents)})
        self._last: tuple[Any, ...] | None = None
        self._view: dict[str, str] = {}
        self.camera_view: CameraView | None = None

    def read(self) -> dict[str, str]:
        if self.room.place_at_robot() != "front":
            self._last = None
            return {}
        group = self.room.group
        raised = {i: r.raised for i, r in enumerate(group.residents) if r.raised is not None}
        moment = (frozenset(raised.items()), self.robot.behaviors_started)
        if moment != self._last:
            self._last = moment
            frame, _ = self.camera.render(raised, self.rng)
            self._view = self.reader.read(frame)
            names = {r.id: r.name for r in group.residents}
            seen = ", ".join(f"{names[u]} {letter}" for u, letter in sorted(self._view.items()))
            self.camera_view = CameraView("Room camera (paddles)", frame, f"Paddles up: {seen or 'none'}")
        return self._view
