"""A scripted teacher demonstrating whole games into a store (``tangy teach --auto``).

The games are played as with residents (players act on their own); every decision comes from
the teacher model and every executed behavior is stored as that teacher's demonstration.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from tangy_bt.activity import Activity
from tangy_bt.learning.demonstrations import Demonstrations
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.learning.writer import DemonstrationWriter
from tangy_bt.registry import PluginRegistry
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.teaching.session import StoreRecorder
from tangy_bt.teaching.teacher_model import TeacherModel


def demonstrate_games(activity: Activity, registry: PluginRegistry, store: DemonstrationStore,
                      model: TeacherModel, *, games: int, seed: int = 0, players: int = 6,
                      teacher: str | None = None, options: Mapping[str, Any] | None = None,
                      on_game: Callable[[int, int], None] | None = None,
                      keep: Callable[[int, SessionSettings], Any] | None = None) -> int:
    """Play ``games`` games from ``model``; returns how many pairs were stored. ``keep`` gives
    each game's session recorder (:mod:`tangy_bt.sessions`), or None not to keep it."""
    stored = 0
    for index in range(games):
        recorder = StoreRecorder(DemonstrationWriter(store, activity.schema, teacher=teacher or model.name,
                                                     session=f"auto-{seed}-{index}"))
        # the plain room, as for the coverage search: the situations taught, ten times sooner
        settings = SessionSettings(players=players, seed=seed * 100_003 + index, options=dict(options or {}),
                                   room=None)
        kept = keep(index, settings) if keep is not None else None
        with Session(activity, None, registry, settings, sinks=[recorder, *([kept] if kept else [])],
                     draw_from=model) as session:
            if kept is not None:
                kept.attach(session.parts)
            try:
                session.run()
            finally:
                if kept is not None:
                    kept.close()
            count = len(session.events.of_type("behavior"))
        stored += count
        if on_game is not None:
            on_game(index + 1, count)
    return stored


def starter_demonstrations(activity: Activity, registry: PluginRegistry, model: TeacherModel, *, games: int,
                           seed: int = 0, players: int = 6, options: Mapping[str, Any] | None = None,
                           on_game: Callable[[int, int], None] | None = None) -> Demonstrations:
    """What ``model`` demonstrates in ``games`` seeded games: how an activity nobody has taught
    yet gets the demonstrations a fresh install plays from (``tangy demos starter``)."""
    with tempfile.TemporaryDirectory() as folder, DemonstrationStore(Path(folder) / "starter.db") as store:
        demonstrate_games(activity, registry, store, model, games=games, seed=seed, players=players,
                          options=options, on_game=on_game)
        return store.demonstrations(activity.schema)
