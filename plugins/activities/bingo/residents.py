"""Simulated residents: seeded people who mark their cards imperfectly and ask for help.

Profiles follow what the paper's scenarios need the robot to handle: some miss called numbers,
some mark numbers that were not called, some hold the card out of view, some press the help
button to have their card checked, and anyone who believes they have a Bingo asks for help.
They are part of the simulation (:class:`tangy_bt.sim.players.SimulatedGroup`): they sit
in the simulated room, hear what the robot says, and press the room's help buttons.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from tangy_bt.activity import Game, Player
from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError
from tangy_bt.sim.players import Scenario, SimulatedGroup
from tangy_plugins.activities.bingo.card import BingoCard, CardReading, read_card

if TYPE_CHECKING:
    from tangy_bt.sim.simulated_room import SimulatedRoom
    from tangy_plugins.activities.bingo.game import BingoGame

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


class BingoResident:
    def __init__(self, *, player: Player, profile: ResidentProfile, rng: np.random.Generator, room: SimulatedRoom,
                 autonomous: bool = True) -> None:
        self.player = player
        self.id, self.name, self.seat, self.position = player.id, player.name, player.seat, player.position
        self.profile = profile
        self.marked: set[int] = set()
        self.missed: set[int] = set()  # called numbers this resident knows they did not mark
        self.card_hidden = False
        #: Holding the card out for the robot because it asked (or the teacher staged it), help
        #: light on or not: "show your card" is answered by showing it.
        self.showing_card = False
        self.autonomous = autonomous  # False while a teacher stages what this resident does
        self.room = room
        self._rng = rng
        self.game: BingoGame | None = None

    @property
    def card(self) -> BingoCard:
        assert self.game is not None, "the resident has not been dealt a card yet"
        return self.game.cards[self.id]

    # what the robot can see -------------------------------------------------------------
    @property
    def holds_card_up(self) -> bool:
        """Where the robot's camera can see it: while asking for help or showing it when asked,
        unless hiding it."""
        return (self.requesting_help or self.showing_card) and not self.card_hidden

    @property
    def requesting_help(self) -> bool:
        return self.id in self.room.help_since

    def visible_state(self) -> tuple[str, dict[str, Any]] | None:
        """A resident holds the card up only while asking for help, and not if hiding it."""
        if not self.holds_card_up:
            return None
        reading = self.reading()
        return reading.state, reading.details()

    def reading(self) -> CardReading:
        """The ground truth of the card, as a perfect reader would see it."""
        assert self.game is not None
        return read_card(self.card, self.marked, self.game.called, self.game.pattern)

    # reacting to the game -------------------------------------------------------------
    def _later(self, callback: Any) -> None:
        self.room.clock.call_later(self._rng.uniform(*REACTION_SECONDS), callback)

    def hear(self, number: int) -> None:
        if not self.autonomous or self.game is None:
            return
        if number in self.card.numbers:
            if self._rng.random() >= self.profile.miss_rate:
                self._later(lambda: self.mark(number))
            elif self._rng.random() < self.profile.help_rate:
                self.missed.add(number)
                self._later(self.ask_for_help)  # "I missed that one - can you check my card?"
        if self._rng.random() < self.profile.false_mark_rate:
            uncalled = sorted(self.card.numbers - set(self.game.called) - self.marked)
            if uncalled:
                wrong = int(self._rng.choice(uncalled))
                self._later(lambda: self.mark(wrong))

    def mark(self, number: int) -> None:
        self.marked.add(number)
        if self.autonomous and self.believes_bingo():
            self.ask_for_help()  # "I think I have Bingo!"

    def believes_bingo(self) -> bool:
        assert self.game is not None
        return self.game.pattern.satisfied(self.card.cells(self.marked))

    def ask_for_help(self) -> None:
        """Press the button, if something is still amiss (a number missed, or a Bingo believed)."""
        assert self.game is not None
        amiss = self.believes_bingo() or bool(self.missed - self.marked)
        if self.requesting_help or self.game.finished or not amiss:
            return
        self.card_hidden = self._rng.random() < self.profile.hide_card_rate
        self.room.press_help(self.id)

    def show_card(self) -> None:
        self.card_hidden = False
        self.showing_card = True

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
        self.room.clear_help(self.id)
        self.card_hidden = self.showing_card = False
        if self.autonomous and self.believes_bingo():
            self._later(self.ask_for_help)


#: What a resident at whose seat the robot stands does when it finishes a behavior.
AT_SEAT_REACTIONS = {
    "ask_show_card": BingoResident.show_card,
    "ask_mark_missing": BingoResident.mark_missing,
    "ask_remove_markers": BingoResident.remove_wrong,
}


class BingoResidents(SimulatedGroup):
    """Everyone at the tables; a teacher stages scenarios on them when ``staged``."""

    scenarios = {
        "press_help": Scenario("the player presses the help button and holds the card up"),
        "clear_help": Scenario("the player's question is answered: help light off, card down"),
        "mark_called": Scenario("the player marks every called number on the card",
                                label="Mark the called numbers"),
        "mark_uncalled": Scenario("the player marks a number that has not been called",
                                  label="Mark a number not called"),
        "miss_called": Scenario("the player takes the marker off a called number", label="Unmark a called number"),
        "hide_card": Scenario("the player holds the card out of the robot's view"),
        "show_card": Scenario("the player holds the card where the robot can see it"),
        "get_bingo": Scenario("the player completes the pattern (its numbers count as called)", label="Get Bingo"),
    }

    def __init__(self, *, players: int, rng: np.random.Generator, staged: bool) -> None:
        self.count = players
        self.rng = rng
        self.staged = staged
        self.residents: list[BingoResident] = []
        self.game: BingoGame | None = None

    def take_seats(self, room: SimulatedRoom) -> Sequence[Player]:
        for player in room.people:
            self.residents.append(BingoResident(player=player, profile=ResidentProfile.draw(self.rng), rng=self.rng,
                                                room=room, autonomous=not self.staged))
        return [r.player for r in self.residents]

    def join(self, game: Game) -> None:
        self.game = game  # type: ignore[assignment]
        for resident in self.residents:
            resident.game = self.game

    def resident(self, user_id: str) -> BingoResident:
        for resident in self.residents:
            if resident.id == user_id:
                return resident
        raise KeyError(user_id)

    def robot_completed(self, command: Command) -> None:
        name = command.behavior
        focus = self.resident(command.player) if command.player else None
        if name == "call_number" and "value" in command.details:
            for resident in self.residents:
                resident.hear(command.details["value"])
        elif name == "encourage" and focus is None:
            for resident in self.residents:
                resident.encouraged()
        elif focus is None or name.startswith("navigate") or name == "celebrate":
            return
        elif name in AT_SEAT_REACTIONS:
            AT_SEAT_REACTIONS[name](focus)
        elif focus.requesting_help:
            focus.done_with_help()

    # teaching -------------------------------------------------------------------------
    def stage(self, scenario: str, user: str | None = None) -> None:
        assert user is not None  # the teaching session checked it: every scenario takes a player
        resident = self.resident(user)
        game = self.game
        assert game is not None
        called = set(game.called)
        if scenario == "press_help":
            resident.card_hidden = False
            self.residents[0].room.press_help(resident.id)
        elif scenario == "clear_help":
            resident.done_with_help()
        elif scenario == "mark_called":
            resident.marked |= resident.card.numbers & called
        elif scenario == "mark_uncalled":
            uncalled = sorted(resident.card.numbers - called - resident.marked)
            if not uncalled:
                raise TangyError(f"{resident.name}'s card has no uncalled number left to mark")
            resident.marked.add(uncalled[0])
        elif scenario == "miss_called":
            marked_called = sorted(resident.marked & called)
            if not marked_called:
                raise TangyError(f"{resident.name} has no marked called number to take off: call and mark some first")
            resident.marked.discard(marked_called[-1])
        elif scenario == "show_card":
            resident.show_card()
        elif scenario == "hide_card":
            resident.card_hidden = True
        else:
            self._stage_bingo(resident)

    def _stage_bingo(self, resident: BingoResident) -> None:
        """Complete the group of cells closest to done; its numbers count as called."""
        game = self.game
        assert game is not None
        called = set(game.called)
        group = min(game.pattern.groups, key=lambda g: sum(
            1 for (r, c) in g if resident.card.grid[r][c] not in called and (r, c) != (2, 2)))
        for r, c in group:
            number = resident.card.grid[r][c]
            if (r, c) == (2, 2):
                continue
            if number not in called:
                game.balls.remove(number)
                game.called.append(number)
            resident.marked.add(number)
