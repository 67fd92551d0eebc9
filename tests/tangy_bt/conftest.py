"""Fixtures for the package's own tests: a Foxglove WebSocket client, as Foxglove connects."""

from __future__ import annotations

import asyncio
import json
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

import pytest


async def _advertised(url: str) -> dict[str, str]:
    import websockets

    async with websockets.connect(url, subprotocols=["foxglove.sdk.v1"], open_timeout=10) as client:
        found: dict[str, str] = {}
        while True:
            try:
                message = json.loads(await asyncio.wait_for(client.recv(), timeout=2))
            except TimeoutError:
                return found
            if message.get("op") == "advertise":
                found.update({c["topic"]: c["schemaName"] for c in message["channels"]})


@pytest.fixture
def foxglove_channels() -> Callable[[str], dict[str, str]]:
    """Topic → schema name of every channel a live server at ``url`` advertises to a new client
    (connecting raises OSError when nothing serves there)."""
    pytest.importorskip("websockets")

    def channels(url: str) -> dict[str, str]:
        with ThreadPoolExecutor(1) as thread:  # a loop of its own: the browser tests' Playwright owns this one's
            return thread.submit(asyncio.run, _advertised(url)).result()

    return channels
