"""docs/robot.md's "Try it without a robot": its commands, run as written (on a free port)."""

from __future__ import annotations

import re
import shlex
import signal
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("roslibpy")
DOC = Path(__file__).resolve().parents[3] / "docs" / "robot.md"


def documented_commands() -> list[list[str]]:
    section = DOC.read_text().split("## Try it without a robot", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```sh\n(.*?)```", section, re.S)
    return [shlex.split(line) for block in blocks for line in block.splitlines() if line.strip()]


def test_the_documented_fake_robot_serves_passes_its_check_and_plays_over_the_wire(tmp_path, free_port):
    fake, check, run = documented_commands()
    assert fake[:3] == ["tangy", "robot", "fake"] and check[:3] == ["tangy", "robot", "check"]
    port = str(free_port())
    commands = [[sys.executable, "-m", "tangy_bt.cli", *(port if a == "9090" else a for a in c[1:])]
                for c in (fake, check, run)]
    server = subprocess.Popen(commands[0], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        ready = server.stdout.readline()
        assert "serves rosbridge at ws://127.0.0.1:" + port in ready, ready + server.stderr.read()
        checked = subprocess.run(commands[1], cwd=tmp_path, capture_output=True, text=True, timeout=60)
        assert checked.returncode == 0, checked.stdout + checked.stderr
        played = subprocess.run(commands[2], cwd=tmp_path, capture_output=True, text=True, timeout=180)
    finally:
        server.send_signal(signal.SIGINT)
        server.wait(timeout=30)
    out = played.stdout + played.stderr
    assert 'Tangy to everyone: "Hi!' in out and "(wave)" in out and "The next number is" in out
    assert "link to the robot dropped" not in out and "internal error" not in out
    assert "Game over: stopped after 0.5 minutes: " in out
    assert server.returncode == 0


def test_the_ros1_fake_serves_everything_its_own_profile_names_and_a_game_plays_on_it(tmp_path, free_port):
    port = str(free_port())
    tangy = [sys.executable, "-m", "tangy_bt.cli"]
    server = subprocess.Popen([*tangy, "robot", "fake", "--port", port, "--ros", "1", "--profile-out", "ros1.toml"],
                              cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        ready = server.stdout.readline()
        assert "A fake ROS 1 robot" in ready, ready + server.stderr.read()
        profile = (tmp_path / "ros1.toml").read_text()
        assert "/action/" not in profile and "/msg/" not in profile  # ROS 1 type names throughout
        checked = subprocess.run([*tangy, "robot", "check", "ros1.toml", "--activity", "bingo"], cwd=tmp_path,
                                 capture_output=True, text=True, timeout=60)
        assert checked.returncode == 0, checked.stdout + checked.stderr
        assert "ok speech: action /say (tangy_msgs/SayAction)" in checked.stdout
        played = subprocess.run([*tangy, "run", "bingo", "--players", "4", "--environment", "ros", "--robot",
                                 "ros1.toml", "--room", "default", "--max-minutes", "0.4"],
                                cwd=tmp_path, capture_output=True, text=True, timeout=120)
    finally:
        server.send_signal(signal.SIGINT)
        server.wait(timeout=30)
    out = played.stdout + played.stderr
    assert 'Tangy to everyone: "Hi!' in out and "(wave)" in out and "The next number is" in out, out
    assert "could not carry out" not in out and "internal error" not in out


def _fake(tmp_path, port, out="fake.toml"):
    server = subprocess.Popen([sys.executable, "-m", "tangy_bt.cli", "robot", "fake", "--port", port,
                               "--profile-out", out], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True)
    ready = server.stdout.readline()
    server.send_signal(signal.SIGINT)
    _, err = server.communicate(timeout=30)
    return ready, err, server.returncode


def test_a_restarted_fake_reuses_its_own_profile_and_still_refuses_another_file(tmp_path, free_port):
    port = str(free_port())
    first, _, code = _fake(tmp_path, port)
    assert "serves rosbridge" in first and code == 0
    written = (tmp_path / "fake.toml").read_text()
    again, err, code = _fake(tmp_path, port)  # the same robot again: the same profile, reused
    assert "serves rosbridge" in again and code == 0, err
    assert (tmp_path / "fake.toml").read_text() == written
    other, err, code = _fake(tmp_path, str(free_port()))  # another port: another profile
    assert code == 2 and err.strip().splitlines() == [
        "tangy: error: fake.toml exists and is not this robot's profile; give another --profile-out "
        "(nothing was overwritten)"], err
    assert (tmp_path / "fake.toml").read_text() == written
