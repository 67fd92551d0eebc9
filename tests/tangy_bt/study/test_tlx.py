"""NASA-TLX from the paper's own Table 2 typed in as ratings and tallies."""

from __future__ import annotations

from pathlib import Path

import pytest

from tangy_bt.study import tlx
from tangy_bt.study.tables import StudyError

DATA = Path(__file__).parents[2] / "data" / "study"
#: Table 2's overall workloads; participant 4 is printed 38.70 (see the README's study section).
PRINTED = {"1": 42.00, "2": 51.33, "3": 34.67, "4": 38.67, "5": 40.33}


def test_table_2_overall_workloads_come_out_as_printed():
    scores = tlx.read(DATA / "table2_tlx.csv")
    assert {s.participant: round(s.overall, 2) for s in scores} == PRINTED
    assert [round(w, 2) for w in scores[0].weights.values()] == [0.20, 0.0, 0.20, 0.20, 0.33, 0.07]


def test_table_2_means_and_population_standard_deviations():
    summary = tlx.summary(tlx.read(DATA / "table2_tlx.csv"))
    assert {k: round(v, 1) for k, v in summary["mean"].items()} == {
        "mental": 11.0, "physical": 4.0, "temporal": 10.2, "performance": 5.8, "effort": 6.6, "frustration": 5.6,
        "overall": 41.4}
    assert {k: round(v, 2) for k, v in summary["sd"].items()} == {
        "mental": 1.55, "physical": 3.79, "temporal": 3.43, "performance": 2.64, "effort": 4.59,
        "frustration": 3.61, "overall": 5.53}
    sample = tlx.summary(tlx.read(DATA / "table2_tlx.csv"), sd="sample")
    assert round(sample["sd"]["overall"], 2) == 6.18  # n - 1: larger, and not the paper's


def test_ratings_on_a_0_to_100_scale(tmp_path):
    rows = (DATA / "table2_tlx.csv").read_text().splitlines()
    header, first = rows[0].split(","), rows[1].split(",")
    scaled = [v if name == "participant" or name.endswith("_tally") else str(int(v) * 5)
              for name, v in zip(header, first)]
    path = tmp_path / "tlx100.csv"
    path.write_text(rows[0] + "\n" + ",".join(scaled) + "\n")
    assert round(tlx.read(path, scale=100)[0].overall, 2) == 42.00
    with pytest.raises(StudyError, match="column mental_rating: 50 is outside 0 to 20"):
        tlx.read(path)


def bad(tmp_path: Path, change) -> Path:
    lines = (DATA / "table2_tlx.csv").read_text().splitlines()
    path = tmp_path / "tlx.csv"
    path.write_text("\n".join(change(lines)) + "\n")
    return path


@pytest.mark.parametrize("change, says", [
    (lambda ls: [ls[0], ls[1].replace("1,10,3,1,0", "1,25,3,1,0", 1)],
     r"tlx.csv, line 2, column mental_rating: 25 is outside 0 to 20"),
    (lambda ls: [ls[0], ls[1], ls[2].replace("2,10,4,10,1", "2,10,4,10,0", 1)],
     r"tlx.csv, line 3: the six tallies sum to 14, not 15"),
    (lambda ls: [ls[0], ls[1], "," + ls[2].split(",", 1)[1]],
     r"tlx.csv, line 3, column participant: the participant id is missing"),
    (lambda ls: [], r"tlx.csv is empty: expected a header row with participant"),
    (lambda ls: [ls[0]], r"tlx.csv has a header but no responses"),
    (lambda ls: [ls[0].replace("effort_tally", "effort_count")], r"line 1: the header has no column effort_tally"),
])
def test_bad_input_names_the_line_and_column(tmp_path, change, says):
    with pytest.raises(StudyError, match=says):
        tlx.read(bad(tmp_path, change))
