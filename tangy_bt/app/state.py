"""The app's one state, shared by every tab: the facility's settings, and the live game or the
teaching session (never both: the py_trees blackboard is process-global)."""

from __future__ import annotations

import threading
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tangy_bt.activity import Activity
from tangy_bt.app.live import GameRequest, LiveGame, robot_settings
from tangy_bt.app.uploads import MAX_UPLOAD_BYTES
from tangy_bt.app.workers import Workers
from tangy_bt.behaviors.library import BehaviorLibrary
from tangy_bt.camera import CameraView
from tangy_bt.errors import TangyError
from tangy_bt.facility import Facility
from tangy_bt.learning.policy import Policy
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.navigation.floor_plan import for_game
from tangy_bt.registry import AppPageSpec, PluginRegistry
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.runtime.supervision import UNTAUGHT_SECONDS
from tangy_bt.sessions import LIVE_PORT
from tangy_bt.sessions.live_tree import LiveTree
from tangy_bt.sessions.record import SessionRecorder
from tangy_bt.sessions.recording import record_teaching
from tangy_bt.sim.simulated_room import default_residents
from tangy_bt.study.measures import SUPERVISING
from tangy_bt.teaching.session import TeachingSession, TeachingSettings


@dataclass
class AppSettings:
    store: Path
    facility: Path
    host: str = "127.0.0.1"
    port: int = 8080
    passphrase: str | None = None
    drivers: dict[str, str] = field(default_factory=dict)
    #: What one client may take (the README's app section has the table); see tangy_bt.app.network.
    max_connections: int = 500
    max_client_requests: int = 100
    request_rate: str = "50/second;1000/minute"
    max_body_bytes: int = 2**20
    max_upload_bytes: int = MAX_UPLOAD_BYTES
    #: The emergency stop's own port (its endpoint is served by a thread of its own); 0: any free
    #: port, which the app then writes here (the pages call it there).
    stop_port: int = 0
    #: The dead man's switch: a game pauses when no page has been in contact this long (None: off).
    contact_seconds: float | None = None
    #: How long a question about a situation nobody taught waits before the safe behavior runs.
    untaught_seconds: float = UNTAUGHT_SECONDS
    #: Where a game is served live to Foxglove when the Facilitate page's switch is on (0: any free port).
    foxglove_port: int = LIVE_PORT


class AppState:
    def __init__(self, registry: PluginRegistry, settings: AppSettings) -> None:
        self.registry = registry
        self.settings = settings
        self.game: LiveGame | None = None
        self.teaching: TeachingSession | None = None
        #: The facility's folder, store and verbs: every page asks it, none builds a path.
        self.facility = Facility(settings.facility, registry, store=settings.store)
        #: The teaching session's record (``FACILITY/sessions/``) and its running tree, as a game's.
        self._teaching_record: SessionRecorder | None = None
        self.teaching_tree: LiveTree | None = None
        #: Why the teaching session is not kept, when it is not (the Teach page says so).
        self.teaching_note = ""
        self.lock = threading.RLock()  # one teaching command or game start at a time
        self._jpegs: dict[str, tuple[int, bytes]] = {}
        self.workers = Workers()  # heavy jobs, off the event loop the stop shares

    def activity(self, name: str) -> Activity:
        """The activity as this facility has it, with the behaviors it created."""
        return self.facility.activity(name)

    def library(self, name: str) -> BehaviorLibrary:
        return self.facility.library(name)

    def app_pages(self) -> list[AppPageSpec]:
        """The pages activity plugins add, for the installed activities."""
        installed = set(self.registry.activity_names)
        return [p.value for p in self.registry.of_kind("app_page") if p.value.activity in installed]

    @property
    def store(self) -> DemonstrationStore:
        return self.facility.store

    # the residents ----------------------------------------------------------------------------
    def residents(self) -> tuple[list[RosterEntry], bool]:
        """The facility's residents and whether they were saved (else six example names)."""
        saved = self.facility.residents()
        return (saved, True) if saved is not None else (default_residents(6), False)

    def save_residents(self, entries: list[RosterEntry]) -> list[RosterEntry]:
        with self.lock:
            return self.facility.save_residents(entries)

    # facilitating ---------------------------------------------------------------------------
    def start_game(self, request: GameRequest, policy: Policy | None = None) -> LiveGame:
        """``policy``: ``request.policy`` already loaded (else it is loaded here)."""
        with self.lock:
            if self.teaching is not None:
                raise TangyError("a teaching session is open: end it on the Teach page first")
            if self.game is not None and self.game.running:
                raise TangyError("a game is already running")
            drivers = self._drivers(request.activity, request.vision)
            schema = self.activity(request.activity).schema
            teachers = self.store.teachers_by_state(schema) if request.policy is not None else None
            teacher = LiveGame.answered_by(request)

            def picks(state: Mapping[str, str], behavior: str, t: float) -> Any:
                """Every game may ask at the page (untaught situations); the store is opened only
                when a pick is written (a read-only facility still plays)."""
                return self.facility.writer(schema, teacher=teacher, session=SUPERVISING)(state, behavior, t)
            game = LiveGame(self.registry, request, self.settings.facility, drivers, save_pick=picks,
                            teachers=teachers, policy=policy, contact_seconds=self.settings.contact_seconds,
                            store=self.store if request.supervised_by else None,  # opened only to be written
                            submit=self.workers.submit)
            game.start()
            self.game = game
            return game

    def _drivers(self, activity: str, vision: bool) -> dict[str, str]:
        """The app's drivers, and for a game with cameras every percept's ``vision`` driver."""
        if not vision:
            return dict(self.settings.drivers)
        return {**self.settings.drivers, **self.registry.vision_drivers(self.activity(activity))}

    # teaching ---------------------------------------------------------------------------------
    def start_teaching(self, activity: str, teacher: str, *, residents: list[RosterEntry], skip_motion: bool,
                       speed: float, vision: bool = False, options: dict[str, Any] | None = None,
                       robot: Path | None = None) -> TeachingSession:
        """``robot``: teach on the facility's robot over ROS (its profile), at its own speed."""
        with self.lock:
            if self.game is not None and self.game.running:
                raise TangyError("a game is running: end it on the Facilitate page first")
            if not teacher.strip():
                raise TangyError("type the teacher's name first: every demonstration is saved with it")
            self.end_teaching()
            chosen = self.activity(activity)
            chosen.check_players(len(residents))
            on_robot = robot_settings(chosen, robot, skip_motion=skip_motion)
            if on_robot and speed != 1.0:
                raise TangyError("the speed is for the simulated room: a real robot keeps to its own limits")
            drivers = on_robot.pop("drivers", None) or self._drivers(activity, vision)
            settings = TeachingSettings(residents=residents, options=chosen.resolve_options(options or {}),
                                        speed_factor=speed, skip_motion=skip_motion, drivers=drivers,
                                        facility=self.settings.facility, realtime=bool(on_robot),
                                        room=for_game(None, on_robot=bool(on_robot)), **on_robot)
            self.teaching_tree, unkept = LiveTree(), []
            record = record_teaching(self.settings.facility, chosen.name, settings, teacher=teacher.strip(),
                                     warn=unkept.append, observers=[self.teaching_tree])
            try:
                self.teaching = TeachingSession(chosen, self.registry, self.store, teacher=teacher.strip(),
                                                settings=settings, sinks=[record] if record is not None else None)
            except BaseException:
                if record is not None:
                    record.close()  # nothing happened: the empty record is not kept
                raise
            if record is not None:
                record.attach(self.teaching.parts)
                self.teaching.tree.tick()  # the tree as the teacher first sees it, in the record and its panel
            self._teaching_record, self.teaching_note = record, "; ".join(unkept)
            return self.teaching

    def end_teaching(self) -> None:
        with self.lock:
            if self.teaching is not None:
                self.teaching.close()
                self.teaching = None
            if self._teaching_record is not None:
                self._teaching_record.close()
                self._teaching_record = None

    # the sensor views ---------------------------------------------------------------------------
    def camera_views(self) -> dict[str, CameraView]:
        """What the robot's cameras last saw, in the game or the teaching session (vision on)."""
        if self.teaching is not None:
            return self.teaching.parts.robot.camera_views()
        return self.game.camera_views() if self.game is not None else {}

    def camera_jpeg(self, percept: str) -> bytes | None:
        """One camera's last frame as JPEG, encoded once however many tabs look at it."""
        view = self.camera_views().get(percept)
        if view is None:
            return None
        cached = self._jpegs.get(percept)
        if cached is None or cached[0] != view.number:
            import cv2  # only once someone looks

            ok, encoded = cv2.imencode(".jpg", view.image, [cv2.IMWRITE_JPEG_QUALITY, 80])
            if not ok:
                return None
            cached = (view.number, encoded.tobytes())
            self._jpegs[percept] = cached
        return cached[1]

    # the emergency stop ------------------------------------------------------------------------
    def emergency_stop(self) -> Confirmation | None:
        """Stop the robot now, from any thread; None when no game is running (nothing moves)."""
        game = self.game
        return game.emergency_stop() if game is not None and game.running else None

    def release_stop(self) -> Confirmation | None:
        """Release the emergency stop, from any thread; None when no game is running."""
        game = self.game
        return game.release_stop() if game is not None and game.running else None

    def contact(self) -> None:
        """A page of the app is open and in contact: the dead man's switch is fed."""
        game = self.game
        if game is not None:
            game.contact()

    def close(self) -> None:
        if self.game is not None and self.game.running:
            self.game.end()
            self.game.wait(5)
        self.end_teaching()
        self.workers.stop()
        self.facility.close()


def stop_message(result: Confirmation | None) -> str:
    """What the page tells the caregiver after an emergency stop."""
    if result is None:
        return ("Nothing is moving: no game is running (while teaching, Tangy moves only while a button's "
                "behavior runs).")
    if result.confirmed:
        return "Emergency stop: Tangy has stopped. Press Release to go on, or End game."
    return f"Emergency stop not confirmed — retrying ({'; '.join(result.unconfirmed)})"
