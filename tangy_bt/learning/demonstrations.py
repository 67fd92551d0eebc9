"""Demonstrations: (world state, behavior) pairs and how many times each was shown.

Training only depends on the counts, never on the order the pairs arrived in, so the same
demonstrations always give the same forest for a seed however they were stored or imported.
"""

from __future__ import annotations

import hashlib
import json
from collections import Counter
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from tangy_bt.errors import SchemaError
from tangy_bt.learning import files as demo_files
from tangy_bt.world import Schema


@dataclass(frozen=True)
class Demonstrations:
    """Counts of (state, behavior) pairs under one schema."""

    schema: Schema
    counts: Mapping[tuple[tuple[str, ...], str], int]

    @classmethod
    def from_pairs(
        cls, schema: Schema, pairs: Iterable[tuple[Mapping[str, str], str, int]]
    ) -> Demonstrations:
        counts: Counter[tuple[tuple[str, ...], str]] = Counter()
        for state, behavior, count in pairs:
            if count < 1:
                raise SchemaError(f"a demonstration count must be at least 1, not {count}")
            counts[(schema.key(state), schema.check_behavior(behavior))] += count
        return cls(schema, dict(counts))

    def __len__(self) -> int:
        return sum(self.counts.values())

    def canonical(self) -> list[tuple[dict[str, str], str, int]]:
        """Pairs in a fixed order (schema value order, then behavior order)."""
        schema = self.schema
        index = [{v: i for i, v in enumerate(f.values)} for f in schema.features]

        def order(item: tuple[tuple[tuple[str, ...], str], int]) -> tuple[int, ...]:
            (key, behavior), _ = item
            return (*(index[i][v] for i, v in enumerate(key)), schema.behaviors.index(behavior))

        return [
            (dict(zip(schema.feature_names, key)), behavior, n)
            for (key, behavior), n in sorted(self.counts.items(), key=order)
        ]

    def expanded(self) -> Iterator[tuple[dict[str, str], str]]:
        for state, behavior, n in self.canonical():
            for _ in range(n):
                yield state, behavior

    def by_state(self) -> dict[tuple[str, ...], Counter[str]]:
        grouped: dict[tuple[str, ...], Counter[str]] = {}
        for (key, behavior), n in self.counts.items():
            grouped.setdefault(key, Counter())[behavior] += n
        return grouped

    def digest(self) -> str:
        """SHA-256 of the canonical pairs: identifies the training data in a policy file."""
        text = json.dumps([[s, b, n] for s, b, n in self.canonical()], sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    def to_records(self) -> list[dict[str, object]]:
        return [{"state": s, "behavior": b, "count": n} for s, b, n in self.canonical()]


def read_file(path: Path, schema: Schema, teachers: Sequence[str] | None = None) -> Demonstrations:
    """Demonstrations from a .csv or .jsonl file (see :mod:`tangy_bt.learning.files`), optionally
    only those of some teachers."""
    rows = [r for r in demo_files.read(path, schema) if not teachers or r.teacher in teachers]
    return Demonstrations.from_pairs(schema, [(r.state, r.behavior, r.count) for r in rows])
