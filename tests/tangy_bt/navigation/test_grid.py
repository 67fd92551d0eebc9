"""The occupancy grid and the ROS map_server format, both ways."""

from __future__ import annotations

import cv2
import numpy as np
import yaml

from tangy_bt.navigation import grid as grids
from tangy_bt.navigation.floor_plan import default_room
from tangy_bt.navigation.room_grid import from_room


def test_the_ros_map_round_trips_with_the_same_cells_and_origin(tmp_path):
    grid = from_room(default_room())
    pgm, meta = grids.write_ros(grid, tmp_path / "room")
    document = yaml.safe_load(meta.read_text())
    assert document["image"] == "room.pgm" and document["resolution"] == 0.05 and document["mode"] == "trinary"
    image = cv2.imread(str(pgm), cv2.IMREAD_GRAYSCALE)
    assert set(np.unique(image)) <= {0, 254, 205} and image[0, 0] == 0  # the top row is the back wall
    back = grids.read_ros(meta)
    assert np.array_equal(back.cells, grid.cells) and back.origin == grid.origin


def test_a_hand_made_ros_map_loads_with_its_thresholds(tmp_path):
    image = np.full((40, 60), 254, dtype=np.uint8)
    image[:, :2] = image[:, -2:] = image[:2, :] = image[-2:, :] = 0
    image[10:20, 10:20] = 205  # unknown
    cv2.imwrite(str(tmp_path / "hall.pgm"), image)
    (tmp_path / "hall.yaml").write_text("image: hall.pgm\nresolution: 0.1\norigin: [-3.0, -2.0, 0.0]\n"
                                        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    grid = grids.read_ros(tmp_path / "hall.yaml")
    assert grid.shape == (40, 60) and grid.origin == (-3.0, -2.0, 0.0)
    assert grid.cells[grid.cell(-2.95, 1.0)] == grids.OCCUPIED and grid.cells[grid.cell(0.0, 0.0)] == grids.FREE
    # image row 15 from the top is map row 40 - 1 - 15 from the bottom
    assert grid.cells[40 - 1 - 15, 15] == grids.UNKNOWN
