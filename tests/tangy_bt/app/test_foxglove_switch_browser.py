"""The Facilitate page's Foxglove switch in a real browser: switched on under Advanced, the
game is served live on loopback at the address the page shows, a Foxglove client sees its
channels, the server is gone when the game ends, and the switch is remembered."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import expect

from tangy_bt.app.foxglove_switch import LABEL

pytest.importorskip("tangy_bt.sessions.foxglove_live")
ADDRESS = re.compile(r"Foxglove: connect to (ws://127\.0\.0\.1:\d+) ")


def test_switched_on_the_game_is_served_live_until_it_ends(page, app_factory, foxglove_channels):
    app = app_factory("--foxglove-port", "0")  # any free port: tests run side by side
    page.goto(app.url)
    page.get_by_text("Advanced", exact=True).click()
    switch = page.get_by_role("switch", name=LABEL)
    expect(switch).not_to_be_checked()
    switch.click()
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()
    line = page.get_by_text(ADDRESS)
    expect(line).to_be_visible()
    url = ADDRESS.match(line.inner_text()).group(1)
    channels = foxglove_channels(url)
    assert {"/events": "tangy.Event", "/decisions": "tangy.Decision",
            "/transcript": "foxglove.Log"}.items() <= channels.items()
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()
    expect(page.get_by_text(re.compile("^Bingo: over"))).to_be_visible()
    expect(page.get_by_text(ADDRESS)).to_have_count(0)
    with pytest.raises(OSError):
        foxglove_channels(url)
    page.goto(app.url)
    page.get_by_text("Advanced", exact=True).click()
    expect(page.get_by_role("switch", name=LABEL)).to_be_checked()
    app.assert_printed_no_stack()

