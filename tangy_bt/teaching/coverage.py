"""What the robot has not been taught (paper Sect. 6.1: the caregivers left scenarios out).

Reachable world states come from the activity's own engine: simulated games are played by the
learned policy with some exploration, and every state a decision was taken in is counted. The
states demonstrated 0 or 1 times are then listed, most likely first, as "teach this next"
prompts (two demonstrations per scenario suffice, the paper found).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tangy_bt.activity import Activity
from tangy_bt.behaviors.library import facility_activity
from tangy_bt.learning.decision import DecisionSource
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import PolicyAnswer, train
from tangy_bt.learning.support_guard import SupportGuard
from tangy_bt.registry import PluginRegistry, load_plugins
from tangy_bt.runtime.session import Session, SessionSettings

ENOUGH = 2


class Explorer:
    """The guarded policy, mixed with a share ``explore`` of uniform choice over behaviors."""

    def __init__(self, guard: SupportGuard, behaviors: tuple[str, ...], explore: float) -> None:
        self.guard, self.behaviors, self.explore = guard, behaviors, explore

    def __call__(self, state: Mapping[str, str]) -> PolicyAnswer:
        base = self.guard(state)
        uniform = self.explore / len(self.behaviors)
        return PolicyAnswer({b: (1 - self.explore) * base.get(b, 0.0) + uniform for b in self.behaviors},
                            DecisionSource.EXPLORE)


def reachable_states(activity: Activity, registry: PluginRegistry, demos: Demonstrations, *, games: int = 40,
                     explore: float = 0.25, seed: int = 0, players: int = 6,
                     options: Mapping[str, Any] | None = None, seen: Counter[tuple[str, ...]] | None = None,
                     on_game: Callable[[int], None] | None = None) -> Counter[tuple[str, ...]]:
    """How often each world state came up for a decision in ``games`` simulated games.

    Counts go into ``seen`` (a new Counter if not given) game by game, so a caller stopped
    part-way (Ctrl-C) still has every finished game's; ``on_game`` hears each game's number."""
    policy = train(demos, seed=0)
    explorer = Explorer(SupportGuard(policy, activity), activity.schema.behaviors, explore)
    seen = Counter() if seen is None else seen
    for index in range(games):
        # the plain room: a situation is the same however the base drove there, and a search in
        # the default room (its laser and particle filter at every base step) is ten times slower
        settings = SessionSettings(players=players, seed=seed * 7919 + index, max_minutes=90,
                                   options=dict(options or {}), room=None)
        with Session(activity, policy, registry, settings, draw_from=explorer) as session:
            session.run()
            seen.update(activity.schema.key(e["state"]) for e in session.events.of_type("behavior"))
        if on_game is not None:
            on_game(index + 1)
    return seen


@dataclass(frozen=True)
class Gap:
    state: dict[str, str]
    support: int
    share: float  # of all decisions in the simulated games


def gaps(demos: Demonstrations, reachable: Counter[tuple[str, ...]], *, enough: int = ENOUGH) -> list[Gap]:
    support = {key: sum(c.values()) for key, c in demos.by_state().items()}
    total = sum(reachable.values()) or 1
    names = demos.schema.feature_names
    found = [Gap(dict(zip(names, key)), support.get(key, 0), n / total)
             for key, n in reachable.items() if support.get(key, 0) < enough]
    return sorted(found, key=lambda g: (-g.share, g.support))


def total_variation(p: Mapping[str, float], q: Mapping[str, float]) -> float:
    keys = set(p) | set(q)
    return 0.5 * float(np.sum([abs(p.get(k, 0.0) - q.get(k, 0.0)) for k in keys]))


def coverage_gaps(activity_name: str, facility: Path, demos: Any, games: int = 10) -> list[Any]:
    """The reachable situations taught fewer than twice (``tangy coverage``), for a caller that
    runs it in a process of its own (the app's pool): its simulated games must not touch the
    teaching session's blackboard, which py_trees keeps per process."""
    registry = load_plugins()
    activity = facility_activity(registry, activity_name, facility)
    return gaps(demos, reachable_states(activity, registry, demos, games=games))
