"""Global planning on the room's grid (paper Sect. 4.4: A* on the map, then a local planner).

The grid is inflated by the robot's radius (from the URDF) plus a margin, the search is
pyastar2d's A* (C++, 8-connected) with a cost that rises near obstacles so paths keep their
distance, and the result is shortened by line of sight — every shortcut checked against the
inflated grid — into a few straight legs the base can follow. (libtcod's pathfinder, tried
first, took 25–40 ms per plan on a 20 m × 15 m room at 5 cm; pyastar2d takes about 6.)
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np

from tangy_bt.errors import TangyError
from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS, FloorPlan, Seat
from tangy_bt.navigation.grid import OccupancyGrid

Point = tuple[float, float]
MARGIN = 0.08  # m kept between the robot's edge and anything, on top of its radius
COMFORT = 0.3  # m of extra clearance the search prefers when it can have it ...
COMFORT_COST = 0.5  # ... at up to this much extra cost per cell (more makes long detours round aisles)
CARDINAL, DIAGONAL = 70, 99  # 99 / 70 ≈ √2: octile distances in whole numbers for libtcod
#: The size given to each laser hit the map does not explain, when replanning around it.
SEEN_RADIUS = 0.12
#: Where the robot stands to look at a resident's card: behind-beside the seat, facing them.
APPROACH_BACK, APPROACH_SIDE = 0.65, 0.6


class NoPath(TangyError):
    """Nothing connects the robot to its goal (a person in a doorway, say)."""


@cache
def robot_radius() -> float:
    """The base's radius from ``tangy.urdf``: the planner and the safety checks use the body
    the simulation moves."""
    urdf = ElementTree.fromstring((resources.files("tangy_bt.robot_model") / "tangy.urdf").read_text())
    base = urdf.find("./link[@name='base']/collision/geometry/cylinder")
    if base is None:
        raise TangyError("tangy.urdf has no base cylinder to plan with")
    return float(base.get("radius", "0"))


@dataclass(frozen=True)
class Path:
    points: tuple[Point, ...]

    @property
    def length(self) -> float:
        return sum(math.dist(a, b) for a, b in zip(self.points, self.points[1:]))


def approach_pose(seat: Seat, room: FloorPlan) -> tuple[float, float, float]:
    """Behind-beside the resident (away from the front), on the side nearer the room's wall,
    facing them at a comfortable distance: where the robot looks at a card or helps."""
    x, y = seat.at
    side = 1.0 if x >= room.origin[0] + room.size[0] / 2 else -1.0
    px, py = x + side * APPROACH_SIDE, y + APPROACH_BACK
    heading = math.degrees(math.atan2(y - py, x - px))
    return (round(px, 3), round(py, 3), round(heading, 1))


class GlobalPlanner:
    """Plans on one grid; ``obstacles`` (residents, people standing) are added per plan."""

    def __init__(self, grid: OccupancyGrid, *, radius: float | None = None, margin: float = MARGIN) -> None:
        self.grid = grid
        self.radius = robot_radius() if radius is None else radius
        self.margin = margin
        self._costmap: tuple[tuple[object, ...], np.ndarray, np.ndarray] | None = None

    def inflated(self, obstacles: list[Point] = (), obstacle_radius: float = RESIDENT_RADIUS,
                 seen: list[Point] = ()) -> np.ndarray:
        """Clearance (m) of every cell once the obstacles (round, people) and the laser's
        unexplained hits (``seen``, points) are added."""
        grid = self.grid.with_circles(list(obstacles), obstacle_radius) if obstacles else self.grid
        grid = grid.with_circles(list(seen), SEEN_RADIUS) if seen else grid
        return grid.clearance()

    def costmap(self, obstacles: tuple[Point, ...], obstacle_radius: float,
                seen: tuple[Point, ...] = ()) -> tuple[np.ndarray, np.ndarray]:
        """Clearance and A* weights for one set of obstacles, kept until the obstacles change
        (seated residents rarely do): the weights need at least 1 per cell, more near obstacles."""
        key = (obstacles, obstacle_radius, seen)
        if self._costmap is None or self._costmap[0] != key:
            clearance = self.inflated(list(obstacles), obstacle_radius, list(seen))
            needed = self.radius + self.margin
            near = np.clip((needed + COMFORT - clearance) / COMFORT, 0.0, 1.0)
            weights = np.where(clearance >= needed, 1.0 + COMFORT_COST * near, np.inf).astype(np.float32)
            self._costmap = (key, clearance, weights)
        return self._costmap[1], self._costmap[2]

    def plan(self, start: Point, goal: Point, obstacles: list[Point] = (),
             obstacle_radius: float = RESIDENT_RADIUS, seen: list[Point] = ()) -> Path:
        import pyastar2d

        clearance, weights = self.costmap(tuple(obstacles), obstacle_radius, tuple(seen))
        needed = self.radius + self.margin
        start_cell, goal_cell = self.grid.cell(*start), self.grid.cell(*goal)
        for name, (cell, point) in {"start": (start_cell, start), "goal": (goal_cell, goal)}.items():
            if not self.grid.contains(*cell):
                raise NoPath(f"the {name} ({point[0]:.2f}, {point[1]:.2f}) is outside the map")
        if clearance[goal_cell] < needed:
            raise NoPath(f"the goal ({goal[0]:.2f}, {goal[1]:.2f}) is too close to an obstacle for the robot")
        started = weights[start_cell]
        weights[start_cell] = min(float(started), 1.0 + COMFORT_COST)  # it may start a hair inside the margin
        try:
            cells = pyastar2d.astar_path(weights, start_cell, goal_cell, allow_diagonal=True)
        finally:
            weights[start_cell] = started
        if cells is None:
            raise NoPath(f"no way from ({start[0]:.2f}, {start[1]:.2f}) to ({goal[0]:.2f}, {goal[1]:.2f})")
        free = clearance >= needed
        corners = [tuple(c) for c in _corners(np.asarray(cells))]
        points = [start, *(self.grid.centre(int(r), int(c)) for r, c in corners[1:-1]), goal]
        return Path(tuple(self.shortcut(points, free, start_cell)))

    def shortcut(self, points: list[Point], free: np.ndarray, start_cell: tuple[int, int]) -> list[Point]:
        """Keep only the corners: from each kept point, jump to the farthest point in sight."""
        kept = [points[0]]
        i = 0
        while i < len(points) - 1:
            j = len(points) - 1
            while j > i + 1 and not self.clear(points[i], points[j], free, start_cell):
                j -= 1
            kept.append(points[j])
            i = j
        return kept

    def clear(self, a: Point, b: Point, free: np.ndarray, start_cell: tuple[int, int] | None = None) -> bool:
        """Every cell the straight segment a→b crosses (sampled at half a cell) is free."""
        steps = max(2, int(math.dist(a, b) / (self.grid.resolution / 2)) + 1)
        t = np.linspace(0.0, 1.0, steps)
        x0, y0, _ = self.grid.origin
        cols = np.floor((a[0] + (b[0] - a[0]) * t - x0) / self.grid.resolution).astype(int)
        rows = np.floor((a[1] + (b[1] - a[1]) * t - y0) / self.grid.resolution).astype(int)
        inside = (rows >= 0) & (rows < free.shape[0]) & (cols >= 0) & (cols < free.shape[1])
        if not inside.all():
            return False
        ok = free[rows, cols]
        if start_cell is not None:
            ok |= (rows == start_cell[0]) & (cols == start_cell[1])
        return bool(ok.all())

    def grid_optimum(self, start: Point, goal: Point, obstacles: list[Point] = ()) -> float:
        """The shortest 8-connected path (m, diagonals √2) through the inflated grid: what a
        smoothed path is measured against in the bench (scipy's Dijkstra; slow, exact)."""
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import dijkstra

        free = self.inflated(obstacles) >= self.radius + self.margin
        start_cell, goal_cell = self.grid.cell(*start), self.grid.cell(*goal)
        free[start_cell] = True
        rows, cols = free.shape
        index = np.arange(rows * cols).reshape(rows, cols)
        sources, targets, lengths = [], [], []
        for dr, dc, length in ((0, 1, 1.0), (1, 0, 1.0), (1, 1, math.sqrt(2)), (1, -1, math.sqrt(2))):
            r1, c0, c1 = rows - dr, max(0, -dc), cols - max(0, dc)  # (r, c) and (r + dr, c + dc) both inside
            here, there = (slice(0, r1), slice(c0, c1)), (slice(dr, r1 + dr), slice(c0 + dc, c1 + dc))
            both = free[here] & free[there]
            ia, ib = index[here][both], index[there][both]
            sources += [ia, ib]
            targets += [ib, ia]
            lengths += [np.full(ia.size, length)] * 2
        graph = coo_matrix((np.concatenate(lengths), (np.concatenate(sources), np.concatenate(targets))),
                           shape=(rows * cols, rows * cols)).tocsr()
        found = dijkstra(graph, indices=index[start_cell], min_only=True)
        return float(found[index[goal_cell]]) * self.grid.resolution


def _corners(cells: np.ndarray) -> np.ndarray:
    """The cells where a grid path changes direction, with its ends: what shortcutting needs."""
    if len(cells) <= 2:
        return cells
    steps = np.diff(cells, axis=0)
    turns = np.any(steps[1:] != steps[:-1], axis=1)
    return np.concatenate([cells[:1], cells[1:-1][turns], cells[-1:]])
