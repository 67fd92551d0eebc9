"""What the app runs: one live game on the wall clock, or one teaching session, at a time.

The game's tree ticks in its own thread at the control rate and never waits for a browser:
pages only read snapshots this module keeps (the transcript, the last decision and why, the
room) and set the facilitator's console switches. Because the state lives here and not in a
page, a closed or reloaded tab changes nothing and every tab shows the same game. One tree at
a time, because the py_trees blackboard is process-global.

The switches are the session's (:meth:`Session.emergency_stop` and the rest), which act at
once from any thread and say whether the robot confirmed. The dead man's switch lives here
too: with ``contact_seconds``, a game whose pages have all been silent that long pauses, says
why, and goes on only when a caregiver presses Resume.
"""

from __future__ import annotations

import io
import threading
import time
from collections import deque
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tangy_bt.activity import Activity, Player
from tangy_bt.behaviors.library import facility_activity
from tangy_bt.camera import CameraView
from tangy_bt.errors import TangyError
from tangy_bt.events import Event, JsonLinesSink, TranscriptSink
from tangy_bt.learning.policy import ActivityPolicy
from tangy_bt.facility import default_facility
from tangy_bt.registry import PluginRegistry
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.session import Session, SessionSettings, load_policy
from tangy_bt.sessions.recording import record_game
from tangy_bt.nodes.stochastic_selector import GO, SKIP
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.runtime.supervision import Supervisor
from tangy_bt.world import Console

TRANSCRIPT_LINES = 400
EVENTS_FOLDER = "events"


def events_file(facility: Path, activity: str) -> Path:
    """A new file for a game's events, ``FACILITY/events/<date>-<time>-<activity>.jsonl``: the
    app only writes inside the facility's own folders, never onto a path typed in a page (one
    such path, the store's, was once overwritten by a game's events)."""
    stem = f"{time.strftime('%Y%m%d-%H%M%S')}-{activity}"
    folder = Path(facility) / EVENTS_FOLDER
    path, number = folder / f"{stem}.jsonl", 1
    while path.exists():  # two games started within a second: each keeps its own
        number += 1
        path = folder / f"{stem}-{number}.jsonl"
    return path


#: How often the dead man's switch looks at the last contact.
WATCH_EVERY_SECONDS = 0.2


@dataclass
class Decision:
    """Why the robot is doing what it does: the state it decided in and how."""

    behavior: str
    label: str
    state: dict[str, str]
    probabilities: dict[str, float] | None
    source: str
    support: int
    speech: str = ""
    #: Who taught this situation, from the facility's store (empty for the built-in policy).
    teachers: Mapping[str, int] = field(default_factory=dict)


@dataclass
class RoomView:
    seats: list[tuple[str, str, tuple[float, float]]]  # (id, name, position)
    robot: tuple[float, float]
    asking: list[str]
    tablet: str
    #: Where the robot is, in words: "at the front", "at Dorothy's seat", "on its way".
    robot_at: str = "on its way"
    #: The room's tables as (centre, size) and its outline (origin, size), when a room file is used.
    tables: list[tuple[tuple[float, float], tuple[float, float]]] = field(default_factory=list)
    outline: tuple[tuple[float, float], tuple[float, float]] | None = None


def room_view(env: Any, players: Sequence[Player]) -> RoomView | None:
    """The room plan's data, from any environment that says where the robot is (the simulated
    room does; a hardware room without a position gives no plan)."""
    if not hasattr(env, "robot_position"):
        return None
    beside = env.user_at_robot() if hasattr(env, "user_at_robot") else None
    front = hasattr(env, "place_at_robot") and env.place_at_robot() == "front"
    at = f"at {beside.name}'s seat" if beside else "at the front" if front else "on its way"
    plan = getattr(env, "plan", None)
    tables = [(t.centre, t.size) for t in plan.tables] if plan is not None else []
    return RoomView([(p.id, p.name, p.position) for p in players], tuple(env.robot_position),
                    sorted(getattr(env, "help_since", {})), getattr(env, "tablet", ""), at, tables,
                    (plan.origin, plan.size) if plan is not None else None)


@dataclass
class GameRequest:
    activity: str
    #: Who takes part, by name and seat (the facility's list); empty: six with default names.
    residents: Sequence[RosterEntry] = ()
    seed: int = 0
    options: Mapping[str, Any] = field(default_factory=dict)
    policy: Path | None = None
    vision: bool = False
    #: Play in an activity room (walls, tables, seats; the base plans around them): a loaded room.
    room: Any = None
    #: Where the game's events go: :func:`events_file`, inside the facility (None: not kept).
    events: Path | None = None
    #: Supervised: each draw waits a few seconds for the caregiver, whose picks are saved as theirs.
    supervised_by: str | None = None


class _Lines(io.TextIOBase):
    """The transcript as lines kept in memory, for every tab to read."""

    def __init__(self) -> None:
        self.lines: deque[str] = deque(maxlen=TRANSCRIPT_LINES)

    def write(self, text: str) -> int:
        self.lines.extend(line for line in text.splitlines() if line)
        return len(text)


class LiveGame:
    """A game running on the wall clock in a thread of its own."""

    def __init__(self, registry: PluginRegistry, request: GameRequest, facility: Path | None,
                 drivers: Mapping[str, str], save_pick: Callable[[Activity, dict[str, str], str, str], None]
                 | None = None, teachers: Mapping[tuple[str, ...], Mapping[str, int]] | None = None,
                 policy: ActivityPolicy | None = None, contact_seconds: float | None = None) -> None:
        """``policy``: ``request.policy`` already loaded (the app loads it in a worker process);
        ``contact_seconds``: the dead man's switch (None: off)."""
        self.registry = registry
        self.request = request
        self.activity: Activity = facility_activity(registry, request.activity, facility)
        options = self.activity.resolve_options(request.options)  # a bad option: refused before starting
        self.activity.check_players(len(request.residents) or 6)
        self.policy = policy if policy is not None else load_policy(self.activity, request.policy)
        drivers = {**drivers, **({"navigation": "planned"} if request.room is not None else {})}
        self.settings = SessionSettings(seed=request.seed, options=options, realtime=True, drivers=drivers,
                                        facility=facility, residents=list(request.residents) or None,
                                        room=request.room)
        self.labels = {b.name: b.label for b in self.activity.behaviors()}
        self._lines = _Lines()
        self._transcript = TranscriptSink(self._lines, formatter=self.activity.format_event)
        self._jsonl, self.events_note = self._events_sink(request.events)
        self._record = record_game(facility or default_facility(), self.activity.name, self.settings,
                                   policy_file=request.policy, policy=self.policy, who=request.supervised_by,
                                   warn=self._lines.write)
        self.decision: Decision | None = None
        self.status = "starting"
        self.outcome = ""
        self.session: Session | None = None
        self.supervisor: Supervisor | None = None
        self._save_pick = save_pick
        self._teachers = teachers if request.policy is not None else None  # the built-in policy has none
        self._ready = threading.Event()
        self._sink_lock = threading.Lock()
        self._thread = threading.Thread(target=self._run, name="tangy-game", daemon=True)
        #: The dead man's switch: pause when no page has been in contact for this long (None: off).
        self.contact_seconds = contact_seconds
        self._last_contact = time.monotonic()
        #: Why the game is paused when the app paused it (the page and the transcript say so).
        self.pause_reason: str | None = None

    @staticmethod
    def _events_sink(path: Path | None) -> tuple[JsonLinesSink | None, str]:
        """The game's record, and what the page says about it. A facility folder that cannot be
        written (read-only) does not stop a game the residents are waiting for: it is said."""
        if path is None:
            return None, "its events are not kept"
        try:
            return JsonLinesSink(path), f"its events are kept in {path}"
        except TangyError as exc:
            return None, f"its events are not kept: {exc}"

    def start(self) -> None:
        self._thread.start()
        self._ready.wait(timeout=30)
        if self.session is None:
            raise TangyError(f"the game did not start: {self.outcome or 'unknown reason'}")
        if self.contact_seconds is not None:
            self._last_contact = time.monotonic()
            threading.Thread(target=self._watch_contact, name="tangy-contact", daemon=True).start()

    def contact(self) -> None:
        """A supervising page is there (its heartbeat, through the stop endpoint's own thread)."""
        self._last_contact = time.monotonic()

    def _watch_contact(self) -> None:
        """Pause the game once every page has been silent for ``contact_seconds``; only a
        caregiver's Resume lets it go on."""
        assert self.contact_seconds is not None
        while self.running:
            silent = time.monotonic() - self._last_contact
            session = self.session
            if silent >= self.contact_seconds and self.pause_reason is None and session is not None:
                reason = f"no page has been in contact for {self.contact_seconds:g} s"
                self.pause_reason = reason
                session.pause(reason=reason, by="The app")
            time.sleep(WATCH_EVERY_SECONDS)

    def _sink(self, event: Event) -> None:
        """Events come from the tree's thread and from the facilitator's console: one at a time."""
        with self._sink_lock:
            event["wall"] = round(time.time(), 4)  # a live game's events also say when, for studies and latency
            self._transcript(event)
            if self._jsonl is not None:
                self._jsonl(event)
            if self._record is not None:
                self._record(event)
        if event["type"] == "behavior":
            state = dict(event["state"])
            taught = (self._teachers or {}).get(self.activity.schema.key(state), {})
            self.decision = Decision(event["name"], self.labels.get(event["name"], event["name"]), state,
                                     event.get("probabilities"), event.get("source", ""),
                                     self.policy.support(state), event.get("speech", ""), dict(taught))
        elif event["type"] == "end":
            self.outcome = event.get("message", "")

    def _review(self, decision: Mapping[str, Any]) -> str:
        assert self.supervisor is not None
        return self.supervisor.review(decision)

    def _picked(self, state: Mapping[str, str], behavior: str) -> None:
        if self._save_pick is not None and self.request.supervised_by:
            self._save_pick(self.activity, dict(state), behavior, self.request.supervised_by)

    def _verdict(self, verdict: str, decision: Mapping[str, Any]) -> None:
        """Skips and picks go into the event log (a let-go is just the behavior that follows)."""
        session = self.session
        if session is None or verdict == GO:
            return
        fields = {"verdict": "skip"} if verdict == SKIP else {"verdict": "pick", "picked": verdict}
        session.events.emit(session.clock.now(), "supervision", drawn=decision["behavior"],
                            caregiver=self.request.supervised_by, **fields)

    def _run(self) -> None:
        review = self._review if self.request.supervised_by else None
        try:
            with Session(self.activity, self.policy, self.registry, self.settings, sinks=[self._sink],
                         review=review) as session:
                if review is not None:
                    self.supervisor = Supervisor(session.clock, self._picked, on_verdict=self._verdict)
                self.session = session
                if self._record is not None:
                    self._record.attach(session.parts)
                self.status = "running"
                self._ready.set()
                session.run()
        except Exception as exc:  # the page shows it; the app keeps serving
            self.outcome = f"{type(exc).__name__}: {exc}"
        finally:
            if self._jsonl is not None:  # in place before the page says "over"
                try:
                    self._jsonl.close()
                except TangyError as exc:
                    self.outcome = str(exc)
            self.status = "over"
            self._ready.set()
            if self._record is not None:
                self._record.close()

    # what the pages show ------------------------------------------------------------------
    @property
    def running(self) -> bool:
        return self.status == "running"

    def transcript(self) -> list[str]:
        return list(self._lines.lines)

    def console(self) -> Console | None:
        """The facilitator's switches as they are now."""
        return self.session.switches if self.session is not None else None

    def stop_result(self) -> Confirmation | None:
        """Whether the emergency stop now on was confirmed (None: not stopped)."""
        session = self.session
        if session is None or not session.switches.estop:
            return None
        return session.result("estop")

    def camera_views(self) -> dict[str, CameraView]:
        return self.session.robot.camera_views() if self.session is not None else {}

    def room(self) -> RoomView | None:
        session = self.session
        return room_view(session.env, session.game.players) if session is not None else None

    # what the facilitator does -----------------------------------------------------------
    def set_paused(self, paused: bool) -> Confirmation | None:
        session = self.session
        if session is None:
            return None
        if paused:
            return session.pause()
        self.pause_reason = None
        self._last_contact = time.monotonic()  # whoever resumes is in contact now
        if self.supervisor is not None:
            self.supervisor.restart_countdown()
        return session.resume()

    def emergency_stop(self) -> Confirmation | None:
        return self.session.emergency_stop() if self.session is not None else None

    def release_stop(self) -> Confirmation | None:
        return self.session.release_stop() if self.session is not None else None

    def end(self) -> None:
        if self.session is not None:
            self.session.stop()

    def wait(self, timeout: float | None = None) -> None:
        self._thread.join(timeout)
