"""The shipped demonstrations are the paper's Table 3, row for row."""

from __future__ import annotations

import csv
from collections import Counter
from importlib import resources

# (table row, location, help, card, demonstrated behavior, total instances) as printed in Table 3.
TABLE_3 = [
    (1, "front", "not_requested", "occluded", "greet", 5),
    (2, "front", "not_requested", "occluded", "encourage", 49),
    (3, "front", "not_requested", "occluded", "call_number", 271),
    (4, "front", "not_requested", "occluded", "tell_joke", 10),
    (5, "at_user", "requested", "bingo", "celebrate", 5),
    (6, "at_user", "requested", "incorrectly_marked", "ask_remove_markers", 3),
    (7, "at_user", "requested", "missing_numbers", "ask_mark_missing", 11),
    (8, "at_user", "requested", "occluded", "ask_show_card", 3),
    (9, "front", "requested", "occluded", "navigate_to_player", 22),
    (10, "at_user", "not_requested", "occluded", "navigate_to_front", 16),
    (11, "at_user", "requested", "bingo", "say_goodbye", 5),
]
PREVIOUS = {
    1: {"none"}, 2: {"call_number"}, 4: {"call_number"}, 5: {"navigate_to_player"}, 6: {"navigate_to_player"},
    7: {"navigate_to_player"}, 8: {"navigate_to_player"}, 11: {"celebrate"},
    3: {"navigate_to_front", "greet", "call_number", "tell_joke", "encourage"},
    9: {"call_number", "tell_joke", "encourage"},
    10: {"ask_mark_missing", "celebrate", "ask_remove_markers"},
}


def rows():
    data = resources.files("tangy_plugins.activities.bingo") / "data" / "table3.csv"
    lines = [line for line in data.read_text(encoding="utf-8").splitlines() if not line.startswith("#")]
    return list(csv.DictReader(lines))


def test_every_row_of_table_3_has_its_count_and_its_previous_behaviors():
    totals, previous = Counter(), {}
    for row in rows():
        n = int(row["table_row"])
        expected = TABLE_3[n - 1]
        assert (row["robot_location"], row["help"], row["card"], row["behavior"]) == expected[1:5]
        totals[n] += int(row["count"])
        previous.setdefault(n, set()).add(row["robot_behavior"])
    assert {n: totals[n] for n in totals} == {r[0]: r[5] for r in TABLE_3}
    assert previous == PREVIOUS


def test_the_table_adds_up_to_400_pairs(bingo):
    # The paper's text says 404; its table's counts add up to 400 (see data/README.md).
    assert len(bingo.default_demonstrations()) == 400 == sum(r[5] for r in TABLE_3)
