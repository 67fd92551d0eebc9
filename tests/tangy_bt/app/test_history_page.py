"""The History page's list: what each kept session shows, and what the filters pick."""

from __future__ import annotations

import time
from pathlib import Path

from tangy_bt.app.history_page import matching, person, session_row
from tangy_bt.sessions.archive import SessionSummary
from tangy_bt.sessions.replay import clock


def _summary(kind, activity, who, residents, outcome, seconds):
    header = {"id": f"{activity}-{who}", "kind": kind, "activity": activity, "who": who,
              "started": "2026-12-15T06:05:44+00:00", "settings": {"players": 6, "residents": residents}}
    return SessionSummary(header["id"], Path("x"), header, {"outcome": outcome} if outcome else None, seconds)


TITLES = {"bingo": "Bingo", "trivia": "Trivia"}
ROWS = [session_row(_summary("game", "bingo", "Bea", ["Ada", "Bert"], "win", 333.7), TITLES),
        session_row(_summary("teaching", "bingo", "Ann", None, "closed", 4000.0), TITLES),
        session_row(_summary("game", "trivia", "Bea", None, None, 61.0), TITLES)]


def test_a_row_says_when_what_who_how_long_and_with_whom(monkeypatch):
    monkeypatch.setenv("TZ", "Europe/Berlin")
    time.tzset()
    try:
        row = session_row(_summary("game", "bingo", "Bea", ["Ada", "Bert"], "win", 333.7), TITLES)
    finally:
        monkeypatch.undo()
        time.tzset()
    assert row == {"id": "bingo-Bea", "date": "15 Dec 2026, 07:05 (CET)", "started": "2026-12-15T06:05:44+00:00",
                   "activity_name": "bingo", "activity": "Bingo", "kind": "game", "who": "Bea", "length": "5:33",
                   "outcome": "win", "residents": "Ada, Bert"}
    assert ROWS[1]["length"] == "1:06:40" and ROWS[1]["residents"] == "6 (example names)"
    assert ROWS[2]["outcome"] == "unfinished" and clock(None) == "-"


def test_a_row_names_a_person_only_when_someone_typed_one_and_an_activity_gone_by_its_name():
    header = {"id": "x", "kind": "game", "activity": "memory_cards", "who": "root", "named": False,
              "started": "2026-12-15T06:05:44+00:00", "settings": {}}
    row = session_row(SessionSummary("x", Path("x"), header, None, 1.0), TITLES)
    assert row["who"] == "" and row["activity"] == "memory_cards"
    assert person({"who": "Bea"}) == "Bea"  # kept before the record said whether a person was named


def test_the_filters_pick_by_activity_kind_and_words():
    assert [r["id"] for r in matching(ROWS, activity="bingo")] == ["bingo-Bea", "bingo-Ann"]
    assert [r["id"] for r in matching(ROWS, kind="teaching")] == ["bingo-Ann"]
    assert [r["id"] for r in matching(ROWS, text=" ada ")] == ["bingo-Bea"]
    assert [r["id"] for r in matching(ROWS, activity="trivia", text="bea")] == ["trivia-Bea"]
    assert matching(ROWS, activity="trivia", kind="teaching") == []
