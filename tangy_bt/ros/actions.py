"""Action goals the way py_trees_ros's action clients handle them: the goal is sent when the
behavior starts, the goal's status says busy or done, and a goal still running when the behavior
is interrupted is cancelled. Rejected, aborted, a result that never comes (the modality's
timeout) and feedback that stops coming (the stall limit) end the goal with a reason, which the
executor hands to the tree as a failure.

ROS 2 goals go through the bridge's action operations; ROS 1 goals through actionlib's
goal / cancel / status / feedback / result topics, which any rosbridge carries.
"""

from __future__ import annotations

import itertools
import threading
from collections.abc import Callable
from typing import Any

from tangy_bt.ros.link import Link
from tangy_bt.ros.profile import Endpoint
from tangy_bt.ros.transport import ActionOutcome, GoalStatus, LinkLost

#: actionlib_msgs/GoalStatus (ROS 1) onto action_msgs/GoalStatus (ROS 2); REJECTED is its own case.
ROS1_STATUS = {0: GoalStatus.ACCEPTED, 1: GoalStatus.EXECUTING, 2: GoalStatus.CANCELED, 3: GoalStatus.SUCCEEDED,
               4: GoalStatus.ABORTED, 6: GoalStatus.CANCELING, 7: GoalStatus.CANCELING, 8: GoalStatus.CANCELED,
               9: GoalStatus.ABORTED}
ROS1_REJECTED = 5
_ids = itertools.count(1)


class GoalTracker:
    """One action endpoint; at most one goal at a time (a new goal replaces the old one)."""

    def __init__(self, link: Link, endpoint: Endpoint, *, timeout: float, stall: float | None,
                 on_feedback: Callable[[dict[str, Any]], None] | None = None) -> None:
        """``timeout``: seconds a goal may take beyond what it should; ``stall``: seconds without
        feedback (None for actions that send none)."""
        self.link = link
        self.endpoint = endpoint
        self.timeout = timeout
        self.stall = stall
        self.on_feedback = on_feedback
        self.channel = Ros1Goals(link, endpoint) if link.ros == 1 else Ros2Goals(link, endpoint)
        self._lock = threading.Lock()
        self._goal: str | None = None
        self._outcome: ActionOutcome | None = None
        self._failure: str | None = None
        self._sent_at = 0.0
        self._heard_at = 0.0
        self._limit = timeout
        self._deadline: Any = None
        self._stall_entry: Any = None
        #: Goals whose cancel could not be sent (the link was down): cancelled when it returns.
        self._orphans: list[str] = []
        self._abandoned: set[str] = set()

    def send(self, goal: dict[str, Any], expected: float = 0.0) -> None:
        """Send ``goal``, which should take ``expected`` s; it fails ``timeout`` s after that."""
        self.cancel()
        clock = self.link.clock
        with self._lock:
            self._outcome, self._failure = None, None
            self._sent_at = self._heard_at = clock.now()
            self._limit = expected + self.timeout
            goal_id = self._goal = f"tangy:{self.endpoint.name}:{next(_ids)}"
        # the simulated clock must stop at the moment the goal would time out
        self._deadline = clock.call_at(self._sent_at + self._limit, lambda: None)
        try:
            self.channel.send(goal_id, goal, lambda f: self._feedback(goal_id, f), lambda o: self._ended(goal_id, o))
        except LinkLost:
            return  # the goal stays pending: the pause that a dropped link brings preempts it
        self.link.settle()

    def _feedback(self, goal_id: str, values: dict[str, Any]) -> None:
        with self._lock:
            if goal_id != self._goal:
                return
            self._heard_at = self.link.clock.now()
        if self.on_feedback is not None:
            self.on_feedback(values)

    def _ended(self, goal_id: str, outcome: ActionOutcome) -> None:
        with self._lock:
            if goal_id in self._abandoned:  # we stopped it: the tree's preemption ends the behavior
                return
            if goal_id == self._goal:
                self.link.clock.cancel(self._deadline)
                self.link.clock.cancel(self._stall_entry)
                self._goal, self._outcome = None, outcome
                if not outcome.succeeded:
                    self._failure = f"{self.endpoint.name}: {outcome.reason()}"

    def refuse(self, reason: str) -> None:
        """Send nothing: the command ends as failed with ``reason`` (e.g. the arm's start is unknown)."""
        self.cancel()
        self._fail(reason)

    def _fail(self, reason: str) -> None:
        with self._lock:
            self._goal, self._failure = None, f"{self.endpoint.name}: {reason}"

    def busy(self) -> bool:
        self.link.look()
        with self._lock:
            if self._goal is None:
                return False
            now = self.link.clock.now()
            if now - self._sent_at >= self._limit:
                reason = f"no result within {self._limit:.1f} s"
            elif self.link.connected and self.stall is not None and now - self._heard_at >= self.stall:
                reason = f"no feedback for {self.stall:g} s"
            else:  # a dropped link is no failure of the goal: the game pauses, and its return stops the robot
                self._wake_at_stall()
                return True
        self.cancel()
        self._fail(reason)
        return False

    def _wake_at_stall(self) -> None:
        """Keep a clock entry at the moment feedback would count as stalled (on the tree's thread:
        the simulated clock must stop there, not jump past it to the next thing due)."""
        if self.stall is None:
            return
        due = self._heard_at + self.stall
        if self._stall_entry is None or self._stall_entry.t != due:
            self.link.clock.cancel(self._stall_entry)
            self._stall_entry = self.link.clock.call_at(due, lambda: None)

    def failure(self) -> str | None:
        with self._lock:
            return self._failure

    @property
    def outcome(self) -> ActionOutcome | None:
        return self._outcome

    def cancel(self) -> bool:
        """Cancel the goal that is running, if any; True when a cancel went on the wire."""
        self.link.clock.cancel(self._deadline)
        self.link.clock.cancel(self._stall_entry)
        self._stall_entry = None
        with self._lock:
            goal_id, self._goal, self._failure = self._goal, None, None
        if goal_id is None:
            return False
        try:
            self.channel.cancel(goal_id)
        except LinkLost:
            self._orphans.append(goal_id)
            return False
        self.link.settle()
        return True

    def abandon(self) -> None:
        """Cancel on the wire every goal that may still run on the robot (the link is back, or the
        robot's e-stop is pressed). Called on the transport's thread, so it sends and never
        waits. The behavior itself stays running until the tree preempts it (the pause, the
        e-stop) or its timeout fails it: a stop is no failure of the behavior."""
        with self._lock:
            goals, self._orphans = [*self._orphans, *([self._goal] if self._goal else [])], []
            self._abandoned.update(goals)
        for goal_id in goals:
            try:
                self.channel.cancel(goal_id)
            except LinkLost:
                self._orphans.append(goal_id)


class Ros2Goals:
    def __init__(self, link: Link, endpoint: Endpoint) -> None:
        self.link, self.endpoint = link, endpoint
        self._wire_ids: dict[str, str] = {}

    def send(self, goal_id: str, goal: dict[str, Any], feedback: Callable[[dict[str, Any]], None],
             ended: Callable[[ActionOutcome], None]) -> None:
        self._wire_ids[goal_id] = self.link.transport.send_goal(self.endpoint.name, self.endpoint.type, goal,
                                                                feedback, ended)

    def cancel(self, goal_id: str) -> None:
        wire = self._wire_ids.pop(goal_id, None)
        if wire is not None:
            if not self.link.connected:
                raise LinkLost("the link to the robot is down")
            self.link.transport.cancel_goal(self.endpoint.name, wire)


class Ros1Goals:
    """actionlib over topics: ``NS/goal``, ``NS/cancel``, ``NS/feedback``, ``NS/result``."""

    def __init__(self, link: Link, endpoint: Endpoint) -> None:
        self.link, self.endpoint = link, endpoint
        self.base = endpoint.type.removesuffix("Action")
        self._callbacks: dict[str, tuple[Callable[[dict[str, Any]], None], Callable[[ActionOutcome], None]]] = {}
        ns = endpoint.name
        link.transport.subscribe(f"{ns}/feedback", f"{self.base}ActionFeedback", self._heard_feedback)
        link.transport.subscribe(f"{ns}/result", f"{self.base}ActionResult", self._heard_result)

    def send(self, goal_id: str, goal: dict[str, Any], feedback: Callable[[dict[str, Any]], None],
             ended: Callable[[ActionOutcome], None]) -> None:
        self._callbacks[goal_id] = (feedback, ended)
        self.link.transport.publish(f"{self.endpoint.name}/goal", f"{self.base}ActionGoal",
                                    {"goal_id": {"stamp": {"secs": 0, "nsecs": 0}, "id": goal_id}, "goal": goal})

    def cancel(self, goal_id: str) -> None:
        self.link.transport.publish(f"{self.endpoint.name}/cancel", "actionlib_msgs/GoalID",
                                    {"stamp": {"secs": 0, "nsecs": 0}, "id": goal_id})

    def _heard_feedback(self, msg: dict[str, Any]) -> None:
        found = self._callbacks.get(msg.get("status", {}).get("goal_id", {}).get("id", ""))
        if found is not None:
            found[0](msg.get("feedback", {}))

    def _heard_result(self, msg: dict[str, Any]) -> None:
        status = msg.get("status", {})
        found = self._callbacks.pop(status.get("goal_id", {}).get("id", ""), None)
        if found is None:
            return
        code = status.get("status", 0)
        if code == ROS1_REJECTED:
            found[1](ActionOutcome(GoalStatus.UNKNOWN, status.get("text", ""), rejected=True))
        else:
            found[1](ActionOutcome(ROS1_STATUS.get(code, GoalStatus.UNKNOWN), msg.get("result", {})))


class GoalGroup:
    """Several action endpoints that carry parts of one command (each arm's controller its
    part of one timed trajectory): busy while any part runs, failed when one fails, and then,
    like on a cancel, every other part is cancelled too, so the arms never run apart."""

    def __init__(self, trackers: dict[str, GoalTracker]) -> None:
        self.trackers = trackers

    def send(self, goals: dict[str, dict[str, Any]], expected: float = 0.0) -> None:
        for key, goal in goals.items():
            self.trackers[key].send(goal, expected)

    def busy(self) -> bool:
        running = [tracker.busy() for tracker in self.trackers.values()]  # each looks at its own timeout
        if self.failure() is not None:
            for tracker in self.trackers.values():
                if tracker.failure() is None:  # (a cancel clears a failure: keep the one that says why)
                    tracker.cancel()
            return False
        return any(running)

    def failure(self) -> str | None:
        return next((f for f in (t.failure() for t in self.trackers.values()) if f is not None), None)

    def cancel(self) -> bool:
        return any([tracker.cancel() for tracker in self.trackers.values()])

    def refuse(self, reason: str) -> None:
        self.cancel()
        next(iter(self.trackers.values())).refuse(reason)
