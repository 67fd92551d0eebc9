"""Simulated residents: seeded people who mark their cards imperfectly and ask for help.

Profiles follow what the paper's scenarios need the robot to handle: some miss called numbers,
some mark numbers that were not called, some hold the card out of view, some press the help
button to have their card checked, and anyone who believes they have a Bingo asks for help.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from tangy_bt.activity import Participant
from tangy_bt.world import Position
from tangy_plugins.activities.bingo.card import BingoCard, CardReading, read_card

if TYPE_CHECKING:
    from tangy_plugins.activities.bingo.game import BingoGame

NAMES = ("Margaret", "Harold", "Dorothy", "Walter", "Betty", "Frank",
         "Joan", "Albert", "Irene", "George", "Edith", "Stanley")
REACTION_SECONDS = (2.0, 8.0)


@dataclass(frozen=True)
class ResidentProfile:
    miss_rate: float  # chance of not marking a called number that is on the card
    false_mark_rate: float  # chance, per call, of marking a number that was not called
    hide_card_rate: float  # chance of holding the card out of the robot's view when it comes
    help_rate: float  # chance of noticing a number they missed and pressing the help button
    recheck_rate: float  # chance of catching up on missed numbers when the robot encourages

    @classmethod
    def draw(cls, rng: np.random.Generator) -> ResidentProfile:
        return cls(
            miss_rate=float(rng.choice([0.0, 0.0, 0.1, 0.25])),
            false_mark_rate=float(rng.choice([0.0, 0.0, 0.0, 0.03])),
            hide_card_rate=float(rng.choice([0.0, 0.0, 0.0, 0.7])),
            help_rate=float(rng.choice([0.2, 0.5, 0.8])),
            recheck_rate=float(rng.uniform(0.3, 0.9)),
        )


class BingoResident(Participant):
    def __init__(self, *, index: int, position: Position, card: BingoCard, profile: ResidentProfile,
                 rng: np.random.Generator, game: BingoGame, autonomous: bool = True) -> None:
        self.id = f"p{index + 1}"
        self.name = NAMES[index % len(NAMES)] if index < len(NAMES) else f"Player {index + 1}"
        self.seat = index + 1
        self.position = position
        self.card = card
        self.profile = profile
        self.marked: set[int] = set()
        self.missed: set[int] = set()  # called numbers this resident knows they did not mark
        self.card_hidden = False
        self.autonomous = autonomous  # False while a teacher stages what this resident does
        self._rng = rng
        self._game = game

    # what the robot can see -------------------------------------------------------------
    @property
    def game(self) -> BingoGame:
        return self._game

    @property
    def holds_card_up(self) -> bool:
        """Where the robot's camera can see it: while asking for help, unless hiding it."""
        return self.requesting_help and not self.card_hidden

    @property
    def requesting_help(self) -> bool:
        return self.id in self._game.room.help_since

    def visible_state(self) -> tuple[str, Mapping[str, Any]] | None:
        """A resident holds the card up only while asking for help, and not if hiding it."""
        if not self.holds_card_up:
            return None
        reading = self.reading()
        return reading.state, reading.details()

    def reading(self) -> CardReading:
        """The ground truth of the card, as a perfect reader would see it."""
        return read_card(self.card, self.marked, self._game.called, self._game.pattern)

    # reacting to the game -------------------------------------------------------------
    def _later(self, callback: Any) -> None:
        self._game.room.clock.call_later(self._rng.uniform(*REACTION_SECONDS), callback)

    def hear(self, number: int) -> None:
        if not self.autonomous:
            return
        if number in self.card.numbers:
            if self._rng.random() >= self.profile.miss_rate:
                self._later(lambda: self.mark(number))
            elif self._rng.random() < self.profile.help_rate:
                self.missed.add(number)
                self._later(self.ask_for_help)  # "I missed that one - can you check my card?"
        if self._rng.random() < self.profile.false_mark_rate:
            uncalled = sorted(self.card.numbers - set(self._game.called) - self.marked)
            if uncalled:
                wrong = int(self._rng.choice(uncalled))
                self._later(lambda: self.mark(wrong))

    def mark(self, number: int) -> None:
        self.marked.add(number)
        if self.autonomous and self.believes_bingo():
            self.ask_for_help()  # "I think I have Bingo!"

    def believes_bingo(self) -> bool:
        return self._game.pattern.satisfied(self.card.cells(self.marked))

    def ask_for_help(self) -> None:
        """Press the button, if something is still amiss (a number missed, or a Bingo believed)."""
        amiss = self.believes_bingo() or bool(self.missed - self.marked)
        if self.requesting_help or self._game.finished or not amiss:
            return
        self.card_hidden = self._rng.random() < self.profile.hide_card_rate
        self._game.room.press_help(self.id)

    def show_card(self) -> None:
        self.card_hidden = False

    def mark_missing(self) -> None:
        for number in self.reading().missing:
            self.marked.add(number)
        self.done_with_help()

    def remove_wrong(self) -> None:
        self.marked -= set(self.reading().wrong)
        self.done_with_help()

    def encouraged(self) -> None:
        """Checks the card again, unless already waiting for the robot to check it."""
        if self.autonomous and not self.requesting_help and self._rng.random() < self.profile.recheck_rate:
            for number in self.reading().missing:
                self.mark(number)

    def done_with_help(self) -> None:
        """The question is answered: card back on the table, help light off."""
        self._game.room.clear_help(self.id)
        self.card_hidden = False
        if self.autonomous and self.believes_bingo():
            self._later(self.ask_for_help)
