"""The running tree as the session record last saw it: what the app's Tree panel draws.

It is an observer of the session's record (:class:`~tangy_bt.sessions.record.SessionRecorder`
hands it every line), so the panel costs the tick nothing more than the record already does:
the tree's own thread never waits for a page, and a page never walks the tree while it ticks.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from tangy_bt.sessions.record import TREE, TREE_SHAPE
from tangy_bt.sessions.tree_snapshot import Selectors, Snapshot, carry, expand


class LiveTree:
    """Keeps the tree's shape and its last recorded change; :meth:`snapshot` expands them."""

    def __init__(self) -> None:
        self._shape: Snapshot | None = None
        self._carried: Selectors = {}
        #: ``(number, status letters, selectors)`` replaced whole, so a page reads one consistent change.
        self._last: tuple[int, str, Selectors] | None = None
        #: The last ``interrupted`` event: what was stopped and why (the panel says it).
        self.interrupted: Mapping[str, Any] | None = None

    def __call__(self, line: Mapping[str, Any]) -> None:
        kind = line.get("record")
        if kind == TREE_SHAPE:
            self._shape = line["tree"]
        elif kind is None and line.get("type") == "interrupted":
            self.interrupted = line
        elif kind == TREE:
            self._carried = carried = carry(self._carried, line["selectors"])
            number = self._last[0] + 1 if self._last is not None else 1
            self._last = (number, line["status"], carried)

    @property
    def changes(self) -> int:
        """How many times the tree changed so far (a page redraws only when this moved)."""
        return self._last[0] if self._last is not None else 0

    def snapshot(self) -> Snapshot | None:
        """The tree as of its last change (None before its first tick)."""
        shape, last = self._shape, self._last
        if shape is None or last is None:
            return None
        return expand(shape, last[1], last[2])
