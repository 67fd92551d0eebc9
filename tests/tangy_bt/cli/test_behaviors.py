"""``tangy gesture learn`` and ``tangy behavior`` given bad input (segments, recordings, speech,
names): one line, exit 2, and the facility's behavior files exactly as they were."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tangy_bt.cli.main import main

MOCAP = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap"
WAVE = MOCAP / "wave_hello.bvh"  # 839 frames at 120 per second: 6.99 s


def _bvh(tmp_path: Path, name: str, *, frames: int | None = None, frame_time: str | None = None,
         replace: tuple[str, str] | None = None) -> Path:
    """wave_hello.bvh with its motion cut to ``frames`` (the header claims them all), another
    frame time or one word replaced."""
    head, _, motion = WAVE.read_text().partition("MOTION")
    lines = motion.strip().splitlines()
    rows = lines[2:] if frames is None else lines[2:2 + min(frames, 3)]
    text = head + f"MOTION\nFrames: {frames or len(rows)}\nFrame Time: {frame_time or '0.008342'}\n" + "\n".join(rows)
    if replace:
        text = text.replace(*replace, 1)
    (tmp_path / name).write_text(text + "\n")
    return tmp_path / name


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture
def facility(tmp_path):
    """A facility whose greet behavior already has its own file (a changed speech)."""
    folder = tmp_path / "facility"
    assert main(["behavior", "set-speech", "greet", "Hello everyone!", "--activity", "bingo",
                 "--facility", str(folder)]) == 0
    return folder


def _one_line_exit_2(argv: list[str], capsys) -> str:
    try:
        status = main(argv)
    except SystemExit as stopped:  # argparse's own refusals
        status = stopped.code
    err = capsys.readouterr().err
    assert status == 2, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err and "internal error" not in err, err
    return err


@pytest.mark.parametrize("extra, says", [
    (["--start", "5", "--end", "2"], "the end (2 s) must be after the start (5 s)"),
    (["--start", "100"], "the start (100 s) must be within the recording, 0 to 6.99 s"),
    (["--end", "100"], "the end (100 s) must be after the start (0 s) and within the recording"),
    (["--end", "-1"], "argument --end: must be a number from 0"),
    (["--fps", "-5"], "argument --fps: must be a number from 1 to 1000, not '-5'"),
    (["--max-seconds", "-1"], "argument --max-seconds: must be a number from 2 to 120"),
    (["--max-seconds", "0"], "argument --max-seconds: must be a number from 2 to 120"),
    (["--max-seconds", "nan"], "argument --max-seconds: must be a number from 2 to 120, not 'nan'"),
])
def test_a_bad_segment_or_limit_leaves_the_behavior_as_it_was(facility, extra, says, capsys):
    before = _files(facility)
    err = _one_line_exit_2(["gesture", "learn", str(WAVE), "--behavior", "greet", "--activity", "bingo",
                            "--facility", str(facility), *extra], capsys)
    assert says in err
    assert _files(facility) == before


@pytest.mark.parametrize("recording, says", [
    (dict(frames=1), "the recording has only one frame: a gesture is learned from movement"),
    (dict(frame_time="1e-300"), "the recording's frame rate must be from 1 to 1000 frames per second, not 1e+300"),
    (dict(frames=100_000), "the recording has 100000 frames; at most 36000 are read"),
    (dict(replace=("Zrotation", "Qrotation")), "unknown channel 'Qrotation' of joint 'Hips'"),
])
def test_a_bad_recording_leaves_the_behavior_as_it_was(facility, tmp_path, recording, says, capsys):
    clip = _bvh(tmp_path, "take.bvh", **recording)
    before = _files(facility)
    err = _one_line_exit_2(["gesture", "learn", str(clip), "--behavior", "greet", "--activity", "bingo",
                            "--facility", str(facility)], capsys)
    assert says in err
    assert _files(facility) == before


def test_more_than_a_minute_of_recording_is_refused_with_the_bound(facility, tmp_path, capsys):
    head, _, motion = WAVE.read_text().partition("MOTION")
    rows = motion.strip().splitlines()[2:]
    long = [rows[i % len(rows)] for i in range(9000)]  # 75 s at 120 per second
    clip = tmp_path / "long.bvh"
    clip.write_text(head + f"MOTION\nFrames: {len(long)}\nFrame Time: 0.008333\n" + "\n".join(long) + "\n")
    before = _files(facility)
    err = _one_line_exit_2(["gesture", "learn", str(clip), "--behavior", "greet", "--activity", "bingo",
                            "--facility", str(facility)], capsys)
    assert "a gesture is learned from at most 60 s of a recording, not 75.0 s" in err
    assert _files(facility) == before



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
    (["create", "sing_a_song", "--label", "Sing\x1b[2J"], "control characters"),
    (["set-speech", "greet", "Hello!", "--teacher", "Ann\x07"], "control characters"),
])
def test_a_reserved_name_or_a_control_character_is_one_line_exit_2_and_writes_nothing(tmp_path, command, says):
    result = tangy("behavior", *command, "--activity", "bingo", "--facility", str(tmp_path))
    assert result.returncode == 2 and says in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not list(tmp_path.rglob("*.json"))
