"""Pure pursuit along planned paths: within the base's limits at every control step, clear of
everything, arriving at the approach pose."""

from __future__ import annotations

import math

import pytest

from tangy_bt.navigation.controller import Command, PurePursuit, integrate
from tangy_bt.navigation.floor_plan import RESIDENT_RADIUS, default_room
from tangy_bt.navigation.planner import GlobalPlanner, approach_pose
from tangy_bt.navigation.room_grid import from_room
from tangy_bt.safety import CONTROL_RATE_HZ, SafetyLimits, SafetyViolation

DT = 1.0 / CONTROL_RATE_HZ


@pytest.fixture(scope="module")
def setting():
    room = default_room()
    return room, GlobalPlanner(from_room(room))


def drive(controller: PurePursuit, pose, limits: SafetyLimits, steps: int = 2000, check=None):
    speed = 0.0
    for step in range(steps):
        command = controller.step(pose, DT)
        if command.done:
            return pose, step * DT
        after = integrate(pose, command, DT)
        speed = limits.check_base_motion(pose, after, speed, DT)  # every control step, through the one place
        if check is not None:
            check(after)
        pose = after
    raise AssertionError(f"did not arrive; at {pose}")


@pytest.mark.parametrize("seat", [1, 4, 9, 12])
def test_the_base_follows_the_plan_within_its_limits_and_arrives(setting, seat):
    room, planner = setting
    people = [s.at for s in room.seats]
    gx, gy, heading = approach_pose(room.seat(seat), room)
    path = planner.plan(room.front[:2], (gx, gy), people)
    limits = SafetyLimits()
    clearance = planner.inflated(people)

    def clear_of_everything(pose):
        assert clearance[planner.grid.cell(pose[0], pose[1])] > planner.radius, pose
        assert min(math.dist(pose[:2], p) for p in people) > RESIDENT_RADIUS + planner.radius, pose

    start = (*room.front[:2], math.radians(room.front[2]))
    end, seconds = drive(PurePursuit(path, limits, math.radians(heading)), start, limits, check=clear_of_everything)
    assert math.dist(end[:2], (gx, gy)) <= 0.05
    assert abs(math.degrees(math.remainder(end[2] - math.radians(heading), math.tau))) <= 5
    assert path.length / limits.base_speed < seconds < path.length / limits.base_speed + 25  # real motion time


def test_it_slows_and_stops_short_of_someone_ahead():
    from tangy_bt.navigation.controller import STOP_DISTANCE
    from tangy_bt.navigation.planner import Path, robot_radius

    limits = SafetyLimits()
    controller = PurePursuit(Path(((0.0, 0.0), (6.0, 0.0))), limits)
    person_x = 3.0  # someone standing on the path, 0.3 m in radius
    pose, speed, nearest = (0.0, 0.0, 0.0), 0.0, math.inf
    for _ in range(300):
        free = person_x - RESIDENT_RADIUS - pose[0] - robot_radius()
        after = integrate(pose, controller.step(pose, DT, obstacle_ahead=free), DT)
        speed = limits.check_base_motion(pose, after, speed, DT)
        pose, nearest = after, min(nearest, free)
    assert speed == 0.0 and pose[0] > 1.5  # it drove, then stopped and stayed stopped
    assert STOP_DISTANCE * 0.8 <= nearest <= STOP_DISTANCE + 0.05


def test_the_limits_refuse_a_step_too_fast_too_sharp_or_too_sudden():
    limits = SafetyLimits()
    with pytest.raises(SafetyViolation, match="base speed"):
        limits.check_base_motion((0, 0, 0), (0.06, 0, 0), 0.5, DT)
    with pytest.raises(SafetyViolation, match="acceleration"):
        limits.check_base_motion((0, 0, 0), (0.03, 0, 0), 0.0, DT)
    with pytest.raises(SafetyViolation, match="turn rate"):
        limits.check_base_motion((0, 0, 0), (0, 0, 0.2), 0.0, DT)
    assert limits.base_command(2.0, 5.0, 0.45, DT) == (0.5, 1.0)
    assert limits.base_command(0.5, -5.0, 0.0, DT) == (pytest.approx(0.05), -1.0)
    assert integrate((0, 0, 0), Command(0.5, 0.0), DT) == pytest.approx((0.05, 0, 0))
