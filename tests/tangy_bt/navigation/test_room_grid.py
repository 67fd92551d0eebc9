"""A room drawn into the robot's map: walls and tables occupied, aisles and doors free."""

from __future__ import annotations

from tangy_bt.navigation import grid as grids
from tangy_bt.navigation.floor_plan import default_room
from tangy_bt.navigation.room_grid import from_room


def test_walls_and_tables_are_occupied_and_the_aisles_free():
    room = default_room()
    grid = from_room(room)
    assert grid.cells[grid.cell(0.0, 1.95)] == grids.OCCUPIED  # a table
    assert grid.cells[grid.cell(0.0, -1.0)] == grids.OCCUPIED  # the front wall
    assert grid.cells[grid.cell(4.0, 7.0)] == grids.FREE  # the door
    for free in ((0.0, 0.0), (0.0, 3.4), (-4.5, 3.0)):
        assert grid.cells[grid.cell(*free)] == grids.FREE
    assert grid.cells[grid.cell(*room.seats[0].at)] == grids.FREE  # people are not in the map
