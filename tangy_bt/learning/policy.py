"""The activity policy π_a(W) = Ω_B: a random forest (Gini) over one-hot world-state features.

Caregivers are not deterministic: in one Bingo state they called a number 82 % of the time,
encouraged 15 % and joked 3 %. The forest's ``predict_proba`` is therefore used as a
distribution to sample from, never as an argmax (Sect. 3.1.2, 6.2).

A supervised game's verdicts join the demonstrations as weighted samples
(:mod:`tangy_bt.learning.verdicts` says how much each kind weighs, and why).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from typing import Protocol

import numpy as np

from tangy_bt.errors import PolicyError
from tangy_bt.learning.decision import DecisionSource
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.verdicts import Feedback
from tangy_bt.world import Schema

DEFAULT_TREES = 100
Progress = Callable[[int, int], None]
#: Schemas with at most this many feature combinations get every answer precomputed (Bingo has
#: 240; Trivia's 19 968 take longer to precompute than a game has decisions, so they fill lazily).
TABLE_LIMIT = 5_000
#: Trees × demonstration pairs a forest may be grown from: each limit alone (10 000 trees, a
#: million pairs) still allows a rebuild that runs for hours. Table 3's 100 trees × 352 pairs
#: is 35 200; this allows 100 trees on 200 000 pairs, about a minute here.
MAX_FOREST_WORK = 20_000_000


def check_forest_size(trees: int, pairs: int) -> None:
    if trees * pairs > MAX_FOREST_WORK:
        raise PolicyError(f"{trees} trees on {pairs} demonstrations is more than the {MAX_FOREST_WORK:,} "
                          f"trees × demonstrations a forest may grow from; use fewer trees")


class PolicyAnswer(dict[str, float]):
    """A distribution over behaviors that also says where it came from and, when a trained
    policy was asked, on how many demonstrations of the state (the selector's :class:`Decision`
    carries both)."""

    def __init__(self, probabilities: Mapping[str, float], source: DecisionSource,
                 support: int | None = None) -> None:
        super().__init__(probabilities)
        self.source = DecisionSource(source)
        self.support = support


class Policy(Protocol):
    """What the runtime asks of a policy: an answer Ω_B per state in ``schema``, how many
    demonstrations of a state it learned from, whether it can answer a state at all, and the
    forest behind it (to inspect, draw or save). :class:`ActivityPolicy` and
    :class:`WidenedPolicy` are the two there are."""

    @property
    def schema(self) -> Schema: ...

    @property
    def trained(self) -> ActivityPolicy: ...

    def distribution(self, state: Mapping[str, str]) -> dict[str, float]: ...

    def distributions(self, states: Sequence[Mapping[str, str]]) -> list[dict[str, float]]: ...

    def support(self, state: Mapping[str, str]) -> int: ...

    def covers(self, state: Mapping[str, str]) -> bool: ...


class ActivityPolicy:
    """A forest trained on demonstrations, answering with a probability per schema behavior."""

    def __init__(self, schema: Schema, *, n_estimators: int = DEFAULT_TREES, random_state: int = 0) -> None:
        self.schema = schema
        self.n_estimators = n_estimators
        self.random_state = random_state
        self._memo: dict[tuple[str, ...], dict[str, float]] = {}
        self._vetoed: dict[tuple[str, ...], set[str]] = {}

    def _check_fitted(self) -> None:
        if not hasattr(self, "forest_"):
            raise PolicyError("the policy has not been trained yet")

    def fit(self, demonstrations: Demonstrations, progress: Progress | None = None, *,
            feedback: Feedback | None = None) -> ActivityPolicy:
        """Grow the forest, in chunks of trees when ``progress(trees_done, trees_total)`` is given.

        Chunks use scikit-learn's ``warm_start``, which draws each tree's seed as a one-shot fit
        would, so the forest is the same either way. ``feedback``: a supervised game's verdicts
        as weighted samples beside the demonstrations (each demonstration weighs 1).
        """
        if demonstrations.schema != self.schema:
            raise PolicyError("demonstrations were recorded under another schema")
        feedback = feedback or Feedback()
        check_forest_size(self.n_estimators, len(demonstrations) + len(feedback.samples))
        pairs = [(s, b, 1.0) for s, b in demonstrations.expanded()] + list(feedback.samples)
        if not pairs:
            raise PolicyError("cannot learn from zero demonstrations")
        from sklearn.ensemble import RandomForestClassifier  # 1 s to import: only when learning

        X = self.schema.encode([s for s, _, _ in pairs])
        y = np.array([b for _, b, _ in pairs])
        # no weights at all without verdicts: a policy trained on demonstrations alone stays as it was
        weights = np.array([w for _, _, w in pairs]) if feedback.samples else None
        step = self.n_estimators if progress is None else max(1, self.n_estimators // 20)
        forest = RandomForestClassifier(n_estimators=0, criterion="gini", random_state=self.random_state,
                                        warm_start=True)
        while forest.n_estimators < self.n_estimators:
            forest.n_estimators = min(self.n_estimators, forest.n_estimators + step)
            forest.fit(X, y, sample_weight=weights)
            if progress is not None:
                progress(forest.n_estimators, self.n_estimators)
        self.forest_ = forest
        self.demonstrations_ = demonstrations
        self.feedback_ = feedback
        taught = demonstrations.by_state()
        self._support = {key: sum(c.values()) for key, c in taught.items()}
        # the caregivers' vetoes, but never of a behavior demonstrated in that very state
        self._vetoed = {key: {b for b in vetoed if not taught.get(key, Counter())[b]}
                        for key, vetoed in feedback.vetoed.items()}
        for key, count in feedback.support.items():
            self._support[key] = self._support.get(key, 0) + count
        self._memo = {}
        if _combinations(self.schema) <= TABLE_LIMIT:
            states = list(self.schema.all_states())
            self._memo = {self.schema.key(s): d for s, d in zip(states, self.distributions(states))}
        return self

    def distribution(self, state: Mapping[str, str]) -> dict[str, float]:
        """Ω_B for one state: every schema behavior with its probability (most are 0).

        This is the compiled form the tree ticks with. A forest's answer depends only on the
        state and the states are categorical, so for a schema of up to ``TABLE_LIMIT``
        combinations every answer is computed in one batch when the forest is fitted, and a
        query is a dictionary look-up instead of a forest vote (about 1000x faster); larger
        schemas fill the same table as states are met.
        """
        self._check_fitted()
        key = self._key(state)
        cached = self._memo.get(key)
        if cached is None:
            cached = self.distributions([state])[0]
            self._memo[key] = cached
        return dict(cached)

    def _key(self, state: Mapping[str, str]) -> tuple[str, ...]:
        """The state's table key; a state not already in the table is validated first."""
        if len(state) == len(self.schema.features):
            key = tuple(state.get(name, "") for name in self.schema.feature_names)
            if key in self._memo:
                return key
        return self.schema.key(state)

    def distributions(self, states: Sequence[Mapping[str, str]]) -> list[dict[str, float]]:
        """Ω_B for many states in one forest call (no memo): what ``distribution`` is built on."""
        self._check_fitted()
        proba = self.forest_.predict_proba(self.schema.encode(states))
        classes = [str(c) for c in self.forest_.classes_]
        out = []
        for state, row in zip(states, proba):
            dist = {b: 0.0 for b in self.schema.behaviors}
            dist.update({c: float(p) for c, p in zip(classes, row)})
            vetoed = self._vetoed.get(self.schema.key(state)) if self._vetoed else None
            out.append(_without(dist, vetoed) if vetoed else dist)
        return out

    def support(self, state: Mapping[str, str]) -> int:
        """How many demonstrations were recorded in exactly this state, with the supervising
        caregivers' picks and endorsements there."""
        self._check_fitted()
        return self._support.get(self._key(state), 0)

    def covers(self, state: Mapping[str, str]) -> bool:
        """Whether the forest can answer in this state at all (see :class:`WidenedPolicy`)."""
        return True

    @property
    def trained(self) -> ActivityPolicy:
        """The forest answers in its own schema: it is its own trained policy."""
        return self


class WidenedPolicy:
    """A policy trained before its facility created some behaviors, answering in the facility's
    schema: a created behavior gets probability 0 (it was never taught), and a state the trained
    schema cannot express (the robot has just done a created behavior) is not covered, so the
    support guard asks a caregiver or takes the safe behavior. Everything else is the trained
    policy's own, answer for answer; the forest itself (to inspect or save) is :attr:`trained`,
    in the schema it was trained in."""

    def __init__(self, trained: ActivityPolicy, schema: Schema) -> None:
        self._trained = trained
        self._schema = schema

    @property
    def schema(self) -> Schema:
        return self._schema

    @property
    def trained(self) -> ActivityPolicy:
        return self._trained

    def covers(self, state: Mapping[str, str]) -> bool:
        return all(state.get(f.name) in f.values for f in self.trained.schema.features)

    def _narrow(self, state: Mapping[str, str]) -> dict[str, str]:
        valid = self.schema.validate(state)
        if not self.covers(valid):
            raise PolicyError("the policy was trained before this state's behaviors were created: retrain it")
        return valid

    def support(self, state: Mapping[str, str]) -> int:
        return self.trained.support(self.schema.validate(state)) if self.covers(state) else 0

    def distribution(self, state: Mapping[str, str]) -> dict[str, float]:
        return self._widen(self.trained.distribution(self._narrow(state)))

    def distributions(self, states: Sequence[Mapping[str, str]]) -> list[dict[str, float]]:
        return [self._widen(d) for d in self.trained.distributions([self._narrow(s) for s in states])]

    def _widen(self, answer: Mapping[str, float]) -> dict[str, float]:
        return {b: answer.get(b, 0.0) for b in self.schema.behaviors}


def _without(dist: dict[str, float], vetoed: set[str]) -> dict[str, float]:
    """``dist`` with the vetoed behaviors at 0 and the rest scaled up (unchanged when nothing
    else is left: the robot still needs a choice; see :mod:`tangy_bt.learning.verdicts`)."""
    left = sum(p for b, p in dist.items() if b not in vetoed)
    if left <= 0:
        return dist
    return {b: 0.0 if b in vetoed else p / left for b, p in dist.items()}


def _combinations(schema: Schema) -> int:
    count = 1
    for feature in schema.features:
        count *= len(feature.values)
    return count


def train(demonstrations: Demonstrations, *, seed: int = 0, n_estimators: int = DEFAULT_TREES,
          progress: Progress | None = None) -> ActivityPolicy:
    """The one way a policy is trained, from the command line, the app and the tests alike."""
    return ActivityPolicy(demonstrations.schema, n_estimators=n_estimators, random_state=seed).fit(
        demonstrations, progress=progress)
