"""Printable Bingo cards and their registry (paper Sect. 4.4.2).

Each card is a PNG at 200 dpi (6 x 7.5 inches): large black numbers on white in a thick grid,
and four ArUco markers at its corners, clear of the numbers. The markers' ids say which card
it is (card k carries ids 4k..4k+3, one per corner), so the card identifies its player, and
their corners tell the reader where the card is even when a hand covers one of them. The
registry (JSON) lists, per card, its id, player, seat, the 25 numbers and each cell's box in
the card image's pixels.
"""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from tangy_bt.atomic_files import write_image_atomic, write_text_atomic
from tangy_bt.roster import RosterEntry
from tangy_plugins.activities.bingo.card import BingoCard
from tangy_plugins.activities.bingo.numbers import FREE, LETTERS
from tangy_plugins.sensors.fiducials import marker_image

DPI = 200
WIDTH, HEIGHT = 1200, 1500
MARKER = 140
MARGIN = 40
CELL = 190
GRID_LEFT, GRID_TOP = (WIDTH - 5 * CELL) // 2, 310
LETTER_ROW = 250
GRID_LINE = 8
DICTIONARY = "DICT_4X4_1000"

#: Top-left corner of each marker on the card: top-left, top-right, bottom-right, bottom-left.
MARKER_ORIGINS = ((MARGIN, MARGIN), (WIDTH - MARGIN - MARKER, MARGIN),
                  (WIDTH - MARGIN - MARKER, HEIGHT - MARGIN - MARKER), (MARGIN, HEIGHT - MARGIN - MARKER))


def marker_corners(corner: int) -> np.ndarray:
    """The marker's four corners on the card, in ArUco's order (clockwise from top-left)."""
    x, y = MARKER_ORIGINS[corner]
    return np.array([[x, y], [x + MARKER, y], [x + MARKER, y + MARKER], [x, y + MARKER]], dtype=np.float32)


def cell_box(row: int, column: int) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1) of a cell's inside, in card pixels."""
    x0, y0 = GRID_LEFT + column * CELL, GRID_TOP + row * CELL
    return (x0 + GRID_LINE, y0 + GRID_LINE, x0 + CELL - GRID_LINE, y0 + CELL - GRID_LINE)


def _centred(image: np.ndarray, text: str, centre: tuple[int, int], scale: float, thickness: int) -> None:
    font = cv2.FONT_HERSHEY_DUPLEX
    (w, h), _ = cv2.getTextSize(text, font, scale, thickness)
    cv2.putText(image, text, (centre[0] - w // 2, centre[1] + h // 2), font, scale, (0, 0, 0), thickness,
                cv2.LINE_AA)


def render(card: BingoCard, index: int, player: str) -> np.ndarray:
    """The printable card, BGR."""
    image = np.full((HEIGHT, WIDTH, 3), 255, np.uint8)
    for corner, (x, y) in enumerate(MARKER_ORIGINS):
        marker = marker_image(DICTIONARY, 4 * index + corner, MARKER)
        image[y:y + MARKER, x:x + MARKER] = marker[:, :, None]
    for column, letter in enumerate(LETTERS):
        _centred(image, letter, (GRID_LEFT + column * CELL + CELL // 2, LETTER_ROW), 3.0, 9)
    for k in range(6):
        cv2.line(image, (GRID_LEFT + k * CELL, GRID_TOP), (GRID_LEFT + k * CELL, GRID_TOP + 5 * CELL), (0, 0, 0),
                 GRID_LINE)
        cv2.line(image, (GRID_LEFT, GRID_TOP + k * CELL), (GRID_LEFT + 5 * CELL, GRID_TOP + k * CELL), (0, 0, 0),
                 GRID_LINE)
    for row in range(5):
        for column in range(5):
            number = card.grid[row][column]
            centre = (GRID_LEFT + column * CELL + CELL // 2, GRID_TOP + row * CELL + CELL // 2)
            _centred(image, "FREE" if number == FREE else str(number), centre, 1.8 if number == FREE else 3.5, 10)
    _centred(image, player[:18], (WIDTH // 2, HEIGHT - MARGIN - MARKER // 2), 2.2, 5)
    return image


def make_cards(players: list[RosterEntry], out: Path, seed: int = 0) -> Path:
    """Write card-<n>.png for each player and registry.json; returns the registry's path."""
    rng = np.random.default_rng(seed)
    cards = []
    for index, player in enumerate(players):
        card = BingoCard.generate(f"card-{index}", rng)
        image_path = out / f"card-{index}.png"
        write_image_atomic(image_path, render(card, index, player.name), (cv2.IMWRITE_PNG_COMPRESSION, 6))
        cards.append({
            "card_id": index, "player": player.name, "seat": player.seat, "image": image_path.name,
            "numbers": [list(row) for row in card.grid],
            "cells": [[list(cell_box(r, c)) for c in range(5)] for r in range(5)],
        })
    registry = out / "registry.json"
    write_text_atomic(registry, json.dumps({"format": "tangy_bt.bingo_cards", "version": 1, "dpi": DPI,
                                            "size": [WIDTH, HEIGHT], "dictionary": DICTIONARY, "cards": cards},
                                           indent=1))
    return registry
