"""A selector whose next child is drawn from a learned distribution, not tried in order.

It is written like ``py_trees.composites.Selector.tick``: on a fresh start it clears stale
children and picks a ``current_child``, yields from the child's tick, mirrors RUNNING, and
otherwise stops with the child's status. The pick is a sample from the policy's distribution
over the children for the state on the blackboard, and the draw is written to the blackboard
as a :class:`~tangy_bt.learning.decision.Decision` for the leaf that carries it out. A child
that fails is excluded and another is drawn in the same tick, as a selector moves on to its next option; when none with
non-zero probability is left, the selector fails.

An interruptible child (a wait, say) whose room has changed is preempted the way a memoryless
``Selector`` preempts a running child: stopped with INVALID, and a fresh draw is made from the
new state in the same tick.

With a ``review`` (supervised facilitation, after SPARC), a drawn child is not started until
the review lets it go: the selector stays RUNNING while the review answers ``Verdict.WAIT``,
redraws without the child on ``Verdict.SKIP``, or starts the child an :class:`Instead` names. A
drawn child that says it cannot start now (``why_not``) is drawn again without, before the
review sees it: the caregiver is shown only what the robot can do. Every draw is reviewed, also
the fresh one after a change in the room.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping, Sequence

import numpy as np
import py_trees
from py_trees.common import Access, Status

from tangy_bt.errors import PolicyError
from tangy_bt.learning.decision import Decision, DecisionSource
from tangy_bt.nodes import DECISION, STATE
from tangy_bt.nodes.choosing import room_changed, start_fresh
from tangy_bt.review import Instead, Review, Verdict

Distribution = Mapping[str, float]
DistributionFn = Callable[[Mapping[str, str]], Distribution]


class StochasticSelector(py_trees.composites.Selector):
    """Samples a child with the probability ``policy(state)`` gives its name.

    A memoryless :class:`py_trees.composites.Selector` whose order of trying children is
    drawn instead of fixed, so py_trees' tools draw and treat it as the selector it is.

    Args:
        name: the composite's name
        policy: maps the blackboard state to a probability per child name
        rng: the seeded generator draws come from (so a seed reproduces a game)
        children: the behaviors to choose among
    """

    def __init__(
        self,
        name: str,
        *,
        policy: DistributionFn,
        rng: np.random.Generator,
        children: Sequence[py_trees.behaviour.Behaviour] | None = None,
        state_key: str = STATE,
        review: Review | None = None,
    ) -> None:
        super().__init__(name, memory=False, children=children)
        self.distribution = policy  # not ``policy``: py_trees' renderers read that name
        self.rng = rng
        self.state_key = state_key
        self.blackboard = self.attach_blackboard_client(name)
        self.blackboard.register_key(key=state_key, access=Access.READ)
        self.blackboard.register_key(key=DECISION, access=Access.WRITE)
        self._excluded: set[str] = set()
        self.review = review
        self._approved = False  # the review has let the current child go

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING or room_changed(self.current_child):
            start_fresh(self)
            self._excluded = set()
            self._approved = False  # a fresh draw after a change in the room is reviewed too
            self.initialise()
        if not self.children:
            self.stop(Status.FAILURE)
            yield self
            return
        while True:
            if self.current_child is None:
                self.current_child = self._draw()
                if self.current_child is None:
                    self.stop(Status.FAILURE)
                    yield self
                    return
            if self.review is not None and not self._approved:
                if _why_not(self.current_child) is not None:  # never proposed: it would fail at once
                    self._excluded.add(self.current_child.name)
                    self.current_child = None
                    continue
                verdict = self.review(self.blackboard.get(DECISION))
                if verdict is Verdict.WAIT:
                    self.status = Status.RUNNING
                    yield self
                    return
                if verdict is Verdict.SKIP:
                    self._excluded.add(self.current_child.name)
                    self.current_child = None
                    continue
                if isinstance(verdict, Instead):
                    self.current_child = self._replace(verdict.behavior)
                self._approved = True
            child = self.current_child
            yield from child.tick()
            if child.status == Status.RUNNING:
                self.status = Status.RUNNING
                yield self
                return
            if child.status == Status.SUCCESS:
                self.stop(Status.SUCCESS)
                yield self
                return
            self._excluded.add(child.name)
            self.current_child = None
            self._approved = False

    def tip(self) -> py_trees.behaviour.Behaviour | None:
        """While a draw waits for its review, the selector itself is what runs (so simulated
        time passes while the caregiver thinks)."""
        if self.review is not None and self.current_child is not None and not self._approved:
            return self if self.status == Status.RUNNING else None
        return super().tip()

    def _replace(self, behavior: str) -> py_trees.behaviour.Behaviour:
        """The child the review chose instead of the draw; the decision records who chose."""
        chosen = next((c for c in self.children if c.name == behavior), None)
        if chosen is None:
            raise PolicyError(f"the review chose {behavior!r}, which selector '{self.name}' has no child for")
        self.blackboard.set(DECISION, self.blackboard.get(DECISION).picked_by_caregiver(behavior))
        return chosen

    def _checked(self, distribution: Distribution) -> dict[str, float]:
        names = [child.name for child in self.children]
        unknown = [b for b in distribution if b not in names]
        if unknown:
            raise PolicyError(
                f"the policy names behavior(s) {', '.join(map(repr, unknown))} that selector "
                f"'{self.name}' has no child for; its children are: {', '.join(names)}"
            )
        checked = {}
        for behavior, p in distribution.items():
            p = float(p)
            if not math.isfinite(p) or p < 0:
                raise PolicyError(f"the policy gave behavior {behavior!r} the probability {p}")
            checked[behavior] = p
        return checked

    def _draw(self) -> py_trees.behaviour.Behaviour | None:
        state = self.blackboard.get(self.state_key)
        answer = self.distribution(state)
        distribution = self._checked(answer)
        options = [c for c in self.children if c.name not in self._excluded and distribution.get(c.name, 0.0) > 0]
        if not options:
            return None
        weights = np.array([distribution[c.name] for c in options])
        cumulative = np.cumsum(weights / weights.sum())
        index = min(int(np.searchsorted(cumulative, self.rng.random(), side="right")), len(options) - 1)
        chosen = options[index]
        self.blackboard.set(DECISION, Decision(
            chosen.name, state, distribution, getattr(answer, "source", DecisionSource.POLICY),
            support=getattr(answer, "support", None), redraws=tuple(sorted(self._excluded)),
        ))
        return chosen

    def stop(self, new_status: Status = Status.INVALID) -> None:
        if new_status == Status.INVALID:
            self._excluded = set()
        self._approved = False
        super().stop(new_status)


def _why_not(child: py_trees.behaviour.Behaviour) -> str | None:
    """Why ``child`` cannot start now, for a child that can tell (None: it can, or cannot tell)."""
    check = getattr(child, "why_not", None)
    return check() if check is not None else None
