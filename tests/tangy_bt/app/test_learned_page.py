"""The Learned page in a real browser: it loads a policy off the event loop (another tab's
emergency stop is answered while a large policy is still being rebuilt), and a broken policy
file is an error on the page, not HTTP 500."""

from __future__ import annotations

import re
import subprocess
import sys
from importlib import resources

from playwright.sync_api import expect

from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.learning import policy_file
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import ActivityPolicy
from tangy_bt.registry import load_plugins

#: Every built-in demonstration taught 250 times: 100 000, well within policy_file.MAX_PAIRS, and
#: seconds to rebuild (a million took 32 s here, on the event loop).
TIMES_TAUGHT = 250
LOADING, LOADED = "Loading the policy trained last", "Showing the policy trained last"


def large_policy(path) -> None:
    bingo = load_plugins().activity("bingo")
    taught = [(state, behavior, count * TIMES_TAUGHT)
              for state, behavior, count in bingo.default_demonstrations().canonical()]
    policy = ActivityPolicy(bingo.schema).fit(Demonstrations.from_pairs(bingo.schema, taught))
    path.parent.mkdir(parents=True)
    policy_file.save(policy, path)


def shows(page, text: str) -> bool:
    return page.evaluate("text => document.body !== null && document.body.innerText.includes(text)", text)


def test_a_stop_in_one_tab_is_answered_while_another_loads_a_large_policy(page, app, stop_in_another_tab):
    large_policy(app.facility / "policies" / "bingo.json")
    page.goto(f"{app.url}/learned", wait_until="commit")  # before the fix: once the policy is loaded
    page.wait_for_function("texts => document.body !== null && texts.some(t => document.body.innerText.includes(t))",
                           arg=[LOADING, LOADED], polling=100)

    stop_in_another_tab()
    loaded_when_answered = shows(page, LOADED)  # read after the answer: it was so when answered

    expect(page.get_by_text(LOADED)).to_be_visible(timeout=180_000)  # slow on a shared machine
    assert not loaded_when_answered, "the stop was answered only once the other tab's policy had loaded"


def test_a_broken_policy_file_is_shown_as_an_error_not_a_server_error(page, app):
    path = FacilityFolder(app.facility).single_policy("bingo")  # kept before policies were dated
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"[" * 100_000 + b"]" * 100_000)  # a RecursionError in the standard json module
    response = page.goto(f"{app.url}/learned")
    assert response.status == 200
    expect(page.get_by_text("The last policy cannot be shown")).to_be_visible()
    expect(page.get_by_text("not a tangy policy file")).to_be_visible()


def table3_policy(path) -> None:
    bingo = load_plugins().activity("bingo")
    path.parent.mkdir(parents=True, exist_ok=True)
    policy_file.save(ActivityPolicy(bingo.schema).fit(bingo.default_demonstrations()), path)


def test_the_tree_fits_its_box_reads_in_words_and_zooms_and_pans(page, app):
    """The picture was 3 205 px wide in a 1 184 px box, its root off-screen, its boxes saying
    "card=occluded <= 0.5" and "gini = 0.858"."""
    table3_policy(FacilityFolder(app.facility).single_policy("bingo"))
    page.goto(f"{app.url}/learned")
    picture = page.get_by_role("img", name="Decision tree 1 of 100")
    expect(picture.locator("svg")).to_be_visible(timeout=60_000)
    box, svg = picture.bounding_box(), picture.locator("svg").bounding_box()
    assert svg["width"] <= box["width"] + 1 and svg["height"] <= box["height"] + 1
    root = picture.locator("g.node").first.bounding_box()
    assert box["x"] <= root["x"] and root["x"] + root["width"] <= box["x"] + box["width"]
    words = picture.inner_text()
    assert "gini" not in words and "<=" not in words and "?" in words and "%" in words
    page.get_by_role("button", name="Zoom in").click()
    page.wait_for_function("() => { const b = document.querySelector('.tangy-tree-box');"
                           " return b.scrollWidth > b.clientWidth; }")
    before = page.evaluate("() => document.querySelector('.tangy-tree-box').scrollLeft")
    picture.scroll_into_view_if_needed()
    box = picture.bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 - 200, box["y"] + box["height"] / 2, steps=5)
    page.mouse.up()
    assert page.evaluate("() => document.querySelector('.tangy-tree-box').scrollLeft") != before
    page.screenshot(path="/tmp/h21-teach-shots/learned-tree-1280x800.png", full_page=True)


def test_choices_under_five_percent_read_rarely_not_as_bars(page, app):
    table3_policy(FacilityFolder(app.facility).single_policy("bingo"))
    page.goto(f"{app.url}/learned")
    expect(page.get_by_text(LOADED)).to_be_visible(timeout=60_000)
    expect(page.get_by_text("After calling a number · at the front · nobody is asking for help · "
                            "the card can't be seen")).to_be_visible()
    expect(page.get_by_text(re.compile(r"^Rarely: ")).first).to_be_visible()
    expect(page.get_by_role("img", name=re.compile(r": [0-4]%$"))).to_have_count(0)


def import_table3(app) -> None:
    table3 = resources.files("tangy_plugins.activities.bingo") / "data" / "table3.csv"
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "import", "bingo", str(table3), "--store",
                    str(app.store)], check=True, capture_output=True)


def test_the_training_bar_goes_away_when_training_is_done(page, app):
    """It stayed part-filled under "Learned from ...", as if training still ran."""
    import_table3(app)
    page.goto(f"{app.url}/learned")
    expect(page.get_by_text("Nothing trained yet for this activity.")).to_be_visible()
    page.get_by_role("button", name="Train from the demonstrations").click()
    expect(page.get_by_text(re.compile(r"^Learned from \d+ demonstrations"))).to_be_visible(timeout=120_000)
    expect(page.get_by_label("Training progress")).to_be_hidden()


def test_the_training_bar_goes_away_when_training_fails(page, app):
    """It stayed at "Training: 75 of 100 trees" under the error, as if training still ran."""
    import_table3(app)
    page.goto(f"{app.url}/learned")
    expect(page.get_by_text("Nothing trained yet for this activity.")).to_be_visible()
    app.facility.mkdir(parents=True, exist_ok=True)
    (app.facility / "policies").write_text("not a folder")  # the trained policy cannot be kept
    page.get_by_role("button", name="Train from the demonstrations").click()
    expect(page.get_by_role("alert").filter(has_text="cannot write")).to_be_visible(timeout=120_000)
    expect(page.get_by_label("Training progress")).to_be_hidden()
    expect(page.get_by_text(re.compile(r"^Training: "))).to_have_count(0)


def test_closing_the_tab_while_finding_untaught_situations_leaves_no_traceback(browser, page, app):
    table3_policy(FacilityFolder(app.facility).single_policy("bingo"))
    closed = browser.new_context()
    first = closed.new_page()
    for tab in (first, page):
        tab.goto(f"{app.url}/learned")
        expect(tab.get_by_text(LOADED)).to_be_visible(timeout=60_000)
    first.get_by_role("button", name="Find untaught situations").click()
    expect(first.get_by_text("Playing simulated games to find the situations Tangy meets")).to_be_visible()
    closed.close()  # NiceGUI deletes the tab's client 3 s later, long before the games end
    page.get_by_role("button", name="Find untaught situations").click()  # its games queue behind the first's
    expect(page.get_by_text(re.compile(r"^\d+% of decisions: |^Every situation met")).first).to_be_visible(
        timeout=600_000)  # a busy machine
    page.wait_for_timeout(2000)  # the closed tab's result, handled just before
    app.assert_printed_no_stack()
