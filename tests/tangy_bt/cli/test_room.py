"""``tangy room`` as an installer meets it: a template to edit, a ROS map, a picture, one-line errors."""

from __future__ import annotations

import subprocess
import sys

import cv2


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
