"""Reading the answer paddles held up in one camera frame of the room.

frame → ArUco markers (full resolution: paddles across the room are small) → each known
marker's player and letter → one answer per player. A player who shows two different letters
at once gives no answer until only one is up; markers that are not in the registry are
ignored. With ``zones`` (where in the frame each player's seat is), a paddle seen far from
its owner's seat is ignored too: a neighbour's arm across a marker can, rarely, turn it into
another valid marker, and crediting the wrong resident is the one error that must not happen.
Anything that is not a colour image reads as nobody answering, never an exception.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from tangy_plugins.activities.trivia.paddles import DICTIONARY
from tangy_plugins.sensors.fiducials import MarkerDetector

#: OpenCV's default lets a marker with several damaged bits be decoded; across a room that
#: trades a missed paddle for a wrong one, and crediting the wrong resident is the worse error:
#: only markers read exactly count.
ERROR_CORRECTION = 0.0


@dataclass(frozen=True)
class PaddleView:
    answers: dict[str, str]  # player → letter
    ambiguous: tuple[str, ...] = ()  # players showing more than one letter
    unknown: tuple[int, ...] = ()  # marker ids not in the registry
    misplaced: tuple[str, ...] = ()  # players whose paddle was seen away from their seat
    where: dict[str, Any] = field(default_factory=dict)  # player → the answer's marker corners in the frame


class PaddleReader:
    """``markers``: marker id → (player, letter); ``zones``: player → (x0, x1), the columns of
    the frame where that player's paddle can be (None: anywhere, e.g. a photo)."""

    def __init__(self, markers: dict[int, tuple[str, str]],
                 zones: dict[str, tuple[float, float]] | None = None) -> None:
        self.markers = markers
        self.zones = zones
        self.detector = MarkerDetector(DICTIONARY, downscale=False, error_correction=ERROR_CORRECTION)

    def view(self, image: Any) -> PaddleView:
        if not isinstance(image, np.ndarray) or image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
            return PaddleView({})
        corners, ids = self.detector.detect(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY))
        shown: dict[str, set[str]] = {}
        where: dict[str, Any] = {}
        unknown, misplaced = [], []
        for marker, found in zip(ids, corners):
            if marker not in self.markers:
                unknown.append(marker)
                continue
            player, letter = self.markers[marker]
            zone = self.zones.get(player) if self.zones is not None else None
            if zone is not None and not zone[0] <= float(found[:, 0].mean()) <= zone[1]:
                misplaced.append(player)
                continue
            shown.setdefault(player, set()).add(letter)
            where[player] = tuple((float(x), float(y)) for x, y in found)
        answers = {p: next(iter(letters)) for p, letters in shown.items() if len(letters) == 1}
        ambiguous = tuple(sorted(p for p, letters in shown.items() if len(letters) > 1))
        return PaddleView(answers, ambiguous, tuple(sorted(unknown)), tuple(sorted(misplaced)),
                          {p: where[p] for p in answers})

    def read(self, image: Any) -> dict[str, str]:
        return self.view(image).answers
