"""Every placeholder the editor offers is filled whenever the game speaks the behavior: for each
built-in behavior of each activity and for a behavior created at each location, in simulated
games where any behavior may be chosen in any situation."""

from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.learning.decision import DecisionSource
from tangy_bt.learning.policy import PolicyAnswer
from tangy_bt.runtime.session import Session, SessionSettings

CREATED = {"sing_here": None, "sing_at_front": "front", "sing_to_a_player": "player"}


def every_placeholder(library: BehaviorLibrary, name: str) -> str:
    """A speech with one sentence per offered placeholder, each marked: ``Name is [{name}].``"""
    return " ".join(f"{field.capitalize()} is [{{{field}}}]." for field in library.allowed_placeholders(name))


@pytest.mark.parametrize("activity_name", ["bingo", "trivia"])
def test_every_offered_placeholder_is_filled_whenever_the_behavior_is_spoken(registry, tmp_path, activity_name):
    library = BehaviorLibrary(registry.activity(activity_name), tmp_path)
    for name, location in CREATED.items():
        library.create(name, name.replace("_", " ").capitalize(), speech="La la la.", location=location)
    expected = {}
    for name in library.names():
        speech = every_placeholder(library, name)
        if speech:
            library.save(name, speech=speech)
            expected[name] = speech.count("[")
    activity = library.activity_for_facility()
    behaviors = activity.schema.behaviors
    rng = np.random.default_rng(0)

    def uniform(state) -> PolicyAnswer:  # any behavior in any situation: every binding is tried
        weights = rng.random(len(behaviors))
        return PolicyAnswer(dict(zip(behaviors, weights / weights.sum())), DecisionSource.EXPLORE)

    spoken: dict[str, int] = {}
    for seed in range(3):
        with Session(activity, None, registry, SessionSettings(seed=seed, facility=tmp_path, max_minutes=30),
                     draw_from=uniform) as session:
            session.run()
        for event in session.events.of_type("behavior"):
            if event["name"] in expected:
                assert "[]" not in event["speech"], (event["name"], event["speech"])
                assert event["speech"].count("[") == expected[event["name"]], (event["name"], event["speech"])
                spoken[event["name"]] = spoken.get(event["name"], 0) + 1
    assert {"navigate_to_player", "sing_to_a_player"} <= set(spoken)  # bound with a player
