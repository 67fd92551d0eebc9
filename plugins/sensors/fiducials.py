"""Fiducial markers (OpenCV ArUco) for anything the robot reads by sight: Bingo cards, Trivia
answer paddles, whatever an activity prints next.

One place knows how markers are made and found, so a fix in detection (sub-pixel corners, the
half-size pass that makes large markers four times cheaper) helps every activity. OpenCV is
imported on first use, like every sensor driver here.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import cv2
    import numpy as np


def dictionary(name: str = "DICT_4X4_1000") -> cv2.aruco.Dictionary:
    """A predefined ArUco dictionary by its OpenCV name. Smaller dictionaries (``DICT_4X4_50``)
    have markers further apart in bits, so a misread bit is less likely to give another id."""
    import cv2

    return cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, name))


def marker_image(name: str, marker_id: int, size: int) -> np.ndarray:
    """The printable marker, ``size`` pixels square, 8-bit grey (white quiet zone not included)."""
    import cv2

    return cv2.aruco.generateImageMarker(dictionary(name), marker_id, size)


class MarkerDetector:
    """Finds markers of one dictionary in a grey image.

    ``downscale`` looks on a half-size image first (for markers that are large in the frame,
    like a card held up close) and refines the corners at full size; small markers far away
    (paddles across the room) need ``downscale=False``. ``error_correction`` is the share of a
    marker's bits OpenCV may correct: lower means fewer ids decoded from a damaged marker.
    """

    def __init__(self, name: str = "DICT_4X4_1000", *, downscale: bool = True, subpixel: bool = True,
                 error_correction: float = 0.6) -> None:
        import cv2

        parameters = cv2.aruco.DetectorParameters()
        if subpixel:
            parameters.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
        parameters.errorCorrectionRate = error_correction
        self.detector = cv2.aruco.ArucoDetector(dictionary(name), parameters)
        self.downscale = downscale

    def detect(self, gray: np.ndarray) -> tuple[list[np.ndarray], list[int]]:
        """Each marker found: its four corners (4 x 2, clockwise from its top-left) and its id."""
        import cv2
        import numpy as np

        if self.downscale:
            small = cv2.resize(gray, (gray.shape[1] // 2, gray.shape[0] // 2), interpolation=cv2.INTER_AREA)
            corners, ids, _ = self.detector.detectMarkers(small)
            if ids is not None and len(ids):
                criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 20, 0.05)
                refined = []
                for found in corners:
                    points = (found.reshape(-1, 1, 2) * 2.0).astype(np.float32)
                    refined.append(cv2.cornerSubPix(gray, points, (5, 5), (-1, -1), criteria).reshape(4, 2))
                return refined, [int(i) for i in ids.flatten()]
        corners, ids, _ = self.detector.detectMarkers(gray)
        if ids is None:
            return [], []
        return [c.reshape(4, 2) for c in corners], [int(i) for i in ids.flatten()]
