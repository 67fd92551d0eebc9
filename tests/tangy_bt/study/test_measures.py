"""Objective measures from the store and from events files, and the paper's correlation."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tangy_bt.learning.store import Pair
from tangy_bt.study import measures
from tangy_bt.study.correlate import correlate
from tangy_bt.study.tables import StudyError

DATA = Path(__file__).parents[2] / "data" / "study"


def pair(teacher: str, session: str, at: float) -> Pair:
    return Pair(0, {}, "greet", teacher, session, 0.0, at)


def test_per_teacher_pairs_time_and_behaviors_made():
    pairs = [pair("Ann", "s1", 1000), pair("Ann", "s1", 1120), pair("Ann", "s2", 5000), pair("Ann", "s2", 5060),
             pair("Ben", "s3", 10), pair("Ann", measures.SUPERVISING, 9000)]
    found = {t.teacher: t for t in measures.teachers(pairs, {"greet": "Ann", "tell_joke": "Cy", "encourage": ""})}
    ann = found["Ann"]
    assert (ann.pairs, ann.sessions, ann.teaching_minutes, ann.pairs_per_minute) == (4, 2, 3.0, 1.33)
    assert (ann.behaviors_customised, ann.supervised_picks, ann.objective_workload) == (1, 1, 5)
    assert (found["Ben"].pairs_per_minute, found["Cy"].pairs, found["Cy"].objective_workload) == (None, 0, 1)


def test_a_game_measures_help_waits_from_the_request_to_the_robot_arriving(tmp_path):
    result = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "run", "bingo", "--seed", "2", "--quiet",
                             "--events", str(tmp_path / "game.jsonl")], capture_output=True, text=True, check=True)
    assert "won" in result.stdout
    events = measures.read_events(tmp_path / "game.jsonl")
    found = measures.game("game.jsonl", events)
    help_at = next(e["t"] for e in events if e["type"] == "help")
    went = next(i for i, e in enumerate(events) if e.get("destination") and e["type"] == "behavior")
    arrived = next(e["t"] for e in events[went + 1:] if e["type"] == "behavior")
    assert found.help_requests == 1 and found.help_wait_seconds == [pytest.approx(arrived - help_at, abs=1e-3)]
    assert found.activity_events["call"] == sum(e["type"] == "call" for e in events) > 0  # Bingo's numbers
    assert found.activity_events["win"] == 1 and "behavior" not in found.activity_events
    assert found.behaviors == sum(e["type"] == "behavior" for e in events) and found.outcome == "win"


def test_a_broken_events_file_is_one_line(tmp_path):
    path = tmp_path / "e.jsonl"
    path.write_text('{"t": 0, "type": "behavior"}\nnot json\n')
    with pytest.raises(StudyError, match="e.jsonl, line 2: not a JSON event"):
        measures.read_events(path)


def test_the_paper_correlation_of_subjective_and_objective_workload():
    found = correlate(f"{DATA / 'table2_tlx.csv'}:overall", f"{DATA / 'table2_objective.csv'}:objective_workload")
    assert found.n == 5
    assert (round(found.pearson_r, 3), round(found.pearson_p, 3)) == (0.514, 0.376)
    assert round(found.spearman_rho, 3) == 0.3  # ranks 4,5,1,2,3 vs 3,5,4,2,1: 1 - 6·14 / (5·24)


def test_the_cli_reports_the_tables_and_charts(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "report"
    result = subprocess.run(
        [sys.executable, "-m", "tangy_bt.cli", "study", "report", "--out", str(out),
         "--tlx", str(DATA / "table2_tlx.csv"), "--likert", str(DATA / "table4_residents.csv"),
         "--statements", str(DATA / "table4_statements.csv"),
         "--correlate", f"{DATA / 'table2_tlx.csv'}:overall", f"{DATA / 'table2_objective.csv'}:objective_workload"],
        capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    report = (out / "report.md").read_text()
    assert "| Overall workload | 42.00 | 51.33 | 34.67 | 38.67 | 40.33 | 41.4 | 5.53 |" in report
    assert "| I thought it was helpful when the robot pointed to its screen | 3.5 | 1 | 0 | 8 | 2 | 7 | 0 |" in report
    assert "| 0.514 | 0.376 |" in report
    for chart in ("tlx.png", "likert.png"):
        assert (out / chart).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("args, says", [
    (["tlx", "missing.csv"], "cannot read study sheet missing.csv"),
    (["correlate", "a.csv", "b.csv:x"], "name a measure as FILE:COLUMN"),
])
def test_the_cli_says_what_is_wrong_in_one_line_exit_2(args, says):
    result = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "study", *args], capture_output=True, text=True)
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and says in result.stderr
    assert "Traceback" not in result.stderr


def test_without_matplotlib_the_report_keeps_every_table_and_leaves_out_the_charts(tmp_path, monkeypatch):
    from tangy_bt.study import likert, report, tlx

    monkeypatch.setattr(report, "charts_available", lambda: False)
    data = report.StudyData(tlx=tlx.read(DATA / "table2_tlx.csv"), likert=likert.read(DATA / "table4_residents.csv"))
    text = report.write(data, tmp_path).read_text()
    assert "| Overall workload | 42.00 |" in text and "## Questionnaire" in text
    assert "![" not in text and not list(tmp_path.glob("*.png"))


def test_the_objective_csv_neutralises_a_teacher_named_like_a_formula(tmp_path, bingo):
    from tangy_bt.learning.store import DemonstrationStore
    from tangy_bt.study.tables import read_table

    greet = {"robot_behavior": "none", "robot_location": "front", "help": "not_requested", "card": "occluded"}
    with DemonstrationStore(tmp_path / "demonstrations.db") as store:
        store.record(bingo.schema, greet, "greet", teacher="=cmd|' /C calc'!A0", session="s1", t=0.0)
    out = tmp_path / "objective.csv"
    result = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "study", "objective", "--activity", "bingo",
                             "--facility", str(tmp_path), "--out", str(out)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert out.read_text().splitlines()[1].startswith("'=cmd|' /C calc'!A0,1,")
    assert read_table(out).rows[0].cells["participant"] == "=cmd|' /C calc'!A0"
