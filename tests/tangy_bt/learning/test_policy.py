"""The forest learned from Table 3: probabilistic where the caregivers were, sure where they were."""

from __future__ import annotations

import pytest

from tangy_bt.errors import PolicyError
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import ActivityPolicy, train

# Table 3's rows where one behavior was always demonstrated in that state.
DETERMINISTIC = [
    ({"robot_behavior": "none", "robot_location": "front", "help": "not_requested", "card": "occluded"}, "greet"),
    ({"robot_behavior": "navigate_to_player", "robot_location": "at_user", "help": "requested", "card": "bingo"}, "celebrate"),
    ({"robot_behavior": "navigate_to_player", "robot_location": "at_user", "help": "requested", "card": "incorrectly_marked"}, "ask_remove_markers"),
    ({"robot_behavior": "navigate_to_player", "robot_location": "at_user", "help": "requested", "card": "missing_numbers"}, "ask_mark_missing"),
    ({"robot_behavior": "navigate_to_player", "robot_location": "at_user", "help": "requested", "card": "occluded"}, "ask_show_card"),
    ({"robot_behavior": "call_number", "robot_location": "front", "help": "requested", "card": "occluded"}, "navigate_to_player"),
    ({"robot_behavior": "ask_mark_missing", "robot_location": "at_user", "help": "not_requested", "card": "occluded"}, "navigate_to_front"),
    ({"robot_behavior": "celebrate", "robot_location": "at_user", "help": "requested", "card": "bingo"}, "say_goodbye"),
    ({"robot_behavior": "encourage", "robot_location": "front", "help": "not_requested", "card": "occluded"}, "call_number"),
    ({"robot_behavior": "navigate_to_front", "robot_location": "front", "help": "not_requested", "card": "occluded"}, "call_number"),
]
AFTER_A_CALL = {"robot_behavior": "call_number", "robot_location": "front", "help": "not_requested", "card": "occluded"}


@pytest.mark.parametrize("state, behavior", DETERMINISTIC, ids=[b for _, b in DETERMINISTIC])
def test_deterministic_rows_get_their_behavior_with_probability_at_least_0_9(table3_policy, state, behavior):
    assert table3_policy.distribution(state)[behavior] >= 0.9


def test_after_a_call_the_policy_mixes_calling_encouraging_and_joking(table3_policy):
    dist = table3_policy.distribution(AFTER_A_CALL)
    assert dist["call_number"] == pytest.approx(191 / 250, abs=0.04)
    assert dist["encourage"] == pytest.approx(49 / 250, abs=0.04)
    assert dist["tell_joke"] == pytest.approx(10 / 250, abs=0.02)
    assert sum(dist.values()) == pytest.approx(1.0)


def test_every_state_gets_a_distribution_over_all_behaviors(table3_policy, bingo):
    states = list(bingo.schema.all_states())
    for dist in table3_policy.distributions(states):
        assert list(dist) == list(bingo.schema.behaviors)
        assert sum(dist.values()) == pytest.approx(1.0)


def test_the_memo_answers_exactly_what_the_forest_answers(table3_policy, bingo):
    states = list(bingo.schema.all_states())
    for state, direct in zip(states, table3_policy.distributions(states)):
        assert table3_policy.distribution(state) == direct


def test_training_is_deterministic_for_a_seed_and_ignores_demonstration_order(bingo):
    demos = bingo.default_demonstrations()
    shuffled = Demonstrations.from_pairs(bingo.schema, list(reversed(demos.canonical())))
    a, b = train(demos, seed=3), train(shuffled, seed=3)
    states = list(bingo.schema.all_states())
    assert a.distributions(states) == b.distributions(states)


def test_support_counts_demonstrations_in_exactly_that_state(table3_policy):
    assert table3_policy.support(AFTER_A_CALL) == 191 + 49 + 10


def test_an_untrained_policy_says_so(bingo):
    with pytest.raises(PolicyError, match="not been trained"):
        ActivityPolicy(bingo.schema).distribution(AFTER_A_CALL)


def test_the_compiled_policy_matches_single_state_predict_proba_in_every_state(table3_policy, bingo):
    worst = 0.0
    for state in bingo.schema.all_states():
        raw = table3_policy.forest_.predict_proba(bingo.schema.encode([state]))[0]
        fast = table3_policy.distribution(state)
        for behavior, p in zip(table3_policy.forest_.classes_, raw):
            worst = max(worst, abs(fast[behavior] - p))
    assert worst <= 1e-12


def test_growing_the_forest_in_chunks_for_a_progress_display_changes_nothing(bingo, table3_policy):
    seen = []
    chunked = ActivityPolicy(bingo.schema, random_state=0).fit(
        bingo.default_demonstrations(), progress=lambda done, total: seen.append((done, total)))
    states = list(bingo.schema.all_states())
    assert chunked.distributions(states) == table3_policy.distributions(states)
    assert seen[-1] == (100, 100) and len(seen) > 5


@pytest.mark.parametrize("bad", [
    {**AFTER_A_CALL, "card": "soggy"},
    {"robot_behavior": "call_number", "robot_location": "front", "help": "not_requested"},
    {**AFTER_A_CALL, "mood": "happy"},
])
def test_the_compiled_table_still_refuses_a_bad_state(table3_policy, bad):
    from tangy_bt.errors import SchemaError

    with pytest.raises(SchemaError):
        table3_policy.distribution(bad)
