"""Unsure means ask (paper Sect. 5.4.1, 6.1: caregivers left scenarios out).

In a world state the teachers demonstrated too rarely, a forest's vote is a guess shaped by
whichever features its trees happened to split on. The facilitating runtime does not act on
such a guess: it asks a connected caregiver, or else takes the activity's declared safe
behavior. Every such decision is marked in the event log by its ``source``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from tangy_bt.activity import Activity
from tangy_bt.learning.policy import ActivityPolicy, PolicyAnswer

#: A caregiver's answer for a state: a behavior name, or None to leave it to the safe behavior.
AskCaregiver = Callable[[Mapping[str, str]], str | None]

DEFAULT_MIN_SUPPORT = 1


class SupportGuard:
    """A policy that trusts the forest only where it has seen at least ``min_support`` pairs."""

    def __init__(self, policy: ActivityPolicy, activity: Activity, *, min_support: int = DEFAULT_MIN_SUPPORT,
                 ask: AskCaregiver | None = None) -> None:
        if min_support < 0:
            raise ValueError("min_support cannot be negative")
        self.policy = policy
        self.activity = activity
        self.min_support = min_support
        self.ask = ask

    def __call__(self, state: Mapping[str, str]) -> PolicyAnswer:
        if self.policy.covers(state) and self.policy.support(state) >= self.min_support:
            return PolicyAnswer(self.policy.distribution(state), "policy")
        if self.ask is not None:
            answer = self.ask(state)
            if answer is not None:
                return PolicyAnswer({self.activity.schema.check_behavior(answer): 1.0}, "caregiver")
        return PolicyAnswer({self.activity.safe_behavior(state): 1.0}, "safe_behavior")
