"""What a camera driver last saw, for the people watching (paper Fig. 3: the robot, help and
card views of the demonstration interface).

A sensor driver that looks through a camera keeps its latest frame as a :class:`CameraView` in
``camera_view``; the app shows every such view beside the game, and a kept session stores each
new one as a JPEG with what the reader found (:mod:`tangy_bt.sessions.camera_frames`). Keeping
only the last frame (no queue) means watching costs the robot nothing when nobody looks.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

Point = tuple[float, float]

_frames = itertools.count(1)


@dataclass(frozen=True)
class Found:
    """One thing a reader found in a frame, where it found it: a card's or a marker's corners, a
    marked cell's outline, a single point. Kept in the frame's pixels (x right, y down) so a
    researcher sees the reader's evidence drawn on the very image it read (Foxglove's
    ImageAnnotations), not only its conclusion."""

    #: Three or more: a closed outline; one or two: points.
    points: tuple[Point, ...]
    #: What was read there ("B7", "A", "Margaret's card"), or "".
    label: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"points": [[round(float(x), 1), round(float(y), 1)] for x, y in self.points], "label": self.label}


@dataclass(frozen=True)
class CameraView:
    """What a camera driver shows the caregivers (its ``camera_view``): the app draws the frame
    beside what the detector made of it, so a caregiver can tell a misread from a mistake."""

    #: What the caregiver calls this camera ("Card camera").
    title: str
    #: The frame as the detector saw it: an 8-bit BGR or grey image (a NumPy array).
    image: Any
    #: What the detector read in it, in words ("Margaret's card: 4 marked, no Bingo").
    caption: str
    #: Where in the frame the detector found what the caption says.
    found: tuple[Found, ...] = ()
    #: Increases with every new view, so a page redraws only a frame it has not shown.
    number: int = field(default_factory=lambda: next(_frames))
