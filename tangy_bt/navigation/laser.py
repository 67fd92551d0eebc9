"""A simulated 2-D laser scanner (the paper's URG-04LX: 240°, 5.6 m), ray-cast on the room's
grid and on round people, and what the controller needs from a scan: the free distance in
the robot's path, and the hits the map does not explain (someone standing, walking)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tangy_bt.navigation.grid import OccupancyGrid

FIELD_OF_VIEW = math.radians(240.0)
MAX_RANGE = 5.6  # m
BEAMS = 121


@dataclass(frozen=True)
class Scan:
    pose: tuple[float, float, float]  # where it was taken: x, y, heading
    angles: np.ndarray  # beam angles relative to the heading
    ranges: np.ndarray  # m; MAX_RANGE where nothing was hit

    def points(self) -> np.ndarray:
        """World (x, y) where every beam ends (a hit, or its maximum range)."""
        x, y, theta = self.pose
        a = self.angles + theta
        return np.stack([x + self.ranges * np.cos(a), y + self.ranges * np.sin(a)], axis=1)

    def unexplained(self, grid: OccupancyGrid, clearance: np.ndarray, known: list[tuple[float, float]],
                    known_radius: float) -> np.ndarray:
        """Beams that hit something neither the map nor the ``known`` people account for."""
        points = self.points()
        cols = np.floor((points[:, 0] - grid.origin[0]) / grid.resolution).astype(int)
        rows = np.floor((points[:, 1] - grid.origin[1]) / grid.resolution).astype(int)
        inside = (rows >= 0) & (rows < grid.shape[0]) & (cols >= 0) & (cols < grid.shape[1])
        away_from_map = np.zeros(len(points), dtype=bool)
        away_from_map[inside] = clearance[rows[inside], cols[inside]] >= 0.15
        found = (self.ranges < MAX_RANGE) & away_from_map
        for px, py in known:
            found &= np.hypot(points[:, 0] - px, points[:, 1] - py) >= known_radius + 0.1
        return found

    def free_ahead(self, half_width: float, only: np.ndarray | None = None) -> float:
        """How far the robot can drive straight on before its body (± half_width) meets a hit
        (of the beams ``only`` marks, when given)."""
        forward = self.ranges * np.cos(self.angles)
        lateral = np.abs(self.ranges * np.sin(self.angles))
        in_path = (self.ranges < MAX_RANGE) & (forward > 0) & (lateral < half_width)
        if only is not None:
            in_path &= only
        return float(forward[in_path].min()) if in_path.any() else MAX_RANGE


def cast(grid: OccupancyGrid, pose: tuple[float, float, float], people: list[tuple[float, float]],
         person_radius: float, rng: np.random.Generator | None = None, noise: float = 0.01,
         beams: int = BEAMS) -> Scan:
    """One scan from ``pose``: walls and tables from the grid, people as circles, each range
    with seeded Gaussian noise."""
    x, y, theta = pose
    angles = np.linspace(-FIELD_OF_VIEW / 2, FIELD_OF_VIEW / 2, beams)
    step = grid.resolution  # every cell along the beam (walls are two cells thick)
    distances = np.arange(step, MAX_RANGE, step)
    world = angles[:, None] + theta
    xs = x + distances[None, :] * np.cos(world)
    ys = y + distances[None, :] * np.sin(world)
    cols = np.floor((xs - grid.origin[0]) / grid.resolution).astype(int)
    rows = np.floor((ys - grid.origin[1]) / grid.resolution).astype(int)
    outside = (rows < 0) | (rows >= grid.shape[0]) | (cols < 0) | (cols >= grid.shape[1])
    blocked = np.ones_like(outside)
    inside = ~outside
    blocked[inside] = grid.blocked()[rows[inside], cols[inside]]
    first = np.where(blocked.any(axis=1), blocked.argmax(axis=1), -1)
    ranges = np.where(first >= 0, distances[np.maximum(first, 0)], MAX_RANGE)
    directions = np.stack([np.cos(angles + theta), np.sin(angles + theta)], axis=1)
    for px, py in people:  # the nearest crossing of each beam with each person's circle
        dx, dy = px - x, py - y
        along = directions[:, 0] * dx + directions[:, 1] * dy
        off = (dx * dx + dy * dy) - along ** 2
        crossing = along - np.sqrt(np.maximum(person_radius ** 2 - off, 0.0))
        seen = (off <= person_radius ** 2) & (crossing > 0)
        ranges = np.where(seen & (crossing < ranges), crossing, ranges)
    if rng is not None and noise > 0:
        ranges = np.where(ranges < MAX_RANGE, ranges + rng.normal(0.0, noise, ranges.shape), ranges)
    return Scan(pose, angles, np.clip(ranges, 0.0, MAX_RANGE))
