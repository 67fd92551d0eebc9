"""Unsure means ask: too little support → a caregiver's answer, or the safe behavior."""

from __future__ import annotations

import pytest

from tangy_bt.learning.support_guard import SupportGuard
from tangy_bt.runtime.session import Session, SessionSettings

UNTAUGHT = {"robot_behavior": "navigate_to_front", "robot_location": "front", "help": "requested", "card": "occluded"}
UNTAUGHT_AT_USER = {"robot_behavior": "ask_show_card", "robot_location": "at_user", "help": "requested", "card": "bingo"}
TAUGHT = {"robot_behavior": "call_number", "robot_location": "front", "help": "not_requested", "card": "occluded"}


def test_a_demonstrated_state_gets_the_forest(table3_policy, bingo):
    answer = SupportGuard(table3_policy, bingo)(TAUGHT)
    assert answer.source == "policy" and answer == table3_policy.distribution(TAUGHT)


@pytest.mark.parametrize("state, safe", [(UNTAUGHT, "call_number"), (UNTAUGHT_AT_USER, "navigate_to_front")])
def test_an_untaught_state_gets_the_safe_behavior(table3_policy, bingo, state, safe):
    answer = SupportGuard(table3_policy, bingo)(state)
    assert answer.source == "safe_behavior" and answer == {safe: 1.0}


def test_a_connected_caregiver_is_asked_first(table3_policy, bingo):
    asked = []
    guard = SupportGuard(table3_policy, bingo, ask=lambda state: asked.append(state) or "navigate_to_player")
    answer = guard(UNTAUGHT)
    assert asked == [UNTAUGHT] and answer.source == "caregiver" and answer == {"navigate_to_player": 1.0}
    assert guard(TAUGHT).source == "policy" and len(asked) == 1


def test_the_threshold_is_configurable(table3_policy, bingo):
    assert table3_policy.support(TAUGHT) == 250
    assert SupportGuard(table3_policy, bingo, min_support=251)(TAUGHT).source == "safe_behavior"
    assert SupportGuard(table3_policy, bingo, min_support=0)(UNTAUGHT).source == "policy"


def test_fallbacks_are_logged_as_such_in_a_game(registry, bingo, table3_policy):
    sources = set()
    for seed in range(20):
        session = Session(bingo, table3_policy, registry, SessionSettings(seed=seed))
        assert session.run()
        for event in session.events.of_type("behavior"):
            sources.add(event["source"])
            if event["source"] == "safe_behavior":
                assert table3_policy.support(event["state"]) == 0
    assert sources == {"policy", "safe_behavior"}
