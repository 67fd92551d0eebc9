"""The caregivers' app in a real browser: teaching by clicking, facilitating a live game, and
what a reload, a second tab and the emergency stop do."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time

from playwright.sync_api import expect

from tangy_bt.app.frame import STOP_KEY

TEN_CLICKS = ["Greet players", "Call out a Bingo number", "Call out a Bingo number", "Encourage a player",
              "Call out a Bingo number", "Tell a joke", "Call out a Bingo number"]


def test_a_teacher_teaches_ten_pairs_undoes_one_relabels_one_and_the_store_has_nine(page, app, start_teaching):
    start_teaching(page, app)
    for label in TEN_CLICKS:
        page.get_by_role("button", name=label, exact=True).click()
    page.get_by_role("button", name="Press help").click()  # Margaret presses her help button
    for label in ("Navigate to a player who requires help", "Encourage a player",
                  "Navigate to the front of the room"):
        page.get_by_role("button", name=label, exact=True).click()
    expect(page.get_by_text("#10: Navigate to the front of the room", exact=True)).to_be_visible()
    page.get_by_role("button", name="Undo #4").click()
    expect(page.get_by_role("button", name="Undo #4")).to_have_count(0)
    page.get_by_label("Relabel #2").click()
    page.get_by_role("option", name="Encourage a player").click()
    expect(page.get_by_text("#2: Encourage a player", exact=True)).to_be_visible()
    listed = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "export", "bingo", "--store",
                             str(app.store), "--out", str(app.store.with_suffix(".jsonl"))],
                            capture_output=True, text=True, check=True)
    assert "exported 9 pairs" in listed.stdout
    pairs = [json.loads(line) for line in app.store.with_suffix(".jsonl").read_text().splitlines()]
    assert {p["teacher"] for p in pairs} == {"Ann"}
    assert [p["behavior"] for p in pairs][:3] == ["greet", "encourage", "call_number"]


def test_every_control_has_a_name_and_is_big_enough_to_touch(page, app, start_teaching):
    start_teaching(page, app)
    buttons = page.get_by_role("button")
    assert buttons.count() > 20
    for i in range(buttons.count()):
        button = buttons.nth(i)
        if not button.is_visible():
            continue
        name = button.get_attribute("aria-label") or button.inner_text()
        box = button.bounding_box()
        assert name.strip(), button.evaluate("b => b.outerHTML")
        assert box["height"] >= 44 and box["width"] >= 44, name
    expect(page.get_by_role("button", name=re.compile("^Emergency stop"))).to_have_count(1)


def start_game(page, app) -> None:
    page.goto(app.url)
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    expect(page.get_by_text("it is kept on the History page")
           ).to_be_visible()


def events_of(app) -> list[dict]:
    """The game's events, from its one record in the facility (``FACILITY/sessions/``)."""
    from tangy_bt.sessions.archive import SessionArchive

    kept = SessionArchive(app.facility).summaries("bingo")
    assert len(kept) == 1, kept
    return SessionArchive(app.facility).read(kept[0].id).events


def test_a_game_is_paused_resumed_and_emergency_stopped_from_the_page_and_the_events_say_so(page, app):
    start_game(page, app)
    page.get_by_role("button", name="Pause").click()
    expect(page.get_by_text("Bingo: paused")).to_be_visible()
    page.get_by_role("button", name="Resume").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    time.sleep(1.5)  # the robot calls a number or two
    page.keyboard.press(STOP_KEY)  # the emergency stop's key
    expect(page.get_by_text("Bingo: EMERGENCY STOP")).to_be_visible()
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("Bingo: over"))).to_be_visible()
    logged = events_of(app)
    console = [e["action"] for e in logged if e["type"] == "console"]
    assert console == ["pause", "resume", "emergency_stop"]
    stop_at = next(i for i, e in enumerate(logged) if e.get("action") == "emergency_stop")
    assert not [e for e in logged[stop_at:] if e["type"] == "behavior"], "nothing starts after the stop"
    assert logged[-1]["type"] == "end" and logged[-1]["outcome"] == "stopped"


def test_a_reload_and_a_second_tab_show_the_same_game_still_running(page, app, browser):
    start_game(page, app)
    first = page.get_by_label("Transcript").inner_text().splitlines()[0]
    page.reload()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    expect(page.get_by_label("Transcript")).to_contain_text(first)
    other = browser.new_page()
    other.goto(app.url)
    expect(other.get_by_text("Bingo: running")).to_be_visible()
    expect(other.get_by_label("Transcript")).to_contain_text(first)
    other.close()


def test_a_supervised_game_waits_for_the_caregiver_and_saves_what_she_picks(page, app):
    page.goto(app.url)
    page.get_by_role("checkbox", name="Supervise: show each behavior before it starts").click()
    page.get_by_label("Your name (saved with every behavior you pick)").fill("Bea")
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Tangy is about to: Greet players")).to_be_visible()
    page.get_by_role("button", name="Let it go").click()
    expect(page.get_by_text(re.compile("Tangy is about to: (?!Greet)"))).to_be_visible(timeout=30_000)
    page.get_by_role("button", name="Do this instead").click()  # nothing chosen yet: it said nothing at all
    expect(page.get_by_text('First choose what Tangy should do instead, under "Or do this instead"')).to_be_visible()
    page.get_by_label("Or do this instead").click()
    page.get_by_role("option", name="Tell a joke").click()
    page.get_by_role("button", name="Do this instead").click()
    expect(page.get_by_text("Saved as your demonstration: Tell a joke")).to_be_visible()
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("Bingo: over"))).to_be_visible()
    logged = events_of(app)
    behaviors = [e for e in logged if e["type"] == "behavior"]
    assert behaviors[0]["name"] == "greet" and behaviors[1]["name"] == "tell_joke"
    assert behaviors[1]["source"] == "caregiver"
    assert [e["verdict"] for e in logged if e["type"] == "supervision"] == ["pick"]
    export = app.store.with_suffix(".jsonl")
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "export", "bingo", "--store", str(app.store),
                    "--out", str(export)], check=True, capture_output=True)
    saved = [json.loads(line) for line in export.read_text().splitlines()]
    assert [(p["behavior"], p["teacher"], p["session"]) for p in saved] == \
        [("tell_joke", "Bea", "supervised-facilitation")]
    assert saved[0]["robot_behavior"] == "greet"


def test_the_residents_are_kept_for_the_facility_and_the_cameras_shown(page, app, connected):
    page.goto(app.url)
    connected(page)
    page.get_by_text("Residents taking part (6)").click()
    page.get_by_label("Resident 1: name").fill("Ada")
    page.get_by_label("Resident 2: seat").fill("3")  # Dorothy's seat
    page.get_by_label("Resident 2: seat").press("Tab")  # a number field takes its value as it is left
    page.get_by_role("button", name="Save residents").click()
    expect(page.get_by_text("seat 3 is given to both Harold and Dorothy")).to_be_visible()
    page.get_by_role("button", name="Remove resident 3").click()
    page.get_by_role("checkbox", name="Use the cameras (vision)").click()
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    assert (app.facility / "residents.csv").read_text().splitlines() == [
        "name,seat", "Ada,1", "Harold,3", "Walter,4", "Betty,5", "Frank,6"]
    expect(page.get_by_label("Room plan")).to_have_attribute("aria-label", re.compile("5 seats"))
    help_view = page.get_by_role("img", name="Help camera (infrared)")
    expect(help_view).to_be_visible()
    source = help_view.evaluate("e => (e.querySelector('img') || e).getAttribute('src')")
    frame = page.request.get(app.url + source)
    assert frame.ok and frame.headers["content-type"] == "image/jpeg" and frame.body()[:2] == b"\xff\xd8"
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("Bingo: over"))).to_be_visible()
    page.reload()  # the list is the facility's, not the tab's
    page.get_by_text("Residents taking part (5)").click()
    expect(page.get_by_label("Resident 1: name")).to_have_value("Ada")


def test_the_teacher_chooses_whom_the_robot_goes_to(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Press help").click()  # Margaret
    page.get_by_label("Resident", exact=True).click()
    page.get_by_role("option", name="Dorothy", exact=True).click()
    page.get_by_role("button", name="Press help").click()
    page.get_by_label("Go to whom (asking for help)").click()
    page.get_by_role("option", name="Dorothy", exact=True).last.click()  # the menu just opened (the other may be closing)
    page.get_by_role("button", name="Navigate to a player who requires help", exact=True).click()
    expect(page.get_by_text("At a resident's seat", exact=True)).to_be_visible()
    expect(page.get_by_label("Room plan")).to_have_attribute("aria-label", re.compile("the robot is at Dorothy.s seat"))
