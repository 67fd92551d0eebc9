"""A game of the app served live to Foxglove, as ``tangy run --foxglove`` serves one: the
server goes to the game's record as an observer, and the record closes it with itself
(:class:`~tangy_bt.sessions.record.SessionRecorder`), so it is gone when the game ends,
however it ends. The page's switch and line are :mod:`tangy_bt.app.foxglove_switch`'s.

A live view that cannot start (the port taken, the SDK not installed) never stops the game: a
researcher's extra must not keep residents waiting. It says why in one line instead.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tangy_bt.errors import TangyError
from tangy_bt.events import EventFormatter


@dataclass
class LiveFoxglove:
    """What a game's live view hands the record (nothing if it did not start) and what the
    page says about it."""

    line: str
    observers: list[Callable[[dict[str, Any]], None]] = field(default_factory=list)


def serve(port: int | None, formatter: EventFormatter | None) -> LiveFoxglove | None:
    """Serve on 127.0.0.1:``port`` (0: any free port); None: not asked to."""
    if port is None:
        return None
    try:
        from tangy_bt.sessions.foxglove_live import LiveServer

        server = LiveServer(port, formatter)
    except TangyError:  # the SDK is not installed; the page says so without an install command
        return LiveFoxglove("Foxglove: not shown live, this computer lacks the part for it (the 'logs' extra); "
                            "the game goes on.")
    except RuntimeError:  # the SDK's error for a port in use
        return LiveFoxglove(f"Foxglove: not shown live, another program uses port {port}; the game goes on.")
    return LiveFoxglove(f"Foxglove: connect to {server.url} (Open connection, then Foxglove WebSocket).",
                        [server])
