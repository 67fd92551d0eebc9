"""On a robot the goals come from the facility's room (its seats on the robot's map), never
from the built-in room's coordinates."""

from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.runtime.clock import WallClock
from tangy_bt.runtime.environment import EnvironmentRequest

pytest.importorskip("roslibpy")


def test_the_goals_are_the_seats_of_the_facilitys_room_file(tmp_path, robot, bingo):
    import tomllib

    from tangy_bt.navigation.floor_plan import default_room_text, load
    from tangy_bt.navigation.planner import approach_pose
    from tangy_bt.ros.environment import ros_environment
    from tangy_bt.ros.profile import parse

    (tmp_path / "room.toml").write_text(default_room_text().replace("at = [-3.0, 2.55]", "at = [-3.4, 2.55]"))
    plan = load(tmp_path / "room.toml")
    request = EnvironmentRequest(activity=bingo, players=4, rng=np.random.default_rng(0), clock=WallClock(),
                                 robot=parse(tomllib.loads(robot.profile_toml())), facility=tmp_path)
    env = ros_environment(request)
    try:
        seat_1 = env.players()[0]
        assert seat_1.seat == 1 and seat_1.position == (-3.4, 2.55)
        x, y, _ = env.pose(seat_1.id)
        assert (x, y) == approach_pose(plan.seat(1), plan)[:2]
        assert env.place("front") == plan.front[:2]
    finally:
        env.close()
