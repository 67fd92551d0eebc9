"""The Bingo engine: the caller, the cards, and what each behavior does to the game.

Nothing here decides what the robot does next; that is the learned policy's job. The engine
only fills a chosen behavior in (the next number, the player's wrong or missing numbers, where
that player sits) and applies its effect once the robot has carried it out.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from tangy_bt.activity import Game, NotApplicable
from tangy_bt.behavior import BehaviorSpec, Command, join_labels
from tangy_bt.errors import TangyError
from tangy_bt.events import EventLog
from tangy_bt.sim.room import FRONT, SimRoom
from tangy_bt.world import WorldState
from tangy_plugins.activities.bingo.card import BingoCard
from tangy_plugins.activities.bingo.numbers import BALLS, label
from tangy_plugins.activities.bingo.patterns import Pattern
from tangy_plugins.activities.bingo.residents import BingoResident, ResidentProfile

#: What a card in view must show for a card behavior to make sense (celebrating a card that has
#: not won would be a false win in front of the residents).
NEEDS_CARD: dict[str, Callable[[str | None, Mapping[str, Any]], bool]] = {
    "celebrate": lambda state, details: state == "bingo",
    "ask_remove_markers": lambda state, details: bool(details.get("wrong")),
    "ask_mark_missing": lambda state, details: bool(details.get("missing")),
}


class BingoGame(Game):
    def __init__(self, *, room: SimRoom, players: int, rng: np.random.Generator, events: EventLog,
                 pattern: Pattern, behaviors: Mapping[str, BehaviorSpec], staged: bool = False) -> None:
        self.room = room
        self.events = events
        self.pattern = pattern
        self.behaviors = dict(behaviors)
        self._balls = [int(b) for b in rng.permutation(np.array(BALLS))]
        self.called: list[int] = []
        self.winner: BingoResident | None = None
        self.goodbye_said = False
        self.residents = [
            BingoResident(index=i, position=room.seats[i], card=BingoCard.generate(f"card-{i + 1}", rng),
                          profile=ResidentProfile.draw(rng), rng=rng, game=self, autonomous=not staged)
            for i in range(players)
        ]
        for resident in self.residents:
            room.seat(resident)
        self._help_seen: set[str] = set()
        self._cards_seen: dict[str, tuple[Any, ...]] = {}

    @property
    def participants(self) -> list[BingoResident]:  # type: ignore[override]
        return self.residents

    # outcome ---------------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        return self.goodbye_said

    @property
    def succeeded(self) -> bool:
        return self.goodbye_said and self.winner is not None

    @property
    def outcome(self) -> str:
        if self.succeeded:
            assert self.winner is not None
            return f"{self.winner.name} won after {len(self.called)} numbers; the win was celebrated and goodbye said"
        if self.goodbye_said:
            return f"goodbye was said after {len(self.called)} numbers, but no win was celebrated"
        return f"the game is still going after {len(self.called)} numbers"

    def activity_state(self) -> dict[str, Any]:
        return {"called": list(self.called), "pattern": self.pattern.name,
                "winner": self.winner.id if self.winner else None}

    # perception events -----------------------------------------------------------------
    def observe(self, world: WorldState) -> None:
        for user in world.users:
            if user.help_requested and user.id not in self._help_seen:
                resident = self.resident(user.id)
                self.events.emit(world.t, "help", user=user.id, name=user.name, seat=resident.seat)
            if user.activity_state is not None:
                details = user.details
                seen = (user.activity_state, tuple(details.get("wrong", ())), tuple(details.get("missing", ())))
                if self._cards_seen.get(user.id) != seen:
                    self.events.emit(world.t, "card", user=user.id, name=user.name, state=seen[0],
                                     wrong=list(seen[1]), missing=list(seen[2]))
                self._cards_seen[user.id] = seen
            else:
                self._cards_seen.pop(user.id, None)
        self._help_seen = {u.id for u in world.users if u.help_requested}

    def resident(self, user_id: str) -> BingoResident:
        for resident in self.residents:
            if resident.id == user_id:
                return resident
        raise KeyError(user_id)

    # teaching -------------------------------------------------------------------------
    scenarios = {
        "press_help": "the player presses the help button and holds the card up",
        "clear_help": "the player's question is answered: help light off, card down",
        "mark_called": "the player marks every called number on the card",
        "mark_uncalled": "the player marks a number that has not been called",
        "miss_called": "the player takes the marker off a called number",
        "hide_card": "the player holds the card out of the robot's view",
        "show_card": "the player holds the card where the robot can see it",
        "get_bingo": "the player completes the pattern (its numbers count as called)",
    }

    def stage(self, scenario: str, user: str | None = None) -> None:
        if scenario not in self.scenarios:
            raise TangyError(f"no Bingo scenario {scenario!r}; scenarios: {', '.join(self.scenarios)}")
        ids = [r.id for r in self.residents]
        if user is None or user not in ids:
            raise TangyError(f"scenario {scenario} needs a player: one of {', '.join(ids)}")
        resident = self.resident(user)
        called = set(self.called)
        if scenario == "press_help":
            resident.card_hidden = False
            self.room.press_help(resident.id)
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
        elif scenario in ("hide_card", "show_card"):
            resident.card_hidden = scenario == "hide_card"
        else:
            self._stage_bingo(resident)

    def _stage_bingo(self, resident: BingoResident) -> None:
        """Complete the group of cells closest to done; its numbers count as called."""
        called = set(self.called)
        group = min(self.pattern.groups, key=lambda g: sum(
            1 for (r, c) in g if resident.card.grid[r][c] not in called and (r, c) != (2, 2)))
        for r, c in group:
            number = resident.card.grid[r][c]
            if (r, c) == (2, 2):
                continue
            if number not in called:
                self._balls.remove(number)
                self.called.append(number)
            resident.marked.add(number)

    # behaviors -------------------------------------------------------------------------
    def bind(self, behavior: str, world: WorldState) -> Command:
        spec = self.behaviors[behavior]
        focus = world.user(world.robot.user) if world.robot.user else None
        if behavior == "call_number":
            if not self._balls:
                raise NotApplicable("all 75 numbers have been called")
            number = self._balls.pop()
            return Command.from_spec(spec, values={"number": label(number), "value": number})
        if behavior == "navigate_to_player":
            waiting = [u for u in world.help_queue if focus is None or u != focus.id]
            if not waiting:
                raise NotApplicable("nobody else is asking for help")
            target = self.resident(waiting[0])
            return Command.from_spec(spec, target=self.room.approach_point(target.id), user=target.id,
                                     user_name=target.name)
        if behavior == "navigate_to_front":
            if focus is None and world.robot.position == FRONT:
                raise NotApplicable("already at the front")
            return Command.from_spec(spec, target=FRONT)
        if behavior == "say_goodbye" and self.winner is None:
            raise NotApplicable("nobody has won yet")
        needs_card = NEEDS_CARD.get(behavior)
        if needs_card is not None:
            if focus is None or not needs_card(focus.activity_state, focus.details):
                raise NotApplicable(f"no card in view that calls for {behavior}")
        elif behavior == "ask_show_card" and (focus is None or focus.activity_state is not None):
            raise NotApplicable("no hidden card to ask for")
        values: dict[str, Any] = {}
        if focus is not None:
            key = {"ask_remove_markers": "wrong", "ask_mark_missing": "missing"}.get(behavior)
            if key:
                values["numbers"] = join_labels(focus.details.get(key, []))
        return Command.from_spec(spec, values=values, user=focus.id if focus else None,
                                 user_name=focus.name if focus else None)

    def started(self, command: Command) -> None:
        number = command.details.get("value")
        if command.behavior == "call_number" and number is not None:
            self.called.append(number)
            self.events.emit(self.room.clock.now(), "call", number=label(number), value=number,
                             count=len(self.called))

    def interrupted(self, command: Command) -> None:
        number = command.details.get("value")
        if command.behavior == "call_number" and number is not None:
            self.called.remove(number)  # not heard to the end: it will be called again
            self._balls.append(number)

    def completed(self, command: Command) -> None:
        name = command.behavior
        focus = self.resident(command.user) if command.user else None
        now = self.room.clock.now()
        if name == "call_number" and "value" in command.details:
            for resident in self.residents:
                resident.hear(command.details["value"])
        elif name == "say_goodbye":
            self.goodbye_said = True
            outcome = "win" if self.winner else "no_win"
            self.events.emit(now, "end", outcome=outcome, winner=self.winner.name if self.winner else None,
                             calls=len(self.called), message=self.outcome)
        elif name == "encourage" and focus is None:
            for resident in self.residents:
                resident.encouraged()
        elif focus is None or name.startswith("navigate"):
            return
        elif name == "celebrate":
            if focus.reading().state == "bingo" and self.winner is None:
                self.winner = focus
                self.events.emit(now, "win", user=focus.id, name=focus.name, pattern=self.pattern.name,
                                 calls=len(self.called))
        elif name == "ask_show_card":
            focus.show_card()
        elif name == "ask_mark_missing":
            focus.mark_missing()
        elif name == "ask_remove_markers":
            focus.remove_wrong()
        elif focus.requesting_help:
            focus.done_with_help()
