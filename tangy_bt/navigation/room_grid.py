"""A room as the robot's map: its outline, walls and tables drawn into an occupancy grid (or
its ROS map read as it is), for the planner, the localization and the simulated laser."""

from __future__ import annotations

import cv2
import numpy as np

from tangy_bt.navigation.floor_plan import FloorPlan
from tangy_bt.navigation.grid import DEFAULT_RESOLUTION, FREE, OCCUPIED, OccupancyGrid, read_ros


def from_room(room: FloorPlan, resolution: float = DEFAULT_RESOLUTION) -> OccupancyGrid:
    """Rasterise the room: the outline (less its doors), inner walls and tables are occupied
    (or read the room's ROS map as it is). Residents are not in the map: they move, and the
    robot sees them with its laser."""
    if room.map_file is not None:
        return read_ros(room.map_file)
    (x0, y0), (width, depth) = room.origin, room.size
    margin = 2  # cells of wall outside the outline
    cols, rows = int(round(width / resolution)) + 2 * margin, int(round(depth / resolution)) + 2 * margin
    origin = (x0 - margin * resolution, y0 - margin * resolution, 0.0)
    grid = OccupancyGrid(np.full((rows, cols), FREE, dtype=np.int8), resolution, origin)
    cells = grid.cells
    thick = max(1, round(room.wall_thickness / resolution))

    def px(point: tuple[float, float]) -> tuple[int, int]:
        row, col = grid.cell(*point)
        return (col, row)

    corners = [(x0, y0), (x0 + width, y0), (x0 + width, y0 + depth), (x0, y0 + depth)]
    outline = list(zip(corners, corners[1:] + corners[:1]))
    for start, end in [*outline, *room.walls]:
        cv2.line(cells, px(start), px(end), OCCUPIED, thick)
    cells[:margin, :] = cells[-margin:, :] = OCCUPIED
    cells[:, :margin] = cells[:, -margin:] = OCCUPIED
    for door in room.doors:
        half = door.width / 2
        horizontal = min(abs(door.at[1] - y0), abs(door.at[1] - y0 - depth)) < min(abs(door.at[0] - x0),
                                                                                    abs(door.at[0] - x0 - width))
        a = (door.at[0] - half, door.at[1]) if horizontal else (door.at[0], door.at[1] - half)
        b = (door.at[0] + half, door.at[1]) if horizontal else (door.at[0], door.at[1] + half)
        cv2.line(cells, px(a), px(b), FREE, thick + 2)  # a doorway is open to the corridor beyond
    for table in room.tables:
        (cx, cy), (w, d) = table.centre, table.size
        cv2.rectangle(cells, px((cx - w / 2, cy - d / 2)), px((cx + w / 2, cy + d / 2)), OCCUPIED, -1)
    return grid
