from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tangy_plugins.activities.bingo.card import BingoCard, read_card
from tangy_plugins.activities.bingo.numbers import FREE, label
from tangy_plugins.activities.bingo.patterns import PATTERNS


@given(st.integers(0, 2**32 - 1))
def test_cards_have_column_ranges_distinct_numbers_and_a_free_centre(seed):
    card = BingoCard.generate("c", np.random.default_rng(seed))
    assert card.grid[2][2] == FREE
    assert len(card.numbers) == 24
    for r, row in enumerate(card.grid):
        for c, n in enumerate(row):
            if (r, c) != (2, 2):
                assert c * 15 + 1 <= n <= c * 15 + 15


def test_cards_are_seeded():
    a = BingoCard.generate("c", np.random.default_rng(4))
    assert a == BingoCard.generate("c", np.random.default_rng(4))
    assert a != BingoCard.generate("c", np.random.default_rng(5))


def test_labels():
    assert [label(n) for n in (1, 15, 16, 45, 60, 75)] == ["B-1", "B-15", "I-16", "N-45", "G-60", "O-75"]
    with pytest.raises(ValueError):
        label(76)


CARD = BingoCard("t", ((1, 16, 31, 46, 61), (2, 17, 32, 47, 62), (3, 18, FREE, 48, 63),
                       (4, 19, 34, 49, 64), (5, 20, 35, 50, 65)))
LINE = PATTERNS["line"]


def test_a_completed_row_of_called_numbers_is_bingo():
    assert read_card(CARD, {1, 16, 31, 46, 61}, {1, 16, 31, 46, 61}, LINE).state == "bingo"


def test_the_free_centre_counts_towards_a_line():
    assert read_card(CARD, {3, 18, 48, 63}, {3, 18, 48, 63}, LINE).state == "bingo"


def test_a_row_with_an_uncalled_marker_is_not_bingo_but_incorrectly_marked():
    reading = read_card(CARD, {1, 16, 31, 46, 61}, {1, 16, 31, 46}, LINE)
    assert reading.state == "incorrectly_marked" and reading.wrong == (61,)


def test_called_numbers_left_unmarked_are_missing():
    reading = read_card(CARD, {1}, {1, 2, 70}, LINE)
    assert reading.state == "missing_numbers" and reading.missing == (2,)
    assert reading.details() == {"wrong": [], "missing": ["B-2"]}


def test_a_card_marked_exactly_with_called_numbers_is_correct():
    assert read_card(CARD, {1, 2}, {1, 2, 70}, LINE).state == "correct"


@pytest.mark.parametrize("name, marked", [
    ("four_corners", {1, 61, 5, 65}),
    ("x", {1, 17, 49, 65, 61, 47, 19, 5}),
    ("blackout", set(CARD.numbers)),
])
def test_other_patterns(name, marked):
    pattern = PATTERNS[name]
    assert read_card(CARD, marked, marked, pattern).state == "bingo"
    assert read_card(CARD, set(list(sorted(marked))[1:]), marked, pattern).state != "bingo"
