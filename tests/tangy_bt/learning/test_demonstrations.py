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


@pytest.mark.parametrize("cells, says", [
    (("greet", b"\xff\xfe"), r"line 3, column \d+: not UTF-8 text \(byte \d+ is 0xff\)"),
    (("greet", b"nan"), "column 't'"),
    (("greet", b"inf"), "column 't'"),
    (("greet", b"9" * 5000), "5000 characters"),
    (("greet", b"1", b"9" * 5000), "5000 characters"),
    (("greet", b"1", b"1000000000000"), "column 'count': must be from 1 to"),
    ((b'"' + b"x" * 200_000 + b'"', b"1"), "not a CSV line"),
])
def test_a_bad_demonstrations_csv_is_one_line_naming_the_file(tmp_path, bingo, cells, says):
    """Each of these was a traceback (UnicodeDecodeError, csv.Error) or silently accepted."""
    features = [f.name.encode() for f in bingo.schema.features]
    state = [f.values[0].encode() for f in bingo.schema.features]
    header = b",".join([*features, b"behavior", b"t", b"count"])
    good = b",".join([*state, b"greet", b"1", b"1"])
    bad = b",".join([*state, *(c.encode() if isinstance(c, str) else c for c in cells)])
    bad += b"," * (len(features) + 3 - bad.count(b",") - 1)
    path = tmp_path / "demos.csv"
    path.write_bytes(b"\n".join([header, good, bad, b""]))
    with pytest.raises(TangyError, match=says) as refused:
        read_file(path, bingo.schema)
    assert "\n" not in str(refused.value) and str(path) in str(refused.value)


def test_a_deep_or_huge_number_jsonl_line_is_one_line(tmp_path, bingo):
    path = tmp_path / "demos.jsonl"
    path.write_text('{"behavior": "greet", "t": ' + "[" * 5000 + "]" * 5000 + "}\n")
    with pytest.raises(TangyError, match="line 1"):
        read_file(path, bingo.schema)


def test_a_device_given_as_demonstrations_is_not_read(tmp_path, bingo):
    """/dev/zero read until memory ran out."""
    (tmp_path / "zero.csv").symlink_to("/dev/zero")
    with pytest.raises(TangyError, match="not a regular file"):
        read_file(tmp_path / "zero.csv", bingo.schema)


def test_a_teacher_name_with_a_control_character_in_a_csv_is_one_line(tmp_path, bingo):
    state = ",".join(f.values[0] for f in bingo.schema.features)
    path = tmp_path / "demos.csv"
    path.write_text(f"{','.join(bingo.schema.feature_names)},behavior,teacher\n{state},greet,Ann\x1b[31m\n")
    with pytest.raises(TangyError, match="line 2, column 'teacher': a teacher's name cannot hold control"):
        read_file(path, bingo.schema)
