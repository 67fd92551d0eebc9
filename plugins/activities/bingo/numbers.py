"""The 75 Bingo balls: B 1-15, I 16-30, N 31-45, G 46-60, O 61-75."""

from __future__ import annotations

from collections.abc import Iterable

LETTERS = "BINGO"
BALLS = tuple(range(1, 76))
FREE = 0  # the free centre square


def column_range(column: int) -> range:
    return range(column * 15 + 1, column * 15 + 16)


def label(number: int) -> str:
    """B-12 style, as the robot calls it and shows it on the tablet."""
    if number not in BALLS:
        raise ValueError(f"{number} is not a Bingo ball (1-75)")
    return f"{LETTERS[(number - 1) // 15]}-{number}"


def labels(numbers: Iterable[int]) -> list[str]:
    return [label(n) for n in sorted(numbers)]
