"""Unsure means ask (paper Sect. 5.4.1, 6.1: caregivers left scenarios out).

In a world state the teachers demonstrated too rarely, a forest's vote is a guess shaped by
whichever features its trees happened to split on. The facilitating runtime does not act on
such a guess: it asks a connected caregiver, or else takes the activity's declared safe
behavior. Every such decision is marked in the event log by its ``source``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Protocol

from tangy_bt.learning.decision import DecisionSource
from tangy_bt.learning.policy import Policy, PolicyAnswer
from tangy_bt.world import Schema

#: A caregiver's answer for a state: a behavior name, or None to leave it to the safe behavior.
AskCaregiver = Callable[[Mapping[str, str]], str | None]

DEFAULT_MIN_SUPPORT = 1


class HasSafeBehavior(Protocol):
    """What the guard needs of an activity: its schema and its safe behavior. Learning sits
    below the activity API, so it names only this much of an :class:`~tangy_bt.activity.Activity`."""

    @property
    def schema(self) -> Schema: ...

    def safe_behavior(self, state: Mapping[str, str]) -> str: ...


class SupportGuard:
    """A policy that trusts the forest only where it has seen at least ``min_support`` pairs."""

    def __init__(self, policy: Policy, activity: HasSafeBehavior, *, min_support: int = DEFAULT_MIN_SUPPORT,
                 ask: AskCaregiver | None = None) -> None:
        if min_support < 0:
            raise ValueError("min_support cannot be negative")
        self.policy = policy
        self.activity = activity
        self.min_support = min_support
        self.ask = ask

    def __call__(self, state: Mapping[str, str]) -> PolicyAnswer:
        support = self.policy.support(state) if self.policy.covers(state) else 0
        if self.policy.covers(state) and support >= self.min_support:
            return PolicyAnswer(self.policy.distribution(state), DecisionSource.POLICY, support)
        if self.ask is not None:
            answer = self.ask(state)
            if answer is not None:
                return PolicyAnswer({self.activity.schema.check_behavior(answer): 1.0}, DecisionSource.CAREGIVER,
                                    support)
        return PolicyAnswer({self.activity.safe_behavior(state): 1.0}, DecisionSource.SAFE_FALLBACK, support)
