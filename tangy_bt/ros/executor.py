"""What every ROS executor shares: one action goal at a time, tracked by :class:`GoalTracker`,
and the executor side of the stop contract and of the failure channel (``failure()``: why the
last command did not complete, which ends the behavior as failed)."""

from __future__ import annotations

from typing import Any

from tangy_bt.errors import TangyError
from tangy_bt.ros import environment
from tangy_bt.ros.actions import GoalTracker
from tangy_bt.ros.environment import reached
from tangy_bt.ros.profile import Endpoint
from tangy_bt.runtime.stopping import Confirmation


class ActionExecutor:
    modality = ""
    #: Whether the action sends feedback as it goes (then silence longer than the profile's
    #: ``feedback_stall`` fails the goal).
    feedback = True

    def __init__(self, robot: Any, endpoint: Endpoint | None = None) -> None:
        self.robot = robot
        self.env = environment.of(robot)
        self.profile = self.env.profile
        endpoint = endpoint or getattr(self.profile, self.modality)
        if endpoint is None:
            raise TangyError(f"the robot profile has no [{self.modality}]: add it, or choose another "
                             f"{self.modality} driver with --driver {self.modality}=NAME")
        self.goals = GoalTracker(self.env.link, endpoint, timeout=self.profile.timeouts[self.modality],
                                 stall=self.profile.feedback_stall if self.feedback else None,
                                 on_feedback=self.heard)
        self.env.trackers.append(self.goals)

    def heard(self, feedback: dict[str, Any]) -> None:
        """Feedback on the running goal (on the transport's thread)."""

    def busy(self) -> bool:
        return self.goals.busy()

    def failure(self) -> str | None:
        return self.goals.failure()

    def cancel(self) -> None:
        self.goals.cancel()

    def stop(self) -> Confirmation:
        self.goals.cancel()
        return reached(self.env.link.connected)

    def pause(self) -> Confirmation:
        return self.stop()

    def resume(self) -> Confirmation:
        return reached(self.env.link.connected)

    def release(self) -> Confirmation:
        return Confirmation.yes()
