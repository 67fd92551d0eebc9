"""The one writer of demonstrations: a teacher's pairs in one session, at the game clock's time.

A pair is taught two ways — a teaching command the robot carried out, and a behavior a
caregiver picked while supervising a game — and both are the same record: the state, the
behavior, who, in which session, and when on that session's clock (studies measure teaching
time from it, so a pick is never stamped 0).
"""

from __future__ import annotations

from collections.abc import Mapping

from tangy_bt.learning.store import DemonstrationStore, Pair
from tangy_bt.world import Schema


class DemonstrationWriter:
    def __init__(self, store: DemonstrationStore, schema: Schema, *, teacher: str, session: str) -> None:
        self.store, self.schema, self.teacher, self.session = store, schema, teacher, session

    def __call__(self, state: Mapping[str, str], behavior: str, t: float) -> Pair:
        """Store one pair; it is on disk when this returns."""
        return self.store.record(self.schema, dict(state), behavior, teacher=self.teacher, session=self.session,
                                 t=t)
