"""``tangy sessions``: list, show, export, delete, prune, and a bad id is one line, exit 2."""

from __future__ import annotations

import json

import pytest

from tangy_bt.cli.main import main


@pytest.fixture
def played(tmp_path, capsys):
    facility = tmp_path / "facility"
    for activity in ("bingo", "trivia"):
        assert main(["run", activity, "--quiet", "--seed", "2", "--facility", str(facility)]) == 0
    capsys.readouterr()
    return facility


def test_list_shows_each_session_and_filters_by_activity(played, capsys):
    assert main(["sessions", "list", "--facility", str(played)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 and "-bingo-" in lines[0] and lines[0].endswith("win") and "-trivia-" in lines[1]
    assert main(["sessions", "list", "--activity", "trivia", "--json", "--facility", str(played)]) == 0
    [listed] = json.loads(capsys.readouterr().out)
    assert listed["activity"] == "trivia" and listed["outcome"] == "completed" and listed["game_seconds"] > 60


def test_show_prints_the_transcript_the_live_game_printed(played, tmp_path, capsys):
    assert main(["run", "bingo", "--seed", "2", "--facility", str(tmp_path / "other")]) == 0
    live = capsys.readouterr().out.splitlines()
    assert main(["sessions", "list", "--activity", "bingo", "--json", "--facility", str(played)]) == 0
    [listed] = json.loads(capsys.readouterr().out)
    assert main(["sessions", "show", listed["id"][-6:], "--facility", str(played)]) == 0
    shown = capsys.readouterr().out.splitlines()
    assert shown[0].startswith(f"{listed['id']}: bingo game run by ")
    assert shown[1:] == live


def test_delete_removes_the_session(played, capsys):
    assert main(["sessions", "list", "--json", "--facility", str(played)]) == 0
    first, second = json.loads(capsys.readouterr().out)
    assert main(["sessions", "delete", first["id"], "--facility", str(played)]) == 0
    assert capsys.readouterr().out == f"deleted {first['id']}\n"
    assert main(["sessions", "list", "--json", "--facility", str(played)]) == 0
    assert [s["id"] for s in json.loads(capsys.readouterr().out)] == [second["id"]]


@pytest.mark.parametrize("action", [["show"], ["delete"], ["export", "--mcap", "x.mcap"]])
def test_a_bad_id_is_one_line_and_exit_2(played, action, capsys):
    assert main(["sessions", *action, "nothing-like-it", "--facility", str(played)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.splitlines() == [
        f"tangy: error: no session 'nothing-like-it' in {played / 'sessions'} ('tangy sessions list' shows them)"]


def test_prune_by_flag(played, capsys):
    assert main(["sessions", "prune", "--keep-sessions", "1", "--facility", str(played)]) == 0
    assert capsys.readouterr().out == f"deleted 1 sessions from {played / 'sessions'}\n"
    assert main(["sessions", "prune", "--facility", str(played)]) == 2
    assert "nothing to prune by" in capsys.readouterr().err


def _bingo_id(facility, capsys) -> str:
    assert main(["sessions", "list", "--activity", "bingo", "--json", "--facility", str(facility)]) == 0
    return json.loads(capsys.readouterr().out)[0]["id"]


def test_an_export_never_replaces_a_file_that_is_not_an_earlier_export(played, tmp_path, capsys):
    """It once wrote MCAP over a store, a policy and the session's own record."""
    session = _bingo_id(played, capsys)
    record = next((played / "sessions").glob(f"{session}*"))
    policy = tmp_path / "bingo.json"
    policy.write_text('{"format": "tangy_bt.policy"}')
    for target in (policy, record):
        before = target.read_bytes()
        assert main(["sessions", "export", session, "--mcap", str(target), "--facility", str(played)]) == 2
        assert "it is not an MCAP file" in capsys.readouterr().err
        assert target.read_bytes() == before
    again = tmp_path / "game.mcap"
    for _ in range(2):  # an earlier export is replaced
        assert main(["sessions", "export", session, "--mcap", str(again), "--facility", str(played)]) == 0
    assert again.read_bytes().startswith(b"\x89MCAP0\r\n")


def test_a_command_refused_before_the_game_leaves_no_session(tmp_path, capsys):
    facility = tmp_path / "facility"
    store = tmp_path / "home.db"
    store.write_bytes(b"SQLite format 3\x00")
    assert main(["run", "bingo", "--quiet", "--events", str(store), "--facility", str(facility)]) == 2
    capsys.readouterr()
    assert main(["sessions", "list", "--json", "--facility", str(facility)]) == 0
    assert json.loads(capsys.readouterr().out) == []
