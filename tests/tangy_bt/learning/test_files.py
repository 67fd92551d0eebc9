"""Demonstration files: what an export writes is what an import reads."""

from __future__ import annotations

import csv

from tangy_bt.learning import files

GREET = {"robot_behavior": "none", "robot_location": "front", "help": "not_requested", "card": "occluded"}


def test_an_export_neutralises_formulas_and_an_import_reads_the_names_back(tmp_path, bingo):
    rows = [files.Row(GREET, "greet", "=HYPERLINK(\"http://example.org\")", "@session", 1.5, 1),
            files.Row(GREET, "greet", "-Ann", "s2", 2.0, 1)]
    out = tmp_path / "export.csv"
    assert files.write(out, bingo.schema, rows) == 2
    with open(out, newline="", encoding="utf-8") as handle:
        written = list(csv.DictReader(handle))
    assert [r["teacher"] for r in written] == ["'=HYPERLINK(\"http://example.org\")", "'-Ann"]
    assert written[0]["session"] == "'@session" and written[0]["t"] == "1.5"
    assert [(r.teacher, r.session) for r in files.read(out, bingo.schema)] == [
        ("=HYPERLINK(\"http://example.org\")", "@session"), ("-Ann", "s2")]
