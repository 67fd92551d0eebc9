"""A game of the app served live to Foxglove: a taken port is one plain line and the game is
not kept from starting; the switch off serves nothing."""

from __future__ import annotations

import pytest

from tangy_bt.app.foxglove_serving import serve
from tangy_bt.errors import TangyError

foxglove_live = pytest.importorskip("tangy_bt.sessions.foxglove_live")


def test_a_taken_port_is_one_plain_line_and_nothing_to_serve(bingo):
    busy = foxglove_live.LiveServer(0)
    port = busy.server.port
    try:
        live = serve(port, bingo.format_event)
    finally:
        busy.close()
    assert live is not None and live.observers == []
    assert live.line == (f"Foxglove: not shown live, another program uses port {port}; "
                         "the game goes on.")


def test_a_free_port_says_where_to_connect(bingo, foxglove_channels):
    live = serve(0, bingo.format_event)
    assert live is not None
    (server,) = live.observers
    try:
        assert live.line.startswith(f"Foxglove: connect to {server.url} ")
        assert foxglove_channels(server.url) == {}  # nothing logged yet: served, no channel advertised
    finally:
        server.close()


def test_the_switch_off_serves_nothing(bingo):
    assert serve(None, bingo.format_event) is None


def test_without_the_sdk_one_line_in_plain_words(bingo, monkeypatch):
    def missing():
        raise TangyError("MCAP and Foxglove need foxglove-sdk: pip install 'tangy-bt[logs]'")

    monkeypatch.setattr(foxglove_live, "foxglove_sdk", missing)
    live = serve(0, bingo.format_event)
    assert live is not None and live.observers == []
    assert live.line.startswith("Foxglove: not shown live") and "pip" not in live.line
