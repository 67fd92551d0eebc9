"""A game nobody supervises still asks the caregiver at the page about a situation nobody
taught: the question shows the situation and the choices, a pick is kept as her demonstration,
and unanswered the safe behavior runs after the (here short) timeout."""

from __future__ import annotations

import re
import sqlite3
import time

from playwright.sync_api import expect

from tangy_bt.learning import policy_file
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import train

UNTAUGHT_SECONDS = 3


def goodbye_only(bingo, path):
    """A policy taught one situation only (saying goodbye after a celebration): the game's first
    situations are untaught."""
    state = dict(zip(bingo.schema.feature_names, ("celebrate", "front", "not_requested", "occluded")))
    policy_file.save(train(Demonstrations.from_pairs(bingo.schema, [(state, "say_goodbye", 3)]), seed=0), path)
    return path


def test_an_unsupervised_game_asks_about_an_untaught_situation_keeps_the_pick_and_falls_back_unanswered(
        page, app_factory, bingo, tmp_path):
    app = app_factory("--untaught-seconds", str(UNTAUGHT_SECONDS))
    page.goto(app.url)
    page.get_by_text("Advanced", exact=True).click()
    page.get_by_label("A policy file, by its full path (instead of the choice above)").fill(
        str(goodbye_only(bingo, tmp_path / "goodbye.json")))
    expect(page.get_by_role("checkbox", name="Supervise: show each behavior before it starts")).not_to_be_checked()
    page.get_by_label("Your name (saved with every behavior you pick)").fill("Dee")
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text(re.compile("Bingo: running"))).to_be_visible()
    question = page.get_by_text("Nobody has taught Tangy this situation: Before Tangy has done anything")
    expect(question).to_be_visible()
    expect(page.get_by_text(re.compile(r"Tangy asks: nobody taught it what to do here \(Before Tangy has done "
                                       r"anything.*\)\. Choose a behavior within \d s under \"Or do this instead\""))
           ).to_be_visible()
    expect(page.get_by_label("Supervision so far")).to_be_hidden()  # nobody supervises: only the question
    page.get_by_label("Or do this instead").click()
    page.get_by_role("option", name="Greet players").click()
    page.get_by_role("button", name="Do this instead").click()
    expect(page.get_by_text("Saved as your demonstration: Greet players")).to_be_visible()
    after_greeting = page.get_by_text(re.compile("Nobody has taught Tangy this situation: After greeting"))
    expect(after_greeting).to_be_visible(timeout=30_000)  # once the greeting is over
    asked = time.monotonic()
    expect(page.get_by_text(re.compile("Decided in: After greeting"))).to_be_visible(timeout=15_000)
    expect(page.get_by_text("From: safe fallback (too few demonstrations)", exact=False)).to_be_visible()
    assert time.monotonic() - asked >= UNTAUGHT_SECONDS - 1, "the safe behavior waited for the timeout"
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("Bingo: over"))).to_be_visible()
    expect(page.get_by_text(re.compile("^Tangy asks: "))).to_have_count(0)  # no question left over a game that ended
    with sqlite3.connect(app.store) as db:
        assert db.execute("SELECT state, behavior, teacher FROM pairs").fetchall()[0][1:] == ("greet", "Dee")
