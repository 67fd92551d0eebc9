"""Every game and teaching session is kept: header first, every event, the outcome last; a
killed session keeps what it wrote; a facility that cannot be written never stops a game."""

from __future__ import annotations

import json

import pytest

from tangy_bt.cli.main import main
from tangy_bt.sessions.archive import SessionArchive, read_record
from tangy_bt.sessions.record import SessionHeader, SessionRecorder, decode_ranges


@pytest.fixture
def facility(tmp_path):
    return tmp_path / "facility"


def test_a_game_is_kept_with_its_header_every_event_and_its_outcome(facility, tmp_path, capsys):
    events = tmp_path / "events.jsonl"
    assert main(["run", "bingo", "--seed", "3", "--quiet", "--facility", str(facility), "--events", str(events)]) == 0
    [kept] = SessionArchive(facility).summaries()
    lines = [json.loads(line) for line in kept.path.read_text().splitlines()]
    header = lines[0]
    assert header["record"] == "header" and header["kind"] == "game" and header["activity"] == "bingo"
    assert header["seed"] == 3 and header["options"] == {"pattern": "line"} and header["who"]
    assert header["named"] is False  # nobody named: "who" is the computer's account, no person
    assert header["policy"]["file"] is None and len(header["policy"]["training_hash"]) == 64
    assert kept.id == header["id"] and kept.path.name == f"{kept.id}.jsonl"
    assert lines[-1]["record"] == "outcome" and lines[-1]["outcome"] == "win"
    record = read_record(kept.path)
    assert record.events == [json.loads(line) for line in events.read_text().splitlines()]
    assert [p["name"] for p in record.scene["players"]] == ["Margaret", "Harold", "Dorothy", "Walter", "Betty", "Frank"]
    assert record.tree_shape["name"] == "Tangy facilitates bingo" and len(record.trees) > 20
    assert [t["t"] for t in record.trees] == sorted(t["t"] for t in record.trees)


def test_a_policy_file_is_named_by_its_path_and_hash(facility, tmp_path, capsys):
    import hashlib

    policy = tmp_path / "policy.json"
    assert main(["train", "bingo", "--out", str(policy)]) == 0
    assert main(["run", "bingo", "--quiet", "--policy", str(policy), "--facility", str(facility)]) == 0
    [kept] = SessionArchive(facility).summaries()
    assert kept.header["policy"] == {"file": str(policy.resolve()),
                                     "sha256": hashlib.sha256(policy.read_bytes()).hexdigest()}


def test_a_killed_session_keeps_everything_written_up_to_then(facility):
    folder = facility / "sessions"
    folder.mkdir(parents=True)
    header = SessionHeader(kind="game", activity="bingo", who="Ann", seed=1)
    recorder = SessionRecorder(folder / f"{header.id}.jsonl", header)
    recorder({"t": 0.0, "type": "behavior", "name": "greet"})
    recorder({"t": 7.5, "type": "call", "number": "B-1"})
    with open(recorder.path, "a") as file:  # the process died in the middle of a line
        file.write('{"t": 9.0, "type": "ca')
    [summary] = SessionArchive(facility).summaries()
    assert summary.result == "unfinished" and summary.game_seconds == 7.5
    record = read_record(summary.path)
    assert [e["type"] for e in record.events] == ["behavior", "call"] and record.outcome is None


def test_a_facility_that_cannot_be_written_does_not_stop_the_game(tmp_path, capsys):
    not_a_folder = tmp_path / "facility"
    not_a_folder.write_text("a file where the facility folder should be")
    assert main(["run", "bingo", "--quiet", "--facility", str(not_a_folder)]) == 0
    out, err = capsys.readouterr()
    assert "Game over" in out
    [line] = [line for line in err.splitlines() if "not kept" in line]
    assert line.startswith("tangy: this session is not kept: cannot write to ") and str(not_a_folder) in line


def test_each_scripted_teaching_game_is_kept_as_a_teaching_session(facility, tmp_path, capsys):
    assert main(["teach", "bingo", "--auto", "--teacher", "scripted", "--games", "2", "--teacher-id", "Nadia",
                 "--store", str(tmp_path / "s.db"), "--facility", str(facility)]) == 0
    kept = SessionArchive(facility).summaries()
    assert sorted((s.header["kind"], s.header["who"], s.header["settings"]["game"]) for s in kept) == [  # same second
        ("teaching", "Nadia", 1), ("teaching", "Nadia", 2)]
    assert all(s.header["named"] for s in kept)
    assert all(s.outcome is not None for s in kept)


def test_a_game_in_a_room_records_the_base_its_laser_and_the_map(facility, capsys):
    assert main(["run", "bingo", "--room", "default", "--seed", "1", "--quiet", "--facility", str(facility)]) == 0
    [kept] = SessionArchive(facility).summaries()
    record = read_record(kept.path)
    assert record.header["settings"]["room"] == "Default activity room"
    assert len(record.scene["room"]["tables"]) == 2 and record.scene["map"]["rows"] > 0
    assert len(record.poses) > 100 and [len(decode_ranges(p["scan"]["ranges_cm"])) for p in record.poses[::2]] == [121] * len(record.poses[::2])
    assert not any("scan" in p for p in record.poses[1::2])  # the laser at half the pose rate
    assert [p["t"] for p in record.poses] == sorted(p["t"] for p in record.poses)


def test_a_live_app_game_is_kept_too(registry, tmp_path):
    from tangy_bt.app.live import GameRequest, LiveGame

    game = LiveGame(registry, GameRequest("bingo", supervised_by=None), tmp_path / "facility", drivers={})
    game.start()
    game.end()
    game.wait(10)
    [kept] = SessionArchive(tmp_path / "facility").summaries()
    assert kept.header["kind"] == "game" and kept.header["settings"]["realtime"] is True
    assert kept.outcome is not None and read_record(kept.path).events[-1]["type"] == "end"
