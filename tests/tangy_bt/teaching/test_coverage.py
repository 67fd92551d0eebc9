from __future__ import annotations

import pytest

from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.teaching.coverage import gaps, reachable_states, total_variation

RETURNED_TO_HELP = {"robot_behavior": "navigate_to_front", "robot_location": "front", "help": "requested",
                    "card": "occluded"}


@pytest.fixture(scope="module")
def reachable(bingo, registry):
    return reachable_states(bingo, registry, bingo.default_demonstrations(), games=15, seed=1)


def test_coverage_on_table_3_names_the_states_the_caregivers_never_taught(bingo, reachable):
    found = gaps(bingo.default_demonstrations(), reachable)
    assert found, "the caregivers left scenarios out"
    assert RETURNED_TO_HELP in [g.state for g in found]
    assert all(g.support < 2 for g in found)
    assert [g.share for g in found] == sorted((g.share for g in found), reverse=True)


def test_teaching_a_gap_twice_removes_it(bingo, reachable):
    demos = bingo.default_demonstrations()
    more = Demonstrations.from_pairs(bingo.schema, [*demos.canonical(), (RETURNED_TO_HELP, "navigate_to_player", 2)])
    assert RETURNED_TO_HELP not in [g.state for g in gaps(more, reachable)]


def test_every_reachable_state_is_a_valid_state(bingo, reachable):
    for key in reachable:
        bingo.schema.validate(dict(zip(bingo.schema.feature_names, key)))


def test_total_variation():
    assert total_variation({"a": 1.0}, {"b": 1.0}) == 1.0
    assert total_variation({"a": 0.5, "b": 0.5}, {"a": 0.5, "b": 0.5}) == 0.0
    assert total_variation({"a": 0.8, "b": 0.2}, {"a": 0.6, "b": 0.4}) == pytest.approx(0.2)
