"""What a supervising caregiver answers about a draw, as a type rather than a word.

A review's answer used to be the strings ``go``/``wait``/``skip`` or a behavior's name, so a
facility that created a behavior named "Wait" (``wait``) would have stalled supervision the
moment a caregiver picked it, and such names had to be refused. A :class:`Verdict` and an
:class:`Instead` cannot be mistaken for one another, whatever the behaviors are called.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from tangy_bt.learning.decision import Decision


class Verdict(enum.Enum):
    """The caregiver's answer about the drawn behavior itself."""

    GO = "let go"
    WAIT = "wait"
    SKIP = "skip"


@dataclass(frozen=True)
class Instead:
    """The caregiver picked another behavior to start in the drawn one's place."""

    behavior: str


Answer = Verdict | Instead
#: The tree's question while a draw waits: the decision -> the answer.
Review = Callable[["Decision"], Answer]


def summary_line(tally: Mapping[str, Any]) -> str:
    """A supervised game's tally in a line: "asked 31 times, 24 let go, 5 skipped, 2 replaced"."""
    asked = tally.get("asked", 0)
    line = (f"asked {asked} time{'' if asked == 1 else 's'}, {tally.get('let_go', 0)} let go, "
            f"{tally.get('skipped', 0)} skipped, {tally.get('replaced', 0)} replaced")
    extra = [f"{tally[k]} {words}" for k, words in (("untaught_answered", "untaught answered"),
                                                     ("unanswered", "untaught unanswered"),
                                                     ("went_ahead", "went ahead without asking")) if tally.get(k)]
    return ", ".join([line, *extra])
