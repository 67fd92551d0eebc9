"""``tangy room`` as an installer meets it: a template to edit, a ROS map, a picture, one-line errors."""

from __future__ import annotations

import subprocess
import sys

import cv2
import numpy as np
import pytest


def tangy(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", "room", *args], capture_output=True, text=True,
                          timeout=120)


def test_template_make_and_show(tmp_path):
    room = tmp_path / "our_room.toml"
    assert tangy("template", "--out", str(room)).returncode == 0
    again = tangy("template", "--out", str(room))
    assert again.returncode == 2 and "nothing was overwritten" in again.stderr
    made = tangy("make", str(room), "--out", str(tmp_path / "maps" / "room"))
    assert made.returncode == 0 and "204 x 164 cells of 0.05 m" in made.stdout
    assert (tmp_path / "maps" / "room.pgm").exists() and (tmp_path / "maps" / "room.yaml").exists()
    shown = tangy("show", str(room), "--out", str(tmp_path / "room.png"), "--path-to", "9")
    assert shown.returncode == 0 and "path to seat 9:" in shown.stdout
    assert cv2.imread(str(tmp_path / "room.png")).shape[0] > 500
    from_map = tangy("show", str(tmp_path / "maps" / "room.yaml"), "--out", str(tmp_path / "map.png"))
    assert from_map.returncode == 0


def test_a_seat_in_a_table_is_one_line_exit_2(tmp_path):
    room = tmp_path / "room.toml"
    tangy("template", "--out", str(room))
    room.write_text(room.read_text().replace("at = [-3.0, 2.55]", "at = [-3.0, 1.9]", 1))
    result = tangy("make", str(room), "--out", str(tmp_path / "map"))
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert "seat 1 at [-3.0, 1.9] is inside table 1" in result.stderr and "Traceback" not in result.stderr


def _refused(argv: list[str], capsys) -> str:
    from tangy_bt.cli.main import main

    try:
        status = main(argv)
    except SystemExit as stopped:
        status = stopped.code
    err = capsys.readouterr().err
    assert status == 2 and err.count("\n") == 1 and "internal error" not in err, err
    return err


@pytest.mark.parametrize("old, new, says", [
    ("number = 1\n", "number = 2.5\n", "a seat number must be a whole number from 1 to 99, not 2.5"),
    ("number = 1\n", "number = -2\n", "a seat number must be a whole number from 1 to 99, not -2"),
    ("number = 1\n", "number = 1e20\n", "a seat number must be a whole number from 1 to 99, not 1e+20"),
    ("width = 1.0\n", "width = 1e300\n", "door 1 width must be a number of metres above 0 and at most 100"),
    ("width = 1.0\n", "width = nan\n", "door 1 width must be a number of metres above 0 and at most 100, not nan"),
    ("size = [10.0, 8.0]", "size = [1e20, 8.0]", "size must be two numbers [x, y] in metres (at most 100)"),
])
def test_a_bad_number_in_a_room_file_names_the_file_and_the_field(tmp_path, capsys, old, new, says):
    from tangy_bt.navigation.floor_plan import default_room_text

    room = tmp_path / "room.toml"
    room.write_text(default_room_text().replace(old, new, 1))
    err = _refused(["room", "make", str(room), "--out", str(tmp_path / "map")], capsys)
    assert f"{room}: {says}" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["room.toml"]


@pytest.mark.parametrize("content, says", [
    ("a = " + "[" * 5000 + "]" * 5000 + "\n", "nests tables or lists too deeply"),
    ("name = 'Salle à manger'\n".encode("latin-1"), "line 1, column 15: not UTF-8 text (byte 14"),
])
def test_a_deep_or_latin_1_room_file_is_one_line(tmp_path, capsys, content, says):
    room = tmp_path / "room.toml"
    room.write_bytes(content if isinstance(content, bytes) else content.encode())
    assert says in _refused(["room", "make", str(room), "--out", str(tmp_path / "map")], capsys)


@pytest.fixture
def ros_map(tmp_path):
    """A map made from the default room: NAME.pgm and NAME.yaml."""
    from tangy_bt.cli.main import main

    assert main(["room", "make", "--out", str(tmp_path / "hall")]) == 0
    return tmp_path / "hall.yaml"


@pytest.mark.parametrize("old, new, says", [
    ("resolution: 0.05", "resolution: .nan", "'resolution' must be a number, not nan"),
    ("resolution: 0.05", "resolution: [1, 2]", "'resolution' must be a number, not [1, 2]"),
    ("free_thresh: 0.196", "free_thresh: [0.1]", "'free_thresh' must be a number, not [0.1]"),
])
def test_a_bad_number_in_a_map_names_the_file_and_the_field(ros_map, tmp_path, capsys, old, new, says):
    text = ros_map.read_text()
    assert old in text
    ros_map.write_text(text.replace(old, new))
    err = _refused(["room", "show", str(ros_map), "--out", str(tmp_path / "map.png")], capsys)
    assert f"{ros_map}: {says}" in err


def test_a_huge_map_image_header_is_refused_before_it_is_read(ros_map, tmp_path, capsys):
    (tmp_path / "hall.pgm").write_bytes(b"P5\n100000 100000\n255\n" + b"\0" * 1000)
    err = _refused(["room", "show", str(ros_map), "--out", str(tmp_path / "map.png")], capsys)
    assert "its image hall.pgm is 100000 x 100000 cells; a map may have at most 16000000 cells" in err


def test_a_huge_bmp_map_image_is_one_line(ros_map, tmp_path, capsys):
    """A format whose header is not read before OpenCV's: its pixel limit is an exception."""
    import struct

    ok, encoded = cv2.imencode(".bmp", np.zeros((10, 10), np.uint8))
    bmp = bytearray(encoded.tobytes())
    struct.pack_into("<ii", bmp, 18, 200_000, 200_000)  # BITMAPINFOHEADER width, height
    (tmp_path / "hall.bmp").write_bytes(bytes(bmp))
    ros_map.write_text(ros_map.read_text().replace("hall.pgm", "hall.bmp"))
    err = _refused(["room", "show", str(ros_map), "--out", str(tmp_path / "map.png")], capsys)
    assert "cannot read its image" in err


def test_import_map_makes_the_facilitys_room_on_a_robots_map_with_its_front_and_seats(ros_map, tmp_path, capsys):
    from tangy_bt.cli.main import main
    from tangy_bt.navigation.floor_plan import load
    from tangy_bt.navigation.grid import read_ros

    facility = tmp_path / "facility"
    assert main(["room", "import-map", str(ros_map), "--front", "0", "0", "90", "--seat", "1", "-3", "2.55",
                 "--seat", "2", "-1.8", "2.55", "--facility", str(facility), "--name", "Day room"]) == 0
    assert "Wrote" in capsys.readouterr().out
    room = load(facility / "room.toml")
    assert room.name == "Day room" and room.front == (0.0, 0.0, 90.0) and [s.number for s in room.seats] == [1, 2]
    assert room.map_file == (facility / "room-map.yaml").resolve()
    assert np.array_equal(read_ros(room.map_file).cells, read_ros(ros_map).cells)  # the map as the robot made it
    again = _refused(["room", "import-map", str(ros_map), "--front", "0", "0", "90", "--facility", str(facility)],
                     capsys)
    assert f"{facility / 'room.toml'} exists; give another --out (nothing was overwritten)" in again
    ros_map.unlink()  # the room keeps its own copy
    assert len(load(facility / "room.toml").seats) == 2


@pytest.mark.parametrize("args, says", [
    (["--front", "0", "1.95", "90"], "the front position [0.0, 1.95] is in a wall or furniture of room-map.yaml"),
    (["--front", "0", "0", "90", "--seat", "1", "0", "1.95"], "seat 1 at [0.0, 1.95] is in a wall or furniture"),
    (["--front", "0", "0", "90", "--seat", "1.5", "0", "3"], "--seat 1.5 0 3: a seat's number is a whole number"),
])
def test_import_map_refuses_a_front_or_seat_off_the_floor_in_one_line_and_leaves_nothing(ros_map, tmp_path, capsys,
                                                                                          args, says):
    out = tmp_path / "new" / "room.toml"
    err = _refused(["room", "import-map", str(ros_map), *args, "--out", str(out)], capsys)
    assert says in err
    assert not out.parent.exists() or list(out.parent.iterdir()) == []


def test_import_map_of_a_broken_map_is_one_line_and_writes_nothing(ros_map, tmp_path, capsys):
    ros_map.write_text("image: [")
    out = tmp_path / "room.toml"
    assert "is not a map YAML file" in _refused(["room", "import-map", str(ros_map), "--front", "0", "0", "90",
                                                 "--out", str(out)], capsys)
    assert not out.exists()
    (tmp_path / "hall.pgm").write_bytes(b"P5\n")
    ros_map.write_text("image: hall.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    assert "cannot read its image" in _refused(["room", "import-map", str(ros_map), "--front", "0", "0", "90",
                                                "--out", str(out)], capsys)
