"""Stopping is part of the robot's contract: every stop, release, pause and resume says whether it
was confirmed, and nothing says "stopped" that did not confirm it."""

from __future__ import annotations

import types

import py_trees
import pytest

from tangy_bt.behavior import Command
from tangy_bt.hookspecs import hookimpl
from tangy_bt.registry import load_plugins
from tangy_bt.runtime import session as session_module
from tangy_bt.runtime.clock import SimClock
from tangy_bt.runtime.robot import Robot
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.runtime.stopping import OPERATIONS, Confirmation
from tangy_bt.sim.simulated_room import simulated_room


def tick_until(session: Session, condition, ticks: int = 2000) -> None:
    for _ in range(ticks):
        session.tree.tick()
        if condition():
            return
        session._after_tick(session.tree)
    raise AssertionError("condition never met")


class OldRoom:
    """A third party's environment written before stopping was in the contract: the simulated
    room, less the four operations."""

    def __init__(self, room) -> None:
        object.__setattr__(self, "_room", room)

    def __getattr__(self, name: str):
        if name in OPERATIONS:
            raise AttributeError(name)
        return getattr(self._room, name)

    def __setattr__(self, name: str, value) -> None:
        setattr(self._room, name, value)


@pytest.fixture(scope="module")
def old_room_registry():
    def tangy_register_environments(register):
        register(name="old", factory=lambda request: OldRoom(simulated_room(request)))

    plugin = types.SimpleNamespace(__name__="old_room", tangy_register_environments=hookimpl(tangy_register_environments))
    return load_plugins(extra=[("old_room", plugin)])


def test_the_simulated_room_confirms_a_stop_at_once_and_the_tree_then_preempts_the_behavior(registry, bingo,
                                                                                             table3_policy):
    session = Session(bingo, table3_policy, registry, SessionSettings(seed=2))
    tick_until(session, lambda: session.robot.behavior == "call_number" and any(
        e.busy() for e in session.robot.executors.values()))
    running = session.root.tip()
    stopped = session.emergency_stop()
    assert stopped == Confirmation(True)
    assert not any(e.busy() for e in session.robot.executors.values()), "the drivers stop before the next tick"
    session.tree.tick()
    assert running.status == py_trees.common.Status.INVALID
    assert session.events.of_type("console")[-1] | {"t": 0} == {"t": 0, "type": "console", "action": "emergency_stop",
                                                              "confirmed": True}
    assert session.release_stop().confirmed
    assert session.run()


def test_a_room_without_the_operations_is_never_said_to_have_stopped_and_the_tree_still_holds(
        old_room_registry, bingo, table3_policy):
    session = Session(bingo, table3_policy, old_room_registry, SessionSettings(seed=2, environment="old"))
    tick_until(session, lambda: session.robot.behavior == "call_number")
    stopped = session.emergency_stop()
    assert not stopped.confirmed
    assert stopped.unconfirmed == ("the environment OldRoom has no stop(): nothing confirms it",)
    assert "not confirmed" in stopped.words()
    assert session.events.of_type("console")[-1]["confirmed"] is False
    behaviors = len(session.events.of_type("behavior"))
    for _ in range(30):
        session.tree.tick()
        session._after_tick(session.tree)
    assert len(session.events.of_type("behavior")) == behaviors, "the session's own switch holds the tree"
    assert session.root.tip().name == "Hold still"
    assert not session.pause().confirmed


class CancelOnly:
    """A third party's executor with only start, busy and cancel."""

    def __init__(self, stays_busy: int = 0) -> None:
        self.running = False
        self.stays_busy = stays_busy  # how many cancels it ignores (a slow brake)

    def start(self, command: Command) -> None:
        self.running = True

    def busy(self) -> bool:
        return self.running

    def cancel(self) -> None:
        if self.stays_busy:
            self.stays_busy -= 1
            return
        self.running = False


class Broken(CancelOnly):
    def stop(self):
        raise OSError("the arm does not answer")


def robot_with(**executors) -> Robot:
    clock = SimClock()
    robot = Robot(clock=clock, env=types.SimpleNamespace(stop=Confirmation.yes))
    robot.executors.update(executors)
    for executor in executors.values():
        executor.start(Command(behavior="wave"))
    return robot


def test_an_executor_with_only_start_busy_and_cancel_is_stopped_by_cancel_and_confirmed_when_idle():
    assert robot_with(arm=CancelOnly()).operate("stop") == Confirmation(True)
    assert robot_with(arm=CancelOnly()).operate("release") == Confirmation(False, (
        "the environment SimpleNamespace has no release(): nothing confirms it",))
    slow = robot_with(arm=CancelOnly(stays_busy=1), voice=CancelOnly())
    assert slow.operate("stop") == Confirmation(False, ("arm: still busy after cancel()",))
    assert not slow.executors["voice"].busy(), "the others are stopped all the same"


def test_a_driver_that_fails_to_stop_is_named_and_the_others_still_stop():
    robot = robot_with(arm=Broken(), voice=CancelOnly())
    result = robot.operate("stop")
    assert result == Confirmation(False, ("arm: stop() failed (OSError: the arm does not answer)",))
    assert not robot.executors["voice"].busy()


def test_what_did_not_confirm_is_tried_again_after_a_tick_until_it_does(registry, bingo, table3_policy, monkeypatch):
    monkeypatch.setattr(session_module, "RETRY_SECONDS", 0.0)
    session = Session(bingo, table3_policy, registry, SessionSettings(seed=2))
    session.robot.executors["arm"] = slow = CancelOnly(stays_busy=1)
    slow.start(Command(behavior="wave"))
    assert session.emergency_stop() == Confirmation(False, ("arm: still busy after cancel()",))
    session._after_tick(session.tree)
    assert session.result("estop") == Confirmation(True)
