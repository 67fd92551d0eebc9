"""Supervised facilitation (beyond the paper, after SPARC): the robot shows the behavior it is
about to start, with a short countdown, and the caregiver lets it go, skips it (the robot draws
again) or picks another. Every pick is saved to the store as that caregiver's demonstration,
and every verdict teaches the policy in play (:mod:`tangy_bt.learning.online`).

How much it asks is the game's :class:`~tangy_bt.runtime.autonomy.Autonomy`: about every draw,
only when unsure, or never. A draw it does not ask about runs at once and leaves a short
:class:`Notice` saying why it was sure. A situation nobody taught (the support guard fell back
to the safe behavior) is asked about in every mode, with the choices and a longer timeout;
unanswered, the safe behavior runs.

The tree asks :meth:`Supervisor.review` on every tick while a draw waits (never blocking); the
app or the prompt answers from its own thread with :meth:`let_go`, :meth:`skip` or :meth:`pick`.
"""

from __future__ import annotations

import threading
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from tangy_bt.learning.decision import Decision, DecisionSource
from tangy_bt.learning.verdicts import VerdictKind, tally_key
from tangy_bt.review import Answer, Instead, Verdict, summary_line
from tangy_bt.runtime.autonomy import Autonomy, Evidence, judge
from tangy_bt.runtime.clock import Clock

COUNTDOWN_SECONDS = 4.0
#: How long an untaught situation waits for an answer before the safe behavior runs.
UNTAUGHT_SECONDS = 20.0


@dataclass(frozen=True)
class Proposal:
    """A draw waiting for the caregiver."""

    behavior: str
    state: Mapping[str, str]
    deadline: float  # clock time at which it goes by itself
    #: Why the robot asks, in words.
    why: str = ""
    #: Nobody taught this situation: the behavior is the safe fallback, and any may be picked.
    untaught: bool = False


@dataclass(frozen=True)
class Notice:
    """A draw that ran without asking, and why the robot was sure (shown for a moment)."""

    behavior: str
    why: str
    at: float  # clock time


@dataclass(frozen=True)
class Reviewed:
    """One answered proposal, as the event log and the learner hear it."""

    answer: Answer
    decision: Decision
    proposal: Proposal
    timed_out: bool

    @property
    def kind(self) -> VerdictKind:
        if self.proposal.untaught and self.timed_out:
            return VerdictKind.UNANSWERED  # nobody said anything: the fallback teaches nothing
        return VerdictKind.of(self.answer)


class Supervisor:
    """``on_pick(state, behavior)`` saves a picked behavior as a demonstration; ``on_verdict``
    (optional) hears every answered proposal, for the event log and the learner."""

    def __init__(self, clock: Clock, on_pick: Callable[[Mapping[str, str], str], None], *,
                 countdown: float = COUNTDOWN_SECONDS, untaught_seconds: float = UNTAUGHT_SECONDS,
                 autonomy: Autonomy = Autonomy.ASK_ALL, evidence: Evidence | None = None,
                 on_verdict: Callable[[Reviewed], None] | None = None) -> None:
        self.clock = clock
        self.countdown = countdown
        self.untaught_seconds = untaught_seconds
        self.autonomy = autonomy
        self.evidence = evidence
        self.on_pick = on_pick
        self.on_verdict = on_verdict
        self._lock = threading.Lock()
        self._decision: Decision | None = None
        self._proposal: Proposal | None = None
        self._answer: Answer | None = None
        #: The last draw that ran without asking.
        self.notice: Notice | None = None
        #: decisions, asked (untaught questions too), let_go, skipped, replaced (of asked draws),
        #: went_ahead (not asked), untaught (questions), untaught_answered, unanswered.
        self.tally: Counter[str] = Counter()

    @property
    def proposal(self) -> Proposal | None:
        with self._lock:
            return self._proposal

    def review(self, decision: Decision) -> Answer:
        """The tree's question, every tick while ``decision`` waits."""
        with self._lock:
            if decision is not self._decision:
                self._decision, self._answer = decision, None
                self._proposal = self._propose(decision)
                if self._proposal is None:
                    self._decision = None
                    return Verdict.GO
            proposal, answer, timed_out = self._proposal, self._answer, False
            assert proposal is not None
            if answer is None:
                if self.clock.now() < proposal.deadline:
                    return Verdict.WAIT
                answer, timed_out = Verdict.GO, True
            self._decision = self._proposal = None
            reviewed = Reviewed(answer, decision, proposal, timed_out)
            self._count(reviewed)
        if self.on_verdict is not None:
            self.on_verdict(reviewed)
        return answer

    def _propose(self, decision: Decision) -> Proposal | None:
        """The proposal to show for a new draw, or None (it runs now, with a notice)."""
        self.tally["decisions"] += 1
        now = self.clock.now()
        if decision.source is DecisionSource.SAFE_FALLBACK:  # the support guard: nobody taught it
            self.tally["untaught"] += 1
            return Proposal(decision.behavior, dict(decision.state), now + self.untaught_seconds,
                            "nobody has taught this situation yet", untaught=True)
        judgement = judge(self.autonomy, decision, self.evidence)
        if not judgement.ask:
            self.tally["went_ahead"] += 1
            self.notice = Notice(decision.behavior, judgement.why, now)
            return None
        return Proposal(decision.behavior, dict(decision.state), now + self.countdown, judgement.why)

    def _count(self, reviewed: Reviewed) -> None:
        self.tally["asked"] += 1
        self.tally[tally_key(reviewed.kind, reviewed.proposal.untaught)] += 1

    def summary(self) -> str:
        """The game's line: "asked 31 times, 24 let go, 5 skipped, 2 replaced"."""
        return summary_line(self.tally)

    def restart_countdown(self) -> None:
        """The caregiver has the whole countdown again (after a pause: it did not run for her)."""
        with self._lock:
            proposal = self._proposal
            if proposal is not None:
                seconds = self.untaught_seconds if proposal.untaught else self.countdown
                self._proposal = Proposal(proposal.behavior, proposal.state, self.clock.now() + seconds,
                                          proposal.why, proposal.untaught)

    def _answer_with(self, answer: Answer) -> bool:
        with self._lock:
            if self._decision is None:
                return False
            self._answer = answer
            return True

    def let_go(self) -> bool:
        return self._answer_with(Verdict.GO)

    def skip(self) -> bool:
        """Draw again without this one; refused (False) when there is nothing else to draw, or
        for an untaught situation, where the safe behavior is all the robot knows."""
        with self._lock:
            decision, proposal = self._decision, self._proposal
        if decision is None or proposal is None or proposal.untaught:
            return False
        left_out = {decision.behavior, *decision.redraws}
        if not any(p > 0 for b, p in (decision.distribution or {}).items() if b not in left_out):
            return False
        return self._answer_with(Verdict.SKIP)

    def pick(self, behavior: str) -> bool:
        """Start ``behavior`` instead; it is saved as a demonstration for the waiting state."""
        with self._lock:
            decision = self._decision
        if decision is None:
            return False
        self.on_pick(dict(decision.state), behavior)
        return self._answer_with(Instead(behavior))
