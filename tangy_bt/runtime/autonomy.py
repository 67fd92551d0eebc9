"""How much a supervised robot asks: about everything, when unsure, or not at all.

*Unsure* is a rule a caregiver can read, per situation (the state the robot decides in):

1. **too little evidence**: fewer than :data:`MIN_EVIDENCE` demonstrations and verdicts there;
2. **disagreement**: one of the last :data:`RECENT` verdicts there was a skip or a pick;
3. **a rare choice**: the draw had less than :data:`RARE` probability there and no caregiver
   ever let it go or picked it there;

unless the caregivers have **already answered this draw** there :data:`SETTLED` times, which
settles 2 and 3. Why: caregivers are probabilistic teachers. One who calls a number 75 % of
the time and encourages 20 % lets an encouragement go less often than a call, and a joke
(5 %) hardly ever, even when the robot's choices there are already hers. Her skips there are
then her own variety, not a sign that the robot is wrong; and rules 2 and 3 alone asked in
such a situation for ever (every few draws a skip, so the next ones were asked again; a joke
rejected each time stayed "a rare choice nobody let go"), which kept the contested draws for
her and made the share of proposals she corrected *rise* game after game (21 % in games 1-3,
33 % in 8-10 in bench/supervision.py; 0 % in 8-10 with this rule and the veto of
:mod:`tangy_bt.learning.verdicts`). After a few answers about a draw in a situation the
robot knows what she says to it; those answers are in the policy (a skip moves weight to the
other behaviors, a let-go endorses the draw), so asking again teaches little and only
interrupts her. Too little evidence (1) is never settled this way.

Anything else is a confident draw: it runs at once, with a short notice saying why the robot
is sure, instead of a countdown. A situation nobody taught is asked about in every mode
(:mod:`tangy_bt.runtime.supervision`).
"""

from __future__ import annotations

import enum
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

from tangy_bt.errors import TangyError
from tangy_bt.learning.decision import Decision
from tangy_bt.learning.verdicts import VerdictRecord

MIN_EVIDENCE = 5
RECENT = 2
RARE = 0.15
#: Answers about one draw in one situation after which its verdicts there are known.
SETTLED = 3


class Autonomy(enum.Enum):
    """The per-game setting (its value is the command line's and the page's word)."""

    ASK_ALL = "ask-all"
    ASK_WHEN_UNSURE = "ask-when-unsure"
    DONT_ASK = "dont-ask"

    @property
    def label(self) -> str:
        return {"ask-all": "Ask about everything", "ask-when-unsure": "Ask when unsure",
                "dont-ask": "Don't ask"}[self.value]

    @classmethod
    def named(cls, word: str) -> Autonomy:
        for mode in cls:
            if word in (mode.value, mode.label):
                return mode
        raise TangyError(f"autonomy {word!r}: choose {', '.join(m.value for m in cls)}")


@dataclass(frozen=True)
class Judgement:
    """Whether to ask about a draw, and why, in words."""

    ask: bool
    why: str


class Evidence(Protocol):
    """What the rule reads about a situation (the online learner answers it)."""

    def evidence(self, state: Mapping[str, str]) -> int: ...

    def recent(self, state: Mapping[str, str], count: int) -> Sequence[VerdictRecord]: ...

    def confirmed(self, state: Mapping[str, str], behavior: str) -> bool: ...

    def answered(self, state: Mapping[str, str], behavior: str) -> int: ...


def judge(mode: Autonomy, decision: Decision, evidence: Evidence | None) -> Judgement:
    """Ask about ``decision`` (behavior, state, probabilities) under ``mode``?"""
    if mode is Autonomy.ASK_ALL:
        return Judgement(True, "you asked to be asked about everything")
    if mode is Autonomy.DONT_ASK:
        return Judgement(False, "you asked not to be asked")
    if evidence is None:
        return Judgement(True, "nothing is known about this situation")
    state, behavior = decision.state, decision.behavior
    seen = evidence.evidence(state)
    if seen < MIN_EVIDENCE:
        return Judgement(True, f"it was shown or answered here only {_times(seen)} (fewer than {MIN_EVIDENCE})")
    recent = evidence.recent(state, RECENT)
    answered = evidence.answered(state, behavior)
    if answered >= SETTLED:
        return Judgement(False, f"sure: caregivers answered this choice here {answered} times already, "
                                f"and Tangy learned from each")
    stopped = [v for v in recent if v.intervened]
    if stopped:
        return Judgement(True, f"the last verdicts here disagreed ({stopped[-1].kind.value.replace('_', ' ')})")
    p = float((decision.distribution or {}).get(behavior, 1.0))
    if p < RARE and not evidence.confirmed(state, behavior):
        return Judgement(True, f"a rare choice here ({p:.0%}) nobody has let go yet")
    agreed = ((", the last answer here let it go" if len(recent) == 1 else f", the last {len(recent)} answers here "
               "let it go") if recent else "")
    return Judgement(False, f"sure: shown or answered here {_times(seen)}{agreed}, {p:.0%} likely")


def _times(n: int) -> str:
    return {1: "once", 2: "twice"}.get(n, f"{n} times")


#: The rule in a sentence, for the pages and the command line's help.
UNSURE_RULE = (f"Ask when unsure: Tangy asks where it has fewer than {MIN_EVIDENCE} demonstrations and answers, "
               f"where one of the last {RECENT} answers there was a skip or a pick, or about a rare choice "
               f"(under {RARE:.0%}) nobody let go there, unless caregivers already answered that choice there "
               f"{SETTLED} times; otherwise it goes ahead and says why. A situation nobody taught is asked about "
               f"in every setting.")
