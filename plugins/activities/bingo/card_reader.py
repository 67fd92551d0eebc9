"""The Bingo card reader (paper Sect. 4.4.2, with ArUco standing in for SURF-matched symbols).

image → ArUco markers → which card (and so which player) → homography from every detected
marker corner to the card's layout → rectified card → the printed grid checked where the
registry says it is → red circular markers (colour blobs) → each matched to the nearest cell →
marked numbers → compared with the called numbers and the pattern → the card's state.

A card it cannot read with confidence — too few markers, the grid not where it should be, a
cell covered by something that is neither paper, ink nor a marker (a hand) — is ``occluded``:
the robot then asks to see the card, never guesses. Anything that is not a colour image is
``occluded`` too, never an exception.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from tangy_bt.errors import TangyError
from tangy_bt.reading import read_json
from tangy_plugins.activities.bingo.card import BingoCard, CardReading, read_card
from tangy_plugins.activities.bingo.numbers import labels
from tangy_plugins.activities.bingo.patterns import Pattern
from tangy_plugins.activities.bingo.printed_cards import (
    CELL,
    DICTIONARY,
    GRID_LEFT,
    GRID_TOP,
    HEIGHT,
    WIDTH,
    marker_corners,
)
from tangy_plugins.sensors.fiducials import MarkerDetector

MIN_MARKERS = 2
SCALE = 0.5  # the card is rectified at half its print resolution: plenty for markers, 4x faster
GRID_DARK = 0.6  # share of grid-line samples that must be ink
FOREIGN_LIMIT = 0.2  # share of a cell that may be neither paper, ink nor marker
MARKER_SHARE = 0.12  # a marked cell is at least this red; a neighbour's marker spills at most ~6 %


@dataclass(frozen=True)
class RegisteredCard:
    card_id: int
    player: str
    seat: int
    card: BingoCard
    cells: list[list[tuple[int, ...]]]  # (x0, y0, x1, y1) in the printed card's pixels


@dataclass(frozen=True)
class Registry:
    cards: dict[int, RegisteredCard]

    @classmethod
    def load(cls, path: Path) -> Registry:
        try:
            document = read_json(path, what="card registry")
            cards = {}
            for c in document["cards"]:
                grid = tuple(tuple(int(n) for n in row) for row in c["numbers"])
                cells = [[tuple(int(v) for v in box) for box in row] for row in c["cells"]]
                cards[int(c["card_id"])] = RegisteredCard(int(c["card_id"]), str(c["player"]), int(c["seat"]),
                                                          BingoCard(f"card-{c['card_id']}", grid), cells)
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            raise TangyError(f"{path} is not a card registry ({exc!r})") from None
        return cls(cards)


@dataclass(frozen=True)
class CardView:
    """What the reader made of one image."""

    state: str
    card_id: int | None = None
    player: str | None = None
    marked: tuple[int, ...] = ()
    reading: CardReading | None = None
    why: str = ""
    extra: dict[str, Any] = field(default_factory=dict)
    #: Printed-card pixels → photo pixels (3×3), when the card was found: to draw over the photo.
    to_photo: Any = None

    def to_json(self) -> dict[str, Any]:
        reading = self.reading
        return {"card_id": self.card_id, "player": self.player, "state": self.state,
                "marked": labels(self.marked), "wrong": labels(reading.wrong) if reading else [],
                "missing": labels(reading.missing) if reading else [], "why": self.why}


class CardReader:
    def __init__(self, registry: Registry) -> None:
        self.registry = registry
        self.markers = MarkerDetector(DICTIONARY)

    def read(self, image: Any, called: set[int], pattern: Pattern) -> CardView:
        if not isinstance(image, np.ndarray) or image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
            return CardView("occluded", why="not a colour image")
        if min(image.shape[:2]) < 64:
            return CardView("occluded", why="image too small")
        card_view = self._rectify(image)
        if isinstance(card_view, str):
            return CardView("occluded", why=card_view)
        registered, view, homography = card_view
        to_photo = np.linalg.inv(homography) @ np.diag([SCALE, SCALE, 1.0])
        marked = self._marked(view, registered)
        if isinstance(marked, str):
            return CardView("occluded", registered.card_id, registered.player, why=marked, to_photo=to_photo)
        reading = read_card(registered.card, marked, called, pattern)
        return CardView(reading.state, registered.card_id, registered.player, tuple(sorted(marked)), reading,
                        to_photo=to_photo)

    def _rectify(self, image: np.ndarray) -> tuple[RegisteredCard, tuple[np.ndarray, np.ndarray], np.ndarray] | str:
        corners, ids = self.markers.detect(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY))
        if not ids:
            return "no card marker in view"
        by_card: dict[int, list[tuple[int, np.ndarray]]] = {}
        for marker_id, found in zip(ids, corners):
            by_card.setdefault(marker_id // 4, []).append((marker_id % 4, found))
        card_id, seen = max(by_card.items(), key=lambda kv: len({c for c, _ in kv[1]}))
        if len({c for c, _ in seen}) < MIN_MARKERS:
            return "too few card markers in view"
        registered = self.registry.cards.get(card_id)
        if registered is None:
            return f"card {card_id} is not in the registry"
        source = np.concatenate([found for _, found in seen]).astype(np.float32)
        target = np.concatenate([marker_corners(corner) for corner, _ in seen]) * SCALE
        homography, inliers = cv2.findHomography(source, target, cv2.RANSAC, 6.0)
        if homography is None or inliers.sum() < 6:
            return "the card's markers do not agree on where it is"
        flat = cv2.warpPerspective(image, homography, (int(WIDTH * SCALE), int(HEIGHT * SCALE)),
                                   flags=cv2.INTER_AREA, borderValue=(128, 128, 128))
        hsv = cv2.cvtColor(flat, cv2.COLOR_BGR2HSV)
        lightness = _even_light(hsv[:, :, 2])
        if not self._grid_in_place(lightness):
            return "the grid is not where the card's layout puts it"
        return registered, (hsv, lightness), homography

    @staticmethod
    def _grid_in_place(lightness: np.ndarray) -> bool:
        """The printed grid lines are dark where the layout says (within a few pixels)."""
        samples = []
        along = (np.linspace(GRID_TOP + 20, GRID_TOP + 5 * CELL - 20, 40) * SCALE).astype(int)
        across = along - int(GRID_TOP * SCALE) + int(GRID_LEFT * SCALE)
        for k in range(6):
            x, y = int((GRID_LEFT + k * CELL) * SCALE), int((GRID_TOP + k * CELL) * SCALE)
            samples += [lightness[along, x - 3:x + 4].min(axis=1), lightness[y - 3:y + 4, across].min(axis=0)]
        return float(np.mean(np.concatenate(samples) < 0.6)) >= GRID_DARK

    @staticmethod
    def _marked(view: tuple[np.ndarray, np.ndarray], registered: RegisteredCard) -> set[int] | str:
        hsv, lightness = view
        h, s = hsv[:, :, 0], hsv[:, :, 1]
        red_pixels = (((h <= 10) | (h >= 165)) & (s >= 110) & (hsv[:, :, 2] >= 50)).astype(np.uint8)
        red = cv2.morphologyEx(red_pixels, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
        paper = (lightness >= 0.75) & (s <= 70)
        ink = lightness <= 0.55
        foreign = ~(paper | ink | red.astype(bool))
        marked = set()
        for r, row in enumerate(registered.cells):
            for c, box in enumerate(row):
                x0, y0, x1, y1 = (int(v * SCALE) for v in box)
                number = registered.card.grid[r][c]
                if foreign[y0:y1, x0:x1].mean() > FOREIGN_LIMIT:
                    return f"something covers the cell of {number or 'FREE'}"
                # a marker belongs to the cell it mostly covers, even off-centre or over a line
                if number and red[y0:y1, x0:x1].mean() >= MARKER_SHARE:
                    marked.add(number)
        return marked


def _even_light(value: np.ndarray) -> np.ndarray:
    """Brightness relative to the paper around it (0-1), so a shadow or a lamp does not change
    what counts as paper, ink or marker."""
    small = cv2.resize(value, (value.shape[1] // 4, value.shape[0] // 4), interpolation=cv2.INTER_AREA)
    paper = cv2.GaussianBlur(cv2.dilate(small, np.ones((7, 7), np.uint8)).astype(np.float32), (0, 0), 3)
    paper = cv2.resize(paper, (value.shape[1], value.shape[0]), interpolation=cv2.INTER_LINEAR)
    return value.astype(np.float32) / np.maximum(paper, 1.0)


def load_image(path: Path) -> np.ndarray | None:
    """The image in a file, or None when it is missing or not an image (the reader: occluded)."""
    try:
        data = np.fromfile(path, dtype=np.uint8)
    except OSError:
        return None
    image = cv2.imdecode(data, cv2.IMREAD_UNCHANGED) if data.size else None
    if image is not None and image.ndim == 3 and image.shape[2] == 4:
        image = cv2.cvtColor(image, cv2.COLOR_BGRA2BGR)
    return image


#: BGR colours of what the overlay shows: a marked number that was called, one marked but never
#: called (to remove), one called but not marked (missing).
OVERLAY = {"marked": (60, 160, 40), "wrong": (40, 40, 220), "missing": (0, 150, 255)}


def _on_photo(view: CardView, x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    """A box on the printed card → its four corners in the photo (float, shape 4×2)."""
    corners = np.array([[[x0, y0], [x1, y0], [x1, y1], [x0, y1]]], dtype=np.float64)
    return cv2.perspectiveTransform(corners, view.to_photo)[0]


def card_on_photo(view: CardView) -> np.ndarray | None:
    """The card's four corners in the photo, when it was found."""
    return _on_photo(view, 0, 0, WIDTH, HEIGHT) if view.to_photo is not None else None


def cells_on_photo(view: CardView, registry: Registry) -> list[tuple[str, int, np.ndarray]]:
    """Each marked, wrong (marked, never called) and missing (called, not marked) cell as
    ``(kind, number, its four corners in the photo)``: what the overlay draws and a kept
    session annotates."""
    registered = registry.cards.get(view.card_id) if view.card_id is not None else None
    if registered is None or view.to_photo is None:
        return []
    reading = view.reading
    kinds = {**{n: "marked" for n in view.marked},
             **({n: "wrong" for n in reading.wrong} if reading else {}),
             **({n: "missing" for n in reading.missing} if reading else {})}
    found = []
    for r, row in enumerate(registered.cells):
        for c, box in enumerate(row):
            number = registered.card.grid[r][c]
            if number in kinds:
                found.append((kinds[number], number, _on_photo(view, *box)))
    return found


def overlay(image: np.ndarray, view: CardView, registry: Registry) -> np.ndarray:
    """The photo with what was read drawn over it: each marked, wrong and missing cell outlined
    where it is in the photo, and the card's state written at the top."""
    drawn = image.copy()
    scale = max(1, round(min(image.shape[:2]) / 400))
    for kind, _, corners in cells_on_photo(view, registry):
        cv2.polylines(drawn, [corners.astype(np.int32)], True, OVERLAY[kind], 3 * scale, cv2.LINE_AA)
    who = f"{view.player}'s card" if view.player else "the card"
    caption = f"{who}: {view.state.replace('_', ' ')}" + (f" ({view.why})" if view.why else "")
    cv2.rectangle(drawn, (0, 0), (drawn.shape[1], 34 * scale), (255, 255, 255), -1)
    cv2.putText(drawn, caption, (8 * scale, 25 * scale), cv2.FONT_HERSHEY_SIMPLEX, 0.75 * scale, (20, 20, 20),
                2 * scale, cv2.LINE_AA)
    return drawn
