"""The supervisor: a countdown, then the draw goes by itself; a caregiver's answer comes first."""

from __future__ import annotations

import dataclasses

import pytest

from tangy_bt.learning.decision import Decision, DecisionSource
from tangy_bt.learning.verdicts import VerdictKind
from tangy_bt.review import Instead, Verdict
from tangy_bt.runtime.autonomy import Autonomy
from tangy_bt.runtime.clock import SimClock
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.runtime.supervision import Supervisor


def decision(behavior="call_number", source=DecisionSource.POLICY):
    return Decision(behavior, {"robot_behavior": "greet"}, {"call_number": 0.8, "encourage": 0.2}, source)


def test_without_an_answer_the_draw_goes_when_the_countdown_ends():
    clock = SimClock()
    supervisor = Supervisor(clock, lambda state, b: None, countdown=4.0)
    waiting = decision()
    assert supervisor.review(waiting) is Verdict.WAIT and supervisor.proposal.behavior == "call_number"
    clock.skip(3.9)
    assert supervisor.review(waiting) is Verdict.WAIT
    clock.skip(0.2)
    assert supervisor.review(waiting) is Verdict.GO and supervisor.proposal is None


def test_a_pick_is_saved_for_the_waiting_state_and_answers_the_tree():
    saved, heard = [], []
    supervisor = Supervisor(SimClock(), lambda state, b: saved.append((state, b)),
                            on_verdict=lambda reviewed: heard.append(reviewed.answer))
    waiting = decision()
    supervisor.review(waiting)
    assert supervisor.pick("tell_joke")
    assert supervisor.review(waiting) == Instead("tell_joke")
    assert saved == [({"robot_behavior": "greet"}, "tell_joke")] and heard == [Instead("tell_joke")]
    assert not supervisor.pick("encourage"), "nothing is waiting any more"


def test_a_skip_answers_once_and_a_new_draw_waits_again():
    supervisor = Supervisor(SimClock(), lambda state, b: None)
    first = decision()
    supervisor.review(first)
    supervisor.skip()
    assert supervisor.review(first) is Verdict.SKIP
    assert supervisor.review(decision("encourage")) is Verdict.WAIT


@pytest.mark.parametrize("activity", ["bingo", "trivia"])
def test_a_supervised_game_proposes_only_what_it_then_does(registry, activity):
    """Every draw proposed and let go is the behavior that starts next: nothing that cannot be
    done is shown (a policy that always wants to visit a player, though nobody asks), and no
    behavior starts without being proposed (the redraw after a change in the room)."""
    game = registry.activity(activity)
    log: list[tuple[str, str]] = []

    def review(decision):
        log.append(("proposed", decision.behavior))
        return Verdict.GO

    def visit_first(state):
        return {b: (100.0 if b == "navigate_to_player" else 1.0) for b in game.schema.behaviors}

    session = Session(game, None, registry, SessionSettings(seed=3, max_minutes=20), draw_from=visit_first,
                      review=review)
    session.events.sinks.append(lambda e: log.append(("started", e["name"])) if e["type"] == "behavior" else None)
    session.run()
    started = [name for kind, name in log if kind == "started"]
    assert len(started) > 10
    assert [x for x in log if x[0] == "proposed"] == [("proposed", name) for name in started]


def test_a_behavior_named_wait_is_picked_like_any_other_and_does_not_stall_the_draw():
    """A facility may call a behavior "wait": picking it answers the tree with that behavior,
    not with "keep waiting"."""
    supervisor = Supervisor(SimClock(), lambda state, b: None)
    waiting = decision()
    supervisor.review(waiting)
    supervisor.pick("wait")
    assert supervisor.review(waiting) == Instead("wait")


def test_dont_ask_never_waits_and_leaves_a_notice():
    supervisor = Supervisor(SimClock(), lambda state, b: None, autonomy=Autonomy.DONT_ASK)
    for behavior in ("call_number", "encourage", "call_number"):
        assert supervisor.review(decision(behavior)) is Verdict.GO
    assert supervisor.proposal is None and supervisor.notice.behavior == "call_number"
    assert supervisor.summary().startswith("asked 0 times")


def test_an_untaught_situation_asks_in_every_mode_and_unanswered_falls_back_after_its_timeout():
    for mode in Autonomy:
        clock, heard = SimClock(), []
        supervisor = Supervisor(clock, lambda state, b: None, autonomy=mode, untaught_seconds=20.0,
                                on_verdict=heard.append)
        untaught = decision("greet", source=DecisionSource.SAFE_FALLBACK)
        assert supervisor.review(untaught) is Verdict.WAIT
        assert supervisor.proposal.untaught and "nobody has taught" in supervisor.proposal.why
        assert not supervisor.skip(), "the safe behavior is all it knows there: nothing to draw instead"
        clock.skip(19.9)
        assert supervisor.review(untaught) is Verdict.WAIT
        clock.skip(0.2)
        assert supervisor.review(untaught) is Verdict.GO, mode
        assert [r.kind for r in heard] == [VerdictKind.UNANSWERED]


def test_an_answered_untaught_question_is_a_pick():
    saved = []
    supervisor = Supervisor(SimClock(), lambda state, b: saved.append(b), autonomy=Autonomy.DONT_ASK)
    untaught = decision("greet", source=DecisionSource.SAFE_FALLBACK)
    supervisor.review(untaught)
    assert supervisor.pick("call_number")
    assert supervisor.review(untaught) == Instead("call_number") and saved == ["call_number"]


def test_a_skip_is_refused_when_nothing_else_could_be_drawn():
    supervisor = Supervisor(SimClock(), lambda state, b: None)
    only = dataclasses.replace(decision(), distribution={"call_number": 1.0, "encourage": 0.0})
    supervisor.review(only)
    assert not supervisor.skip() and supervisor.review(only) is Verdict.WAIT
