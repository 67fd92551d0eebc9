"""A leaf that carries out one robot behavior and stays RUNNING until the robot is done.

Lifecycle (py_trees): ``initialise`` binds the behavior to the world (``Game.bind``) and starts
it on every executor (``Game.started``); ``update`` is RUNNING while any executor is busy, then
SUCCESS (``Game.completed``), or FAILURE when an executor says it could not carry the command out
(``Robot.failure``: the robot rejected or aborted it, or it timed out) — the other executors are
stopped, the game hears it was interrupted, and the selector above draws again;
``terminate(INVALID)`` — a preemption by the emergency stop, a pause, or for an interruptible
behavior a change the game watches — cancels the executors (``Game.interrupted``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

import py_trees
from py_trees.common import Access, Status

from tangy_bt.activity import NotApplicable
from tangy_bt.behavior import Command
from tangy_bt.learning.decision import Decision, DecisionSource
from tangy_bt.nodes import CONSOLE, DECISION, STATE, WATCH, WORLD
from tangy_bt.nodes.setup_args import require
from tangy_bt.world import WorldState


class ExecuteBehavior(py_trees.behaviour.Behaviour):
    """Binds the behavior to the world on start, runs it on every executor, cancels on INVALID.

    A behavior whose preconditions do not hold fails at once without moving the robot, and
    ``not_applicable`` says why; a selector above it then tries another behavior.
    """

    def __init__(self, behavior: str) -> None:
        super().__init__(name=behavior)
        self.blackboard = self.attach_blackboard_client(f"Execute {behavior}")
        for key in (WORLD, STATE, DECISION, WATCH, CONSOLE):
            self.blackboard.register_key(key=key, access=Access.READ)
        self.robot: Any = None
        self.game: Any = None
        #: Binds this behavior when the facility created it (the game knows nothing of it).
        self.created: Callable[[WorldState], Command] | None = None
        self.events: Any = None
        self.command: Command | None = None
        self.not_applicable: str | None = None
        self._watched: Any = None

    def setup(self, **kwargs: Any) -> None:
        """``created``: how the runtime binds each of the facility's created behaviors (name →
        ``bind(world)``); the game binds, and hears about, only its own."""
        self.robot = require(kwargs, "robot", self.name)
        self.game = require(kwargs, "game", self.name)
        self.events = require(kwargs, "events", self.name)
        self.created = kwargs.get("created", {}).get(self.name)

    def _decision(self) -> Decision:
        decision = self.blackboard.get(DECISION) if self.blackboard.exists(DECISION) else None
        if decision is None or decision.behavior != self.name:  # ticked by a tree with no selector of ours
            decision = Decision(self.name, self.blackboard.get(STATE), None, DecisionSource.TEACHER)
        return decision

    def _bind(self, decision: Decision) -> Command:
        world = self.blackboard.get(WORLD)
        if decision.to:  # a teacher's "go to this player"
            world = dataclasses.replace(world, chosen=decision.to)
        return self.created(world) if self.created else self.game.bind(self.name, world)

    def why_not(self) -> str | None:
        """Why this behavior cannot start in the room as it is now (None: it can), asked before it
        is proposed to a supervising caregiver, so she is never shown what the robot cannot do.
        A bind changes nothing in the game (``Game.bind``), so asking is free of side effects."""
        try:
            self._bind(self._decision())
        except NotApplicable as reason:
            return str(reason)
        return None

    def initialise(self) -> None:
        self.not_applicable = None
        decision = self._decision()
        try:
            command = self._bind(decision)
        except NotApplicable as reason:
            self.not_applicable = str(reason)
            self.feedback_message = f"not applicable: {reason}"
            return
        self.events.emit(
            self.robot.clock.now(), "behavior", **decision.to_event(),
            speech=command.speech, to=command.player_name, gesture=command.gesture.name if command.gesture else None,
            tablet=command.tablet, destination=_destination(command),
            **({"wait": command.wait} if command.wait else {}),
        )
        self.command = command
        self._watched = self.blackboard.get(WATCH)
        self.robot.start(command)
        self._tell_game(self.game.started, command)

    def room_changed(self) -> bool:
        """Running an interruptible behavior while something the game watches has changed."""
        return (self.command is not None and self.command.interruptible
                and self.blackboard.get(WATCH) != self._watched)

    def update(self) -> Status:
        if self.command is None:
            return Status.FAILURE
        busy = self.robot.busy()  # busy() is where an executor notices a goal timed out
        failure = self.robot.failure()
        if failure is not None:
            command, self.command = self.command, None
            self.robot.cancel(command)
            self._tell_game(self.game.interrupted, command)
            self.feedback_message = f"failed: {failure}"
            self.events.emit(self.robot.clock.now(), "behavior_failed", name=self.name, reason=failure)
            return Status.FAILURE
        if busy:
            return Status.RUNNING
        command, self.command = self.command, None
        self._tell_game(self.game.completed, command)
        self.robot.completed(command)
        return Status.SUCCESS

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.command is not None:
            reason = self._why_stopped()
            command, self.command = self.command, None
            self.robot.cancel(command)
            self._tell_game(self.game.interrupted, command)
            self.events.emit(self.robot.clock.now(), "interrupted", name=self.name, reason=reason)

    def _why_stopped(self) -> str:
        """Why the tree took this behavior away: the console's switches (the emergency stop, a
        pause — a robot's own e-stop and a dropped link are these too), else the room or the chooser."""
        console = self.blackboard.get(CONSOLE) if self.blackboard.exists(CONSOLE) else None
        if console is not None and console.estop:
            return "emergency stop"
        if console is not None and console.paused:
            return "paused"
        return "the room changed" if self.room_changed() else "preempted"

    def _tell_game(self, hook: Callable[[Command], None], command: Command) -> None:
        """The game hears of its own behaviors only: a created one was never the game's."""
        if self.created is None:
            hook(command)


def _destination(command: Command) -> str | None:
    if command.destination is None:
        return None
    return command.player_name or ("the front of the room" if command.destination == "front" else command.destination)
