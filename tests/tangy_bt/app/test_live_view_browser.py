"""The live game view in a real browser: the emergency stop's state in sight and uncovered
wherever the page is scrolled and whatever folds are open (and the stop's answer covers none of
the header's links); from one game to the next, what it shows of a game that is over, and that a
new game never shows the one before's."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import expect

from tangy_bt.app.frame import STOP_BUTTON, STOP_KEY

#: Whether the element's centre is on screen and the element itself (or a child) is what a click
#: there would reach: in view but under the header is not visible to a caregiver.
UNCOVERED = """el => {
  const r = el.getBoundingClientRect(), x = r.left + r.width / 2, y = r.top + r.height / 2;
  if (!r.width || !r.height || x < 0 || y < 0 || x > innerWidth || y > innerHeight) return false;
  const top = document.elementFromPoint(x, y);
  return !!top && (top === el || el.contains(top));
}"""
#: Where the page is scrolled before each stop, as a fraction of how far it can scroll.
SCROLLED = (0.0, 0.5, 1.0)


def assert_uncovered(locator) -> None:
    expect(locator).to_be_in_viewport(ratio=1)
    assert locator.evaluate(UNCOVERED), f"{locator} is covered"


#: Samples, every 50 ms, the game's status line and its "What Tangy is doing, and why" panel.
SAMPLE = """() => {
  window.tangySamples = [];
  setInterval(() => {
    const status = [...document.querySelectorAll('.text-h6')].find(e => /^(Bingo|Trivia): /.test(e.textContent));
    const panel = [...document.querySelectorAll('.tangy-panel')]
      .find(e => e.textContent.startsWith('What Tangy is doing'));
    window.tangySamples.push([status ? status.textContent : '', panel ? panel.textContent : '']);
  }, 50);
}"""


def choose_activity(page, title: str) -> None:
    page.get_by_label("Activity").click()
    page.get_by_role("option", name=title, exact=True).click()


def why_panel(page):
    return page.locator(".tangy-panel").filter(has_text="What Tangy is doing, and why")


def end_game(page, title: str) -> None:
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile(f"^{title}: over"))).to_be_visible()


def supervise(page) -> None:
    supervised = page.get_by_role("checkbox", name="Supervise: show each behavior before it starts")
    if supervised.get_attribute("aria-checked") != "true":
        supervised.click()
    page.get_by_label("Your name (saved with every behavior you pick)").fill("Bea")


def test_a_new_game_never_shows_the_decision_or_the_behaviors_of_the_game_before(page, app):
    """Both games are supervised: the second's first decision waits for the caregiver, the time
    the page had to show the first game's."""
    page.goto(app.url)
    choose_activity(page, "Trivia")
    supervise(page)
    page.get_by_role("button", name="Start game").click()
    page.get_by_role("button", name="Let it go").click()
    expect(why_panel(page)).to_contain_text("Decided in: ")
    end_game(page, "Trivia")
    before = why_panel(page).text_content()
    page.evaluate(SAMPLE)
    choose_activity(page, "Bingo")
    supervise(page)
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    page.get_by_label("Or do this instead").click()
    expect(page.get_by_role("option", name="Call out a Bingo number")).to_be_visible()  # not Trivia's list
    page.keyboard.press("Escape")
    page.get_by_role("button", name="Let it go").click()  # until then the second game has decided nothing
    expect(why_panel(page)).to_contain_text("the card can")  # a situation in Bingo's words
    samples = page.evaluate("window.tangySamples")
    shown = [panel for status, panel in samples if status.startswith("Bingo")]
    assert shown, "the sampler saw the second game"
    assert before not in shown, "the second game showed the first game's decision"


def do_instead(page, label: str) -> None:
    page.get_by_label("Or do this instead").click()
    page.get_by_role("option", name=label, exact=True).click()
    page.get_by_role("button", name="Do this instead").click()


def test_the_game_over_line_counts_a_number_whose_call_a_pause_cut_short(page, app):
    """Two calls are heard, the second cut short by a pause: the result says 2 numbers."""
    page.goto(app.url)
    supervise(page)
    page.get_by_role("button", name="Start game").click()
    do_instead(page, "Call out a Bingo number")
    expect(why_panel(page)).to_contain_text('"The next number is: ')
    first = why_panel(page).text_content()
    expect(page.get_by_text(re.compile("^Tangy is about to: "))).to_be_visible(timeout=30_000)  # the call is over
    do_instead(page, "Call out a Bingo number")
    expect(why_panel(page)).not_to_have_text(first)
    expect(why_panel(page)).to_contain_text('"The next number is: ')
    page.get_by_role("button", name="Pause").click()
    expect(page.get_by_text("Bingo: paused")).to_be_visible()
    end_game(page, "Bingo")
    expect(page.get_by_text(re.compile("^Bingo: over"))).to_contain_text("after 2 numbers")


def test_after_the_game_only_starting_a_new_one_is_offered(page, app):
    page.goto(app.url)
    page.get_by_role("button", name="Start game").click()
    page.get_by_role("button", name="Pause").click()
    expect(page.get_by_text("Bingo: paused")).to_be_visible()
    end_game(page, "Bingo")
    for gone in ("Resume", "Pause", "End game", "Release emergency stop"):
        expect(page.get_by_role("button", name=gone, exact=True)).to_be_hidden()
    page.get_by_role("button", name="Start a new game").click()
    form = page.get_by_text("Start a game", exact=True)
    expect(form).to_be_in_viewport()
    page.wait_for_timeout(500)  # scrolled
    assert_uncovered(form)


@pytest.mark.parametrize("size", [(1280, 800), (768, 1024)], ids=["laptop", "tablet"])
def test_the_stop_banner_and_release_are_in_view_and_uncovered_wherever_the_page_is(browser, app, size):
    context = browser.new_context(viewport={"width": size[0], "height": size[1]})
    page = context.new_page()
    page.set_default_timeout(20_000)
    page.goto(app.url)
    page.get_by_text(re.compile(r"^Residents taking part")).click()
    page.get_by_text("Advanced", exact=True).click()
    expect(page.get_by_label("A policy file, by its full path (instead of the choice above)")).to_be_visible()
    start = page.get_by_role("button", name="Start game")
    start.scroll_into_view_if_needed()
    start.click()
    status = page.get_by_text("Bingo: running")
    expect(status).to_be_in_viewport()
    page.wait_for_timeout(500)  # the scroll to the game has happened
    assert_uncovered(status)  # the page scrolled to the game, its first line below the header
    banner = page.get_by_role("alert").filter(has_text="EMERGENCY STOP")
    release = page.get_by_role("button", name="Release emergency stop")
    for n, where in enumerate(SCROLLED):
        page.evaluate(f"window.scrollTo(0, (document.documentElement.scrollHeight - innerHeight) * {where})")
        page.wait_for_timeout(300)
        if n % 2:
            page.get_by_role("button", name=STOP_BUTTON).click()
        else:
            page.keyboard.press(STOP_KEY)
        expect(banner).to_be_visible()
        page.wait_for_timeout(500)  # the stop's answer and the header have settled
        assert_uncovered(banner)
        assert_uncovered(release)
        links = page.locator(".q-header a")
        for i in range(links.count()):
            assert_uncovered(links.nth(i))
        page.screenshot(path=f"/tmp/facil/stop-{size[0]}-{where}.png")
        release.click()
        expect(banner).to_have_count(0)
    context.close()


def test_before_any_game_the_page_shows_no_stop_banner(page, app):
    """The banner lives in the header, drawn before any game: it showed "Release emergency stop"
    on a fresh page where nothing had been stopped."""
    page.goto(app.url)
    expect(page.get_by_role("button", name="Start game")).to_be_visible()
    expect(page.get_by_role("button", name="Release emergency stop")).to_have_count(0)
    expect(page.get_by_role("alert")).to_have_count(0)
