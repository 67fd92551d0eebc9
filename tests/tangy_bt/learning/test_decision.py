"""A decision keeps one shape from the selector to a session file and back."""

from __future__ import annotations

import dataclasses
import json

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.learning.decision import Decision, DecisionSource

STATE = {"robot_behavior": "none", "help": "requested"}


@pytest.mark.parametrize("source", list(DecisionSource))
def test_every_source_survives_the_event_and_json_round_trip(source):
    decision = Decision("greet", STATE, {"greet": 0.75, "joke": 0.25}, source, support=4, redraws=("joke",))
    event = json.loads(json.dumps({"t": 1.5, "type": "behavior", **decision.to_event()}))
    assert Decision.from_event(event) == decision
    assert event["source"] == source.value


def test_a_teachers_command_has_no_distribution_and_no_support():
    decision = Decision("greet", STATE, None, DecisionSource.TEACHER)
    assert decision.to_event() == {"name": "greet", "state": STATE, "probabilities": None, "redrawn_after": [],
                                   "source": "teacher"}
    assert Decision.from_event(decision.to_event()) == decision


def test_an_event_from_before_the_type_reads_with_the_same_field_names():
    """A session file written before ``support`` was logged (a recorded event, as it was)."""
    old = {"t": 3.0, "type": "behavior", "name": "call", "state": STATE, "probabilities": {"call": 1.0},
           "redrawn_after": ["joke"], "source": "safe_behavior", "speech": "B 7", "to": None}
    assert Decision.from_event(old) == Decision("call", STATE, {"call": 1.0}, DecisionSource.SAFE_FALLBACK,
                                                redraws=("joke",))


def test_a_decision_cannot_be_changed_after_it_is_taken():
    state = dict(STATE)
    decision = Decision("greet", state, {"greet": 1.0}, DecisionSource.POLICY)
    state["help"] = "not_requested"  # the caller's dict is not the decision's
    assert decision.state == STATE
    with pytest.raises(dataclasses.FrozenInstanceError):
        decision.behavior = "joke"  # type: ignore[misc]
    with pytest.raises(TypeError):
        decision.state["help"] = "not_requested"  # type: ignore[index]
    with pytest.raises(TypeError):
        decision.distribution["joke"] = 1.0  # type: ignore[index]


def test_a_caregivers_pick_keeps_what_was_drawn():
    drawn = Decision("call", STATE, {"call": 1.0}, DecisionSource.POLICY, support=2)
    picked = drawn.picked_by_caregiver("joke")
    assert (picked.behavior, picked.source, picked.drawn, picked.support) == ("joke", DecisionSource.CAREGIVER,
                                                                            "call", 2)


def test_an_unknown_source_or_a_broken_event_is_one_line():
    with pytest.raises(TangyError, match="t=2.0 is not a decision"):
        Decision.from_event({"t": 2.0, "name": "greet", "state": STATE, "source": "oracle"})
    with pytest.raises(TangyError, match="not a decision"):
        Decision.from_event({"t": 2.0, "name": "greet"})
