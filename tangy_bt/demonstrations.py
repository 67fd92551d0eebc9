"""Demonstrations: (world state, behavior) pairs and how many times each was shown.

Training only depends on the counts, never on the order the pairs arrived in, so the same
demonstrations always give the same forest for a seed however they were stored or imported.
"""

from __future__ import annotations

import csv
import hashlib
import json
from collections import Counter
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

from tangy_bt.errors import SchemaError, TangyError
from tangy_bt.world import Schema

#: Columns a demonstrations file may carry besides the features, ``behavior`` and ``count``.
INFORMATIVE_COLUMNS = ("table_row", "teacher", "session", "t")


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


def read_csv(path: Path, schema: Schema) -> Demonstrations:
    """Read a CSV of pairs; a bad row is refused with its line, column and the allowed values."""
    try:
        handle = open(path, newline="", encoding="utf-8")
    except OSError as exc:
        raise TangyError(f"cannot read demonstrations {path}: {exc.strerror}") from None
    with handle:
        rows = list(csv.DictReader(line for line in handle if not line.startswith("#")))
    if not rows:
        raise TangyError(f"{path} holds no demonstrations")
    needed = [*schema.feature_names, "behavior"]
    missing = [c for c in needed if c not in rows[0]]
    if missing:
        raise TangyError(f"{path}: missing column(s) {', '.join(missing)}")
    allowed = {*needed, "count", *INFORMATIVE_COLUMNS}
    extra = [c for c in rows[0] if c not in allowed]
    if extra:
        raise TangyError(
            f"{path}: unknown column(s) {', '.join(extra)}; features are {', '.join(schema.feature_names)}"
        )
    pairs = []
    for line, row in enumerate(rows, start=2):
        try:
            state = {name: row[name] for name in schema.feature_names}
            count = int(row.get("count") or 1)
            pairs.append((schema.validate(state), schema.check_behavior(row["behavior"]), count))
        except (SchemaError, ValueError) as exc:
            raise TangyError(f"{path}, line {line}: {exc}") from None
    return Demonstrations.from_pairs(schema, pairs)
