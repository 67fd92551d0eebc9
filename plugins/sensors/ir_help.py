"""Help requests seen in infrared (paper Sect. 4.4.3): pressing the button on a player's
assistance device reveals an IR-reflective triangle; the detector finds bright triangles in
the IR image and maps each to the seat whose device is nearest. Bright reflections that are
not triangles (a glass, a watch) are ignored."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from tangy_bt.camera import CameraView, Found
from tangy_bt.help_requests import HELP_PERCEPT
from tangy_bt.hookspecs import hookimpl

if TYPE_CHECKING:
    import numpy as np

Point = tuple[float, float]
MIN_AREA, MAX_AREA = 60, 4000
MAX_SEAT_DISTANCE = 40.0  # pixels between a triangle and a seat's device
IR_SIZE = (480, 640)


def device_at(position: Point) -> Point:
    """Where the device of a seat at ``position`` (room metres) appears in the rear IR camera's
    image: the camera is mounted fixed, looking over the room."""
    x, y = position
    return IR_SIZE[1] / 2 + x * 70, IR_SIZE[0] - 60 - (y - 2.0) * 60


def find_triangles(ir: np.ndarray) -> list[Point]:
    """Centres of bright triangles in an 8-bit IR image."""
    import cv2  # imported where used: loading plugins must stay quick
    import numpy as np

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


def requests_seen(ir: np.ndarray, devices: Mapping[str, Point]) -> dict[str, Point]:
    """The players whose device shows a triangle, and where the triangle is."""
    import numpy as np

    seats = {}
    for x, y in find_triangles(ir):
        nearest = min(devices, key=lambda u: (devices[u][0] - x) ** 2 + (devices[u][1] - y) ** 2, default=None)
        if nearest is not None and np.hypot(devices[nearest][0] - x, devices[nearest][1] - y) <= MAX_SEAT_DISTANCE:
            seats[nearest] = (x, y)
    return seats


def seats_requesting(ir: np.ndarray, devices: Mapping[str, Point]) -> set[str]:
    """The players whose device shows a triangle."""
    return set(requests_seen(ir, devices))


def render_ir(devices: Mapping[str, Point], lit: set[str], rng: np.random.Generator,
              size: tuple[int, int] = (480, 640), glints: int = 3) -> np.ndarray:
    """A simulated IR frame of the room: dark, noisy, lit triangles on pressed devices, and a
    few round glints that are not help requests."""
    import cv2
    import numpy as np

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


class InfraredHelp:
    """The ``help_requests`` percept from the rear IR camera: each seat's device reveals a
    triangle when its button is pressed. In the simulated room the IR frame is rendered from
    the room's help lights and read by the real detector, whenever the lights change."""

    def __init__(self, robot: Any) -> None:
        import numpy as np

        self.room = robot.env
        self.rng = np.random.default_rng(20261)
        self.since: dict[str, float] = {}
        self._last: frozenset[str] | None = None
        self.camera_view: CameraView | None = None

    def devices(self) -> dict[str, tuple[float, float]]:
        """Where each seat's device appears in the rear IR camera's image."""
        return {p.id: device_at(p.position) for p in self.room.players()}

    def read(self) -> dict[str, float]:
        lit = frozenset(self.room.help_since)
        if lit != self._last:
            self._last = lit
            frame = render_ir(self.devices(), set(lit), self.rng, IR_SIZE)
            seen = requests_seen(frame, self.devices())
            names = {p.id: p.name for p in self.room.players()}
            asking = ", ".join(names.get(u, u) for u in sorted(seen))
            found = tuple(Found((seen[u],), names.get(u, u)) for u in sorted(seen))
            self.camera_view = CameraView("Help camera (infrared)", frame, f"Asking for help: {asking or 'nobody'}",
                                          found)
            now = self.room.clock.now()
            self.since = {u: self.since.get(u, now) for u in seen}
        return dict(self.since)


@hookimpl
def tangy_register_sensors(register: Any) -> None:
    register(percept=HELP_PERCEPT, name="vision", factory=InfraredHelp)
