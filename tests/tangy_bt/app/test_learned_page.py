"""The Learned page in a real browser: it loads a policy off the event loop (another tab's
emergency stop is answered while a large policy is still being rebuilt), and a broken policy
file is an error on the page, not HTTP 500."""

from __future__ import annotations

from playwright.sync_api import expect

from tangy_bt.app.learned_page import policy_path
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
    path = policy_path(app.facility, "bingo")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"[" * 100_000 + b"]" * 100_000)  # a RecursionError in the standard json module
    response = page.goto(f"{app.url}/learned")
    assert response.status == 200
    expect(page.get_by_text("The last policy cannot be shown")).to_be_visible()
    expect(page.get_by_text("not a tangy policy file")).to_be_visible()
