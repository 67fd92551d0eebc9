"""Kept sessions are found by a prefix of their id, deleted, and forgotten as the facility's
retention setting says, when a new session starts."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.sessions.archive import SessionArchive
from tangy_bt.sessions.record import SessionHeader, SessionRecorder
from tangy_bt.sessions.recording import start_recording
from tangy_bt.sessions.retention import Retention, facility_retention

NOW = datetime(2026, 12, 15, 3, 0, tzinfo=UTC)
#: A session that never began (no event) is not kept: these have begun.
BEGUN = {"t": 0.0, "type": "behavior", "behavior": "greet"}


def keep(facility, *, days_ago: float, short_id: str, activity: str = "bingo") -> SessionHeader:
    folder = facility / "sessions"
    folder.mkdir(parents=True, exist_ok=True)
    header = SessionHeader(kind="game", activity=activity, who="Ann", seed=0, started=NOW - timedelta(days=days_ago),
                           short_id=short_id)
    recorder = SessionRecorder(folder / f"{header.id}.jsonl", header)
    recorder(BEGUN)
    recorder.close()
    return header


def test_a_session_is_found_by_a_prefix_of_its_id_or_of_its_short_id(tmp_path):
    a = keep(tmp_path, days_ago=1, short_id="abc123")
    keep(tmp_path, days_ago=2, short_id="abd456", activity="trivia")
    archive = SessionArchive(tmp_path)
    assert archive.find("abc").id == a.id
    assert archive.find(a.id[:15]).id == a.id  # the day before the other one
    with pytest.raises(TangyError, match="'ab' matches 2 sessions"):
        archive.find("ab")
    with pytest.raises(TangyError, match="no session 'zz'"):
        archive.find("zz")
    assert [s.activity for s in archive.summaries()] == ["trivia", "bingo"]  # oldest first
    assert [s.activity for s in archive.summaries(activity="trivia")] == ["trivia"]


def test_files_that_are_not_session_records_are_skipped(tmp_path):
    keep(tmp_path, days_ago=1, short_id="abc123")
    (tmp_path / "sessions" / "notes.jsonl").write_text('{"hello": 1}\n')
    (tmp_path / "sessions" / "broken.jsonl").write_bytes(b"\x80\x81")
    assert [s.header["short_id"] for s in SessionArchive(tmp_path).summaries()] == ["abc123"]


def test_pruning_keeps_the_newest_and_the_recent_and_spares_the_new_session(tmp_path):
    old, middle, new = (keep(tmp_path, days_ago=d, short_id=f"s{d}0000") for d in (30, 10, 1))
    archive = SessionArchive(tmp_path)
    deleted = archive.prune(keep_days=20, now=NOW)
    assert [p.stem for p in deleted] == [old.id]
    deleted = archive.prune(keep_sessions=1, now=NOW, spare=new.id)  # the new one is the one kept
    assert [p.stem for p in deleted] == [middle.id]
    assert [s.id for s in archive.summaries()] == [new.id]


def test_a_new_session_applies_the_facilitys_retention(tmp_path):
    for days in (3, 2, 1):
        keep(tmp_path, days_ago=days, short_id=f"s{days}0000")
    (tmp_path / "settings.toml").write_text("[sessions]\nkeep_sessions = 2\n")
    warnings: list[str] = []
    header = SessionHeader(kind="game", activity="bingo", who="Ann", seed=0)
    recorder = start_recording(tmp_path, header, warnings.append)
    recorder(BEGUN)
    recorder.close()
    assert warnings == []
    assert [s.header["short_id"] for s in SessionArchive(tmp_path).summaries()] == ["s10000", header.short_id]


def test_a_bad_retention_setting_is_one_line_and_deletes_nothing(tmp_path):
    keep(tmp_path, days_ago=400, short_id="old000")
    (tmp_path / "settings.toml").write_text("[sessions]\nkeep_days = 'a year'\n")
    with pytest.raises(TangyError, match=r"\[sessions\] keep_days must be a whole number, 1 or more, not 'a year'"):
        facility_retention(tmp_path)
    warnings: list[str] = []
    recorder = start_recording(tmp_path, SessionHeader(kind="game", activity="bingo", who="Ann", seed=0), warnings.append)
    recorder(BEGUN)
    recorder.close()
    assert len(warnings) == 1 and warnings[0].startswith("old sessions were not tidied up:")
    assert len(SessionArchive(tmp_path).summaries()) == 2


def test_retention_settings(tmp_path):
    assert facility_retention(tmp_path) == Retention()
    (tmp_path / "settings.toml").write_text("[sessions]\nkeep_days = 90\nkeep_sessions = 500\n")
    assert facility_retention(tmp_path) == Retention(90, 500)
    (tmp_path / "settings.toml").write_text("[sessions]\nkeep_weeks = 3\n")
    with pytest.raises(TangyError, match="has no setting 'keep_weeks'"):
        facility_retention(tmp_path)


def test_a_settings_file_that_is_a_device_is_one_line(tmp_path):
    """A settings.toml pointing at /dev/zero made every game a MemoryError."""
    (tmp_path / "settings.toml").symlink_to("/dev/zero")
    with pytest.raises(TangyError, match="is not a regular file"):
        facility_retention(tmp_path)
