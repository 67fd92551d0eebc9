from __future__ import annotations

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.learning.demonstrations import read_file

HEADER = "robot_behavior,robot_location,help,card,behavior,count\n"


def test_reads_counts_and_groups_by_state(tmp_path, bingo):
    path = tmp_path / "d.csv"
    path.write_text(HEADER + "none,front,not_requested,occluded,greet,2\n"
                    "none,front,not_requested,occluded,greet,1\n"
                    "call_number,front,not_requested,occluded,encourage,\n")
    demos = read_file(path, bingo.schema)
    assert len(demos) == 4
    assert demos.by_state()[("none", "front", "not_requested", "occluded")]["greet"] == 3


def test_a_bad_value_is_refused_with_line_and_allowed_values(tmp_path, bingo):
    path = tmp_path / "d.csv"
    path.write_text(HEADER + "none,front,not_requested,occluded,greet,1\nnone,kitchen,not_requested,occluded,greet,1\n")
    with pytest.raises(TangyError, match=r"line 3, column 'robot_location': feature 'robot_location' has no value 'kitchen'; allowed: front, at_user"):
        read_file(path, bingo.schema)


def test_an_unknown_behavior_is_refused_with_its_line(tmp_path, bingo):
    path = tmp_path / "d.csv"
    path.write_text(HEADER + "none,front,not_requested,occluded,dance,1\n")
    with pytest.raises(TangyError, match="line 2, column 'behavior': unknown behavior 'dance'"):
        read_file(path, bingo.schema)


def test_a_missing_column_is_named(tmp_path, bingo):
    path = tmp_path / "d.csv"
    path.write_text("robot_behavior,robot_location,behavior\nnone,front,greet\n")
    with pytest.raises(TangyError, match="line 2, column 'help': missing"):
        read_file(path, bingo.schema)
