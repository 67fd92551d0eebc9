"""The emergency stop in a real browser, with the page's websocket cut: the button and the key
still stop Tangy through the stop's own endpoint, and the page shows that Tangy confirmed it."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import expect

from tangy_bt.app.frame import STOP_KEY

PASSPHRASE = "blue-teapot-42"


def events_of(facility) -> list[dict]:
    """The game's events, from its one record in the facility (``FACILITY/sessions/``)."""
    from tangy_bt.sessions.archive import SessionArchive

    kept = SessionArchive(facility).summaries("bingo")
    assert len(kept) == 1, kept
    return SessionArchive(facility).read(kept[0].id).events


@pytest.fixture
def cut_websocket():
    """``cut(page)`` forwards the page's websocket until ``cut.now()``; after it, nothing the page
    sends reaches the server (what a websocket lost under load does to a click)."""
    state = {"cut": False}

    def route(ws) -> None:
        server = ws.connect_to_server()
        ws.on_message(lambda message: None if state["cut"] else server.send(message))

    def cut(page) -> None:
        page.route_web_socket(re.compile("_nicegui_ws"), route)

    cut.now = lambda: state.update(cut=True)
    return cut


def start_game(page, url: str) -> None:
    page.goto(url)
    page.get_by_role("button", name="Start game").click()
    expect(page.get_by_text("Bingo: running")).to_be_visible()


def assert_stopped_by_the_endpoint(page, facility) -> None:
    answer = page.get_by_role("status").filter(has_text="Emergency stop")
    expect(answer).to_have_text("Emergency stop: Tangy has stopped. Press Release to go on, or End game.")
    logged = events_of(facility)
    assert [e for e in logged if e["type"] == "console"][-1] | {"t": 0, "wall": 0} == {
        "t": 0, "wall": 0, "type": "console", "action": "emergency_stop", "confirmed": True}


def test_the_button_stops_the_game_through_its_own_endpoint_when_the_websocket_is_lost(page, app,
                                                                                       cut_websocket):
    cut_websocket(page)
    start_game(page, app.url)
    page.wait_for_timeout(1500)  # the robot is doing something
    cut_websocket.now()
    page.get_by_role("button", name=re.compile("^Emergency stop")).click()
    assert_stopped_by_the_endpoint(page, app.facility)


def test_in_passphrase_mode_the_key_stops_the_game_through_the_endpoint_with_the_page_cookie(
        page, app_factory, cut_websocket):
    guarded = app_factory("--passphrase", PASSPHRASE)
    cut_websocket(page)
    start_game(page, f"{guarded.url}/?key={PASSPHRASE}")
    cut_websocket.now()
    page.keyboard.press(STOP_KEY)
    assert_stopped_by_the_endpoint(page, guarded.facility)
