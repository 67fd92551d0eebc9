"""What a camera driver last saw, for the people watching (paper Fig. 3: the robot, help and
card views of the demonstration interface).

A sensor driver that looks through a camera keeps its latest frame as a :class:`CameraView` in
``camera_view``; the app shows every such view beside the game. Keeping only the last frame
(no queue) means watching costs the robot nothing when nobody looks.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

_frames = itertools.count(1)


@dataclass(frozen=True)
class CameraView:
    #: What the caregiver calls this camera ("Card camera").
    title: str
    #: The frame as the detector saw it: an 8-bit BGR or grey image (a NumPy array).
    image: Any
    #: What the detector read in it, in words ("Margaret's card: 4 marked, no Bingo").
    caption: str
    #: Increases with every new view, so a page redraws only a frame it has not shown.
    number: int = field(default_factory=lambda: next(_frames))
