"""The robot's vision in the simulation: real OpenCV detectors on rendered camera frames.

With ``tangy run bingo --vision`` (driver ``user_view=vision``; help requests come from the
infrared detector, ``tangy_plugins.sensors.ir_help``), the card in front of the robot is
rendered as its camera would see it — the resident's printed card and markers, perspective,
light, blur, noise, sometimes a hand — and read by the card reader. A frame is rendered when
something the camera could see has changed, not on every tick.

On a robot over ROS whose profile maps ``user_view`` to a camera's image topic,
:class:`CardImages` reads the robot's images with the same reader, each new image once; the
card in view says whose it is (its markers), as on a real table.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from tangy_bt.activity import Player
from tangy_bt.camera import CameraView, Found
from tangy_bt.sim.simulated_room import simulated_room_of
from tangy_plugins.activities.bingo.card import BingoCard
from tangy_plugins.activities.bingo.card_reader import (
    CardReader,
    CardView,
    RegisteredCard,
    Registry,
    card_on_photo,
    cells_on_photo,
)
from tangy_plugins.activities.bingo.card_scenes import Distortion, scene
from tangy_plugins.activities.bingo.numbers import label
from tangy_plugins.activities.bingo.printed_cards import cell_box

HAND_RATE = 0.05


def _distortion(rng: np.random.Generator) -> Distortion:
    return Distortion(tilt=float(rng.uniform(5, 45)), turn=float(rng.uniform(-20, 20)),
                      blur=float(rng.uniform(0, 2)), noise=float(rng.uniform(2, 10)),
                      light=float(rng.uniform(0, 0.5)), hand=bool(rng.random() < HAND_RATE))


def card_reader(players: Sequence[Player], cards: Sequence[BingoCard]) -> CardReader:
    """A reader for the game's cards: card ``i`` is printed with player ``i``'s markers."""
    cells = [[cell_box(r, c) for c in range(5)] for r in range(5)]
    return CardReader(Registry({i: RegisteredCard(i, p.name, p.seat, card, cells)
                                for i, (p, card) in enumerate(zip(players, cards))}))


#: How a cell the reader found is labelled on the frame: its number, and why it matters.
CELL_LABELS = {"marked": "{}", "wrong": "{} marked, not called", "missing": "{} called, not marked"}


def found_on_card(reader: CardReader, view: CardView, whose: str) -> tuple[Found, ...]:
    """The card's outline and each marked, wrong and missing cell, where they are in the frame."""
    card = card_on_photo(view)
    if card is None:
        return ()
    cells = (Found(tuple(map(tuple, corners)), CELL_LABELS[kind].format(label(number)))
             for kind, number, corners in cells_on_photo(view, reader.registry))
    return (Found(tuple(map(tuple, card)), f"{whose}: {view.state.replace('_', ' ')}"), *cells)


def look(reader: CardReader, frame: np.ndarray, game: Any, name: str | None) -> tuple[CardView, CameraView]:
    """Read ``frame`` against the game's calls and pattern; ``name``: whose card the camera
    faces, when known (else the card's own markers say)."""
    view = reader.read(frame, set(game.called), game.pattern)
    whose = f"{name or view.player}'s card" if name or view.player else "No card"
    seen = (f"{whose}: {len(view.marked)} marked, {view.state.replace('_', ' ')}"
            if view.state != "occluded" else f"{whose}: not readable ({view.why})")
    return view, CameraView("Card camera", frame, seen, found_on_card(reader, view, whose))


def percept(view: CardView, user: str) -> dict[str, tuple[str, Any]]:
    return {} if view.state == "occluded" else {user: (view.state, view.reading.details() if view.reading else {})}


class CardScenes:
    """The simulated room as the card camera sees it (also what the ROS test robot's camera
    publishes): a new frame when what it could see has changed."""

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.room = robot.env
        self.rng = np.random.default_rng(20260)
        self._last: tuple[Any, ...] | None = None

    def next_frame(self) -> tuple[Any, np.ndarray | None] | None:
        """None when nothing changed; else the resident whose card is in view and its frame, or
        (None, None) when the card went out of view."""
        at = self.room.player_at_robot()
        resident = self.room.group.resident(at.id) if at else None
        if resident is None or not resident.holds_card_up:
            gone, self._last = self._last is not None, None
            return (None, None) if gone else None
        game = resident.game
        moment = (resident.id, frozenset(resident.marked), len(game.called), self.robot.behaviors_started)
        if moment == self._last:
            return None
        self._last = moment
        index = self.room.group.residents.index(resident)
        return resident, scene(resident.card, index, resident.name, resident.marked, _distortion(self.rng), self.rng)


class CardCamera:
    def __init__(self, robot: Any) -> None:
        self.room = simulated_room_of(robot, "user_view=vision")
        self.scenes = CardScenes(robot)
        self._reader: CardReader | None = None
        self._view: dict[str, tuple[str, Any]] = {}
        self.camera_view: CameraView | None = None

    def reader(self) -> CardReader:
        if self._reader is None:
            residents = self.room.group.residents
            self._reader = card_reader(residents, [r.card for r in residents])
        return self._reader

    def read(self) -> dict[str, tuple[str, Any]]:
        new = self.scenes.next_frame()
        if new is not None:
            resident, frame = new
            if frame is None:
                self._view = {}
            else:
                view, self.camera_view = look(self.reader(), frame, resident.game, resident.name)
                self._view = percept(view, resident.id)
        return self._view


class CardImages:
    """The card camera on a robot over ROS: its images (``frames``, a
    :class:`tangy_bt.ros.images.CameraFrames`) read by the card reader against the game."""

    def __init__(self, robot: Any, frames: Any) -> None:
        self.env = robot.env
        self.frames = frames
        self._reader: CardReader | None = None
        self._number = 0
        self._view: dict[str, tuple[str, Any]] = {}
        self.camera_view: CameraView | None = None

    def read(self) -> dict[str, tuple[str, Any]]:
        game = self.env.game
        number, frame = self.frames.latest()
        if game is None or number == self._number:
            return self._view
        self._number = number
        if frame is None:  # an image that could not be decoded: the camera saw nothing
            self._view = {}
            return self._view
        if self._reader is None:
            self._reader = card_reader(game.players, [game.cards[p.id] for p in game.players])
        view, self.camera_view = look(self._reader, frame, game, None)
        self._view = {} if view.card_id is None else percept(view, game.players[view.card_id].id)
        return self._view
