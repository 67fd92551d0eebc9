"""Bingo as an activity plugin: schema, world-state features, options and defaults (Sect. 4)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from tangy_bt.activity import Activity, Option, Player
from tangy_bt.behavior import BehaviorSpec
from tangy_bt.events import Event, EventLog
from tangy_bt.help_requests import HELP_FEATURE, HELP_PERCEPT, robot_and_help_values
from tangy_bt.learning.demonstrations import Demonstrations, read_file
from tangy_bt.runtime.clock import Clock
from tangy_bt.world import Feature, Schema, WorldState, robot_features
from tangy_plugins.activities.bingo.behaviors import DEFAULT_BEHAVIORS
from tangy_plugins.activities.bingo.card import CARD_STATES
from tangy_plugins.activities.bingo.game import BingoGame
from tangy_plugins.activities.bingo.patterns import PATTERNS
from tangy_plugins.activities.bingo.residents import BingoResidents

BEHAVIORS = tuple(b.name for b in DEFAULT_BEHAVIORS)
#: The situation after each behavior, in a caregiver's words.
AFTER = {"greet": "after greeting the players", "tell_joke": "after telling a joke",
         "call_number": "after calling a number", "encourage": "after encouraging a player",
         "ask_remove_markers": "after asking to take off wrong markers",
         "ask_mark_missing": "after asking to mark the missing numbers", "celebrate": "after celebrating a Bingo",
         "ask_show_card": "after asking to see the card", "navigate_to_player": "after going to a resident",
         "navigate_to_front": "after going back to the front", "say_goodbye": "after saying goodbye"}
CARD_LABELS = {"occluded": "the card can't be seen", "bingo": "the card has a Bingo",
               "incorrectly_marked": "a number on the card is marked by mistake",
               "missing_numbers": "a called number is not marked yet", "correct": "the card is marked right"}

SCHEMA = Schema(
    activity="bingo",
    version=1,
    features=(
        *robot_features(BEHAVIORS, AFTER),
        HELP_FEATURE,
        Feature("card", CARD_STATES, "the card of the player the robot is at, as seen; occluded when not visible",
                labels=CARD_LABELS),
    ),
    behaviors=BEHAVIORS,
)


class BingoActivity(Activity):
    name = "bingo"
    title = "Bingo"
    schema = SCHEMA
    #: ``help_requests``: {player: since when} (help buttons, or the IR detector);
    #: ``user_view``: {player: (card state, wrong/missing numbers)} for the cards in view.
    percepts = (HELP_PERCEPT, "user_view")
    options = (
        Option("pattern", "the winning pattern: " + "; ".join(f"{p.name} = {p.description}" for p in PATTERNS.values()),
               default="line", choices=tuple(PATTERNS), words="winning pattern"),
    )

    def behaviors(self) -> Sequence[BehaviorSpec]:
        return DEFAULT_BEHAVIORS

    def features(self, world: WorldState) -> dict[str, str]:
        """At a seat the robot sees that player's help light and card; from the front it sees
        every help light and no card (Table 3's columns)."""
        focus = world.focus
        return {**robot_and_help_values(world),
                "card": (focus.activity_state or "occluded") if focus is not None else "occluded"}

    def safe_behavior(self, state: Mapping[str, str]) -> str:
        """Untaught situation: back to the front; at the front, carry on calling numbers."""
        return "navigate_to_front" if state["robot_location"] == "at_user" else "call_number"

    def scripted_teacher(self) -> Path:
        return Path(str(resources.files("tangy_plugins.activities.bingo") / "data" / "scripted_teacher.json"))

    def default_demonstrations(self) -> Demonstrations:
        """The five caregivers' pooled demonstrations, Table 3 (see data/README.md)."""
        data = resources.files("tangy_plugins.activities.bingo") / "data" / "table3.csv"
        with resources.as_file(data) as path:
            return read_file(path, SCHEMA)

    def new_game(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 options: Mapping[str, Any], behaviors: Mapping[str, BehaviorSpec],
                 facility: Path | None = None) -> BingoGame:
        return BingoGame(players=players, rng=rng, events=events, clock=clock,
                         pattern=PATTERNS[self.resolve_options(options)["pattern"]], behaviors=behaviors)

    def simulated_group(self, *, players: int, rng: np.random.Generator, staged: bool) -> BingoResidents:
        return BingoResidents(players=self.check_players(players), rng=rng, staged=staged)

    def format_event(self, event: Event) -> str | None:
        kind = event["type"]
        if kind == "card":
            extra = ""
            if event.get("wrong"):
                extra = f" - not called: {', '.join(event['wrong'])}"
            elif event.get("missing"):
                extra = f" - not marked: {', '.join(event['missing'])}"
            return f"Tangy sees {event['name']}'s card: {event['state'].replace('_', ' ')}{extra}"
        if kind == "win":
            return f"*** {event['name']} wins with {event['pattern']} ***"
        if kind == "call":
            return ""  # the behavior's own line already says the number
        return None
