"""What the robot's camera sees of the room during Trivia: residents at their seats, answer
paddles held up at their own angles, hands on the paddles, now and then a neighbour's arm in
the way, uneven light, a glare on the lamination, blur and sensor noise.

The camera is Tangy's head camera at the front of the room (1.25 m up, looking down the room,
120 degrees wide so both table rows fit in one 1280x720 frame). Each frame comes with its
ground truth: for every raised paddle, the share of its marker nothing covers, so a benchmark
can tell a reader's miss from a paddle no camera could have read.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from tangy_plugins.activities.trivia.paddles import SIZE_M, marker_corners_m, render

OUT_W, OUT_H = 1280, 720
CAMERA_HEIGHT = 1.25
FIELD_OF_VIEW = math.radians(120)
FOCAL = (OUT_W / 2) / math.tan(FIELD_OF_VIEW / 2)
TEXTURE_SCALE = 0.08  # paddle texture resolution: still finer than the paddle ever appears
OCCLUSION_RATE = 0.08  # chance per raised paddle that a neighbour's arm crosses it
GLARE_RATE = 0.05
NOISE_LEVELS = (1.5, 3.0, 5.0)  # sensor noise, standard deviation in grey levels
ZONE_HALF_WIDTH = 0.5  # m either side of a seat where its resident's paddle can be
SKIN = ((140, 170, 220), (105, 140, 195), (70, 100, 150), (160, 190, 235))
CLOTHES = ((120, 60, 40), (60, 110, 60), (150, 150, 150), (60, 60, 140), (40, 90, 160), (110, 80, 120))


@dataclass(frozen=True)
class Seen:
    """Ground truth for one raised paddle in one frame."""

    letter: str
    visible: float  # share of the marker and its white margin that nothing covers (0-1)
    pixels: float  # the marker's side length in the frame, pixels


def _project(points: np.ndarray) -> np.ndarray:
    """Room points (x right, y down the room, z up; metres) to pixels."""
    depth = np.maximum(points[:, 1], 0.2)
    return np.stack([OUT_W / 2 + FOCAL * points[:, 0] / depth,
                     OUT_H / 2 - FOCAL * (points[:, 2] - CAMERA_HEIGHT) / depth], axis=1)


def _rotation(yaw: float, tilt: float, roll: float) -> np.ndarray:
    cz, sz, cx, sx = math.cos(yaw), math.sin(yaw), math.cos(tilt), math.sin(tilt)
    cy, sy = math.cos(roll), math.sin(roll)
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    return rz @ rx @ ry


class RoomCamera:
    """Renders frames of a room whose seats are at ``seats`` (room metres, robot at the origin)."""

    def __init__(self, seats: Sequence[tuple[float, float]]) -> None:
        self.seats = [(float(x), float(y)) for x, y in seats]
        first = min((y for _, y in self.seats), default=2.5)
        self.rows = [round((y - first) / 1.5) for _, y in self.seats]
        self._background = self._room()
        noise = np.random.default_rng(7).normal(0, 1, (OUT_H + 64, OUT_W + 64, 3))
        self._noise = [np.round(noise * sigma).astype(np.int16) for sigma in NOISE_LEVELS]

    def seat_zone(self, index: int) -> tuple[float, float]:
        """The columns of the frame where the resident at seat ``index`` holds a paddle up: their
        seat's bearing, give or take ZONE_HALF_WIDTH either side (what the paddle reader checks)."""
        x, y = self.seats[index]
        u = _project(np.array([[x - ZONE_HALF_WIDTH, y - 0.35, CAMERA_HEIGHT],
                               [x + ZONE_HALF_WIDTH, y - 0.35, CAMERA_HEIGHT]]))[:, 0]
        return float(u.min()), float(u.max())

    @staticmethod
    def _room() -> np.ndarray:
        frame = np.empty((OUT_H, OUT_W, 3), np.uint8)
        horizon = int(OUT_H * 0.55)
        frame[:horizon] = np.linspace(205, 175, horizon)[:, None, None] * np.array([0.93, 0.97, 1.0])
        frame[horizon:] = np.linspace(120, 90, OUT_H - horizon)[:, None, None] * np.array([0.75, 0.85, 1.0])
        return frame

    @staticmethod
    @functools.cache
    def texture(index: int, letter: str) -> np.ndarray:
        """The paddle as the renderer pastes it (made once per process: 25 ms each at print size)."""
        full = render(index, letter, f"Player {index + 1}")
        size = (int(full.shape[1] * TEXTURE_SCALE), int(full.shape[0] * TEXTURE_SCALE))
        return cv2.resize(full, size, interpolation=cv2.INTER_AREA)

    def render(self, raised: Mapping[int, str], rng: np.random.Generator) -> tuple[np.ndarray, dict[int, Seen]]:
        """A BGR frame with the paddles ``raised`` (seat index → letter), and its ground truth."""
        frame = self._background.copy()
        owner = np.zeros((OUT_H, OUT_W), np.uint16)  # who is in front at each pixel
        marker_area: dict[int, tuple[float, float]] = {}
        order = sorted(range(len(self.seats)), key=lambda i: -self.seats[i][1])  # far to near
        for index in order:
            self._resident(frame, owner, index, raised.get(index), rng, marker_area)
        truth = {}
        for index, letter in raised.items():
            area, side = marker_area.get(index, (0.0, 0.0))
            visible = float(np.count_nonzero(owner == 1000 + index)) / area if area else 0.0
            truth[index] = Seen(letter, min(1.0, visible), side)
        return self._camera_effects(frame, rng), truth

    def _resident(self, frame: np.ndarray, owner: np.ndarray, index: int, letter: str | None,
                  rng: np.random.Generator, marker_area: dict[int, tuple[float, float]]) -> None:
        x, y = self.seats[index]
        body = _project(np.array([[x, y, 0.75], [x, y, 1.15]]))
        scale = FOCAL / y
        clothes, skin = CLOTHES[index % len(CLOTHES)], SKIN[index % len(SKIN)]
        centre = (int(body[0, 0]), int(body[0, 1]))
        cv2.ellipse(frame, centre, (int(0.22 * scale), int(0.3 * scale)), 0, 0, 360, clothes, -1, cv2.LINE_AA)
        cv2.ellipse(owner, centre, (int(0.22 * scale), int(0.3 * scale)), 0, 0, 360, index + 1, -1)
        head = (int(body[1, 0]), int(body[1, 1]))
        cv2.circle(frame, head, int(0.1 * scale), skin, -1, cv2.LINE_AA)
        cv2.circle(owner, head, int(0.1 * scale), index + 1, -1)
        if letter is None:
            return
        side = 1 if rng.random() < 0.5 else -1
        height = 1.45 + 0.45 * self.rows[index] + rng.uniform(-0.04, 0.04)
        middle = np.array([x + side * rng.uniform(0.05, 0.2), y - 0.35, height])
        facing = -math.atan2(middle[0], middle[1])  # residents turn the paddle toward the robot, roughly
        rotation = _rotation(facing + math.radians(rng.uniform(-30, 30)), math.radians(rng.uniform(-15, 15)),
                             math.radians(rng.uniform(-12, 12)))
        w, h = SIZE_M

        def on_paddle(points: np.ndarray) -> np.ndarray:
            local = np.stack([points[:, 0], np.zeros(len(points)), points[:, 1]], axis=1)
            return _project(local @ rotation.T + middle)

        quad = on_paddle(np.array([[-w / 2, h / 2], [w / 2, h / 2], [w / 2, -h / 2], [-w / 2, -h / 2]]))
        hand = on_paddle(np.array([[0.0, -h / 2 + 0.02]]))[0]
        shoulder = _project(np.array([[x + side * 0.18, y, 1.0]]))[0]
        cv2.line(frame, tuple(int(v) for v in shoulder), tuple(int(v) for v in hand), clothes,
                 max(2, int(0.09 * scale)), cv2.LINE_AA)
        box = self._paste(frame, owner, self.texture(index, letter), quad, 1000 + index)
        # what a detector needs to see: the marker and its white margin; a
        # margin the frame's edge cuts off, or that something covers, hides the marker's outline
        marker, margin = on_paddle(marker_corners_m()), on_paddle(marker_corners_m(with_margin=True))
        if box is not None:
            x0, y0, x1, y1 = box
            inside = np.zeros((y1 - y0, x1 - x0), np.uint8)
            cv2.fillConvexPoly(inside, (margin - [x0, y0]).astype(np.int32), 1)
            region = owner[y0:y1, x0:x1]
            region[(region == 1000 + index) & (inside == 0)] = 2000 + index  # the rest of the paddle
        inside_frame = bool(np.all((margin >= 1) & (margin <= [OUT_W - 2, OUT_H - 2])))
        marker_area[index] = (abs(float(cv2.contourArea(margin.astype(np.float32)))) if inside_frame else 0.0,
                              float(np.linalg.norm(marker[1] - marker[0])))
        grip = (int(hand[0]), int(hand[1]))
        axes = (max(2, int(0.05 * scale)), max(2, int(0.035 * scale)))
        cv2.ellipse(frame, grip, axes, 0, 0, 360, skin, -1, cv2.LINE_AA)
        cv2.ellipse(owner, grip, axes, 0, 0, 360, index + 1, -1)
        if rng.random() < OCCLUSION_RATE:  # a neighbour's arm reaches across
            across = quad.mean(axis=0) + rng.uniform(-0.5, 0.5, 2) * (quad.max(axis=0) - quad.min(axis=0))
            arm = (max(3, int(rng.uniform(0.04, 0.08) * scale)), max(6, int(rng.uniform(0.12, 0.25) * scale)))
            tone = SKIN[int(rng.integers(len(SKIN)))]
            angle = float(rng.uniform(0, 180))
            cv2.ellipse(frame, (int(across[0]), int(across[1])), arm, angle, 0, 360, tone, -1, cv2.LINE_AA)
            cv2.ellipse(owner, (int(across[0]), int(across[1])), arm, angle, 0, 360, 999, -1)
        if rng.random() < GLARE_RATE:  # light off the lamination
            spot = quad.mean(axis=0) + rng.uniform(-0.3, 0.3, 2) * (quad.max(axis=0) - quad.min(axis=0))
            radius = max(2, int(rng.uniform(0.02, 0.05) * scale))
            x0, y0 = (int(v) - 3 * radius for v in spot)
            if 0 <= x0 < OUT_W - 6 * radius and 0 <= y0 < OUT_H - 6 * radius:
                glare = np.zeros((6 * radius, 6 * radius), np.float32)
                cv2.circle(glare, (3 * radius, 3 * radius), radius, 1.0, -1)
                glare = cv2.GaussianBlur(glare, (0, 0), radius / 2)[:, :, None] * rng.uniform(60, 120)
                region = frame[y0:y0 + 6 * radius, x0:x0 + 6 * radius]
                region[:] = np.clip(region + glare, 0, 255).astype(np.uint8)

    @staticmethod
    def _paste(frame: np.ndarray, owner: np.ndarray, texture: np.ndarray, quad: np.ndarray,
               who: int) -> tuple[int, int, int, int] | None:
        """Warp the paddle texture onto its quad, working only inside the quad's bounding box
        (returned; None when the paddle is out of the frame)."""
        x0, y0 = np.floor(quad.min(axis=0)).astype(int)
        x1, y1 = np.ceil(quad.max(axis=0)).astype(int) + 1
        x0, y0, x1, y1 = max(0, x0), max(0, y0), min(OUT_W, x1), min(OUT_H, y1)
        if x1 <= x0 or y1 <= y0:
            return None
        th, tw = texture.shape[:2]
        source = np.array([[0, 0], [tw, 0], [tw, th], [0, th]], np.float32)
        homography = cv2.getPerspectiveTransform(source, (quad - [x0, y0]).astype(np.float32))
        region = np.ascontiguousarray(frame[y0:y1, x0:x1])
        cv2.warpPerspective(texture, homography, (x1 - x0, y1 - y0), dst=region, flags=cv2.INTER_LINEAR,
                            borderMode=cv2.BORDER_TRANSPARENT)
        frame[y0:y1, x0:x1] = region
        covered = cv2.warpPerspective(np.ones((th, tw), np.uint8), homography, (x1 - x0, y1 - y0),
                                      flags=cv2.INTER_NEAREST)
        owner[y0:y1, x0:x1][covered > 0] = who
        return x0, y0, x1, y1

    def _camera_effects(self, frame: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Focus blur, uneven light and sensor noise, in 8-bit OpenCV arithmetic (saturating, 4x
        faster than the same in numpy floats)."""
        blur = rng.uniform(0, 0.9)
        if blur > 0.2:
            frame = cv2.GaussianBlur(frame, (0, 0), blur)
        ramp = np.linspace(1 - rng.uniform(0, 0.35), 1.0, OUT_W) * rng.uniform(0.7, 1.1)
        if rng.random() < 0.5:
            ramp = ramp[::-1]
        row = np.repeat((ramp * 128).astype(np.uint8), 3)[None, :]  # one value per pixel and channel
        light = cv2.repeat(row, OUT_H, 1).reshape(frame.shape)
        lit = cv2.multiply(frame, light, scale=1 / 128)
        dy, dx = rng.integers(0, 64, 2)
        noise = self._noise[int(rng.integers(len(self._noise)))][dy:dy + OUT_H, dx:dx + OUT_W]
        return cv2.add(lit, noise, dtype=cv2.CV_8U)
