"""The robot's vision in the simulation: real OpenCV detectors on rendered camera frames.

With ``tangy run bingo --vision`` (driver ``user_view=vision``; help requests come from the
infrared detector, ``tangy_plugins.sensors.ir_help``), the card in front of the robot is
rendered as its camera would see it — the resident's printed card and markers, perspective,
light, blur, noise, sometimes a hand — and read by the card reader. A frame is rendered when
something the camera could see has changed, not on every tick.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from tangy_plugins.activities.bingo.card_reader import CardReader, RegisteredCard, Registry
from tangy_plugins.activities.bingo.card_scenes import Distortion, scene
from tangy_plugins.activities.bingo.printed_cards import cell_box

from tangy_bt.camera import CameraView

HAND_RATE = 0.05


def _distortion(rng: np.random.Generator) -> Distortion:
    return Distortion(tilt=float(rng.uniform(5, 45)), turn=float(rng.uniform(-20, 20)),
                      blur=float(rng.uniform(0, 2)), noise=float(rng.uniform(2, 10)),
                      light=float(rng.uniform(0, 0.5)), hand=bool(rng.random() < HAND_RATE))


class CardCamera:
    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.room = robot.env
        self.rng = np.random.default_rng(20260)
        self._reader: CardReader | None = None
        self._last: tuple[Any, ...] | None = None
        self._view: dict[str, tuple[str, Any]] = {}
        self.camera_view: CameraView | None = None

    def reader(self) -> CardReader:
        if self._reader is None:
            cards = {}
            for index, p in enumerate(self.room.group.residents):
                cells = [[cell_box(r, c) for c in range(5)] for r in range(5)]
                cards[index] = RegisteredCard(index, p.name, p.seat, p.card, cells)
            self._reader = CardReader(Registry(cards))
        return self._reader

    def read(self) -> dict[str, tuple[str, Any]]:
        at = self.room.user_at_robot()
        resident = self.room.group.resident(at.id) if at else None
        if resident is None or not resident.holds_card_up:
            self._last = None
            return {}
        game = resident.game
        moment = (resident.id, frozenset(resident.marked), len(game.called), self.robot.behaviors_started)
        if moment != self._last:
            self._last = moment
            index = self.room.group.residents.index(resident)
            frame = scene(resident.card, index, resident.name, resident.marked, _distortion(self.rng), self.rng)
            view = self.reader().read(frame, set(game.called), game.pattern)
            seen = (f"{resident.name}'s card: {len(view.marked)} marked, {view.state.replace('_', ' ')}"
                    if view.state != "occluded" else f"{resident.name}'s card: not readable ({view.why})")
            self.camera_view = CameraView("Card camera", frame, seen)
            self._view = {} if view.state == "occluded" else {
                resident.id: (view.state, view.reading.details() if view.reading else {})}
        return self._view
