"""The History page in a real browser: the kept sessions listed and filtered, a game replayed
(the slider moves the room and the transcript; a help request jumps to the robot going to that
resident), a correction taught from a replayed decision; and the live Tree panel."""

from __future__ import annotations

import re
import shutil

import pytest
from playwright.sync_api import expect

from tangy_bt.cli.main import main
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.sessions.archive import SessionArchive


@pytest.fixture(scope="module")
def kept(tmp_path_factory):
    """Two kept games: Bingo seed 3 (Harold asks for help at 4:38, Harold wins) and Trivia seed 1,
    in the plain room (whose story these checks follow: the page, not the room, is under test)."""
    facility = tmp_path_factory.mktemp("kept") / "facility"
    for activity, seed in (("bingo", "3"), ("trivia", "1")):
        assert main(["run", activity, "--seed", seed, "--room", "plain", "--quiet", "--facility", str(facility)]) == 0
    return facility / "sessions"


@pytest.fixture
def history_app(app_factory, kept):
    started = app_factory()
    shutil.copytree(kept, started.facility / "sessions", dirs_exist_ok=True)
    return started


def _rows(page):
    return page.get_by_role("row").filter(has=page.get_by_role("button", name=re.compile("^Replay")))


def test_the_sessions_are_listed_newest_first_and_filtered(page, history_app):
    page.goto(f"{history_app.url}/history")
    expect(_rows(page)).to_have_count(2)
    expect(_rows(page).first).to_contain_text("Trivia")
    expect(_rows(page).last).to_contain_text("Bingo")
    expect(_rows(page).last).to_contain_text("5:33")
    expect(_rows(page).last).to_contain_text("win")
    page.get_by_label("Activity").click()
    page.get_by_role("option", name="Trivia").click()
    expect(_rows(page)).to_have_count(1)
    expect(_rows(page).first).to_contain_text("Trivia")
    page.get_by_label("Activity").click()
    page.get_by_role("option", name="All activities").click()
    page.get_by_label("Who, resident or outcome").fill("win")
    expect(_rows(page)).to_have_count(1)
    expect(_rows(page).first).to_contain_text("Bingo")


def test_a_replay_follows_the_slider_jumps_to_a_help_request_and_teaches_a_correction(page, history_app):
    bingo = SessionArchive(history_app.facility).summaries("bingo")[0]
    page.goto(f"{history_app.url}/history")
    page.get_by_role("button", name=f"Replay {bingo.id}").click()
    plan = page.get_by_role("img", name=re.compile("^Room plan"))
    transcript = page.get_by_label("Transcript")
    expect(transcript).to_contain_text("Hi! My name is Tangy")
    expect(transcript).not_to_contain_text("Harold (seat 2) pressed the help button")
    slider = page.get_by_label("Time in the session")
    box = slider.bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.99, box["y"] + box["height"] / 2)  # near the end
    expect(transcript).to_contain_text("Harold (seat 2) pressed the help button")
    expect(plan).to_have_attribute("aria-label", re.compile("the robot is at Harold's seat"))
    page.mouse.click(box["x"] + box["width"] * 0.05, box["y"] + box["height"] / 2)  # back near the start
    expect(transcript).not_to_contain_text("pressed the help button")
    expect(plan).to_have_attribute("aria-label", re.compile("the robot is at the front; asking for help: nobody"))
    page.get_by_role("button", name="Harold asks for help (4:38)").click()
    expect(plan).to_have_attribute("aria-label", re.compile("the robot is at the front; asking for help: Harold$"))
    expect(page.get_by_text("4:38 / 5:33")).to_be_visible()
    page.get_by_role("button", name="Next decision").click()
    expect(plan).to_have_attribute("aria-label", re.compile("the robot is on its way to Harold; asking for help: Harold"))
    expect(page.get_by_text("Navigate to a player who requires help (at 4:40)")).to_be_visible()
    page.get_by_label("Instead, Tangy should have").click()
    page.get_by_role("option", name="Encourage a player").click()
    page.get_by_label("Your name (saved with it)").fill("Cleo")
    page.get_by_role("button", name="Teach this differently").click()
    expect(page.get_by_text(re.compile("Saved as Cleo's demonstration #1: in that situation, Encourage a player"))
           ).to_be_visible()
    drive = next(e for e in SessionArchive(history_app.facility).read(bingo.id).events
                 if e["type"] == "behavior" and e["name"] == "navigate_to_player")
    with DemonstrationStore(history_app.store) as store:
        [pair] = store.pairs("bingo")
    assert (pair.state, pair.behavior, pair.teacher, pair.session, pair.t) == (
        drive["state"], "encourage", "Cleo", f"replay-correction:{bingo.id}", drive["t"])


def test_the_tree_panel_follows_the_running_game_and_the_replay(page, history_app):
    page.goto(history_app.url)
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    page.get_by_text("Tree: what Tangy's behavior tree is doing").click()
    expect(page.get_by_role("treeitem", name="Greet players: running, drawn with 100%")).to_be_visible()
    expect(page.get_by_role("treeitem", name="Paused: not now", exact=True)).to_be_visible()
    page.get_by_role("button", name="Pause").click()
    expect(page.get_by_role("treeitem", name="Paused: running", exact=True)).to_be_visible()
    page.get_by_role("button", name="Resume").click()
    expect(page.get_by_role("treeitem", name="Paused: not now", exact=True)).to_be_visible()
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("Bingo: over"))).to_be_visible()
    page.goto(f"{history_app.url}/history")
    bingo = SessionArchive(history_app.facility).summaries("bingo")[0]  # the kept one, not the one just played
    page.get_by_role("button", name=f"Replay {bingo.id}").click()
    page.get_by_text("Tree: what Tangy's behavior tree was doing").click()
    expect(page.get_by_role("treeitem", name="Greet players: running, drawn with 100%")).to_be_visible()
    page.get_by_role("button", name="Harold asks for help (4:38)").click()
    page.get_by_role("button", name="Next decision").click()
    expect(page.get_by_role("treeitem", name=re.compile(r"^Navigate to a player[^:]*: running, drawn with \d+%"))
           ).to_be_visible()


def test_the_tree_panel_shows_the_teaching_session_s_tree(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_text("Tree: what Tangy's behavior tree is doing").click()
    expect(page.get_by_role("treeitem", name="Tangy facilitates bingo: running", exact=True)).to_be_visible()
    expect(page.get_by_role("treeitem", name=re.compile("^Teacher's command: "))).to_be_visible()


def test_the_sliders_bubble_shows_minutes_and_seconds(page, history_app):
    """It showed the raw seconds (127.4) beside "2:07 / 5:33"."""
    bingo = SessionArchive(history_app.facility).summaries("bingo")[0]
    page.goto(f"{history_app.url}/history")
    page.get_by_role("button", name=f"Replay {bingo.id}").click()
    expect(page.get_by_text("0:00 / 5:33")).to_be_visible()
    box = page.get_by_label("Time in the session").bounding_box()
    page.mouse.move(box["x"] + box["width"] * 0.4, box["y"] + box["height"] / 2)
    page.mouse.down()  # the bubble shows while the slider is held
    at = page.get_by_text(re.compile(r"^\d:\d\d / 5:33$"))
    expect(at).not_to_have_text("0:00 / 5:33")
    bubble = page.locator(".q-slider__text")
    expect(bubble).to_have_text(at.inner_text().split(" / ")[0])
    page.mouse.up()
