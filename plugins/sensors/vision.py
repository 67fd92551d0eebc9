"""The robot's vision in the simulation: real OpenCV detectors on rendered camera frames.

With ``tangy run bingo --vision`` (drivers ``user_view=vision``, ``help_requests=vision``),
the card in front of the robot is rendered as its camera would see it — the resident's
printed card and markers, perspective, light, blur, noise, sometimes a hand — and read by the
card reader; and the room is rendered in infrared and searched for revealed triangles. A frame
is rendered when something the camera could see has changed, not on every tick.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tangy_bt.hookspecs import hookimpl
from tangy_plugins.activities.bingo.card_scenes import Distortion, scene
from tangy_plugins.activities.bingo.printed_cards import cell_box
from tangy_plugins.sensors.card_reader import CardReader, RegisteredCard, Registry
from tangy_plugins.sensors.help_ir import render_ir, seats_requesting

HAND_RATE = 0.05
IR_SIZE = (480, 640)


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

    def reader(self) -> CardReader:
        if self._reader is None:
            cards = {}
            for index, p in enumerate(self.room.participants):
                cells = [[cell_box(r, c) for c in range(5)] for r in range(5)]
                cards[index] = RegisteredCard(index, p.name, p.seat, p.card, cells)
            self._reader = CardReader(Registry(cards))
        return self._reader

    def read(self) -> dict[str, tuple[str, Any]]:
        resident = self.room.user_at_robot()
        if resident is None or not resident.holds_card_up:
            self._last = None
            return {}
        game = resident.game
        moment = (resident.id, frozenset(resident.marked), len(game.called), self.robot.behaviors_started)
        if moment != self._last:
            self._last = moment
            index = self.room.participants.index(resident)
            frame = scene(resident.card, index, resident.name, resident.marked, _distortion(self.rng), self.rng)
            view = self.reader().read(frame, set(game.called), game.pattern)
            self._view = {} if view.state == "occluded" else {
                resident.id: (view.state, view.reading.details() if view.reading else {})}
        return self._view


class InfraredHelp:
    def __init__(self, robot: Any) -> None:
        self.room = robot.env
        self.rng = np.random.default_rng(20261)
        self.since: dict[str, float] = {}
        self._last: frozenset[str] | None = None

    def devices(self) -> dict[str, tuple[float, float]]:
        """Where each seat's device appears in the rear IR camera's image (fixed mounting)."""
        out = {}
        for p in self.room.participants:
            x, y = p.position
            out[p.id] = (IR_SIZE[1] / 2 + x * 70, IR_SIZE[0] - 60 - (y - 2.0) * 60)
        return out

    def read(self) -> dict[str, float]:
        lit = frozenset(self.room.help_since)
        if lit != self._last:
            self._last = lit
            seen = seats_requesting(render_ir(self.devices(), set(lit), self.rng, IR_SIZE), self.devices())
            now = self.room.clock.now()
            self.since = {u: self.since.get(u, now) for u in seen}
        return dict(self.since)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept="user_view", name="vision", factory=CardCamera)
    register(percept="help_requests", name="vision", factory=InfraredHelp)
