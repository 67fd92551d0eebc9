"""``tangy room import-map --robot FILE``: the room's map taken from the robot's own
``nav_msgs/OccupancyGrid`` (map_server latches it on /map), and a map message that is not one
refused in one line."""

from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.errors import TangyError
from tangy_bt.navigation.floor_plan import default_room, load
from tangy_bt.navigation.room_grid import from_room
from tangy_bt.ros.messages import occupancy_grid

pytest.importorskip("roslibpy")


def test_the_map_the_robot_publishes_becomes_the_facilitys_room(robot, tmp_path, capsys):
    from tangy_bt.cli.main import main

    made = from_room(default_room())
    robot.latch_map(made)
    profile = tmp_path / "robot.toml"
    profile.write_text(robot.profile_toml())
    assert main(["room", "import-map", "--robot", str(profile), "--front", "0", "0", "90", "--seat", "1", "-3",
                 "2.55", "--facility", str(tmp_path)]) == 0
    room = load(tmp_path / "room.toml")
    from tangy_bt.navigation.grid import read_ros

    mapped = read_ros(room.map_file)
    assert np.array_equal(mapped.cells, made.cells) and mapped.origin == pytest.approx(made.origin)
    assert room.seats[0].at == (-3.0, 2.55)


def test_no_map_on_the_topic_is_one_line(robot, tmp_path, capsys, monkeypatch):
    from tangy_bt.cli import room
    from tangy_bt.cli.main import main

    monkeypatch.setattr(room, "MAP_WAIT", 0.5)
    profile = tmp_path / "robot.toml"
    profile.write_text(robot.profile_toml())
    assert main(["room", "import-map", "--robot", str(profile), "--front", "0", "0", "90",
                 "--facility", str(tmp_path)]) == 2
    assert "no map came on /map within 0.5 s" in capsys.readouterr().err
    assert not (tmp_path / "room.toml").exists()


def grid_msg(**info):
    return {"info": {"width": 2, "height": 2, "resolution": 0.05, **info}, "data": [0, 100, -1, 30]}


@pytest.mark.parametrize(("msg", "says"), [
    ({"info": {}}, "/map: the map has no width and height"),
    (grid_msg(resolution=0), "the map's resolution must be metres per cell above 0"),
    ({**grid_msg(), "data": [0, 0, 0]}, "the map's data is not its 2 x 2 cells"),
    ({**grid_msg(), "data": [0, "x", 0, 0]}, "the map's cells are not numbers"),
    (grid_msg(width=5000, height=5000), "the map is 5000 x 5000 cells; a map may have at most"),
])
def test_a_map_message_that_is_not_one_is_one_line(msg, says):
    with pytest.raises(TangyError, match=says):
        occupancy_grid(msg, "/map")


def test_occupancy_goes_through_map_savers_thresholds():
    grid = occupancy_grid(grid_msg(), "/map")
    assert grid.cells.tolist() == [[0, 100], [-1, -1]]  # 30 % is neither free nor occupied
