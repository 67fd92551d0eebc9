"""A live Foxglove WebSocket on 127.0.0.1 while a game runs (``tangy run ... --foxglove``):
Foxglove or Lichtblick connects to ``ws://127.0.0.1:PORT`` and sees the same topics as an
exported session (:mod:`.foxglove_messages`), as they happen. Loopback only: the room's
residents are in these messages, so they never leave the machine unless someone tunnels them.
"""

from __future__ import annotations

from typing import Any

from tangy_bt.events import EventFormatter
from tangy_bt.sessions import LIVE_HOST, LIVE_PORT
from tangy_bt.sessions.foxglove_messages import Channels, Converter, foxglove_sdk

HOST, DEFAULT_PORT = LIVE_HOST, LIVE_PORT


class LiveServer:
    """Observes a session record's lines (:class:`~tangy_bt.sessions.record.SessionRecorder`
    ``observers``) and publishes each as it is written."""

    def __init__(self, port: int = DEFAULT_PORT, formatter: EventFormatter | None = None) -> None:
        fox = foxglove_sdk()
        self._context = fox.Context()
        self.server = fox.start_server(name="tangy_bt", host=HOST, port=port, context=self._context)
        self._convert = Converter(formatter)
        self._channels = Channels(self._context)

    @property
    def url(self) -> str:
        return f"ws://{HOST}:{self.server.port}"

    def __call__(self, line: dict[str, Any]) -> None:
        for t, topic, message in self._convert(line):
            self._channels.log(t, topic, message)

    def close(self) -> None:
        self.server.stop()
