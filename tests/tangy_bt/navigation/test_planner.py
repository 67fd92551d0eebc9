"""Global plans: clear of inflated obstacles, near the grid's optimum, refused when blocked."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS, default_room
from tangy_bt.navigation.planner import GlobalPlanner, NoPath, approach_pose, robot_radius
from tangy_bt.navigation.room_grid import from_room


@pytest.fixture(scope="module")
def setting():
    room = default_room()
    return room, GlobalPlanner(from_room(room))


def test_the_robot_radius_is_the_urdf_base():
    assert robot_radius() == pytest.approx(0.27)


@pytest.mark.parametrize("seat", range(1, 13))
def test_a_path_to_every_resident_keeps_clear_and_is_near_the_optimum(setting, seat):
    room, planner = setting
    people = [s.at for s in room.seats]
    goal = approach_pose(room.seat(seat), room)
    path = planner.plan(room.front[:2], goal[:2], people)
    assert path.points[0] == room.front[:2] and path.points[-1] == goal[:2]
    clearance = planner.inflated(people)
    for a, b in zip(path.points, path.points[1:]):  # every 2 cm along every leg
        for t in np.linspace(0, 1, max(2, int(math.dist(a, b) / 0.02))):
            point = (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
            assert clearance[planner.grid.cell(*point)] > planner.radius, point  # walls and tables
            assert min(math.dist(point, p) for p in people) > RESIDENT_RADIUS + planner.radius, point
    optimum = planner.grid_optimum(room.front[:2], goal[:2], people)
    assert optimum * 0.97 <= path.length <= optimum * 1.10


def test_the_approach_faces_the_resident_from_behind_beside(setting):
    room, _ = setting
    seat = room.seat(3)
    x, y, heading = approach_pose(seat, room)
    assert y > seat.at[1] and 0.8 < math.dist((x, y), seat.at) < 1.0
    assert heading == pytest.approx(math.degrees(math.atan2(seat.at[1] - y, seat.at[0] - x)), abs=0.1)


def test_no_path_when_people_close_every_way(setting):
    room, planner = setting
    wall_of_people = [(x / 10, 1.0) for x in range(-50, 51, 3)]
    with pytest.raises(NoPath, match="no way from"):
        planner.plan(room.front[:2], approach_pose(room.seat(1), room)[:2], wall_of_people)
    with pytest.raises(NoPath, match="too close to an obstacle"):
        planner.plan(room.front[:2], (0.0, 1.95))  # the middle of a table
