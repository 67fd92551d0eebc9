"""Bingo cards and what a card's markers say about its player (Sect. 4.4.2).

:func:`read_card` is the comparison the robot makes once it knows which squares are marked:
marked numbers against called numbers and the active pattern. The simulation uses it on the
ground truth; a vision driver uses it on the markers it found.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from tangy_plugins.activities.bingo.numbers import FREE, column_range, labels
from tangy_plugins.activities.bingo.patterns import Cell, Pattern

CARD_STATES = ("occluded", "bingo", "incorrectly_marked", "missing_numbers", "correct")


@dataclass(frozen=True)
class BingoCard:
    """5x5 numbers by (row, column); the centre is the free square."""

    id: str
    grid: tuple[tuple[int, ...], ...]

    @classmethod
    def generate(cls, card_id: str, rng: np.random.Generator) -> BingoCard:
        columns = [rng.choice(np.array(column_range(c)), size=5, replace=False).tolist() for c in range(5)]
        columns[2][2] = FREE
        return cls(card_id, tuple(tuple(int(columns[c][r]) for c in range(5)) for r in range(5)))

    @property
    def numbers(self) -> frozenset[int]:
        return frozenset(n for row in self.grid for n in row if n != FREE)

    def cell(self, number: int) -> Cell:
        for r, row in enumerate(self.grid):
            if number in row:
                return (r, row.index(number))
        raise KeyError(number)

    def cells(self, numbers: Iterable[int]) -> set[Cell]:
        return {self.cell(n) for n in numbers if n in self.numbers} | {(2, 2)}


@dataclass(frozen=True)
class CardReading:
    state: str
    wrong: tuple[int, ...] = ()
    missing: tuple[int, ...] = ()

    def details(self) -> dict[str, list[str]]:
        return {"wrong": labels(self.wrong), "missing": labels(self.missing)}


def read_card(card: BingoCard, marked: Iterable[int], called: Iterable[int], pattern: Pattern) -> CardReading:
    """The card's state: a win first, then markers on numbers not called, then called numbers
    left unmarked, else correct so far."""
    called = set(called)
    marked_here = set(marked) & card.numbers
    wrong = tuple(sorted(marked_here - called))
    missing = tuple(sorted((card.numbers & called) - marked_here))
    if pattern.satisfied(card.cells(marked_here & called)):
        return CardReading("bingo", wrong, missing)
    if wrong:
        return CardReading("incorrectly_marked", wrong, missing)
    if missing:
        return CardReading("missing_numbers", wrong, missing)
    return CardReading("correct")
