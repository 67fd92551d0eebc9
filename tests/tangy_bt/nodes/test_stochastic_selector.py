"""Tick tiny trees through the StochasticSelector with stub policies."""

from __future__ import annotations

import collections
import operator

import numpy as np
import py_trees
import pytest
from py_trees.common import Access, ComparisonExpression, Status

from tangy_bt.errors import PolicyError
from tangy_bt.learning.decision import Decision, DecisionSource
from tangy_bt.learning.policy import PolicyAnswer
from tangy_bt.nodes import DECISION, STATE
from tangy_bt.nodes.stochastic_selector import StochasticSelector
from tangy_bt.review import Instead, Verdict


class Recorder(py_trees.behaviour.Behaviour):
    """RUNNING for ``ticks`` ticks, then ``final``; remembers how it was terminated."""

    def __init__(self, name: str, ticks: int = 0, final: Status = Status.SUCCESS) -> None:
        super().__init__(name)
        self.ticks, self.final = ticks, final
        self.started = 0
        self.terminations: list[Status] = []

    def initialise(self) -> None:
        self.started += 1
        self.remaining = self.ticks

    def update(self) -> Status:
        if self.remaining > 0:
            self.remaining -= 1
            return Status.RUNNING
        return self.final

    def terminate(self, new_status: Status) -> None:
        self.terminations.append(new_status)


def write_state(state: dict) -> None:
    client = py_trees.blackboard.Client(name="test")
    client.register_key(key=STATE, access=Access.WRITE)
    client.set(STATE, state)


def selector(children, policy, seed=0):
    write_state({"x": "a"})
    return StochasticSelector("Pick", policy=policy, rng=np.random.default_rng(seed), children=children)


def test_running_child_keeps_running_across_ticks_without_a_new_draw():
    draws = []

    def policy(state):
        draws.append(state)
        return {"slow": 1.0}

    slow = Recorder("slow", ticks=3)
    root = selector([slow], policy)
    statuses = []
    for _ in range(4):
        root.tick_once()
        statuses.append(root.status)
    assert statuses == [Status.RUNNING] * 3 + [Status.SUCCESS]
    assert slow.started == 1 and len(draws) == 1


def test_after_success_the_next_tick_draws_again():
    draws = []
    root = selector([Recorder("a")], lambda s: draws.append(1) or {"a": 1.0})
    root.tick_once()
    root.tick_once()
    assert len(draws) == 2


def test_a_higher_priority_branch_preempts_and_terminates_the_running_child():
    slow = Recorder("slow", ticks=100)
    stop_flag = py_trees.blackboard.Client(name="estop")
    stop_flag.register_key(key="/estop", access=Access.WRITE)
    stop_flag.set("/estop", False)
    guard = py_trees.behaviours.CheckBlackboardVariableValue(
        "E-stop?", ComparisonExpression("/estop", True, operator.eq))
    pick = selector([slow], lambda s: {"slow": 1.0})
    root = py_trees.composites.Selector("Act", memory=False, children=[
        py_trees.composites.Sequence("Stop", memory=False, children=[guard, py_trees.behaviours.Running("Hold")]),
        pick,
    ])
    root.tick_once()
    root.tick_once()
    assert slow.status == Status.RUNNING
    stop_flag.set("/estop", True)
    root.tick_once()
    assert slow.status == Status.INVALID
    assert slow.terminations[-1] == Status.INVALID
    assert pick.status == Status.INVALID


def test_the_same_seed_reproduces_the_choices_and_another_seed_does_not():
    def run(seed):
        names = ["a", "b", "c"]
        children = [Recorder(n) for n in names]
        root = selector(children, lambda s: {"a": 0.5, "b": 0.3, "c": 0.2}, seed=seed)
        chosen = []
        for _ in range(60):
            root.tick_once()
            chosen.append(root.current_child.name)
        return chosen

    assert run(7) == run(7)
    assert run(7) != run(8)


def test_choices_follow_the_distribution():
    children = [Recorder(n) for n in "abc"]
    root = selector(children, lambda s: {"a": 0.82, "b": 0.15, "c": 0.03}, seed=1)
    counts = collections.Counter()
    for _ in range(20000):
        root.tick_once()
        counts[root.current_child.name] += 1
    assert counts["a"] / 20000 == pytest.approx(0.82, abs=0.015)
    assert counts["b"] / 20000 == pytest.approx(0.15, abs=0.015)
    assert counts["c"] / 20000 == pytest.approx(0.03, abs=0.01)


def test_a_zero_probability_child_is_never_chosen():
    never = Recorder("never")
    root = selector([Recorder("a"), never, Recorder("b")], lambda s: {"a": 0.5, "never": 0.0, "b": 0.5})
    for _ in range(2000):
        root.tick_once()
    assert never.started == 0


def test_a_failing_child_is_excluded_and_another_drawn_in_the_same_tick():
    broken = Recorder("broken", final=Status.FAILURE)
    fine = Recorder("fine")
    root = selector([broken, fine], lambda s: {"broken": 0.99, "fine": 0.01})
    for _ in range(50):
        root.tick_once()
        assert root.status == Status.SUCCESS
    assert fine.started == 50
    client = py_trees.blackboard.Client(name="reader")
    client.register_key(key=DECISION, access=Access.READ)
    assert client.get(DECISION).behavior == "fine"


def test_the_draw_is_a_decision_with_the_answers_source_support_and_redraws():
    broken, fine = Recorder("broken", final=Status.FAILURE), Recorder("fine")
    answer = PolicyAnswer({"broken": 1.0, "fine": 1e-9}, DecisionSource.SAFE_FALLBACK, support=3)
    root = selector([broken, fine], lambda s: answer)
    root.tick_once()
    assert root.blackboard.get(DECISION) == Decision("fine", {"x": "a"}, {"broken": 1.0, "fine": 1e-9},
                                                     DecisionSource.SAFE_FALLBACK, support=3, redraws=("broken",))


def test_fails_when_every_child_with_probability_fails():
    root = selector([Recorder("x", final=Status.FAILURE), Recorder("y")], lambda s: {"x": 1.0, "y": 0.0})
    root.tick_once()
    assert root.status == Status.FAILURE


def test_a_policy_naming_a_behavior_the_selector_lacks_is_a_clear_error():
    root = selector([Recorder("a")], lambda s: {"a": 0.5, "dance": 0.5})
    with pytest.raises(PolicyError, match="'dance'.*children are: a"):
        root.tick_once()


@pytest.mark.parametrize("bad", [-0.1, float("nan"), float("inf")])
def test_a_policy_giving_an_impossible_probability_is_a_clear_error(bad):
    root = selector([Recorder("a")], lambda s: {"a": bad})
    with pytest.raises(PolicyError, match="probability"):
        root.tick_once()


def test_it_is_a_real_py_trees_composite():
    assert issubclass(StochasticSelector, py_trees.composites.Composite)


def supervised(children, policy, answers):
    """A selector whose review answers from ``answers`` in turn, recording what it was asked."""
    asked = []

    def review(decision):
        asked.append(decision.behavior)
        return answers.pop(0)

    write_state({"x": "a"})
    root = StochasticSelector("Pick", policy=policy, rng=np.random.default_rng(0), children=children, review=review)
    return root, asked


def test_a_reviewed_draw_waits_without_starting_until_it_is_let_go():
    greet = Recorder("greet")
    root, asked = supervised([greet], lambda s: {"greet": 1.0}, [Verdict.WAIT, Verdict.WAIT, Verdict.GO])
    root.tick_once()
    root.tick_once()
    assert root.status == Status.RUNNING and greet.started == 0 and root.tip() is root
    root.tick_once()
    assert greet.started == 1 and root.status == Status.SUCCESS and asked == ["greet"] * 3


def test_a_skipped_draw_is_drawn_again_without_it_and_a_pick_replaces_it():
    joke, call = Recorder("joke"), Recorder("call")
    root, asked = supervised([joke, call], lambda s: {"joke": 0.5, "call": 0.5}, [Verdict.SKIP, Verdict.GO])
    root.tick_once()
    assert len(asked) == 2 and asked[0] != asked[1] and (joke.started, call.started).count(1) == 1
    joke, call = Recorder("joke"), Recorder("call")
    root, _ = supervised([joke, call], lambda s: {"call": 1.0}, [Instead("joke")])
    root.tick_once()
    decision = root.blackboard.get(DECISION)
    assert (joke.started, call.started) == (1, 0)
    assert (decision.behavior, decision.source, decision.drawn) == ("joke", DecisionSource.CAREGIVER, "call")


class Impossible(Recorder):
    """A behavior that says it cannot start now (as ExecuteBehavior does when its bind fails)."""

    def why_not(self) -> str:
        return "nobody asked for help"


class Watching(Recorder):
    """RUNNING until the room changes (an interruptible wait)."""

    changed = False

    def room_changed(self) -> bool:
        return self.changed


def test_a_draw_that_cannot_start_is_never_proposed_to_the_caregiver():
    help_, call = Impossible("help"), Recorder("call")
    root, asked = supervised([help_, call], lambda s: {"help": 1.0, "call": 1e-9}, [Verdict.GO])
    root.tick_once()
    assert asked == ["call"] and (help_.started, call.started) == (0, 1)


def test_the_fresh_draw_after_a_change_in_the_room_is_reviewed_too():
    wait = Watching("wait", ticks=100)
    root, asked = supervised([wait], lambda s: {"wait": 1.0}, [Verdict.GO, Verdict.WAIT])
    root.tick_once()
    assert wait.started == 1 and asked == ["wait"]
    wait.changed = True
    root.tick_once()
    assert asked == ["wait", "wait"] and wait.started == 1, "the redraw waits for the caregiver"


def test_a_caregiver_picking_a_behavior_named_wait_starts_it_instead_of_stalling():
    wait, call = Recorder("wait"), Recorder("call")
    root, asked = supervised([wait, call], lambda s: {"call": 1.0}, [Instead("wait")])
    root.tick_once()
    assert (wait.started, call.started) == (1, 0) and root.status == Status.SUCCESS and asked == ["call"]
