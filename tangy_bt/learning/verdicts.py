"""How a supervising caregiver's verdicts weigh in the forest (learning online, after SPARC).

While a caregiver supervises a game, every answer about a proposed behavior is evidence about
what to do in that situation, not only the picks:

- **a pick** ("do this instead") is a demonstration: the picked behavior in that state, weight
  :data:`PICK_WEIGHT` (1, as every taught pair);
- **let it go** (the button, or the countdown running out while she watched) endorses the draw:
  the drawn behavior in that state, weight :data:`ENDORSEMENT_WEIGHT` (0.5). Half, because
  letting a proposal run is consent rather than choice: she allowed it, she did not choose it,
  and the robot proposes its likely behaviors most, so full weight would let its own habits
  grow by themselves;
- **skip** rejects the draw. A Gini forest cannot take a negative weight, so a rejection adds
  weight :data:`REJECTION_WEIGHT` (1) to the *other* behaviors of that state, shared out in
  proportion to what the policy in play gave them when she skipped (the rejected and already
  skipped behaviors get none). The leaves that hold the state then hold less of the rejected
  behavior, so its probability there falls, and what she was more likely to want rises most.
  When the policy had nothing else there, the weight goes to the activity's safe behavior.
- an **untaught question nobody answered** (the safe fallback after the timeout) carries no
  weight: nobody said anything;
- **a veto**: a behavior a caregiver stopped (skipped or replaced) in a situation where nobody
  ever demonstrated it, picked it or let it go gets probability 0 *in exactly that situation*
  (:attr:`Feedback.vetoed`; the policy applies it after the forest's vote). Why: a forest
  answers a situation from leaves it shares with neighbouring ones, so a behavior nobody taught
  there keeps some probability from elsewhere, and a weight-1 rejection moves it little (a stray
  35 % fell to 10 % after one skip, tests/tangy_bt/learning/test_online.py). The robot then
  kept proposing it as "a rare choice", the caregiver kept stopping it, and those were most of
  the interventions of the late games in bench/supervision.py.
  Her stopping it in that very situation, with nothing there in its favour, overrides the
  generalisation, until someone teaches it, picks it or lets it go there.

The weights are scikit-learn's ``sample_weight`` on the forest's fit (bootstrap counts are
multiplied by them). A state's *support* counts its demonstrations, picks and endorsements:
a situation the caregivers confirmed twice is taught, one they only rejected in is not.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field

from tangy_bt.review import Answer, Instead, Verdict

PICK_WEIGHT = 1.0
ENDORSEMENT_WEIGHT = 0.5
REJECTION_WEIGHT = 1.0

Sample = tuple[dict[str, str], str, float]


class VerdictKind(enum.Enum):
    """What a verdict says, as it is stored."""

    LET_GO = "let_go"
    SKIP = "skip"
    PICK = "pick"
    UNANSWERED = "unanswered"

    @classmethod
    def of(cls, answer: Answer) -> VerdictKind:
        if isinstance(answer, Instead):
            return cls.PICK
        if answer is Verdict.SKIP:
            return cls.SKIP
        if answer is Verdict.GO:
            return cls.LET_GO
        raise ValueError(f"{answer} is not a verdict about a draw")


def tally_key(kind: VerdictKind, untaught: bool) -> str:
    """Where a verdict counts in a game's tally line. An untaught question is counted apart:
    its answer teaches, it does not correct a draw."""
    if untaught:
        return "unanswered" if kind is VerdictKind.UNANSWERED else "untaught_answered"
    return {VerdictKind.LET_GO: "let_go", VerdictKind.SKIP: "skipped", VerdictKind.PICK: "replaced"}[kind]


@dataclass(frozen=True)
class VerdictRecord:
    """One caregiver's verdict about one proposal, with what the robot believed when it proposed."""

    state: dict[str, str]
    drawn: str
    kind: VerdictKind
    #: The behavior she picked instead (PICK only).
    picked: str | None = None
    #: The policy in play's distribution in ``state`` when the draw was made.
    probabilities: Mapping[str, float] = field(default_factory=dict)
    #: Behaviors already skipped for this decision (they get no share of a rejection).
    excluded: tuple[str, ...] = ()
    caregiver: str = ""
    id: int = 0
    #: Asked because nobody had taught the situation (``drawn`` is the safe behavior).
    untaught: bool = False
    #: The game it was given in (as the store keeps it).
    game: str = ""

    @property
    def intervened(self) -> bool:
        """A skip or a pick: the caregiver stopped the draw."""
        return self.kind in (VerdictKind.SKIP, VerdictKind.PICK)


def samples(verdicts: Iterable[VerdictRecord], safe_behavior: Callable[[Mapping[str, str]], str]) -> Iterator[Sample]:
    """The weighted (state, behavior, weight) training samples the verdicts stand for."""
    for verdict in verdicts:
        if verdict.kind is VerdictKind.PICK and verdict.picked is not None:
            yield verdict.state, verdict.picked, PICK_WEIGHT
        elif verdict.kind is VerdictKind.LET_GO:
            yield verdict.state, verdict.drawn, ENDORSEMENT_WEIGHT
        elif verdict.kind is VerdictKind.SKIP:
            yield from _rejection(verdict, safe_behavior)


def _rejection(verdict: VerdictRecord, safe_behavior: Callable[[Mapping[str, str]], str]) -> Iterator[Sample]:
    left_out = {verdict.drawn, *verdict.excluded}
    others = {b: p for b, p in verdict.probabilities.items() if b not in left_out and p > 0}
    total = sum(others.values())
    if total > 0:
        for behavior, p in others.items():
            yield verdict.state, behavior, REJECTION_WEIGHT * p / total
        return
    safe = safe_behavior(verdict.state)
    if safe not in left_out:
        yield verdict.state, safe, REJECTION_WEIGHT


def supporting(verdict: VerdictRecord) -> bool:
    """Whether the verdict says what to do in its state (counts towards support)."""
    return verdict.kind in (VerdictKind.LET_GO, VerdictKind.PICK)


@dataclass(frozen=True)
class Feedback:
    """Verdicts made ready for a fit: plain data, so a worker process can take it."""

    samples: tuple[Sample, ...] = ()
    #: Per state key, how many verdicts there said what to do (see :func:`supporting`).
    support: Mapping[tuple[str, ...], int] = field(default_factory=dict)
    #: How many verdicts it holds, and the last one's store id (which verdicts went into a policy).
    verdicts: int = 0
    last_id: int = 0
    #: Per state key, the behaviors a caregiver stopped there that no verdict there supported
    #: (the policy drops the ones nobody demonstrated there either).
    vetoed: Mapping[tuple[str, ...], frozenset[str]] = field(default_factory=dict)


def feedback(verdicts: Iterable[VerdictRecord], key: Callable[[Mapping[str, str]], tuple[str, ...]],
             safe_behavior: Callable[[Mapping[str, str]], str]) -> Feedback:
    found = list(verdicts)
    support: dict[tuple[str, ...], int] = {}
    stopped: dict[tuple[str, ...], set[str]] = {}
    supported: dict[tuple[str, ...], set[str]] = {}
    for verdict in found:
        where = key(verdict.state)
        if supporting(verdict):
            support[where] = support.get(where, 0) + 1
            supported.setdefault(where, set()).add(verdict.picked or verdict.drawn)  # a pick says its own
        if verdict.intervened and not verdict.untaught:
            stopped.setdefault(where, set()).add(verdict.drawn)
    vetoed = {where: frozenset(b - supported.get(where, set())) for where, b in stopped.items()}
    return Feedback(tuple(samples(found, safe_behavior)), support, len(found), max((v.id for v in found), default=0),
                    {where: b for where, b in vetoed.items() if b})
