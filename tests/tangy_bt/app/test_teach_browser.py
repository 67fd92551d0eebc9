"""The Teach page in a real browser: what an undo does to the situation shown and taught next."""

from __future__ import annotations

import json
import subprocess
import sys

from playwright.sync_api import expect


def exported(app) -> list[dict]:
    out = app.store.with_suffix(".jsonl")
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "export", "bingo", "--store", str(app.store),
                    "--out", str(out)], check=True, capture_output=True)
    return [json.loads(line) for line in out.read_text().splitlines()]


def test_after_an_undo_the_panel_and_the_next_press_are_in_the_undone_situation(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Tell a joke", exact=True).click()
    expect(page.get_by_text("robot behavior: tell joke", exact=True)).to_be_visible()
    page.get_by_role("button", name="Undo #2").click()
    expect(page.get_by_text("robot behavior: greet", exact=True)).to_be_visible()
    page.get_by_role("button", name="Call out a Bingo number", exact=True).click()
    expect(page.get_by_text("#3: Call out a Bingo number", exact=True)).to_be_visible()
    assert [(p["robot_behavior"], p["behavior"]) for p in exported(app)] == [("none", "greet"),
                                                                             ("greet", "call_number")]


def test_show_card_at_the_residents_seat_shows_the_card_after_her_help_was_answered(page, app, start_teaching):
    """After "Ask a player to remove ..." the help light goes off; "Show card" then left the
    panel at "card: occluded", the card held up in vain."""
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Press help").click()
    page.get_by_role("button", name="Navigate to a player who requires help", exact=True).click()
    page.get_by_role("button", name="Mark uncalled").click()
    page.get_by_role("button", name="Ask a player to remove incorrectly marked numbers on Bingo card",
                     exact=True).click()
    expect(page.get_by_text("#3: Ask a player to remove incorrectly marked numbers on Bingo card",
                            exact=True)).to_be_visible()
    page.get_by_role("button", name="Show card").click()
    expect(page.get_by_text("card: correct", exact=True)).to_be_visible()
