"""Help requests seen in infrared (paper Sect. 4.4.3): pressing the button on a player's
assistance device reveals an IR-reflective triangle; the detector finds bright triangles in
the IR image and maps each to the seat whose device is nearest. Bright reflections that are
not triangles (a glass, a watch) are ignored."""

from __future__ import annotations

from collections.abc import Mapping

import cv2
import numpy as np

Point = tuple[float, float]
MIN_AREA, MAX_AREA = 60, 4000
MAX_SEAT_DISTANCE = 40.0  # pixels between a triangle and a seat's device


def find_triangles(ir: np.ndarray) -> list[Point]:
    """Centres of bright triangles in an 8-bit IR image."""
    if not isinstance(ir, np.ndarray) or ir.ndim != 2 or ir.size == 0 or ir.dtype != np.uint8:
        return []
    _, bright = cv2.threshold(cv2.GaussianBlur(ir, (5, 5), 0), 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    if bright.mean() > 128:  # Otsu on an almost empty image picks the noise: nothing is lit
        return []
    contours, _ = cv2.findContours(bright, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    found = []
    for contour in contours:
        area = cv2.contourArea(contour)
        if not MIN_AREA <= area <= MAX_AREA:
            continue
        polygon = cv2.approxPolyDP(contour, 0.08 * cv2.arcLength(contour, True), True)
        if len(polygon) == 3 and cv2.isContourConvex(polygon):
            m = cv2.moments(contour)
            found.append((m["m10"] / m["m00"], m["m01"] / m["m00"]))
    return found


def seats_requesting(ir: np.ndarray, devices: Mapping[str, Point]) -> set[str]:
    """The players whose device shows a triangle."""
    seats = set()
    for x, y in find_triangles(ir):
        nearest = min(devices, key=lambda u: (devices[u][0] - x) ** 2 + (devices[u][1] - y) ** 2, default=None)
        if nearest is not None and np.hypot(devices[nearest][0] - x, devices[nearest][1] - y) <= MAX_SEAT_DISTANCE:
            seats.add(nearest)
    return seats


def render_ir(devices: Mapping[str, Point], lit: set[str], rng: np.random.Generator,
              size: tuple[int, int] = (480, 640), glints: int = 3) -> np.ndarray:
    """A simulated IR frame of the room: dark, noisy, lit triangles on pressed devices, and a
    few round glints that are not help requests."""
    ir = np.clip(rng.normal(25, 8, size), 0, 255).astype(np.uint8)
    for user, (x, y) in devices.items():
        if user in lit:
            s = rng.uniform(9, 14)
            triangle = np.array([[x, y - s], [x - s, y + s * 0.8], [x + s, y + s * 0.8]], np.int32)
            cv2.fillConvexPoly(ir, triangle, int(rng.integers(200, 255)))
    for _ in range(glints):
        cv2.circle(ir, (int(rng.uniform(0, size[1])), int(rng.uniform(0, size[0]))), int(rng.uniform(4, 9)),
                   int(rng.integers(180, 255)), -1)
    return cv2.GaussianBlur(ir, (3, 3), 0)
