"""Every page of the app, in a real browser, as a caregiver sees it: in her words, not the
programmers' (a list of words found on the pages before, file paths, commands, ids and the
computer's account), also with what a caregiver trial filled them with (a kept session, a trained
policy, a teaching session, a game starting); and readable: every text and every notification has
a contrast of at least 4.5:1 (WCAG AA), computed from the rendered colours."""

from __future__ import annotations

import getpass
import re

import pytest
from playwright.sync_api import expect

from tangy_bt.app.frame import PAGES, STOP_BUTTON
from tangy_bt.cli.main import main
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.registry import load_plugins

#: Programmers' words caregivers met on the pages; internal ids (``sing_a_song``) are found apart.
JARGON = ("Occluded", "Mark uncalled", "Miss called", "retargeted", "key poses", "preempted", "stops call_number",
          "pip install", "tangy study", "gini", "Seed", "Tree number", "Fig. 8", "UTC")
#: An internal id: words joined by underscores, not inside a file's path or name.
INTERNAL_ID = re.compile(r"(?<![\w/.-])[a-z]+(?:_[a-z0-9]+)+(?![\w/.-])")
#: What else only a programmer reads: where a file is, what to type, how the code names things.
PROGRAMMERS_TEXT = {
    "a file's path": re.compile(r"(?<![\w:/.])/(?:[\w.-]+/)+[\w.-]+"),
    "a command to type": re.compile(r"\btangy [a-z]"),
    "a resident's id": re.compile(r"\(p\d+\)"),
    "a session's id": re.compile(r"\d{4}-\d\d-\d\dT\d{6}Z"),
    "the computer's account": re.compile(rf"\b{re.escape(getpass.getuser())}\b"),
    "an activity's id": re.compile(rf"\b(?:{'|'.join(load_plugins().activity_names)})\b"),
}
MINIMUM_CONTRAST = 4.5

#: Every element's own text with its colour over what is rendered behind it (walking up for the
#: first background; opacities multiply). Disabled controls are exempt (WCAG 1.4.3).
CONTRASTS = """
() => {
  const rgba = s => { const m = s.match(/rgba?\\(([^)]+)\\)/); if (!m) return [0, 0, 0, 0];
                      const v = m[1].split(',').map(Number); return [v[0], v[1], v[2], v.length > 3 ? v[3] : 1]; };
  const over = (top, under) => { const a = top[3]; return [0, 1, 2].map(i => top[i] * a + under[i] * (1 - a)); };
  const lum = c => { const f = v => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
                     return 0.2126 * f(c[0]) + 0.7152 * f(c[1]) + 0.0722 * f(c[2]); };
  const background = el => {
    const layers = [];
    for (let e = el; e; e = e.parentElement) {
      const c = rgba(getComputedStyle(e).backgroundColor);
      if (c[3] > 0) { layers.push(c); if (c[3] >= 1) break; }
    }
    let colour = [255, 255, 255];
    for (const layer of layers.reverse()) colour = over(layer, colour);
    return colour;
  };
  const found = [];
  for (const el of document.querySelectorAll('body *')) {
    const own = [...el.childNodes].filter(n => n.nodeType === 3).map(n => n.textContent).join('').trim();
    if (!own || ['SCRIPT', 'STYLE', 'NOSCRIPT'].includes(el.tagName) || el.closest('.q-icon')) continue;
    const box = el.getBoundingClientRect(), style = getComputedStyle(el);
    if (!box.width || !box.height || style.visibility === 'hidden' || style.display === 'none') continue;
    if (el.closest('[disabled], .disabled, [aria-disabled="true"], [aria-hidden="true"]')) continue;
    let opacity = 1;
    for (let e = el; e; e = e.parentElement) opacity *= Number(getComputedStyle(e).opacity);
    if (opacity === 0) continue;
    const under = background(el), text = rgba(style.color);
    const seen = over([text[0], text[1], text[2], text[3] * opacity], under);
    const [a, b] = [lum(seen), lum(under)].sort((x, y) => y - x);
    found.push({text: own.slice(0, 60), ratio: (a + 0.05) / (b + 0.05), colour: style.color,
                under: 'rgb(' + under.map(Math.round).join(',') + ')'});
  }
  return found;
}
"""


#: The text a reader sees: every visible text node, not the names of icons (Material's ligatures).
VISIBLE_TEXT = """
() => [...document.querySelectorAll('body *')].filter(el => {
  const box = el.getBoundingClientRect(), style = getComputedStyle(el);
  return box.width && box.height && style.visibility !== 'hidden' && !el.closest('.q-icon, .material-icons')
         && !['SCRIPT', 'STYLE', 'NOSCRIPT'].includes(el.tagName);
}).map(el => [...el.childNodes].filter(n => n.nodeType === 3).map(n => n.textContent).join('').trim())
  .filter(Boolean).join('\\n')
"""


def app_pages(page, app) -> list[str]:
    """Every page the header links to: the app's and the activities' own."""
    page.goto(app.url)
    expect(page.get_by_role("button", name=STOP_BUTTON)).to_be_visible()
    paths = [re.sub(r"^https?://[^/]+", "", link.get_attribute("href")) for link in page.locator("header a").all()]
    assert {p.path for p in PAGES} <= set(paths) and len(paths) > len(PAGES), paths
    return paths


def with_a_game(page, app) -> None:
    """The Facilitate page with a supervised game and the why panel filled in."""
    page.goto(app.url)
    page.get_by_role("checkbox", name="Supervise: show each behavior before it starts").click()
    page.get_by_label("Your name (saved with every behavior you pick)").fill("Bea")
    page.get_by_role("button", name="Start game").click()
    page.get_by_role("button", name="Let it go").click()
    expect(page.get_by_text(re.compile("^Decided in: "))).to_be_visible()


def jargon_in(text: str) -> list[str]:
    words = [w for w in JARGON if re.search(rf"(?<!\w){re.escape(w)}(?!\w)", text, re.IGNORECASE)]
    shapes = [f"{what}: {found.group()}" for what, pattern in PROGRAMMERS_TEXT.items()
              if (found := pattern.search(text))]
    return words + shapes + sorted(set(INTERNAL_ID.findall(text)))


@pytest.fixture
def lived_in(app_factory, monkeypatch):
    """An app whose facility has what a trial leaves: a kept game (nobody named: the computer's
    account ran it) and demonstrations to train from; on a clock that is not UTC, as a
    facility's is."""
    monkeypatch.setenv("TZ", "Europe/Berlin")
    started = app_factory()
    assert main(["run", "bingo", "--seed", "3", "--quiet", "--facility", str(started.facility)]) == 0
    bingo = load_plugins().activity("bingo")
    with DemonstrationStore(started.store) as store:
        for state, behavior, count in bingo.default_demonstrations().canonical():
            for t in range(count):
                store.record(bingo.schema, state, behavior, teacher="Ann", session="trial", t=float(t))
    return started


def text_after(page, act) -> str:
    """The page's text once ``act`` (clicks) has made it show what it shows next."""
    act()
    page.wait_for_timeout(500)
    return page.evaluate(VISIBLE_TEXT)


def test_no_page_speaks_the_programmers_language(page, lived_in):
    app = lived_in
    found = {}
    for path in app_pages(page, app):
        page.goto(app.url + path)
        expect(page.get_by_role("button", name=STOP_BUTTON)).to_be_visible()
        page.wait_for_timeout(500)  # the page's first refresh
        found[path] = jargon_in(page.evaluate(VISIBLE_TEXT))
    page.goto(app.url)
    page.get_by_label("Activity").click()
    page.get_by_role("option", name="Trivia", exact=True).click()
    expect(page.get_by_label("Activity")).to_have_value("Trivia")
    found["/ (Trivia chosen)"] = jargon_in(text_after(page, lambda: None))
    page.goto(f"{app.url}/history")
    page.get_by_role("button", name=re.compile("^Replay")).first.click()
    slider = page.get_by_role("slider", name="Time in the session")
    expect(slider).to_be_visible()
    slider.focus()
    found["/history/… (a replay, at its end)"] = jargon_in(text_after(page, lambda: page.keyboard.press("End")))
    page.goto(f"{app.url}/learned")
    page.get_by_role("button", name="Train from the demonstrations").click()
    expect(page.get_by_text(re.compile("^Learned from"))).to_be_visible(timeout=120_000)
    found["/learned (just trained)"] = jargon_in(page.evaluate(VISIBLE_TEXT))
    page.goto(f"{app.url}/teach")
    page.get_by_label("Your name (saved with every demonstration)").fill("Ann")
    page.get_by_role("button", name="Start teaching").click()
    expect(page.get_by_text("Teaching Bingo as Ann")).to_be_visible()
    text = text_after(page, lambda: page.get_by_label("Resident", exact=True).click())
    found["/teach (teaching)"] = jargon_in(text)
    page.keyboard.press("Escape")
    page.get_by_role("button", name="End teaching").click()
    expect(page.get_by_text("Ann, you saved 0 demonstrations", exact=False)).to_be_visible()
    with_a_game(page, app)
    found["/ (a game running, its notice shown)"] = jargon_in(page.evaluate(VISIBLE_TEXT))
    spoken = "\n".join(f"{path}: {'; '.join(words)}" for path, words in found.items() if words)
    assert not spoken, spoken


#: Waits for every animation that ends (a notification fading in) to end: a text halfway in is
#: not the colour it will be read in. Endless ones (a spinner) are not waited for.
ANIMATIONS_ENDED = """
async () => { await Promise.all(document.getAnimations()
  .filter(a => a.effect && a.effect.getComputedTiming().endTime !== Infinity)
  .map(a => a.finished.catch(() => null))); }
"""


def low_contrast(page) -> list[str]:
    page.evaluate(ANIMATIONS_ENDED)
    return sorted({f"{t['text']!r}: {t['ratio']:.2f}:1 ({t['colour']} on {t['under']})"
                   for t in page.evaluate(CONTRASTS) if t["ratio"] < MINIMUM_CONTRAST})


def test_every_text_on_every_page_has_enough_contrast(page, app):
    found = {}
    for path in app_pages(page, app):
        page.goto(app.url + path)
        expect(page.get_by_role("button", name=STOP_BUTTON)).to_be_visible()
        page.wait_for_timeout(500)
        found[path] = low_contrast(page)
    with_a_game(page, app)
    found["/ (a game running)"] = low_contrast(page)
    assert not {path: texts for path, texts in found.items() if texts}


@pytest.mark.parametrize("kind", ["positive", "negative", "warning"])
def test_every_kind_of_notification_has_enough_contrast(page, app, kind):
    page.goto(app.url)
    if kind == "positive":  # "Saved 6 residents"
        page.get_by_text(re.compile(r"^Residents taking part")).click()
        page.get_by_role("button", name="Save residents").click()
    elif kind == "negative":  # a one-line error: supervising without a name
        page.get_by_role("checkbox", name="Supervise: show each behavior before it starts").click()
        page.get_by_role("button", name="Start game").click()
    else:  # the stop pressed with nothing running
        page.get_by_role("button", name=STOP_BUTTON).click()
    notification = page.locator(".q-notification").first
    expect(notification).to_be_visible()
    assert not low_contrast(page)
