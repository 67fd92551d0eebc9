"""The numbers the command line takes, as argparse types: one place decides what a seed, a count
or a duration may be, so a bad value is argparse's own one line on every command.

``float("nan")``, ``float("inf")`` and ``int("9" * 5000)`` are all Python numbers: each type
here refuses them (and values outside its bounds) instead of letting them reach a game, a
forest or an allocation. Every type carries its ``minimum`` and ``maximum``, so the tests can
walk the parser and check each numeric flag against its own bounds.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

#: numpy's and scikit-learn's seeds are unsigned 32-bit numbers.
SEED_MAX = 2**32 - 1
#: The largest integer SQLite stores: no count or row number is larger.
WHOLE_MAX = 2**63 - 1
#: No activity seats more (each activity then checks its own range).
PLAYERS_MAX = 12
#: Longer than any number a person types: refused before int() or float() reads it.
_LONGEST = 40


class NumberType:
    """An argparse ``type=``: parses one kind of number and keeps it within its bounds."""

    def __init__(self, parse: Callable[[str], float], what: str, minimum: float, maximum: float, *,
                 above_minimum: bool = False) -> None:
        self.parse, self.what, self.minimum, self.maximum = parse, what, minimum, maximum
        self.above_minimum = above_minimum
        self.__name__ = what  # argparse names the type in its own messages

    def describe(self) -> str:
        low = f"above {_shown(self.minimum)}" if self.above_minimum else f"from {_shown(self.minimum)}"
        return f"{self.what} {low} to {_shown(self.maximum)}"

    def __call__(self, text: str) -> float:
        shown = text if len(text) <= _LONGEST else f"{text[:_LONGEST]}..."
        try:
            if len(text) > _LONGEST:
                raise ValueError(text)
            value = self.parse(text.strip())
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be {self.describe()}, not {shown!r}") from None
        too_low = value <= self.minimum if self.above_minimum else value < self.minimum
        if not math.isfinite(value) or too_low or value > self.maximum:
            raise argparse.ArgumentTypeError(f"must be {self.describe()}, not {shown!r}")
        return value


def _shown(bound: float) -> str:
    return f"{bound:g}" if isinstance(bound, float) else str(bound)


def whole_number(minimum: int, maximum: int = WHOLE_MAX) -> NumberType:
    """A count or an index from ``minimum`` to ``maximum`` (inclusive)."""
    return NumberType(int, "a whole number", minimum, maximum)


def finite_float(minimum: float, maximum: float, *, above_minimum: bool = False) -> NumberType:
    """A measurement (seconds, metres, a factor): never NaN or infinite."""
    return NumberType(float, "a number", minimum, maximum, above_minimum=above_minimum)


seed = NumberType(int, "a whole number (a seed)", 0, SEED_MAX)
players = whole_number(1, PLAYERS_MAX)
#: A TCP port to listen on (0, "any free one", would print a wrong address).
port = whole_number(1, 65535)
positive_int = whole_number(1)
non_negative_int = whole_number(0)
