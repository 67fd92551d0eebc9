"""Speech templates: only plain {placeholders}, filled by our own renderer, never str.format."""

from __future__ import annotations

import pytest

from tangy_bt.behavior import fill, placeholders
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
