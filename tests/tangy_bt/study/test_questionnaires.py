"""The Study page's sheets: one row per participant, inert in a spreadsheet, read back as typed."""

from __future__ import annotations

import errno
import os

import pytest

from tangy_bt.atomic_files import WriteError
from tangy_bt.study import questionnaires as q
from tangy_bt.study import sus
from tangy_bt.study.tables import PARTICIPANT, read_table


def answers(who: str) -> dict[str, object]:
    return {PARTICIPANT: who, **{item: 3 for item in sus.ITEMS}}


def test_a_participant_id_that_is_a_formula_is_saved_inert_and_scored_under_its_name(tmp_path):
    sheet = tmp_path / "study" / "sus.csv"
    q.save_response(sheet, q.SUS_COLUMNS, answers("=HYPERLINK(\"http://x\")"))
    q.save_response(sheet, q.SUS_COLUMNS, answers("@P2"))
    lines = sheet.read_text().splitlines()
    assert [line.split(",")[0] for line in lines] == [PARTICIPANT, "\"'=HYPERLINK(\"\"http://x\"\")\"", "'@P2"]
    assert [row.cells[PARTICIPANT] for row in read_table(sheet).rows] == ["=HYPERLINK(\"http://x\")", "@P2"]
    with pytest.raises(q.StudyError, match="participant @P2 has already answered"):
        q.save_response(sheet, q.SUS_COLUMNS, answers("@P2"))


def test_a_full_disk_keeps_every_earlier_answer(tmp_path, monkeypatch):
    sheet = tmp_path / "sus.csv"
    q.save_response(sheet, q.SUS_COLUMNS, answers("P1"))
    before = sheet.read_bytes()

    def full(_fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(WriteError, match="the disk is full"):
        q.save_response(sheet, q.SUS_COLUMNS, answers("P2"))
    assert sheet.read_bytes() == before and [p.name for p in tmp_path.iterdir()] == ["sus.csv"]
