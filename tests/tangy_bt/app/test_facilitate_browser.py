"""The Facilitate page in a real browser: what the setup form sends after the caregiver changes
her mind about the activity, what it offers and remembers, what supervision proposes, the end of
a game and what the emergency stop shows."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from playwright.sync_api import expect

from tangy_bt.app.frame import STOP_KEY
from tangy_bt.cli.new_activity import write_activity
from tangy_bt.registry import load_plugins
from tangy_bt.testing import findable_without_pip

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


def test_an_activity_made_by_tangy_new_activity_starts_after_another_one_and_plays(page, app_factory, tmp_path,
                                                                                 monkeypatch):
    out = tmp_path / "tangy-charades"
    write_activity("charades", out)
    monkeypatch.setenv("PYTHONPATH", findable_without_pip(out, "charades", "tangy_charades"))
    app = app_factory()
    page.goto(app.url)
    choose_activity(page, "Trivia")
    choose_activity(page, "Charades")
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Charades: running")).to_be_visible()
    transcript = page.get_by_label("Transcript")
    expect(transcript).to_contain_text("Let's play Charades together!", timeout=60_000)
    expect(transcript).to_contain_text("Round 1 of", timeout=60_000)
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


def train_a_policy_that_always_visits(app, tmp_path) -> None:
    """The facility's trained Bingo policy: in the opening situation, visit a player (20 times
    out of 21), though nobody can have asked for help yet."""
    demos = tmp_path / "visit.csv"
    demos.write_text("robot_behavior,robot_location,help,card,behavior,count,teacher,session\n"
                     "none,front,not_requested,occluded,navigate_to_player,20,Bea,s1\n"
                     "none,front,not_requested,occluded,greet,1,Bea,s1\n")
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "train", "bingo", "--demos", str(demos), "--facility",
                    str(app.facility), "--out", str(app.facility / "policies" / "bingo.json")], check=True,
                   capture_output=True)


def supervise(page, name: str = "Bea") -> None:
    supervised = page.get_by_role("checkbox", name="Supervise: show each behavior before it starts")
    if supervised.get_attribute("aria-checked") != "true":
        supervised.click()
    page.get_by_label("Your name (saved with every behavior you pick)").fill(name)


def choose(page, label: str, option) -> None:
    page.get_by_label(label).click()
    page.get_by_role("option", name=option).click()


def test_a_supervised_game_never_proposes_what_tangy_cannot_do(page, app, tmp_path):
    train_a_policy_that_always_visits(app, tmp_path)
    page.goto(app.url)
    choose(page, "What Tangy learned from", re.compile("^Trained .* from 21 demonstrations"))
    supervise(page)
    page.get_by_role("button", name="Start game").click()
    proposal = page.get_by_text(re.compile("^Tangy is about to: "))
    proposal.wait_for()
    assert proposal.inner_text().startswith("Tangy is about to: Greet players"), "the first thing it shows"


def test_the_policy_is_chosen_from_what_the_facility_trained_and_the_form_remembers(page, app, tmp_path):
    train_a_policy_that_always_visits(app, tmp_path)
    page.goto(app.url)
    page.get_by_label("What Tangy learned from").click()
    options = page.get_by_role("option")
    expect(options).to_have_count(2)
    expect(options.first).to_have_text("Built-in demonstrations")
    expect(options.last).to_have_text(re.compile(r"^Trained \d\d \w{3} \d{4}, \d\d:\d\d \(\w+\) from 21 demonstrations$"))
    options.last.click()
    expect(page.get_by_text(re.compile(r"policies/bingo\.json"))).to_have_count(0)  # a path only under Advanced
    expect(page.get_by_role("combobox", name="Room")).to_have_value("Default room: two tables of six")  # the default
    choose(page, "Room", "No furniture (the robot drives straight)")
    supervise(page, "Bea")
    choose(page, "Autonomy", "Ask about everything")  # a choice made, not only the default kept
    choose(page, "Autonomy", "Don't ask")
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("Bingo: over"))).to_be_visible()
    page.goto(app.url)
    expect(page.get_by_label("What Tangy learned from")).to_have_value(re.compile("from 21 demonstrations"))
    expect(page.get_by_role("combobox", name="Room")).to_have_value("No furniture (the robot drives straight)")
    expect(page.get_by_role("checkbox", name="Supervise: show each behavior before it starts")).to_be_checked()
    expect(page.get_by_label("Your name (saved with every behavior you pick)")).to_have_value("Bea")
    expect(page.get_by_label("Autonomy")).to_have_value("Don't ask")  # it went back to "Ask about everything"


def test_end_game_asks_first_and_the_result_stays_in_view(page, app):
    page.goto(app.url)
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Keep playing").click()
    page.wait_for_timeout(500)
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("^Bingo: over"))).to_be_in_viewport()


@pytest.mark.parametrize("size", [(1280, 800), (768, 1024)], ids=["laptop", "tablet"])
def test_after_start_the_supervision_countdown_is_in_view(browser, app, size):
    context = browser.new_context(viewport={"width": size[0], "height": size[1]})
    page = context.new_page()
    page.goto(app.url)
    supervise(page)
    page.get_by_role("button", name="Start game").scroll_into_view_if_needed()
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text(re.compile(r"Tangy is about to: Greet players \(in \d s\)"))).to_be_in_viewport()
    expect(page.get_by_role("button", name="Let it go")).to_be_in_viewport()
    context.close()


def test_the_emergency_stop_is_unmistakable_and_its_one_message_goes_on_release(page, app):
    page.goto(app.url)
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    expect(page.get_by_text("Nothing yet")).to_have_count(0)  # a behavior is under way
    page.keyboard.press(STOP_KEY)
    expect(page.get_by_role("alert").filter(has_text="EMERGENCY STOP")).to_be_visible()
    expect(page.get_by_text(re.compile(r"^Stopped \(emergency stop\): "))).to_be_visible()
    answer = page.get_by_role("status").filter(has_text="Emergency stop")
    expect(answer).to_be_visible()
    page.wait_for_timeout(500)
    expect(page.locator(".q-notification")).to_have_count(0)  # the answer at the top is the one message
    page.get_by_role("button", name="Release emergency stop").click()
    expect(page.locator("#tangy-stop-answer")).to_have_text("", timeout=900)  # not after the next heartbeat
    expect(page.get_by_role("alert").filter(has_text="EMERGENCY STOP")).to_have_count(0)
    expect(page.locator(".q-notification")).to_have_count(0)
