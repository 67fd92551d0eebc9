"""The app's one state, shared by every tab: the facility's settings, and the live game or the
teaching session (never both: the py_trees blackboard is process-global)."""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tangy_bt.app.live import GameRequest, LiveGame
from tangy_bt.errors import TangyError
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.registry import PluginRegistry
from tangy_bt.teaching.session import TeachingSession, TeachingSettings


@dataclass
class AppSettings:
    store: Path
    facility: Path
    host: str = "127.0.0.1"
    port: int = 8080
    passphrase: str | None = None
    drivers: dict[str, str] = field(default_factory=dict)


class AppState:
    def __init__(self, registry: PluginRegistry, settings: AppSettings) -> None:
        self.registry = registry
        self.settings = settings
        self.game: LiveGame | None = None
        self.teaching: TeachingSession | None = None
        self._store: DemonstrationStore | None = None
        self.lock = threading.RLock()  # one teaching command or game start at a time

    @property
    def store(self) -> DemonstrationStore:
        if self._store is None:
            self.settings.store.parent.mkdir(parents=True, exist_ok=True)
            self._store = DemonstrationStore(self.settings.store)
        return self._store

    # facilitating ---------------------------------------------------------------------------
    def start_game(self, request: GameRequest) -> LiveGame:
        with self.lock:
            if self.teaching is not None:
                raise TangyError("a teaching session is open: end it on the Teach page first")
            if self.game is not None and self.game.running:
                raise TangyError("a game is already running")
            game = LiveGame(self.registry, request, self.settings.facility, self._drivers(request),
                            save_pick=self.save_pick)
            game.start()
            self.game = game
            return game

    def _drivers(self, request: GameRequest) -> dict[str, str]:
        """The app's drivers, and for a game with cameras every percept's ``vision`` driver."""
        if not request.vision:
            return dict(self.settings.drivers)
        percepts = set(self.registry.activity(request.activity).percepts)
        vision = {p.slot: "vision" for p in self.registry.of_kind("sensor")
                  if p.name == "vision" and p.slot in percepts}
        return {**self.settings.drivers, **vision}

    def save_pick(self, activity: Any, state: dict[str, str], behavior: str, caregiver: str) -> None:
        """A supervised game's override: a demonstration of that caregiver, its session marked."""
        self.store.record(activity.schema, state, behavior, teacher=caregiver, session="supervised-facilitation",
                          t=0.0)

    # teaching ---------------------------------------------------------------------------------
    def start_teaching(self, activity: str, teacher: str, *, players: int, skip_motion: bool, speed: float,
                       options: dict[str, Any] | None = None) -> TeachingSession:
        with self.lock:
            if self.game is not None and self.game.running:
                raise TangyError("a game is running: end it on the Facilitate page first")
            if not teacher.strip():
                raise TangyError("type the teacher's name first: every demonstration is saved with it")
            if self.teaching is not None:
                self.teaching.close()
            chosen = self.registry.activity(activity)
            settings = TeachingSettings(players=players, options=chosen.resolve_options(options or {}),
                                        speed_factor=speed, skip_motion=skip_motion)
            self.teaching = TeachingSession(chosen, self.registry, self.store, teacher=teacher.strip(),
                                            settings=settings)
            return self.teaching

    def end_teaching(self) -> None:
        with self.lock:
            if self.teaching is not None:
                self.teaching.close()
                self.teaching = None

    # the emergency stop ------------------------------------------------------------------------
    def emergency_stop(self) -> str:
        """Stop the robot now; returns what the page tells the caregiver."""
        if self.game is not None and self.game.running:
            self.game.emergency_stop()
            return "Emergency stop: Tangy has stopped. Press Release to go on, or End game."
        return ("Nothing is moving: no game is running (while teaching, Tangy moves only while a button's "
                "behavior runs).")

    def close(self) -> None:
        if self.game is not None and self.game.running:
            self.game.end()
            self.game.wait(5)
        self.end_teaching()
        if self._store is not None:
            self._store.close()
