"""Where the robot thinks it is: a particle filter in the manner of ROS's AMCL (Thrun, Burgard
& Fox, *Probabilistic Robotics*, ch. 8), matching the laser to the map.

Each control step the particles move by the odometry (which drifts), with noise that grows
with the motion; then each is weighted by how well the scan, seen from it, lands on the map's
walls and tables (a likelihood field: the distance from each beam's end to the nearest
obstacle), with a floor for beams that hit people the map does not hold. Resampling is
systematic and only when the weights have spread (few effective particles).
"""

from __future__ import annotations

import math

import numpy as np

from tangy_bt.navigation.grid import OccupancyGrid
from tangy_bt.navigation.laser import MAX_RANGE, Scan

HIT_SIGMA = 0.08  # m: how far from an obstacle a beam's end may land and still count as a hit
RANDOM_SHARE = 0.15  # weight floor for beams that hit something unmapped
BEAM_STRIDE = 5  # use every 5th beam: enough to localise, a fifth of the work
#: Motion noise: metres of spread per metre driven, radians per radian turned, radians per metre.
TRANSLATION_NOISE, ROTATION_NOISE, DRIFT_NOISE = 0.05, 0.05, 0.02


def odometry_step(before: tuple[float, float, float], after: tuple[float, float, float]) -> tuple[float, float, float]:
    """The motion between two poses in the robot's frame at the first: forward, sideways, turn
    (what :meth:`ParticleFilter.predict` takes), whatever frame the poses were given in."""
    dx, dy = after[0] - before[0], after[1] - before[1]
    forward = dx * math.cos(before[2]) + dy * math.sin(before[2])
    sideways = -dx * math.sin(before[2]) + dy * math.cos(before[2])
    return forward, sideways, math.remainder(after[2] - before[2], math.tau)


class ParticleFilter:
    def __init__(self, grid: OccupancyGrid, pose: tuple[float, float, float], rng: np.random.Generator,
                 particles: int = 200, spread: tuple[float, float, float] = (0.03, 0.03, 0.03)) -> None:
        self.grid = grid
        self.rng = rng
        self.field = grid.clearance()  # m from each cell to the nearest obstacle: the likelihood field
        self.particles = np.column_stack([rng.normal(pose[i], spread[i], particles) for i in range(3)])
        self.weights = np.full(particles, 1.0 / particles)

    def predict(self, forward: float, sideways: float, turn: float) -> None:
        """Move every particle by an odometry step given in the robot's frame."""
        n = len(self.particles)
        distance = math.hypot(forward, sideways)
        f = forward + self.rng.normal(0.0, TRANSLATION_NOISE * distance + 1e-4, n)
        s = sideways + self.rng.normal(0.0, TRANSLATION_NOISE * distance + 1e-4, n)
        t = turn + self.rng.normal(0.0, ROTATION_NOISE * abs(turn) + DRIFT_NOISE * distance + 1e-4, n)
        theta = self.particles[:, 2]
        self.particles[:, 0] += f * np.cos(theta) - s * np.sin(theta)
        self.particles[:, 1] += f * np.sin(theta) + s * np.cos(theta)
        self.particles[:, 2] = theta + t

    def update(self, scan: Scan) -> None:
        keep = np.zeros(len(scan.ranges), dtype=bool)
        keep[::BEAM_STRIDE] = True
        keep &= scan.ranges < MAX_RANGE
        ranges, angles = scan.ranges[keep], scan.angles[keep]
        if len(ranges) == 0:
            return
        world = self.particles[:, 2:3] + angles[None, :]
        xs = self.particles[:, 0:1] + ranges[None, :] * np.cos(world)
        ys = self.particles[:, 1:2] + ranges[None, :] * np.sin(world)
        cols = np.floor((xs - self.grid.origin[0]) / self.grid.resolution).astype(int)
        rows = np.floor((ys - self.grid.origin[1]) / self.grid.resolution).astype(int)
        inside = (rows >= 0) & (rows < self.grid.shape[0]) & (cols >= 0) & (cols < self.grid.shape[1])
        distance = np.full(xs.shape, 1.0)
        distance[inside] = self.field[rows[inside], cols[inside]]
        likely = (1 - RANDOM_SHARE) * np.exp(-0.5 * (distance / HIT_SIGMA) ** 2) + RANDOM_SHARE
        log_weights = np.log(self.weights + 1e-300) + np.log(likely).sum(axis=1)
        log_weights -= log_weights.max()
        weights = np.exp(log_weights)
        self.weights = weights / weights.sum()
        if 1.0 / np.sum(self.weights ** 2) < len(self.weights) / 2:
            self._resample()

    def _resample(self) -> None:
        n = len(self.weights)
        positions = (self.rng.random() + np.arange(n)) / n
        chosen = np.minimum(np.searchsorted(np.cumsum(self.weights), positions), n - 1)
        self.particles = self.particles[chosen].copy()
        self.weights = np.full(n, 1.0 / n)

    def estimate(self) -> tuple[float, float, float]:
        w = self.weights
        angles = self.particles[:, 2]
        theta = math.atan2(float(np.sum(w * np.sin(angles))), float(np.sum(w * np.cos(angles))))
        return (float(np.sum(w * self.particles[:, 0])), float(np.sum(w * self.particles[:, 1])), theta)
