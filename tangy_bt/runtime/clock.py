"""Time for the tree: simulated (a one-hour game in seconds) or the wall clock (hardware).

Drivers and simulated residents schedule what they will do next with :meth:`Clock.call_at`.
Between ticks the runtime calls :meth:`Clock.advance`: the simulated clock jumps straight to the
next scheduled moment, since nothing in the room can change before it; the wall clock only runs
what has come due.
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Callable
from dataclasses import dataclass, field


@dataclass(order=True)
class _Entry:
    t: float
    order: int
    callback: Callable[[], None] = field(compare=False)
    cancelled: bool = field(default=False, compare=False)


class Clock:
    """A scheduler shared by everything that waits; subclasses decide how time passes."""

    def __init__(self) -> None:
        self._queue: list[_Entry] = []
        self._order = itertools.count()
        #: How many callbacks have run: a driver in lockstep with a simulator behind a bridge
        #: knows from it (and :meth:`now`) whether anything can have happened since it last looked.
        self.ran = 0

    def now(self) -> float:
        raise NotImplementedError

    def call_at(self, t: float, callback: Callable[[], None]) -> _Entry:
        entry = _Entry(t, next(self._order), callback)
        heapq.heappush(self._queue, entry)
        return entry

    def call_later(self, delay: float, callback: Callable[[], None]) -> _Entry:
        return self.call_at(self.now() + max(0.0, delay), callback)

    @staticmethod
    def cancel(entry: _Entry | None) -> None:
        if entry is not None:
            entry.cancelled = True

    def next_deadline(self) -> float | None:
        while self._queue and self._queue[0].cancelled:
            heapq.heappop(self._queue)
        return self._queue[0].t if self._queue else None

    def _run_due(self, now: float) -> None:
        while self._queue and self._queue[0].t <= now:
            entry = heapq.heappop(self._queue)
            if not entry.cancelled:
                self.ran += 1
                entry.callback()

    def advance(self) -> None:
        raise NotImplementedError


class SimClock(Clock):
    """Simulated time: jumps to the next scheduled moment, or by ``idle_step`` if none."""

    def __init__(self, idle_step: float = 1.0) -> None:
        super().__init__()
        self._now = 0.0
        self.idle_step = idle_step

    def now(self) -> float:
        return self._now

    def skip(self, seconds: float) -> None:
        """Let ``seconds`` of simulated time pass at once, running what falls due: a teacher
        staging "nobody answers for a minute" should not have to sit through the minute."""
        self._now += max(0.0, seconds)
        self._run_due(self._now)

    def advance(self) -> None:
        deadline = self.next_deadline()
        self._now = max(self._now, deadline) if deadline is not None else self._now + self.idle_step
        self._run_due(self._now)


class WallClock(Clock):
    """Real time since the clock was made; the tree's tick period does the waiting."""

    def __init__(self) -> None:
        super().__init__()
        self._start = time.monotonic()

    def now(self) -> float:
        return time.monotonic() - self._start

    def advance(self) -> None:
        self._run_due(self.now())
