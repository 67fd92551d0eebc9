"""Trivia as an activity plugin: a group quiz the residents answer with printed paddles A-D.

The world state is what a facilitator watches: where the quiz is (not started, a question
open, its answer revealed, the last one revealed), how many have answered, whether anyone got
it right, whether the hint was given, how long the question has been open, and whether someone
asks for help. Built only on the core's public API (``docs/activity-guide.md`` walks through it).
"""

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
from tangy_plugins.activities.trivia import questions as bank
from tangy_plugins.activities.trivia.behaviors import DEFAULT_BEHAVIORS
from tangy_plugins.activities.trivia.game import PHASES, TriviaGame
from tangy_plugins.activities.trivia.residents import TriviaResidents

BEHAVIORS = tuple(b.name for b in DEFAULT_BEHAVIORS)
#: The situation after each behavior, in a caregiver's words.
AFTER = {"greet": "after greeting the players", "ask_question": "after asking a question",
         "wait_for_answers": "after waiting for answers", "give_hint": "after giving a hint",
         "repeat_question": "after repeating the question", "reveal_answer": "after revealing the answer",
         "praise_correct": "after praising the right answers", "encourage": "after encouraging the players",
         "tell_joke": "after telling a joke", "navigate_to_player": "after going to a resident",
         "navigate_to_front": "after going back to the front", "say_goodbye": "after saying goodbye"}
#: A question is "late" after this share of its time, and its time is "up" after all of it.
LATE = 0.5

SCHEMA = Schema(
    activity="trivia",
    version=1,
    features=(
        *robot_features(BEHAVIORS, AFTER),
        Feature("question", PHASES,
                "no question asked yet; a question open; its answer revealed; the last question's answer revealed",
                labels={"not_started": "no question asked yet", "open": "a question is open",
                        "revealed": "its answer was shown", "last_revealed": "the last answer was shown"}),
        Feature("answers", ("none", "some", "all"), "how many players have held up an answer to this question",
                labels={"none": "nobody has answered", "some": "some have answered", "all": "everyone has answered"}),
        Feature("correct", ("yes", "no"), "whether any answer so far is the right one",
                labels={"yes": "someone has it right", "no": "nobody has it right"}),
        Feature("hint", ("given", "not_given"), "whether the hint for this question was given",
                labels={"given": "the hint was given", "not_given": "no hint yet"}),
        Feature("time", ("none", "early", "late", "up"),
                "how long the question has been open: none (no question open), early, late (past half its time), "
                "up (its time is over)",
                labels={"none": "no clock running", "early": "plenty of time left", "late": "past half the time",
                        "up": "time is up"}),
        HELP_FEATURE,
    ),
    behaviors=BEHAVIORS,
)


def _data(name: str) -> Any:
    return resources.files("tangy_plugins.activities.trivia") / "data" / name


class TriviaActivity(Activity):
    name = "trivia"
    title = "Trivia"
    schema = SCHEMA
    #: ``help_requests``: {player: since when}; ``paddles``: {player: letter} for each paddle held up.
    percepts = (HELP_PERCEPT, "paddles")
    options = (
        Option("questions", "how many questions to ask", default=10, kind="int", minimum=1, maximum=50,
               words="number of questions"),
        Option("categories", "which categories to ask from, separated by commas (all: every category); "
               "see tangy trivia questions list", default=(bank.ALL,), many=True, words="categories to ask from"),
        Option("seconds", "how long a question may stay open, in seconds", default=45, kind="int",
               minimum=15, maximum=300, words="seconds a question stays open"),
    )
    min_players = 1
    max_players = 12

    def behaviors(self) -> Sequence[BehaviorSpec]:
        return DEFAULT_BEHAVIORS

    def features(self, world: WorldState) -> dict[str, str]:
        a = world.activity
        answered = [u for u in world.players if u.activity_state is not None]
        since = a["since_question"]
        time = "none" if since is None else "up" if since >= a["seconds"] else \
            "late" if since >= LATE * a["seconds"] else "early"
        return {
            **robot_and_help_values(world),
            "question": a["phase"],
            "answers": "none" if not answered else "all" if len(answered) == len(world.players) else "some",
            "correct": "yes" if any(u.activity_state == a["correct"] for u in answered) else "no",
            "hint": "given" if a["hint_given"] else "not_given",
            "time": time,
        }

    def safe_behavior(self, state: Mapping[str, str]) -> str:
        """Untaught situation: back to the front; with a question open, wait; else ask on."""
        if state["robot_location"] == "at_user":
            return "navigate_to_front"
        if state["question"] == "open":
            return "reveal_answer" if state["time"] == "up" else "wait_for_answers"
        return "say_goodbye" if state["question"] == "last_revealed" else "ask_question"

    def scripted_teacher(self) -> Path:
        return Path(str(_data("scripted_teacher.json")))

    def default_demonstrations(self) -> Demonstrations:
        """Starter demonstrations from the project's scripted teacher (``data/README.md``): no
        caregiver has taught Trivia yet, so a fresh install plays from these."""
        with resources.as_file(_data("starter_demonstrations.csv")) as path:
            return read_file(path, SCHEMA)

    def new_game(self, *, players: Sequence[Player], rng: np.random.Generator, events: EventLog, clock: Clock,
                 options: Mapping[str, Any], behaviors: Mapping[str, BehaviorSpec],
                 facility: Path | None = None) -> TriviaGame:
        chosen = self.resolve_options(options)
        drawn = bank.draw(bank.bank(facility), chosen["questions"], chosen["categories"], rng)
        return TriviaGame(players=players, rng=rng, events=events, clock=clock, questions=drawn,
                          seconds=float(chosen["seconds"]), behaviors=behaviors)

    def option_choices(self, name: str, facility: Path | None = None) -> Mapping[str, str] | None:
        """The categories of this facility's question bank, by the names the robot says them."""
        if name != "categories":
            return None
        return {bank.ALL: "Every category",
                **{c: bank.category_title(c).capitalize() for c in bank.categories(bank.bank(facility))}}

    def simulated_group(self, *, players: int, rng: np.random.Generator, staged: bool) -> TriviaResidents:
        return TriviaResidents(players=self.check_players(players), rng=rng, staged=staged,
                               categories=bank.categories(bank.built_in()))

    def format_event(self, event: Event) -> str | None:
        kind = event["type"]
        if kind == "answer":
            return f"{event['name']} holds up {event['letter']}"
        if kind == "question":
            return f"--- question {event['number']} of {event['total']} ({bank.category_title(event['category'])}) ---"
        if kind == "reveal":
            right = ", ".join(event["right"]) or "nobody"
            return f"answer {event['letter']} ({event['answer']}): {event['answered']} answered, right: {right}"
        return None
