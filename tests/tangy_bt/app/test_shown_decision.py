"""What the Facilitate page says about a decision, from the one Decision the runtime took."""

from __future__ import annotations

from tangy_bt.app.shown_decision import ShownDecision
from tangy_bt.learning.decision import Decision, DecisionSource

STATE = {"robot_behavior": "none", "help": "requested"}


def test_every_source_of_a_decision_is_said_in_words_of_its_own():
    """A source added to the runtime without words for the page fails here, not in front of a caregiver."""
    said = [ShownDecision(Decision("greet", STATE, {"greet": 1.0}, source, support=2), "Greet").origin()
            for source in DecisionSource]
    assert len(set(said)) == len(DecisionSource)
    assert all(line.endswith("; taught 2 times in this situation") for line in said)


def test_a_teachers_command_claims_no_support():
    shown = ShownDecision(Decision("greet", STATE, None, DecisionSource.TEACHER), "Greet")
    assert shown.origin() == "From: the teacher's command"
