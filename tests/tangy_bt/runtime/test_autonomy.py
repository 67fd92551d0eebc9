"""Asking when unsure: the rule a caregiver reads, one clause at a time."""

from __future__ import annotations

from tangy_bt.learning.decision import Decision, DecisionSource
from tangy_bt.learning.verdicts import VerdictKind, VerdictRecord
from tangy_bt.runtime.autonomy import MIN_EVIDENCE, SETTLED, Autonomy, judge

STATE = {"robot_behavior": "call_number"}


class Known:
    """Evidence about one situation."""

    def __init__(self, seen=10, recent=(), confirmed=(), answered=None):
        self.seen, self._recent, self._confirmed = seen, list(recent), set(confirmed)
        self._answered = answered or {}

    def evidence(self, state):
        return self.seen

    def recent(self, state, count):
        return self._recent[-count:]

    def confirmed(self, state, behavior):
        return behavior in self._confirmed

    def answered(self, state, behavior):
        return self._answered.get(behavior, 0)


def draw(behavior="call_number", p=0.8):
    return Decision(behavior, STATE, {behavior: p}, DecisionSource.POLICY)


def verdict(kind):
    return VerdictRecord(STATE, "call_number", kind)


def test_enough_evidence_agreeing_verdicts_and_a_likely_draw_is_sure():
    judgement = judge(Autonomy.ASK_WHEN_UNSURE, draw(), Known(recent=[verdict(VerdictKind.LET_GO)]))
    assert not judgement.ask and judgement.why.startswith("sure: shown or answered here 10 times")


def test_each_clause_of_unsure_asks_and_says_which():
    cases = [
        (draw(), Known(seen=MIN_EVIDENCE - 1), "fewer than"),
        (draw(), Known(recent=[verdict(VerdictKind.LET_GO), verdict(VerdictKind.SKIP)]), "disagreed (skip)"),
        (draw("tell_joke", 0.05), Known(), "rare choice"),
    ]
    for decision, known, says in cases:
        judgement = judge(Autonomy.ASK_WHEN_UNSURE, decision, known)
        assert judgement.ask and says in judgement.why, judgement


def test_a_rare_choice_a_caregiver_once_let_go_there_is_no_longer_asked_about():
    assert not judge(Autonomy.ASK_WHEN_UNSURE, draw("tell_joke", 0.05), Known(confirmed={"tell_joke"})).ask


def test_the_other_modes_ignore_the_evidence():
    assert judge(Autonomy.ASK_ALL, draw(), Known()).ask
    assert not judge(Autonomy.DONT_ASK, draw("tell_joke", 0.01), Known(seen=0)).ask


def test_a_draw_the_caregivers_answered_often_enough_there_is_settled_though_they_skipped_it():
    """A probabilistic caregiver skips a less likely behavior now and then even where the robot
    already chooses as she does: once she has answered that draw there SETTLED times, neither
    her recent skip nor its rarity asks again (before, such a situation was asked for ever)."""
    skipped = [verdict(VerdictKind.LET_GO), verdict(VerdictKind.SKIP)]
    for decision in (draw("encourage", 0.2), draw("tell_joke", 0.05)):
        unsettled = judge(Autonomy.ASK_WHEN_UNSURE, decision, Known(recent=skipped,
                                                                    answered={decision.behavior: SETTLED - 1}))
        settled = judge(Autonomy.ASK_WHEN_UNSURE, decision, Known(recent=skipped,
                                                                  answered={decision.behavior: SETTLED}))
        assert unsettled.ask and not settled.ask, (unsettled, settled)
        assert settled.why == f"sure: caregivers answered this choice here {SETTLED} times already, and Tangy " \
                              "learned from each"


def test_too_little_evidence_is_asked_however_often_the_draw_was_answered():
    judgement = judge(Autonomy.ASK_WHEN_UNSURE, draw(), Known(seen=MIN_EVIDENCE - 1, answered={"call_number": 9}))
    assert judgement.ask and "fewer than" in judgement.why
