"""``tangy behavior``: bad speech and bad names are one line, exit 2, and nothing is written."""

from __future__ import annotations

import subprocess
import sys

import pytest


def tangy(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("command", [
    ["set-speech", "call_number", "Number {number:d}"],
    ["create", "sing_a_song", "--label", "Sing", "--speech", "La {name!r}"],
])
def test_a_format_spec_in_speech_is_one_line_exit_2_and_writes_nothing(tmp_path, command):
    result = tangy("behavior", *command, "--activity", "bingo", "--facility", str(tmp_path))
    assert result.returncode == 2, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
    assert not list(tmp_path.rglob("*.json"))


@pytest.mark.parametrize("command, says", [
    (["create", "none", "--label", "Nothing"], "the world state's \"no behavior yet\""),
    (["create", "skip", "--label", "Skip it"], "a supervisor's verdict"),
    (["create", "sing_a_song", "--label", "Sing\x1b[2J"], "control characters"),
    (["set-speech", "greet", "Hello!", "--teacher", "Ann\x07"], "control characters"),
])
def test_a_reserved_name_or_a_control_character_is_one_line_exit_2_and_writes_nothing(tmp_path, command, says):
    result = tangy("behavior", *command, "--activity", "bingo", "--facility", str(tmp_path))
    assert result.returncode == 2 and says in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not list(tmp_path.rglob("*.json"))
