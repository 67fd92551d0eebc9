"""SUS scored the standard way, and Table 4's medians from answers matching its frequencies."""

from __future__ import annotations

from pathlib import Path

import pytest

from tangy_bt.study import likert, sus
from tangy_bt.study.tables import StudyError

DATA = Path(__file__).parents[2] / "data" / "study"
TABLE_4_MEDIANS = [4, 5, 5, 5, 5, 3.5, 5, 4.5, 5, 5, 5, 5]


def test_sus_scores_and_bands():
    best = sus.score("a", {f"q{i}": 5 if i % 2 else 1 for i in range(1, 11)})
    worst = sus.score("b", {f"q{i}": 1 if i % 2 else 5 for i in range(1, 11)})
    neutral = sus.score("c", dict.fromkeys(sus.ITEMS, 3))
    assert (best.score, worst.score, neutral.score) == (100.0, 0.0, 50.0)
    assert sus.adjective(58) == "OK"  # the paper's mean, as the paper reads it
    assert (sus.adjective(100), sus.adjective(0), sus.adjective(75)) == ("Best imaginable", "Worst imaginable", "Good")
    assert (sus.grade(58), sus.grade(68), sus.grade(85), sus.grade(40)) == ("D", "C", "A+", "F")


def test_sus_file_and_bad_answer(tmp_path):
    path = tmp_path / "sus.csv"
    path.write_text("participant," + ",".join(sus.ITEMS) + "\nP1,4,2,4,2,4,2,4,2,4,2\nP2,3,3,3,3,3,3,3,3,3,6\n")
    with pytest.raises(StudyError, match="sus.csv, line 3, column q10: 6 is outside 1 to 5"):
        sus.read(path)
    path.write_text("participant," + ",".join(sus.ITEMS) + "\nP1,4,2,4,2,4,2,4,2,4,2\nP2,3,3,3,3,3,3,3,3,3,3\n")
    summary = sus.summary(sus.read(path))
    assert [p["score"] for p in summary["participants"]] == [75.0, 50.0]
    assert (summary["mean"], summary["median"], summary["sd"]) == (62.5, 62.5, 12.5)


def test_table_4_medians_and_frequencies_from_the_residents_answers():
    statements = likert.read_statements(DATA / "table4_statements.csv")
    results = likert.read(DATA / "table4_residents.csv", statements)
    assert [r.median for r in results] == TABLE_4_MEDIANS
    assert results[0].statement == "I think Tangy makes the Bingo game interesting"
    assert list(results[5].frequencies.values()) == [1, 0, 8, 2, 7]
    assert all(r.answered == 18 and r.blank == 0 for r in results)


def test_a_blank_is_no_answer_not_a_zero(tmp_path):
    path = tmp_path / "q.csv"
    path.write_text("participant,I liked it\nr1,5\nr2,\nr3,4\n")
    (result,) = likert.read(path)
    assert (result.median, result.blank, result.frequencies[5], result.statement) == (4.5, 1, 1, "I liked it")
