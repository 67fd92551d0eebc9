"""Speech templates: only plain {placeholders}, filled by our own renderer, never str.format."""

from __future__ import annotations

import pytest

from tangy_bt.behavior import BehaviorSpec, Command, Gesture, fill, placeholders
from tangy_bt.errors import TangyError

REFUSED = {
    "{number:d}": "format",
    "{number:%}": "format",
    "{number:>99999999}": "format",
    "{number:>999999999999}": "format",
    "{number!r}": "conversion",
    "{number!s:>5}": "conversion",
    "{name.upper}": "plain name",
    "{name[0]}": "plain name",
    "{0}": "plain name",
    "{}": "plain name",
    "Hello {name": "brace",
    "Hello name}": "brace",
    "{na{me}}": "brace",
}


@pytest.mark.parametrize("template", REFUSED)
def test_a_template_with_more_than_plain_placeholders_is_refused_in_one_line(template):
    with pytest.raises(TangyError, match=REFUSED[template]) as refused:
        placeholders(template)
    assert "\n" not in str(refused.value)


def test_plain_placeholders_and_doubled_braces_are_what_a_template_may_hold():
    assert placeholders("{{Bingo}} {number}, {name}!") == ["number", "name"]


def test_filling_never_runs_format_specs_even_on_an_unchecked_template():
    """A template that slipped past the checks is still filled by name, in bounded time."""
    with pytest.raises(TangyError):
        fill("{number:>999999999999}", {"number": "B 7"})
    assert fill("Number {number}, {name}!", {"number": "B 7", "name": "Ann"}) == "Number B 7, Ann!"


def test_a_value_with_braces_is_said_as_it_is():
    assert fill("The answer: {answer}", {"answer": "{x:>999999999}"}) == "The answer: {x:>999999999}"


def test_a_sentence_with_a_placeholder_the_situation_cannot_fill_is_left_out():
    assert fill("{name}, you are doing wonderfully! Keep going!", {"name": ""}) == "Keep going!"
    assert fill("Hello, {name}!", {}) == ""
    assert fill("{question}\nA {a}", {"question": "Which?", "a": "Tea"}) == "Which?\nA Tea"


RAISE = Gesture("arm raises", ({"left_shoulder_pitch": 150, "right_shoulder_pitch": 150},))
ROLL = Gesture("shoulder rolls", ({"left_shoulder_roll": 30, "right_shoulder_roll": 30},))
OPEN_HAND = Gesture("open hand", ({"right_shoulder_pitch": 40},))
LEAD = BehaviorSpec("lead_exercise", "Lead the next exercise", "Next: {exercise}!", OPEN_HAND,
                    gesture_by="exercise", gestures={"arm raises": RAISE, "shoulder rolls": ROLL})


def test_the_value_the_game_bound_picks_its_items_gesture():
    raised = Command.from_spec(LEAD, values={"exercise": "arm raises"})
    assert raised.gesture == RAISE and raised.speech == "Next: arm raises!"
    assert Command.from_spec(LEAD, values={"exercise": "shoulder rolls"}).gesture == ROLL
    assert LEAD.items == ("arm raises", "shoulder rolls")


def test_a_value_without_a_gesture_of_its_own_and_no_value_at_all_use_the_default():
    assert Command.from_spec(LEAD, values={"exercise": "ankle circles"}).gesture == OPEN_HAND
    assert Command.from_spec(LEAD).gesture == OPEN_HAND


def test_gestures_per_item_without_the_binding_that_picks_them_are_refused_in_one_line():
    with pytest.raises(TangyError, match="no gesture_by naming the value that picks one"):
        BehaviorSpec("lead", "Lead", gestures={"arm raises": RAISE})


def test_a_key_pose_naming_a_joint_tangy_does_not_have_is_refused_with_the_nearest_name():
    with pytest.raises(TangyError, match=r"gesture 'wave' moves 'right_elbw', which Tangy does not have "
                                         r"\(did you mean right_elbow\?\)"):
        Gesture("wave", ({"right_elbw": 40.0},))
