"""One decision of the robot, in one shape from the selector to the page.

The selector that chose a behavior writes a :class:`Decision` to the blackboard; the leaf that
carries it out logs it as the ``behavior`` event (:meth:`Decision.to_event`); the app, the
study measures and the session exports read it back with :meth:`Decision.from_event`. The
event's field names (``name``, ``probabilities``, ``redrawn_after``, ``source``) are those of
every session file written before this type existed, so old records read as they always did.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from enum import StrEnum
from types import MappingProxyType
from typing import Any

from tangy_bt.errors import TangyError


class DecisionSource(StrEnum):
    """Who or what chose the behavior. The values are the event log's (and the study's) words."""

    #: Sampled from the learned policy, in a state it was taught often enough.
    POLICY = "policy"
    #: The activity's declared safe behavior: the state was taught too rarely to trust the policy.
    SAFE_FALLBACK = "safe_behavior"
    #: A teacher's command (teaching) or a scripted teacher's draw.
    TEACHER = "teacher"
    #: A caregiver's pick: asked in a rarely taught state, or instead of a supervised draw.
    CAREGIVER = "caregiver"
    #: An exploring draw (coverage runs, placeholder checks): every behavior has some chance.
    EXPLORE = "explore"


def _frozen(mapping: Mapping[str, Any]) -> Mapping[str, Any]:
    return MappingProxyType(dict(mapping))


@dataclass(frozen=True)
class Decision:
    """What was chosen, in which state, from which distribution, by whom, and on how much.

    ``distribution`` is None for a teacher's command (nothing was sampled); ``support`` is None
    when no trained policy was asked (how many demonstrations of ``state`` it had). ``redraws``
    are the behaviors left out before this draw: they failed or a caregiver skipped them.
    ``to`` is the player a teacher sent the behavior to (None: the game decides whom).
    ``drawn`` is what the selector had drawn when a caregiver picked another behavior instead.
    """

    behavior: str
    state: Mapping[str, str]
    distribution: Mapping[str, float] | None
    source: DecisionSource
    support: int | None = None
    redraws: tuple[str, ...] = ()
    to: str | None = None
    drawn: str | None = None

    def __post_init__(self) -> None:
        """The mappings become read-only copies: a decision logged or shown is the one taken."""
        object.__setattr__(self, "source", DecisionSource(self.source))
        object.__setattr__(self, "redraws", tuple(self.redraws))
        object.__setattr__(self, "state", _frozen(self.state))
        if self.distribution is not None:
            object.__setattr__(self, "distribution", _frozen(self.distribution))

    def picked_by_caregiver(self, behavior: str) -> Decision:
        """This draw replaced by a caregiver's pick (supervised facilitation)."""
        return replace(self, behavior=behavior, source=DecisionSource.CAREGIVER, drawn=self.behavior)

    def to_event(self) -> dict[str, Any]:
        """The decision's fields of a ``behavior`` event (plain JSON values)."""
        event: dict[str, Any] = {
            "name": self.behavior, "state": dict(self.state),
            "probabilities": None if self.distribution is None else dict(self.distribution),
            "redrawn_after": list(self.redraws), "source": self.source.value,
        }
        if self.support is not None:
            event["support"] = self.support
        return event

    @classmethod
    def from_event(cls, event: Mapping[str, Any]) -> Decision:
        """The decision a ``behavior`` event records, from any session file this project wrote
        (older ones have no ``support``; a missing ``source`` was a teacher's command)."""
        try:
            return cls(
                behavior=str(event["name"]), state={str(k): str(v) for k, v in event["state"].items()},
                distribution=None if event.get("probabilities") is None
                else {str(k): float(v) for k, v in event["probabilities"].items()},
                source=DecisionSource(event.get("source") or DecisionSource.TEACHER),
                support=None if event.get("support") is None else int(event["support"]),
                redraws=tuple(str(b) for b in event.get("redrawn_after") or ()),
            )
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise TangyError(f"a behavior event at t={event.get('t', '?')} is not a decision: {exc}") from None
