"""The last message heard on a topic, kept for the tree (py_trees_ros's subscriber rule: the
transport's thread fills a locked cache; the tick reads it and never waits)."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from tangy_bt.ros.link import Link
from tangy_bt.ros.profile import Endpoint


class Latest:
    def __init__(self, link: Link, endpoint: Endpoint, decode: Callable[[dict[str, Any]], Any] = dict,
                 default: Any = None) -> None:
        self.link = link
        self.endpoint = endpoint
        self.decode = decode
        self.heard = 0
        self._value = default
        self._lock = threading.Lock()
        self._listeners: list[Callable[[Any], None]] = []
        link.transport.subscribe(endpoint.name, endpoint.type, self._heard)

    def _heard(self, msg: dict[str, Any]) -> None:
        value = self.decode(msg)
        with self._lock:
            self._value = value
            self.heard += 1
        for listener in list(self._listeners):
            listener(value)

    def listen(self, callback: Callable[[Any], None]) -> None:
        """Also tell ``callback`` of each message (on the transport's thread)."""
        self._listeners.append(callback)

    def get(self) -> Any:
        self.link.look()
        with self._lock:
            return self._value
