"""A decision as the pages show it: the runtime's :class:`~tangy_bt.learning.decision.Decision`
with what only the app knows beside it (the behavior's label, what was said, who taught the
situation), and each source in the caregivers' words — one table for the live game and the
replay alike."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from tangy_bt.learning.decision import Decision, DecisionSource


@dataclass(frozen=True)
class ShownDecision:
    """The robot's last decision and what the page says beside it (the runtime does not know):
    the behavior's label, what the robot said, and who taught the state."""

    decision: Decision
    label: str
    speech: str = ""
    #: Who taught this situation, from the facility's store (empty for the built-in policy).
    teachers: Mapping[str, int] = field(default_factory=dict)

    def origin(self) -> str:
        """Where the decision came from and on how many demonstrations, as the page says it."""
        support = self.decision.support
        said = f"From: {SOURCE_WORDS[self.decision.source]}"
        times = "1 time" if support == 1 else f"{support} times"
        return said if support is None else f"{said}; taught {times} in this situation"


#: Each source of a decision in the caregivers' words.
SOURCE_WORDS: Mapping[DecisionSource, str] = {
    DecisionSource.POLICY: "learned from demonstrations",
    DecisionSource.SAFE_FALLBACK: "safe fallback (too few demonstrations)",
    DecisionSource.CAREGIVER: "chosen by the caregiver",
    DecisionSource.TEACHER: "the teacher's command",
    DecisionSource.EXPLORE: "an exploring draw (any behavior may come)",
}
