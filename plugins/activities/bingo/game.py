"""The Bingo engine: the caller, the cards, and what each behavior does to the game.

Nothing here decides what the robot does next; that is the learned policy's job. The engine
only fills a chosen behavior in (the next number, the player's wrong or missing numbers, whom
to go to) and applies its effect once the robot has carried it out. It knows the players and
their cards, never the people themselves: what a card shows comes from the robot's percepts,
so the same engine runs in the simulated room and in a real one.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from tangy_bt.activity import Game, NotApplicable, Player
from tangy_bt.behavior import BehaviorSpec, Command, join_labels
from tangy_bt.events import EventLog
from tangy_bt.help_requests import HelpRequests
from tangy_bt.runtime.clock import Clock
from tangy_bt.world import PlayerState, RobotState, WorldState
from tangy_plugins.activities.bingo.card import BingoCard
from tangy_plugins.activities.bingo.numbers import BALLS, label
from tangy_plugins.activities.bingo.patterns import Pattern

#: What a card in view must show for a card behavior to make sense (celebrating a card that has
#: not won would be a false win in front of the residents).
NEEDS_CARD: dict[str, Callable[[str | None, Mapping[str, Any]], bool]] = {
    "celebrate": lambda state, details: state == "bingo",
    "ask_remove_markers": lambda state, details: bool(details.get("wrong")),
    "ask_mark_missing": lambda state, details: bool(details.get("missing")),
}


class BingoGame(Game):
    def __init__(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 pattern: Pattern, behaviors: Mapping[str, BehaviorSpec]) -> None:
        self.players = list(players)
        self.events = events
        self.clock = clock
        self.pattern = pattern
        self.behaviors = dict(behaviors)
        self.balls = [int(b) for b in rng.permutation(np.array(BALLS))]
        self.cards = {p.id: BingoCard.generate(f"card-{i + 1}", rng) for i, p in enumerate(self.players)}
        self.called: list[int] = []
        #: The numbers the room heard called, each once, in order: what the result counts, as the
        #: caregiver heard it. A call cut short (a pause, the emergency stop) had begun aloud, so it
        #: counts, though it leaves ``called`` (the cards') until it is called again, to the end.
        self.heard: list[int] = []
        self.winner: Player | None = None
        self.goodbye_said = False
        self.help = HelpRequests(events, self.players)
        self._cards_seen: dict[str, tuple[Any, ...]] = {}

    def player(self, user_id: str) -> Player:
        for p in self.players:
            if p.id == user_id:
                return p
        raise KeyError(user_id)

    # outcome ---------------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        return self.goodbye_said

    @property
    def succeeded(self) -> bool:
        return self.goodbye_said and self.winner is not None

    @property
    def outcome(self) -> str:
        called = "1 number" if len(self.heard) == 1 else f"{len(self.heard)} numbers"
        if self.succeeded:
            assert self.winner is not None
            return f"{self.winner.name} won after {called}; the win was celebrated and goodbye said"
        if self.goodbye_said:
            return f"goodbye was said after {called}, but no win was celebrated"
        return f"nobody had won yet, after {called}"

    def activity_state(self) -> dict[str, Any]:
        return {"called": list(self.called), "pattern": self.pattern.name,
                "winner": self.winner.id if self.winner else None}

    # perception ------------------------------------------------------------------------
    def world_state(self, t: float, robot: RobotState, percepts: Mapping[str, Any]) -> WorldState:
        """Help lights (``help_requests``: since when each player asks) and the cards in view
        (``user_view``: each seen card's state and its wrong or missing numbers)."""
        in_view = percepts["user_view"]
        users = []
        for p in self.players:
            seen = in_view.get(p.id)
            users.append(PlayerState(id=p.id, name=p.name, activity_state=seen[0] if seen else None,
                                   help_since=self.help.since(percepts, p.id), position=p.position,
                                   details=seen[1] if seen else {}))
        return WorldState(t=t, robot=robot, players=tuple(users), activity=self.activity_state())

    def observe(self, world: WorldState) -> None:
        self.help.observe(world)
        for user in world.players:
            if user.activity_state is not None:
                details = user.details
                seen = (user.activity_state, tuple(details.get("wrong", ())), tuple(details.get("missing", ())))
                if self._cards_seen.get(user.id) != seen:
                    self.events.emit(world.t, "card", user=user.id, name=user.name, state=seen[0],
                                     wrong=list(seen[1]), missing=list(seen[2]))
                self._cards_seen[user.id] = seen
            else:
                self._cards_seen.pop(user.id, None)

    # behaviors -------------------------------------------------------------------------
    def bind(self, behavior: str, world: WorldState) -> Command:
        spec = self.behaviors[behavior]
        if (helping := self.help.bind(behavior, spec, world)) is not None:
            return helping
        focus = world.focus
        if behavior == "call_number":
            if not self.balls:
                raise NotApplicable("all 75 numbers have been called")
            number = self.balls[-1]  # drawn when the call starts: a bind changes nothing (supervision checks first)
            return Command.from_spec(spec, values={"number": label(number), "value": number})
        if behavior == "say_goodbye" and self.winner is None:
            raise NotApplicable("nobody has won yet")
        needs_card = NEEDS_CARD.get(behavior)
        if needs_card is not None:
            if focus is None or not needs_card(focus.activity_state, focus.details):
                raise NotApplicable("no card in view that calls for this")
        elif behavior == "ask_show_card" and (focus is None or focus.activity_state is not None):
            raise NotApplicable("no hidden card to ask for")
        return Command.from_spec(spec, values=_numbers_for(behavior, focus), player=focus.id if focus else None,
                                 player_name=focus.name if focus else None)

    def started(self, command: Command) -> None:
        number = command.details.get("value")
        if command.behavior == "call_number" and number is not None:
            self.balls.remove(number)
            self.called.append(number)
            if number not in self.heard:
                self.heard.append(number)
            self.events.emit(self.clock.now(), "call", number=label(number), value=number, count=len(self.called))

    def interrupted(self, command: Command) -> None:
        number = command.details.get("value")
        if command.behavior == "call_number" and number is not None:
            self.called.remove(number)  # not heard to the end: it will be called again
            self.balls.append(number)

    def completed(self, command: Command) -> None:
        now = self.clock.now()
        if command.behavior == "say_goodbye":
            self.goodbye_said = True
            self.events.emit(now, "end", outcome="win" if self.winner else "no_win",
                             winner=self.winner.name if self.winner else None, calls=len(self.called),
                             message=self.outcome)
        elif command.behavior == "celebrate" and command.player is not None and self.winner is None:
            self.winner = self.player(command.player)  # bind checked the card in view shows bingo
            self.events.emit(now, "win", user=self.winner.id, name=self.winner.name, pattern=self.pattern.name,
                             calls=len(self.called))


def _numbers_for(behavior: str, focus: PlayerState | None) -> dict[str, Any]:
    key = {"ask_remove_markers": "wrong", "ask_mark_missing": "missing"}.get(behavior)
    return {"numbers": join_labels(focus.details.get(key, []))} if key and focus is not None else {}
