"""What the robot's camera would see of a resident's card: the printed card, the resident's red
markers (off-centre, overlapping lines), perspective, uneven light, blur, sensor noise, and
sometimes a hand over part of it. Used by the simulation and to test the card reader."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from tangy_plugins.activities.bingo.card import BingoCard
from tangy_plugins.activities.bingo.printed_cards import CELL, GRID_LEFT, GRID_TOP, HEIGHT, WIDTH, render

OUT_W, OUT_H = 1280, 720


@dataclass(frozen=True)
class Distortion:
    tilt: float = 0.0  # degrees the card leans away from the camera
    turn: float = 0.0  # degrees it is rotated in the image
    blur: float = 0.0  # Gaussian sigma, pixels of the output
    noise: float = 0.0  # standard deviation of sensor noise (0-255)
    light: float = 0.0  # how uneven the light is (0: even, 0.6: strong gradient)
    hand: bool = False  # a hand covers part of the card
    jitter: float = 0.25  # how far off a cell's centre a marker may sit (share of a cell)


def draw_markers(image: np.ndarray, card: BingoCard, marked: set[int], rng: np.random.Generator,
                 jitter: float) -> None:
    for r, row in enumerate(card.grid):
        for c, number in enumerate(row):
            if number in marked:
                cx = GRID_LEFT + c * CELL + CELL / 2 + rng.uniform(-jitter, jitter) * CELL
                cy = GRID_TOP + r * CELL + CELL / 2 + rng.uniform(-jitter, jitter) * CELL
                radius = int(CELL * rng.uniform(0.3, 0.38))
                colour = (int(rng.integers(10, 50)), int(rng.integers(10, 45)), int(rng.integers(185, 235)))
                cv2.circle(image, (int(cx), int(cy)), radius, colour, -1, cv2.LINE_AA)


def scene(card: BingoCard, index: int, player: str, marked: set[int], distortion: Distortion,
          rng: np.random.Generator) -> np.ndarray:
    """A 1280x720 BGR camera frame of the card."""
    printed = render(card, index, player)
    draw_markers(printed, card, marked, rng, distortion.jitter)
    scale = 0.42
    w, h = WIDTH * scale, HEIGHT * scale
    tilt, turn = np.radians(distortion.tilt), np.radians(distortion.turn)
    top_shrink = 0.5 * w * (1 - np.cos(tilt)) * 0.9
    quad = np.array([[top_shrink, h * (1 - np.cos(tilt)) * 0.5], [w - top_shrink, h * (1 - np.cos(tilt)) * 0.5],
                     [w, h], [0, h]], dtype=np.float64)
    quad -= quad.mean(axis=0)
    rotation = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    quad = quad @ rotation.T + np.array([OUT_W / 2 + rng.uniform(-120, 120), OUT_H / 2 + rng.uniform(-30, 30)])
    source = np.array([[0, 0], [WIDTH, 0], [WIDTH, HEIGHT], [0, HEIGHT]], dtype=np.float32)
    homography = cv2.getPerspectiveTransform(source, quad.astype(np.float32))
    table = np.full((OUT_H, OUT_W, 3), (96, 122, 139), np.uint8)
    frame = cv2.warpPerspective(printed, homography, (OUT_W, OUT_H), dst=table, borderMode=cv2.BORDER_TRANSPARENT)
    if distortion.hand:
        centre = quad[int(rng.integers(0, 4))] * 0.55 + quad.mean(axis=0) * 0.45
        axes = (int(rng.uniform(70, 110)), int(rng.uniform(120, 170)))
        cv2.ellipse(frame, (int(centre[0]), int(centre[1])), axes, float(rng.uniform(0, 180)), 0, 360,
                    (118, 150, 205), -1, cv2.LINE_AA)
    if distortion.light:
        ramp = np.linspace(1 - distortion.light, 1.0, OUT_W)[None, :, None]
        frame = np.clip(frame * ramp, 0, 255).astype(np.uint8)
    if distortion.blur:
        frame = cv2.GaussianBlur(frame, (0, 0), distortion.blur)
    if distortion.noise:
        frame = np.clip(frame + rng.normal(0, distortion.noise, frame.shape), 0, 255).astype(np.uint8)
    return frame
