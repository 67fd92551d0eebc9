"""The Facilitate page's option fields in a real browser: labelled in words that fit their box,
and chosen by name where the facility knows the names (Trivia's categories from its question
bank), so a caregiver never types an id."""

from __future__ import annotations

import json
import re

from playwright.sync_api import expect

from tangy_bt.sessions.archive import SessionArchive

#: Every field label on the page that its box cuts off (the text is wider than the label).
CUT_LABELS = """
() => [...document.querySelectorAll('.q-field__label')].filter(l => l.getBoundingClientRect().width
        && l.scrollWidth > l.clientWidth + 1).map(l => l.textContent)
"""


def choose_activity(page, title: str) -> None:
    page.get_by_label("Activity").click()
    page.get_by_role("option", name=title, exact=True).click()


def test_no_option_label_is_cut_off(page, app):
    page.goto(app.url)
    for title in ("Bingo", "Trivia"):
        choose_activity(page, title)
        expect(page.get_by_label("Activity")).to_have_value(title)
        page.wait_for_timeout(300)
        assert page.evaluate(CUT_LABELS) == [], title


def test_trivia_categories_are_chosen_by_name_and_the_game_asks_only_those(page, app):
    page.goto(app.url)
    choose_activity(page, "Trivia")
    categories = page.get_by_label("Categories to ask from")
    categories.click()
    for name in ("Every category", "Films", "Music"):  # off the default, on the two
        page.get_by_role("option", name=name, exact=True).click()
    page.keyboard.press("Escape")  # closes the menu
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Trivia: running")).to_be_visible()
    expect(page.get_by_text(re.compile(r"question 1 of 10 \((films|music)\)"))).to_be_visible()
    [kept] = SessionArchive(app.facility).summaries("trivia")
    assert kept.header["options"]["categories"] == ["films", "music"]
    asked = [json.loads(line) for line in kept.path.read_text().splitlines()]
    assert {e["category"] for e in asked if e.get("type") == "question"} <= {"films", "music"}
