"""The live Foxglove WebSocket on loopback: a client connecting while the game is served sees
its channels advertised with their schemas; a busy port is one line, exit 2."""

from __future__ import annotations

import asyncio
from concurrent.futures import ThreadPoolExecutor
import json

import pytest

from tangy_bt.cli.main import main
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.sessions.recording import record_game

websockets = pytest.importorskip("websockets")
foxglove_live = pytest.importorskip("tangy_bt.sessions.foxglove_live")


async def advertised(url: str) -> dict[str, str]:
    """Topic → schema name of every channel the server advertises to a new client."""
    async with websockets.connect(url, subprotocols=["foxglove.sdk.v1"], open_timeout=10) as client:
        found: dict[str, str] = {}
        while True:
            try:
                message = json.loads(await asyncio.wait_for(client.recv(), timeout=2))
            except TimeoutError:
                return found
            if message.get("op") == "advertise":
                found.update({c["topic"]: c["schemaName"] for c in message["channels"]})


def test_a_client_on_loopback_sees_the_games_channels(bingo, registry, table3_policy, tmp_path):
    server = foxglove_live.LiveServer(0, bingo.format_event)
    assert server.url.startswith("ws://127.0.0.1:")
    settings = SessionSettings(seed=1)
    recorder = record_game(tmp_path, "bingo", settings, policy_file=None, policy=table3_policy, who="Ann",
                           warn=print, observers=[server])
    try:
        with Session(bingo, table3_policy, registry, settings, [recorder]) as session:
            recorder.attach(session.parts)
            session.run()
        with ThreadPoolExecutor(1) as thread:  # a loop of its own: the browser tests' Playwright owns this one's
            topics = thread.submit(asyncio.run, advertised(server.url)).result()
    finally:
        recorder.close()  # and the server with it
    assert topics == {"/events": "tangy.Event", "/decisions": "tangy.Decision", "/transcript": "foxglove.Log",
                      "/scene": "foxglove.SceneUpdate"}


def test_a_busy_port_is_one_line_and_exit_2(tmp_path, capsys):
    busy = foxglove_live.LiveServer(0)
    port = busy.server.port
    try:
        assert main(["run", "bingo", "--quiet", "--foxglove", str(port),
                     "--facility", str(tmp_path)]) == 2
    finally:
        busy.close()
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith(f"tangy: error: cannot serve Foxglove on port {port}: ")
    assert "Address already in use" in err[0]
