"""Winning patterns. Homes play many variants (the paper counts 24 in four facilities), so a
pattern is data: a set of alternative cell groups, any one of which completed wins."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

Cell = tuple[int, int]


@dataclass(frozen=True)
class Pattern:
    name: str
    description: str
    groups: tuple[frozenset[Cell], ...]

    def satisfied(self, covered: Iterable[Cell]) -> bool:
        covered = set(covered)
        return any(group <= covered for group in self.groups)


ROWS = [frozenset((r, c) for c in range(5)) for r in range(5)]
COLUMNS = [frozenset((r, c) for r in range(5)) for c in range(5)]
DIAGONALS = [frozenset((i, i) for i in range(5)), frozenset((i, 4 - i) for i in range(5))]


PATTERNS: dict[str, Pattern] = {
    p.name: p
    for p in (
        Pattern("line", "any full row, column or diagonal", tuple(ROWS + COLUMNS + DIAGONALS)),
        Pattern("four_corners", "the four corner squares",
                (frozenset({(0, 0), (0, 4), (4, 0), (4, 4)}),)),
        Pattern("x", "both diagonals", (DIAGONALS[0] | DIAGONALS[1],)),
        Pattern("blackout", "every square on the card", (frozenset((r, c) for r in range(5) for c in range(5)),)),
    )
}
