"""Supervised facilitation (beyond the paper, after SPARC): the robot shows the behavior it is
about to start, with a short countdown, and the caregiver lets it go, skips it (the robot draws
again) or picks another. Every pick is saved to the store as that caregiver's demonstration,
so facilitating also teaches.

The tree asks :meth:`Supervisor.review` on every tick while a draw waits (never blocking); the
app answers from its own thread with :meth:`let_go`, :meth:`skip` or :meth:`pick`.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from tangy_bt.nodes.stochastic_selector import GO, SKIP, WAIT
from tangy_bt.runtime.clock import Clock

COUNTDOWN_SECONDS = 4.0


@dataclass(frozen=True)
class Proposal:
    """A draw waiting for the caregiver."""

    behavior: str
    state: Mapping[str, str]
    deadline: float  # clock time at which it goes by itself


class Supervisor:
    """``on_pick(state, behavior)`` saves a picked behavior as a demonstration; ``on_verdict``
    (optional) hears every answer, for the event log."""

    def __init__(self, clock: Clock, on_pick: Callable[[Mapping[str, str], str], None], *,
                 countdown: float = COUNTDOWN_SECONDS,
                 on_verdict: Callable[[str, Mapping[str, Any]], None] | None = None) -> None:
        self.clock = clock
        self.countdown = countdown
        self.on_pick = on_pick
        self.on_verdict = on_verdict
        self._lock = threading.Lock()
        self._decision: Mapping[str, Any] | None = None
        self._deadline = 0.0
        self._answer: str | None = None

    @property
    def proposal(self) -> Proposal | None:
        with self._lock:
            if self._decision is None:
                return None
            return Proposal(self._decision["behavior"], dict(self._decision["state"]), self._deadline)

    def review(self, decision: Mapping[str, Any]) -> str:
        """The tree's question, every tick while ``decision`` waits."""
        with self._lock:
            if decision is not self._decision:
                self._decision, self._answer = decision, None
                self._deadline = self.clock.now() + self.countdown
            answer = self._answer
            if answer is None:
                if self.clock.now() < self._deadline:
                    return WAIT
                answer = GO
            self._decision = None
        if self.on_verdict is not None:
            self.on_verdict(answer, decision)
        return answer

    def restart_countdown(self) -> None:
        """The caregiver has the whole countdown again (after a pause: it did not run for her)."""
        with self._lock:
            if self._decision is not None:
                self._deadline = self.clock.now() + self.countdown

    def _answer_with(self, answer: str) -> bool:
        with self._lock:
            if self._decision is None:
                return False
            self._answer = answer
            return True

    def let_go(self) -> bool:
        return self._answer_with(GO)

    def skip(self) -> bool:
        return self._answer_with(SKIP)

    def pick(self, behavior: str) -> bool:
        """Start ``behavior`` instead; it is saved as a demonstration for the waiting state."""
        with self._lock:
            decision = self._decision
        if decision is None:
            return False
        self.on_pick(dict(decision["state"]), behavior)
        return self._answer_with(behavior)
