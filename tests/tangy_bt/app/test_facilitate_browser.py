"""The Facilitate page in a real browser: what the setup form sends after the caregiver changes
her mind about the activity, and what the keyboard's emergency stop does with menus open."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import expect

from tangy_bt.app.pages import STOP_KEY
from tangy_bt.registry import load_plugins

INSTALLED = {name: load_plugins().activity(name).title for name in load_plugins().activity_names}


def choose_activity(page, title: str) -> None:
    page.get_by_label("Activity").click()
    page.get_by_role("option", name=title, exact=True).click()


@pytest.mark.parametrize("name", sorted(INSTALLED))
def test_every_installed_activity_starts_after_switching_from_another_one(page, app, name):
    title = INSTALLED[name]
    other = next(t for n, t in INSTALLED.items() if n != name)
    page.goto(app.url)
    choose_activity(page, other)
    choose_activity(page, title)
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text(f"{title}: running")).to_be_visible()
    expect(page.get_by_text(re.compile("has no option"))).to_have_count(0)


def test_esc_closes_a_menu_mid_game_and_only_the_stop_key_stops_the_robot(page, app):
    page.goto(app.url)
    page.get_by_role("checkbox", name="Supervise: show each behavior before it starts").click()
    page.get_by_label("Your name (saved with every behavior you pick)").fill("Bea")
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Tangy is about to: Greet players")).to_be_visible()
    page.get_by_label("Or do this instead").click()
    expect(page.get_by_role("option", name="Tell a joke")).to_be_visible()
    page.keyboard.press("Escape")
    expect(page.get_by_role("option", name="Tell a joke")).to_have_count(0)
    page.wait_for_timeout(1000)  # a stop, had Esc sent one, would be shown by now
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    expect(page.get_by_text(re.compile("Emergency stop:"))).to_have_count(0)
    page.keyboard.press(STOP_KEY)
    expect(page.get_by_text("Bingo: EMERGENCY STOP")).to_be_visible()
    expect(page.get_by_role("button", name=f"Emergency stop ({STOP_KEY})")).to_be_visible()


def test_while_paused_a_proposal_waits_without_a_countdown_and_cannot_be_let_go(page, app):
    page.goto(app.url)
    page.get_by_role("checkbox", name="Supervise: show each behavior before it starts").click()
    page.get_by_label("Your name (saved with every behavior you pick)").fill("Bea")
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Tangy is about to: Greet players")).to_be_visible()
    page.get_by_role("button", name="Pause").click()
    expect(page.get_by_text("Bingo: paused")).to_be_visible()
    page.wait_for_timeout(5000)  # longer than the countdown
    expect(page.get_by_text(re.compile(r"Greet players \(waiting: the game is paused\)"))).to_be_visible()
    expect(page.get_by_role("button", name="Let it go")).to_be_disabled()
    page.get_by_role("button", name="Resume").click()
    expect(page.get_by_text(re.compile(r"Tangy is about to: Greet players \(in [1-9] s\)"))).to_be_visible()
