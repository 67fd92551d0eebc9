"""A supervised game in *ask when unsure* in a real browser: the caregiver's clicks teach Tangy,
and its questions thin out as it learns."""

from __future__ import annotations

import re
import time

from playwright.sync_api import expect

from tangy_bt.learning import policy_file
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.policy import train

#: Long enough for a few numbers to be called (a realtime game).
PLAY_SECONDS = 150


def thin_policy(bingo, path):
    """The built-in demonstrations with each (situation, behavior) shown once: every situation
    has too little evidence to be sure of at first."""
    once = [(dict(zip(bingo.schema.feature_names, key)), behavior, 1)
            for (key, behavior) in bingo.default_demonstrations().counts]
    policy_file.save(train(Demonstrations.from_pairs(bingo.schema, once), seed=0), path)
    return path


def test_in_ask_when_unsure_the_prompts_thin_out_as_the_caregivers_clicks_teach_tangy(page, app, bingo, tmp_path):
    page.goto(app.url)
    page.get_by_text("Advanced", exact=True).click()
    page.get_by_label("A policy file, by its full path (instead of the choice above)").fill(
        str(thin_policy(bingo, tmp_path / "thin.json")))
    page.get_by_role("checkbox", name="Supervise: show each behavior before it starts").click()
    page.get_by_label("Your name (saved with every behavior you pick)").fill("Bea")
    page.get_by_label("Autonomy").click()
    page.get_by_role("option", name="Ask when unsure").click()
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text(re.compile("Bingo: running"))).to_be_visible()
    let_go, notice = page.get_by_role("button", name="Let it go"), page.get_by_text("Tangy goes ahead:")
    untaught = page.get_by_text("Nobody has taught Tangy this situation")
    asked, unknown, deadline = 0, 0, time.monotonic() + PLAY_SECONDS
    while time.monotonic() < deadline and not notice.is_visible():
        if let_go.is_visible():
            expect(page.get_by_text(re.compile("Asking because|Nobody has taught"))).to_be_visible()
            unknown += untaught.is_visible()  # counted apart: an answer there teaches, it corrects nothing
            let_go.click()
            asked += 1
            expect(let_go).to_be_hidden()  # the answer was taken
        time.sleep(0.1)
    assert asked - unknown >= 2, "at first every situation is too little known: Tangy asks"
    expect(notice).to_contain_text(re.compile(r"sure: (shown or answered here (\d+ times|twice|once)|caregivers answered "
                                              r"this choice here \d+ times)"))
    tally = page.get_by_label("Supervision so far")
    expect(tally).to_contain_text(re.compile(r"went ahead without asking"))
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("Bingo: over"))).to_be_visible()
    line = f"asked {asked} times, {asked - unknown} let go, 0 skipped, 0 replaced" + (
        f", {unknown} untaught answered" if unknown else "")
    expect(tally).to_contain_text(line)
    page.goto(f"{app.url}/learned")
    expect(page.get_by_text("What Tangy learned while supervised")).to_be_visible()
    expect(page.get_by_text(re.compile(re.escape(line)))).to_be_visible()
