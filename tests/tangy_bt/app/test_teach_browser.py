"""The Teach page in a real browser: what an undo does to the situation shown and taught next,
what the panels say after each press, the lists, and the layout on a tablet."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from importlib import resources

import pytest
from playwright.sync_api import expect

from tangy_bt.cli.new_activity import write_activity
from tangy_bt.testing import findable_without_pip


def exported(app) -> list[dict]:
    out = app.store.with_suffix(".jsonl")
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "export", "bingo", "--store", str(app.store),
                    "--out", str(out)], check=True, capture_output=True)
    return [json.loads(line) for line in out.read_text().splitlines()]


def test_after_an_undo_the_panel_and_the_next_press_are_in_the_undone_situation(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Tell a joke", exact=True).click()
    expect(page.get_by_text("After telling a joke", exact=True)).to_be_visible()
    page.get_by_role("button", name="Undo #2").click()
    expect(page.get_by_text("After greeting the players", exact=True)).to_be_visible()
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
    page.get_by_role("button", name="Mark a number not called").click()
    page.get_by_role("button", name="Ask a player to remove incorrectly marked numbers on Bingo card",
                     exact=True).click()
    expect(page.get_by_text("#3: Ask a player to remove incorrectly marked numbers on Bingo card",
                            exact=True)).to_be_visible()
    page.get_by_role("button", name="Show card").click()
    expect(page.get_by_text("The card is marked right", exact=True)).to_be_visible()


def _tell_jokes(page, times: int) -> None:
    for number in range(1, times + 1):
        page.get_by_role("button", name="Tell a joke", exact=True).click()
        expect(page.get_by_text(f"#{number}: Tell a joke", exact=True)).to_be_visible()


def test_the_situation_reads_in_words_and_asking_to_see_the_card_is_said_apart(page, app, start_teaching):
    """After "Ask to show card" the panel kept "robot behavior: ask remove markers", as if
    nothing had happened: the robot's state stays by design, so the panel says what was done."""
    start_teaching(page, app)
    expect(page.get_by_text("Before Tangy has done anything", exact=True)).to_be_visible()
    expect(page.get_by_text("The card can't be seen", exact=True)).to_be_visible()
    page.get_by_role("button", name="Press help").click()
    page.get_by_role("button", name="Navigate to a player who requires help", exact=True).click()
    page.get_by_role("button", name="Mark a number not called").click()
    page.get_by_role("button", name="Ask a player to remove incorrectly marked numbers on Bingo card",
                     exact=True).click()
    page.get_by_role("button", name="Ask a player to show Bingo card", exact=True).click()
    expect(page.get_by_text("Tangy just did: Ask a player to show Bingo card", exact=True)).to_be_visible()
    expect(page.get_by_text("After asking to take off wrong markers", exact=True)).to_be_visible()
    expect(page.get_by_text(re.compile("robot behavior|ask remove markers"))).to_have_count(0)


def test_what_tangy_says_and_shows_is_on_the_page(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Call out a Bingo number", exact=True).click()
    said = page.get_by_text(re.compile(r"^Tangy said: “The next number is: [BINGO]-\d+”$"))
    expect(said).to_be_visible()
    number = re.search(r"[BINGO]-\d+", said.inner_text()).group(0)
    expect(page.get_by_text(f"On the tablet: {number}", exact=True)).to_be_visible()
    page.get_by_role("button", name="Call out a Bingo number", exact=True).click()
    expect(page.get_by_label("Said so far").get_by_text(f"The next number is: {number}")).to_be_visible()


def test_a_scenario_buttons_tooltip_is_its_text_escaped_once(page, app, start_teaching):
    start_teaching(page, app)
    title = page.get_by_role("button", name="Clear help").get_attribute("title")
    assert title == "the player's question is answered: help light off, card down"


def test_find_what_to_teach_next_says_it_is_working_and_shows_the_list_on_the_first_click(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    expect(page.get_by_text("#1: Greet players", exact=True)).to_be_visible()
    page.get_by_role("button", name="Find what to teach next").click()
    working = page.locator(".q-card").get_by_text("Playing simulated games to find the situations not taught yet")
    expect(working).to_be_visible(timeout=3000)  # where the list will be, not only in a passing toast
    expect(page.get_by_role("button", name="Find what to teach next")).to_be_disabled()
    expect(page.get_by_text("Teach next (most likely first):")).to_be_visible(timeout=120_000)
    expect(page.get_by_text(re.compile(r"^\d+% of decisions, taught \d+×: [A-Z]")).first).to_be_visible()


def test_the_demonstrations_list_says_how_many_more_and_shows_them(page, app, start_teaching):
    """The list stopped at 15 presses without saying so."""
    start_teaching(page, app)
    _tell_jokes(page, 16)
    expect(page.get_by_text("#4: Tell a joke", exact=True)).to_have_count(0)
    page.get_by_role("button", name="Show 4 more demonstrations").click()
    expect(page.get_by_text("#1: Tell a joke", exact=True)).to_be_visible()


def test_the_situations_list_says_how_many_more_and_shows_them(page, app, start_teaching):
    """It stopped at 12 rows without saying so."""
    table3 = resources.files("tangy_plugins.activities.bingo") / "data" / "table3.csv"
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "import", "bingo", str(table3), "--store",
                    str(app.store)], check=True, capture_output=True)
    start_teaching(page, app)
    more = page.get_by_role("button", name=re.compile(r"^Show \d+ more situations$"))
    expect(more).to_be_visible()
    hidden = int(re.search(r"\d+", more.inner_text()).group(0))
    rows = page.get_by_text(re.compile(r"\(taught \d+×\)$"))
    expect(rows).to_have_count(12)
    more.click()
    expect(rows).to_have_count(12 + hidden)


def test_ending_says_what_was_taught_and_points_to_learned(page, app, start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Tell a joke", exact=True).click()
    expect(page.get_by_text("#2: Tell a joke", exact=True)).to_be_visible()
    page.get_by_role("button", name="End teaching").click()
    expect(page.get_by_text("Ann, you saved 2 demonstrations in 2 situations.")).to_be_visible()
    expect(page.get_by_text("Bingo has 2 demonstrations in all, by Ann.")).to_be_visible()
    expect(page.get_by_role("link", name=re.compile("what Tangy learned"))).to_have_attribute("href", "/learned")


def test_on_an_upright_tablet_the_commands_and_the_perception_are_side_by_side(browser, app, start_teaching):
    context = browser.new_context(viewport={"width": 768, "height": 1024})
    page = context.new_page()
    try:
        start_teaching(page, app)
        commands = page.get_by_text("Robot command centre: what should Tangy do now?").bounding_box()
        perceives = page.get_by_text("What Tangy perceives", exact=True).bounding_box()
        assert perceives["x"] > commands["x"] + commands["width"] - 1 and abs(perceives["y"] - commands["y"]) < 40
        cut = page.evaluate("""() => [...document.querySelectorAll('.q-btn, .q-card .text-lg, .q-card .text-h6')]
            .filter(e => e.scrollWidth > e.clientWidth + 1).map(e => e.innerText)""")
        assert cut == []
        page.screenshot(path="/tmp/h21-teach-shots/teach-768x1024.png", full_page=True)
    finally:
        context.close()


def test_a_group_scenario_has_no_resident_to_pick_and_a_per_player_one_stages_the_picked_one(page, app,
                                                                                            start_teaching):
    """Trivia's "nobody answers" is about the whole room: the page used to send the picked resident
    with it, which the teaching session now refuses."""
    start_teaching(page, app, activity="Trivia")
    page.get_by_role("button", name="Ask the next question", exact=True).click()
    expect(page.get_by_text("A question is open", exact=True)).to_be_visible()
    group = page.locator(".q-card", has_text="Set up the room").locator(".row", has_text="The whole group:")
    expect(group.get_by_role("button", name="Nobody answers")).to_be_visible()
    expect(group.get_by_label("Resident")).to_have_count(0)
    page.get_by_role("button", name="Nobody answers").click()
    expect(page.get_by_text("Time is up", exact=True)).to_be_visible()
    page.get_by_label("Resident", exact=True).click()
    page.get_by_role("option", name="Harold", exact=True).click()
    page.get_by_role("button", name="Ask for help").click()
    page.get_by_role("button", name="Go to a player who asked for help", exact=True).click()
    expect(page.get_by_label("Room plan")).to_have_attribute("aria-label", re.compile("the robot is at .* seat"))


def test_a_fresh_activity_from_the_template_is_taught_with_its_group_and_per_player_scenarios_and_help(
        page, app_factory, tmp_path, monkeypatch, start_teaching):
    out = tmp_path / "tangy-charades"
    write_activity("charades", out)
    monkeypatch.setenv("PYTHONPATH", findable_without_pip(out, "charades", "tangy_charades"))
    app = app_factory()
    start_teaching(page, app, activity="Charades")
    for label in ("Greet the group", "Start the next round"):
        page.get_by_role("button", name=label, exact=True).click()
    expect(page.get_by_text("Round: open", exact=True)).to_be_visible()
    page.get_by_role("button", name="Raise hand").click()  # the first resident, picked by default
    expect(page.get_by_text("Hands: some", exact=True)).to_be_visible()
    page.get_by_role("button", name="Lower hand").click()
    page.get_by_role("button", name="Nobody answers").click()  # the whole group: no resident sent
    expect(page.get_by_text("Time: late", exact=True)).to_be_visible()
    page.get_by_role("button", name="Ask for help").click()
    expect(page.get_by_text("Someone is asking for help", exact=True)).to_be_visible()
    for label in ("Go to a player who asked for help", "Help the player who asked"):
        page.get_by_role("button", name=label, exact=True).click()
    expect(page.get_by_text("Nobody is asking for help", exact=True)).to_be_visible()
    page.get_by_role("button", name="Go back to the front of the room", exact=True).click()
    expect(page.get_by_text("At the front", exact=True)).to_be_visible()


def test_after_undoing_the_last_press_the_panel_says_it_was_undone_not_that_tangy_just_did_it(page, app,
                                                                                               start_teaching):
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Tell a joke", exact=True).click()
    expect(page.get_by_text("Tangy just did: Tell a joke", exact=True)).to_be_visible()
    page.get_by_role("button", name="Undo #2").click()
    expect(page.get_by_text("After greeting the players", exact=True)).to_be_visible()
    expect(page.get_by_text(re.compile("^Tangy just did"))).to_have_count(0)
    expect(page.get_by_text("You undid #2 (Tell a joke): it is not saved", exact=True)).to_be_visible()
    page.get_by_role("button", name="Undo #1").click()  # not the last press: what Tangy did last is kept
    expect(page.get_by_text("#1: Greet players", exact=True)).to_have_count(0)
    expect(page.get_by_text("You undid #2 (Tell a joke): it is not saved", exact=True)).to_be_visible()
    page.get_by_role("button", name="Call out a Bingo number", exact=True).click()
    expect(page.get_by_text("Tangy just did: Call out a Bingo number", exact=True)).to_be_visible()
    expect(page.get_by_text(re.compile("^You undid"))).to_have_count(0)


def test_a_silent_press_after_speech_does_not_say_tangy_has_said_nothing_yet(page, app, start_teaching):
    start_teaching(page, app)
    expect(page.get_by_text("Tangy has said nothing yet", exact=True)).to_be_visible()
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Press help").click()
    page.get_by_role("button", name="Navigate to a player who requires help", exact=True).click()
    expect(page.get_by_text("#2: Navigate to a player who requires help", exact=True)).to_be_visible()
    expect(page.get_by_label("Said so far").get_by_text("Hi! My name is Tangy", exact=False)).to_be_visible()
    expect(page.get_by_text("Tangy has said nothing yet", exact=True)).to_have_count(0)
    expect(page.get_by_text("Tangy said nothing this time; what it said before is below",
                            exact=True)).to_be_visible()


def test_closing_the_tab_while_finding_what_to_teach_next_leaves_no_traceback(browser, page, app, start_teaching):
    """The games' result came back for a page that was gone: NiceGUI's "Client has been deleted
    but is still being used" and a stack in the app's terminal."""
    closed = browser.new_context()
    first = closed.new_page()
    start_teaching(first, app)
    first.get_by_role("button", name="Greet players", exact=True).click()
    expect(first.get_by_text("#1: Greet players", exact=True)).to_be_visible()
    first.get_by_role("button", name="Find what to teach next").click()
    expect(first.get_by_text("Playing simulated games to find the situations not taught yet")).to_be_visible()
    closed.close()  # NiceGUI deletes the page's client 3 s later, long before the games end
    page.goto(f"{app.url}/teach")  # the session goes on; its games queue behind the first tab's
    page.get_by_role("button", name="Find what to teach next").click()
    expect(page.get_by_text("Teach next (most likely first):")).to_be_visible(timeout=600_000)  # a busy machine
    page.wait_for_timeout(2000)  # the first tab's result, handled just before
    app.assert_printed_no_stack()



#: The room plan's labels and their boxes on the screen (the robot's "T" is on its square).
PLAN_LABELS = """() => [...document.querySelectorAll('svg[aria-label^="Room plan"] text')]
    .filter(t => t.textContent !== 'T')
    .map(t => { const r = t.getBoundingClientRect(); return [t.textContent, r.left, r.top, r.right, r.bottom]; })"""


@pytest.mark.parametrize("size", [(1280, 800), (768, 1024)], ids=["1280x800", "768x1024"])
def test_the_residents_names_on_the_room_plan_do_not_overlap(browser, app, start_teaching, size):
    """Beside a resident asking for help, "Margaret (help)" ran into "Harold"."""
    context = browser.new_context(viewport={"width": size[0], "height": size[1]})
    page = context.new_page()
    try:
        start_teaching(page, app)
        plan = page.get_by_role("img", name=re.compile("^Room plan: 6 seats"))
        for resident in ("Margaret", "Harold", "Dorothy", "Betty"):
            page.get_by_label("Resident", exact=True).click()
            page.get_by_role("option", name=resident, exact=True).click()
            page.get_by_role("button", name="Press help").click()
        expect(plan).to_have_attribute("aria-label", re.compile("asking for help: Margaret, Harold, Dorothy, Betty$"))
        plan.screenshot(path=f"/tmp/h21-teach-shots/room-plan-{size[0]}x{size[1]}.png")
        labels = page.evaluate(PLAN_LABELS)
        assert {"Margaret (help)", "Walter", "front"} <= {text for text, *_ in labels}
        overlapping = [(a[0], b[0]) for i, a in enumerate(labels) for b in labels[i + 1:]
                       if a[1] < b[3] and b[1] < a[3] and a[2] < b[4] and b[2] < a[4]]
        assert overlapping == []
        box = plan.bounding_box()
        right, bottom = box["x"] + box["width"] + 1, box["y"] + box["height"] + 1
        assert [text for text, left, top, r, b in labels
                if not (box["x"] - 1 <= left and r <= right and box["y"] - 1 <= top and b <= bottom)] == []
    finally:
        context.close()


def test_a_press_the_room_does_not_call_for_is_named_as_its_button_and_goes_away(page, app, start_teaching):
    """The notice said "ask_mark_missing cannot be done now: no card in view that calls for
    ask_mark_missing", stayed until closed, and covered End teaching."""
    start_teaching(page, app)
    page.get_by_role("button", name="Celebrate a winning Bingo card", exact=True).click()
    notice = page.get_by_text("Celebrate a winning Bingo card can't be done now: no card in view that calls for this")
    expect(notice).to_be_visible()
    expect(page.get_by_text("celebrate", exact=False).filter(has_text="cannot")).to_have_count(0)
    expect(notice).to_be_hidden(timeout=10_000)
