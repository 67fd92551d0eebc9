"""The supervisor: a countdown, then the draw goes by itself; a caregiver's answer comes first."""

from __future__ import annotations

from tangy_bt.runtime.clock import SimClock
from tangy_bt.runtime.supervision import Supervisor


def decision(behavior="call_number"):
    return {"behavior": behavior, "state": {"robot_behavior": "greet"}}


def test_without_an_answer_the_draw_goes_when_the_countdown_ends():
    clock = SimClock()
    supervisor = Supervisor(clock, lambda state, b: None, countdown=4.0)
    waiting = decision()
    assert supervisor.review(waiting) == "wait" and supervisor.proposal.behavior == "call_number"
    clock.skip(3.9)
    assert supervisor.review(waiting) == "wait"
    clock.skip(0.2)
    assert supervisor.review(waiting) == "go" and supervisor.proposal is None


def test_a_pick_is_saved_for_the_waiting_state_and_answers_the_tree():
    saved, heard = [], []
    supervisor = Supervisor(SimClock(), lambda state, b: saved.append((state, b)),
                            on_verdict=lambda verdict, d: heard.append(verdict))
    waiting = decision()
    supervisor.review(waiting)
    assert supervisor.pick("tell_joke")
    assert supervisor.review(waiting) == "tell_joke"
    assert saved == [({"robot_behavior": "greet"}, "tell_joke")] and heard == ["tell_joke"]
    assert not supervisor.pick("encourage"), "nothing is waiting any more"


def test_a_skip_answers_once_and_a_new_draw_waits_again():
    supervisor = Supervisor(SimClock(), lambda state, b: None)
    first = decision()
    supervisor.review(first)
    supervisor.skip()
    assert supervisor.review(first) == "skip"
    assert supervisor.review(decision("encourage")) == "wait"
