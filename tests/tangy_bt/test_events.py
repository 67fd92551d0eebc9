"""A game's JSON Lines record: never in another file's place, never half-written over an earlier one."""

from __future__ import annotations

import errno
import json
import os

import pytest

from tangy_bt.atomic_files import WriteError
from tangy_bt.events import JsonLinesSink


def test_a_full_disk_mid_game_keeps_the_earlier_record_and_leaves_nothing_behind(tmp_path, monkeypatch):
    path = tmp_path / "game.jsonl"
    path.write_text('{"t": 0, "type": "end"}\n')
    sink = JsonLinesSink(path)
    sink({"t": 0.0, "type": "behavior", "name": "greet"})

    def full(_fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(WriteError, match="the disk is full"):
        sink.close()
    assert path.read_text() == '{"t": 0, "type": "end"}\n' and [p.name for p in tmp_path.iterdir()] == ["game.jsonl"]


def test_a_record_with_no_event_changes_nothing(tmp_path):
    earlier = tmp_path / "earlier.jsonl"
    earlier.write_text('{"t": 0, "type": "end"}\n')
    for path in (earlier, tmp_path / "new.jsonl"):
        with JsonLinesSink(path):
            pass
    assert [p.name for p in tmp_path.iterdir()] == ["earlier.jsonl"]


def test_a_new_record_can_be_followed_while_it_grows(tmp_path):
    path = tmp_path / "game.jsonl"
    with JsonLinesSink(path) as sink:
        sink({"t": 0.0, "type": "behavior"})
        assert json.loads(path.read_text())["type"] == "behavior"
        sink({"t": 1.0, "type": "end"})
    assert len(path.read_text().splitlines()) == 2


@pytest.mark.parametrize("first", [b"SQLite format 3\x00", b'{\n "format": "tangy_bt.learning.policy"', b"name,seat\n"])
def test_only_a_tangy_json_lines_file_may_be_replaced(tmp_path, first):
    path = tmp_path / "file"
    path.write_bytes(first)
    with pytest.raises(WriteError, match="is not a tangy JSON Lines file|it is a SQLite database"):
        JsonLinesSink(path)
    assert path.read_bytes() == first and [p.name for p in tmp_path.iterdir()] == ["file"]


def test_a_supervised_games_tally_reads_as_one_line_in_the_transcript():
    import io

    from tangy_bt.events import TranscriptSink

    out = io.StringIO()
    TranscriptSink(out)({"t": 61.0, "type": "supervised", "caregiver": "Bea", "asked": 31, "let_go": 24,
                         "skipped": 5, "replaced": 2})
    assert out.getvalue().strip().endswith("Supervised by Bea: asked 31 times, 24 let go, 5 skipped, 2 replaced")


@pytest.mark.parametrize(("reason", "said"), [("preempted", "something more urgent came up"),
                                              ("emergency stop", "the emergency stop is on"),
                                              ("paused", "the game is paused"),
                                              ("the room changed", "the room changed")])
def test_a_stopped_behavior_is_said_by_its_label_and_why_in_plain_words(reason, said):
    from tangy_bt.events import TranscriptSink

    sink = TranscriptSink(None, labels={"call_number": "Call a number"})  # type: ignore[arg-type] - format() only
    line = sink.format({"t": 3.0, "type": "interrupted", "name": "call_number", "reason": reason})
    assert line == f"Tangy stops Call a number: {said}"
    assert sink.format({"t": 4.0, "type": "supervision", "caregiver": "Bea", "drawn": "call_number",
                        "verdict": "pick", "picked": "tell_joke"}) == (
        "Bea stops Call a number before it starts and picks tell_joke")  # a name without a label: as it is
