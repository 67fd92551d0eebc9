"""``tangy room show``: the map as an installer checks it — walls and tables, the inflation the
robot keeps off, each seat with its number and the approach pose beside it, and the front."""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from tangy_bt.atomic_files import write_image_atomic
from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS, FloorPlan
from tangy_bt.navigation.grid import FREE, OCCUPIED, OccupancyGrid
from tangy_bt.navigation.planner import GlobalPlanner, approach_pose
from tangy_bt.navigation.planner import Path as PlannedPath

SCALE = 4  # image pixels per map cell


def draw(grid: OccupancyGrid, room: FloorPlan | None, out: Path, paths: list[PlannedPath] = ()) -> Path:
    planner = GlobalPlanner(grid)
    inflated = planner.inflated([s.at for s in room.seats] if room else []) < planner.radius + planner.margin
    image = np.full((*grid.shape, 3), (150, 150, 150), dtype=np.uint8)  # unknown: grey
    image[grid.cells == FREE] = (255, 255, 255)
    image[inflated & (grid.cells == FREE)] = (215, 228, 250)  # where the robot's centre may not go
    image[grid.cells == OCCUPIED] = (40, 40, 40)
    image = cv2.resize(np.flipud(image), None, fx=SCALE, fy=SCALE, interpolation=cv2.INTER_NEAREST)
    height = image.shape[0]

    def px(x: float, y: float) -> tuple[int, int]:
        row, col = grid.cell(x, y)
        return (int((col + 0.5) * SCALE), int(height - (row + 0.5) * SCALE))

    pixels_per_m = SCALE / grid.resolution
    for path in paths:
        points = np.array([px(*p) for p in path.points], dtype=np.int32)
        cv2.polylines(image, [points], False, (0, 140, 0), 3, cv2.LINE_AA)
    if room is not None:
        for seat in room.seats:
            cv2.circle(image, px(*seat.at), int(RESIDENT_RADIUS * pixels_per_m), (60, 120, 220), 2, cv2.LINE_AA)
            cv2.putText(image, str(seat.number), px(seat.at[0] - 0.1, seat.at[1] - 0.08), cv2.FONT_HERSHEY_SIMPLEX,
                        0.6, (30, 60, 160), 2, cv2.LINE_AA)
            ax, ay, heading = approach_pose(seat, room)
            _pose(image, px(ax, ay), heading, (0, 110, 200), planner.radius * pixels_per_m)
        fx, fy, heading = room.front
        _pose(image, px(fx, fy), heading, (160, 40, 40), planner.radius * pixels_per_m)
        cv2.putText(image, "front", px(fx + 0.35, fy - 0.1), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (160, 40, 40), 2,
                    cv2.LINE_AA)
    out = Path(out)
    write_image_atomic(out, image)
    return out


def _pose(image: np.ndarray, at: tuple[int, int], heading: float, colour: tuple[int, int, int],
          radius: float) -> None:
    cv2.circle(image, at, int(radius), colour, 2, cv2.LINE_AA)
    tip = (int(at[0] + radius * math.cos(math.radians(heading))), int(at[1] - radius * math.sin(math.radians(heading))))
    cv2.line(image, at, tip, colour, 2, cv2.LINE_AA)
