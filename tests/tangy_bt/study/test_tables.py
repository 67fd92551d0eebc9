"""Study sheets are read bounded: a bad sheet is one line naming where, never a traceback."""

from __future__ import annotations

import pytest

from tangy_bt.study.tables import StudyError, read_table


@pytest.mark.parametrize("content, says", [
    (b"participant,score\nP1,3\nP2,\xff\n", r"line 3, column 4: not UTF-8 text"),
    (b'participant,score\nP1,"' + b"x" * 200_000 + b'"\n', "not a CSV file"),
])
def test_a_bad_study_sheet_is_one_line_naming_where(tmp_path, content, says):
    path = tmp_path / "sheet.csv"
    path.write_bytes(content)
    with pytest.raises(StudyError, match=says):
        read_table(path)


def test_a_device_given_as_a_study_sheet_is_not_read(tmp_path):
    (tmp_path / "sheet.csv").symlink_to("/dev/zero")
    with pytest.raises(StudyError, match="not a regular file"):
        read_table(tmp_path / "sheet.csv")
