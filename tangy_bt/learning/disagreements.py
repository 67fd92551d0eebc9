"""Pooling several teachers (the paper pooled five caregivers) and seeing where they differ."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.world import Schema


@dataclass(frozen=True)
class Disagreement:
    state: dict[str, str]
    by_teacher: dict[str, dict[str, float]]  # teacher -> behavior -> share of that teacher's pairs
    counts: dict[str, int]


def disagreements(store: DemonstrationStore, schema: Schema) -> list[Disagreement]:
    """World states demonstrated by two or more teachers whose choices were not the same."""
    per_state: dict[tuple[str, ...], dict[str, Counter[str]]] = {}
    for pair in store.pairs(schema.activity):
        per_state.setdefault(schema.key(pair.state), {}).setdefault(pair.teacher, Counter())[pair.behavior] += 1
    found = []
    for key, teachers in per_state.items():
        if len(teachers) < 2:
            continue
        shares = {t: {b: n / sum(c.values()) for b, n in sorted(c.items())} for t, c in sorted(teachers.items())}
        if len({tuple(sorted(s.items())) for s in shares.values()}) > 1:
            found.append(Disagreement(dict(zip(schema.feature_names, key)), shares,
                                      {t: sum(c.values()) for t, c in teachers.items()}))
    return sorted(found, key=lambda d: -sum(d.counts.values()))
