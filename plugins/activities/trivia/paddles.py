"""Printable answer paddles: four per player (A, B, C, D), A3 portrait at 150 dpi (print on
card or mount on foam board: light to hold up).

The side that faces the robot carries one large ArUco marker (24 cm, with a white margin of
most of one of its cells, which the detector needs to find its outline) over a band in the
letter's colour with the letter and the player's name. At 24 cm the back row's markers are
still about 25 pixels across in the robot's wide camera; at A4 they were too small to read.

The marker's id says whose paddle it is and which letter: player k (in the residents file's
order) holds ids 4k..4k+3. The ids come from a small dictionary (50 markers, so at most 12
players) whose markers differ in many bits, so a misread marker does not turn into another
player's answer. The registry (JSON) lists every paddle.
"""

from __future__ import annotations

import json
from collections.abc import Hashable, Sequence
from pathlib import Path

import numpy as np

from tangy_bt.atomic_files import write_image_atomic, write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.reading import read_json
from tangy_bt.roster import RosterEntry

LETTERS = ("A", "B", "C", "D")
DICTIONARY = "DICT_4X4_50"
MAX_PLAYERS = 12
DPI = 150
WIDTH, HEIGHT = 1754, 2480  # A3 at 150 dpi
SIZE_M = (0.297, 0.420)
MARKER = 1400
MARGIN = (WIDTH - MARKER) // 2  # 177 px: most of a cell of the 6-cell-wide marker
BAND_TOP = MARGIN + MARKER + 150
#: Colours residents tell apart even with weak sight (BGR): red, blue, orange, green.
COLOURS = {"A": (40, 40, 200), "B": (170, 90, 20), "C": (20, 140, 235), "D": (60, 150, 40)}


def marker_id(player_index: int, letter: str) -> int:
    return 4 * player_index + LETTERS.index(letter)


def markers_for(players: Sequence[Hashable]) -> dict[int, tuple[Hashable, str]]:
    """marker id → (player, letter) for players in paddle order: what ``make_paddles`` prints."""
    return {marker_id(i, letter): (player, letter) for i, player in enumerate(players) for letter in LETTERS}


def marker_corners_m(*, with_margin: bool = False) -> np.ndarray:
    """The marker's corners on the paddle in metres from its centre (x right, y up), in ArUco's
    order (clockwise from top-left); ``with_margin`` gives the white square around it instead."""
    scale = SIZE_M[0] / WIDTH
    extra = MARGIN if with_margin else 0
    x0, x1 = (MARGIN - extra - WIDTH / 2) * scale, (MARGIN + MARKER + extra - WIDTH / 2) * scale
    y0, y1 = (HEIGHT / 2 - MARGIN + extra) * scale, (HEIGHT / 2 - MARGIN - MARKER - extra) * scale
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])


def render(player_index: int, letter: str, name: str) -> np.ndarray:
    """The printable paddle, BGR."""
    import cv2

    from tangy_plugins.sensors.fiducials import marker_image

    image = np.full((HEIGHT, WIDTH, 3), 255, np.uint8)
    image[MARGIN:MARGIN + MARKER, MARGIN:MARGIN + MARKER] = marker_image(DICTIONARY, marker_id(player_index, letter),
                                                                         MARKER)[:, :, None]
    cv2.rectangle(image, (MARGIN, BAND_TOP), (WIDTH - MARGIN, HEIGHT - MARGIN), COLOURS[letter], -1)
    font = cv2.FONT_HERSHEY_DUPLEX
    (w, h), _ = cv2.getTextSize(letter, font, 15.0, 50)
    cv2.putText(image, letter, (MARGIN + 80, BAND_TOP + (HEIGHT - MARGIN - BAND_TOP + h) // 2), font, 15.0,
                (255, 255, 255), 50, cv2.LINE_AA)
    cv2.putText(image, name[:14], (MARGIN + 160 + w, HEIGHT - MARGIN - 80), font, 3.0, (255, 255, 255), 6,
                cv2.LINE_AA)
    return image


def make_paddles(players: list[RosterEntry], out: Path) -> Path:
    """Write ``<seat>-<name>-<letter>.png`` for every player and letter, and registry.json."""
    import cv2

    if len(players) > MAX_PLAYERS:
        raise TangyError(f"paddles can be made for at most {MAX_PLAYERS} players, not {len(players)}")
    paddles = []
    for index, player in enumerate(players):
        for letter in LETTERS:
            stem = "".join(ch for ch in player.name if ch.isalnum())[:20] or "player"
            image_path = out / f"seat{player.seat}-{stem}-{letter}.png"
            write_image_atomic(image_path, render(index, letter, player.name), (cv2.IMWRITE_PNG_COMPRESSION, 6))
            paddles.append({"marker": marker_id(index, letter), "player": player.name, "seat": player.seat,
                            "letter": letter, "image": image_path.name})
    registry = out / "registry.json"
    write_text_atomic(registry, json.dumps({"format": "tangy_bt.trivia_paddles", "version": 1,
                                            "dictionary": DICTIONARY, "dpi": DPI, "paddles": paddles}, indent=1))
    return registry


def load_registry(path: Path) -> dict[int, tuple[str, str]]:
    """marker id → (player, letter), from a registry ``make_paddles`` wrote."""
    try:
        document = read_json(path, what="paddle registry")
        if not isinstance(document, dict) or document.get("format") != "tangy_bt.trivia_paddles":
            raise ValueError("not a paddle registry")
        return {int(p["marker"]): (str(p["player"]), str(p["letter"])) for p in document["paddles"]}
    except (ValueError, KeyError, TypeError, AttributeError) as exc:
        raise TangyError(f"{path} is not a paddle registry ({exc})") from None
