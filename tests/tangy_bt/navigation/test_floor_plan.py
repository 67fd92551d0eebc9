"""The room file: the default room, and one line for each mistake an installer makes."""

from __future__ import annotations

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.navigation import floor_plan as rooms


def test_the_default_room_has_two_tables_of_six_and_a_front():
    room = rooms.default_room()
    assert len(room.tables) == 2 and len(room.seats) == 12
    assert sorted(s.number for s in room.seats) == list(range(1, 13))
    assert room.front == (0.0, 0.0, 90.0)
    for table in room.tables:
        assert sum(abs(s.at[1] - table.centre[1]) < 1.0 for s in room.seats) == 6


def edited(tmp_path, old: str, new: str):
    path = tmp_path / "room.toml"
    text = rooms.default_room_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize("old, new, says", [
    ("at = [-3.0, 2.55]", "at = [-3.0, 1.9]", "seat 1 at [-3.0, 1.9] is inside table 1"),
    ("front = [0.0, 0.0, 90]", "front = [0.0, -1.0, 90]", "the front position [0.0, -1.0] is in a wall"),
    ("front = [0.0, 0.0, 90]", "front = [0.0, 1.9, 90]", "the front position [0.0, 1.9] is in table 1"),
    ("size = [10.0, 8.0]", "size = [10.0]", "size must be two numbers [x, y] in metres"),
    ("at = [-3.0, 2.55]", "at = [-3.0, 9.0]", "seat 1 at [-3.0, 9.0] is outside the room"),
    ('name = "Default activity room"', 'name = "Default activity room', "is not a room file (TOML)"),
])
def test_a_mistake_is_one_line_naming_it(tmp_path, old, new, says):
    with pytest.raises(TangyError, match=rf"room.toml.*{__import__('re').escape(says)}"):
        rooms.load(edited(tmp_path, old, new))
