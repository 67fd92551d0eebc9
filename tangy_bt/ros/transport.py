"""Our side of the wire: what Tangy needs from a ROS middleware, whatever carries it.

The executors and sensors see only :class:`Transport`, so the rosbridge client
(:mod:`tangy_bt.ros.rosbridge`, through roslibpy) could be joined by a native rclpy or rospy
one. Callbacks arrive on the transport's own thread: drivers keep what they hear in a locked
cache and the tree reads it on its tick (py_trees_ros's rule for subscribers).
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol


class GoalStatus(enum.IntEnum):
    """``action_msgs/GoalStatus`` (ROS 2); ROS 1's actionlib statuses map onto it."""

    UNKNOWN = 0
    ACCEPTED = 1
    EXECUTING = 2
    CANCELING = 3
    SUCCEEDED = 4
    CANCELED = 5
    ABORTED = 6


@dataclass(frozen=True)
class ActionOutcome:
    """How a goal ended. ``rejected``: the bridge or the server refused it (no result at all)."""

    status: GoalStatus
    values: Any = None
    rejected: bool = False

    @property
    def succeeded(self) -> bool:
        return self.status == GoalStatus.SUCCEEDED and not self.rejected

    def reason(self) -> str:
        if self.rejected:
            return f"the robot rejected the goal: {self.values}" if self.values else "the robot rejected the goal"
        return f"the goal ended {self.status.name.lower()}"


Feedback = Callable[[dict[str, Any]], None]
Outcome = Callable[[ActionOutcome], None]


class LinkLost(Exception):
    """The connection to the robot is down: nothing can be sent or asked until it returns."""


class Transport(Protocol):
    """Topics, services and actions on one robot, and whether the link to it is up."""

    def connect(self, timeout: float) -> None:
        """Connect, or raise :class:`tangy_bt.errors.TangyError` naming the address."""
        ...

    @property
    def connected(self) -> bool: ...

    def wait_connected(self, timeout: float) -> bool:
        """Block until the link is up (True) or ``timeout`` s have passed (False)."""
        ...

    def on_link(self, callback: Callable[[bool], None]) -> None:
        """``callback(False)`` when the link drops, ``callback(True)`` when it is back."""
        ...

    def publish(self, topic: str, msg_type: str, msg: dict[str, Any]) -> None: ...

    def subscribe(self, topic: str, msg_type: str, callback: Callable[[dict[str, Any]], None]) -> None:
        """Subscribed again by the transport whenever the link returns."""
        ...

    def call_service(self, service: str, srv_type: str, args: dict[str, Any], timeout: float) -> dict[str, Any]:
        """The response's values; :class:`LinkLost`, or TangyError for a failed call."""
        ...

    def send_goal(self, action: str, action_type: str, goal: dict[str, Any], on_feedback: Feedback,
                  on_outcome: Outcome) -> str:
        """Send a ROS 2 action goal; returns its id for :meth:`cancel_goal`."""
        ...

    def cancel_goal(self, action: str, goal_id: str) -> None: ...

    def close(self) -> None: ...
