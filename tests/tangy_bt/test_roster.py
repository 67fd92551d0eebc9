"""The residents file: one set of rules for a file, for the app's editor, and for a room."""

from __future__ import annotations

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.roster import RosterEntry, facility_residents, read_roster, residents_file, write_roster


def test_a_saved_list_reads_back_the_same(tmp_path):
    entries = [RosterEntry("Ada Lovelace", 3), RosterEntry("Bert", 8)]
    write_roster(residents_file(tmp_path), entries)
    assert facility_residents(tmp_path) == entries
    assert residents_file(tmp_path).read_text().splitlines()[0] == "name,seat"


def test_no_list_saved_is_none_not_an_empty_room(tmp_path):
    assert facility_residents(tmp_path) is None


@pytest.mark.parametrize("entries, says", [
    ([RosterEntry("Ada", 3), RosterEntry("Bo", 3)], "seat 3 is given to both Ada and Bo"),
    ([RosterEntry("Ada", 0)], "Ada: seats are numbered from 1, not 0"),
    ([RosterEntry("  ", 1)], "a resident's name must be 1 to 40 characters"),
    ([RosterEntry("Smith, Ada", 1)], "without commas"),
    ([], "list 1 to 250 players"),
])
def test_a_bad_list_is_refused_and_the_saved_one_kept(tmp_path, entries, says):
    saved = [RosterEntry("Clara", 1)]
    write_roster(residents_file(tmp_path), saved)
    with pytest.raises(TangyError, match=says):
        write_roster(residents_file(tmp_path), entries)
    assert facility_residents(tmp_path) == saved
    assert [p.name for p in tmp_path.iterdir()] == ["residents.csv"]  # no temporary file left behind


def test_a_file_error_names_the_file_and_line(tmp_path):
    path = tmp_path / "players.csv"
    path.write_text("name,seat\nAda,3\nBert,x\n")
    with pytest.raises(TangyError, match=r"players.csv, line 2: expected 'name,seat', got 'Bert,x'"):
        read_roster(path)
    path.write_text("Ada,3\nBo,3\n")
    with pytest.raises(TangyError, match="players.csv: seat 3 is given to both Ada and Bo"):
        read_roster(path)


def test_a_name_a_spreadsheet_would_run_is_saved_inert_and_read_back_as_typed(tmp_path):
    entries = [RosterEntry("=HYPERLINK(\"http://x\")", 1), RosterEntry("@Ada", 2), RosterEntry("'Twas", 3)]
    write_roster(residents_file(tmp_path), entries)
    assert residents_file(tmp_path).read_text().splitlines()[1:] == ["'=HYPERLINK(\"http://x\"),1", "'@Ada,2", "'Twas,3"]
    assert facility_residents(tmp_path) == entries


@pytest.mark.parametrize("content, says", [
    (b"name,seat\nAnn,1\nB\xe9a,2\n", r"line 3, column 2: not UTF-8 text"),
    (b"Ann,\xc2\xb2\n", "expected 'name,seat'"),
    (b"Ann," + b"9" * 5000 + b"\n", "expected 'name,seat'"),
    (b"An\x00n,1\n", "control characters"),
    (b"An\x1bn,1\n", "control characters"),
])
def test_a_bad_players_file_is_one_line(tmp_path, content, says):
    path = tmp_path / "players.csv"
    path.write_bytes(content)
    with pytest.raises(TangyError, match=says) as refused:
        read_roster(path)
    assert "\n" not in str(refused.value)


def test_a_device_given_as_players_is_not_read(tmp_path):
    """/dev/zero read until memory ran out."""
    (tmp_path / "players.csv").symlink_to("/dev/zero")
    with pytest.raises(TangyError, match="not a regular file"):
        read_roster(tmp_path / "players.csv")


def test_a_name_typed_with_a_control_character_is_refused_and_nothing_is_written(tmp_path):
    with pytest.raises(TangyError, match="control characters"):
        write_roster(residents_file(tmp_path), [RosterEntry("Ann\tMarie", 1)])
    assert not residents_file(tmp_path).exists()
