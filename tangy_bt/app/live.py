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

from tangy_bt.activity import Activity
from tangy_bt.app.foxglove_serving import serve as serve_foxglove
from tangy_bt.app.room_plan import RoomView, room_view
from tangy_bt.app.shown_decision import ShownDecision
from tangy_bt.behaviors.library import facility_activity
from tangy_bt.camera import CameraView
from tangy_bt.errors import TangyError
from tangy_bt.events import Event, TranscriptSink
from tangy_bt.facility import Facility
from tangy_bt.learning.decision import Decision
from tangy_bt.learning.online import Submit, basis_of
from tangy_bt.learning.policy import Policy
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.navigation.floor_plan import default_room
from tangy_bt.registry import PluginRegistry
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.autonomy import Autonomy
from tangy_bt.runtime.session import Session, SessionSettings, load_policy
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.runtime.supervised import SupervisedGame
from tangy_bt.runtime.supervision import UNTAUGHT_SECONDS, Supervisor
from tangy_bt.sessions.live_tree import LiveTree
from tangy_bt.sessions.recording import record_game
from tangy_bt.world import Console

TRANSCRIPT_LINES = 400
#: Whose an answer to an untaught question is when nobody supervises and no name was typed.
AT_THE_PAGE = "caregiver at the page"


#: How often the dead man's switch looks at the last contact.
WATCH_EVERY_SECONDS = 0.2


@dataclass
class GameRequest:
    activity: str
    #: Who takes part, by name and seat (the facility's list); empty: six with default names.
    residents: Sequence[RosterEntry] = ()
    seed: int = 0
    options: Mapping[str, Any] = field(default_factory=dict)
    policy: Path | None = None
    vision: bool = False
    #: The activity room (walls, tables, seats; the base plans around them), loaded: the default
    #: room unless the caregiver picks another; None: the plain 2-D model, no furniture.
    room: Any = field(default_factory=default_room)
    #: Supervised: each draw waits a few seconds for the caregiver, whose picks are saved as theirs.
    supervised_by: str | None = None
    #: How much a supervised game asks (every draw, when unsure, never; untaught situations always).
    autonomy: Autonomy = Autonomy.ASK_ALL
    #: On the facility's robot over ROS: its profile (None: the simulated room).
    robot: Path | None = None
    #: Who is at the page when nobody supervises: an untaught situation's question is answered
    #: there, and the pick is saved as theirs (blank: :data:`AT_THE_PAGE`).
    caregiver: str = ""
    #: How long an untaught situation's question waits before the safe behavior runs.
    untaught_seconds: float = UNTAUGHT_SECONDS
    #: Serve the game live to Foxglove on 127.0.0.1 at this port (0: any free one); None: not.
    foxglove_port: int | None = None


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
                 drivers: Mapping[str, str], save_pick: Callable[[Mapping[str, str], str, float], Any]
                 | None = None, teachers: Mapping[tuple[str, ...], Mapping[str, int]] | None = None,
                 policy: Policy | None = None, contact_seconds: float | None = None,
                 store: DemonstrationStore | None = None, submit: Submit | None = None) -> None:
        """``policy``: ``request.policy`` already loaded (the app loads it in a worker process);
        ``save_pick(state, behavior, t)``: writes a caregiver's pick (supervising, or answering
        an untaught question) as her demonstration (:meth:`tangy_bt.facility.Facility.writer`);
        ``contact_seconds``: the dead man's switch (None: off); ``store``: where the game's
        verdicts and refits are kept; ``submit``: where its refits run."""
        self.registry = registry
        self.request = request
        self.activity: Activity = facility_activity(registry, request.activity, facility)
        options = self.activity.resolve_options(request.options)  # a bad option: refused before starting
        self.activity.check_players(len(request.residents) or 6)
        self.policy = policy if policy is not None else load_policy(self.activity, request.policy)
        # the profile checked before anything moves; on the robot the facility's room (its seats on
        # the robot's map) replaces the form's room, which is a simulation's
        on_robot = robot_settings(self.activity, request.robot)
        drivers = on_robot.pop("drivers", None) or drivers
        self.settings = SessionSettings(seed=request.seed, options=options, realtime=True, drivers=drivers,
                                        facility=facility, residents=list(request.residents) or None,
                                        room=None if on_robot else request.room, **on_robot)
        self.labels = {b.name: b.label for b in self.activity.behaviors()}
        self._lines = _Lines()
        self._transcript = TranscriptSink(self._lines, formatter=self.activity.format_event, labels=self.labels)
        #: The running tree as the record last saw it (the Tree panel's).
        self.tree = LiveTree()
        unkept: list[str] = []

        def warn(line: str) -> None:
            unkept.append(line)
            self._lines.write(line)
        #: The game served live to Foxglove (None: not asked): the record closes its server.
        self.foxglove = serve_foxglove(request.foxglove_port, self.activity.format_event)
        watching = self.foxglove.observers if self.foxglove is not None else []
        #: The one record of the game (``FACILITY/sessions/``), also what the History page replays.
        self._record = record_game(Facility(facility).root, self.activity.name, self.settings,
                                   policy_file=request.policy, policy=self.policy, who=request.supervised_by,
                                   warn=warn, observers=[self.tree, *watching])
        kept = self._record.path if self._record is not None else None
        #: What the page says about the record: where it is kept, or why it is not.
        self.events_note = ("it is kept on the History page" if kept is not None
                            else unkept[0] if unkept else "this session is not kept")
        self.decision: ShownDecision | None = None
        self.status = "starting"
        self.outcome = ""
        self.session: Session | None = None
        self.supervisor: Supervisor | None = None
        self._store, self._submit = store, submit
        self._save_pick = save_pick
        self.supervised = self._supervision()
        # what earlier supervised games taught this policy, from the start (a game nobody
        # supervises has no store here: its answered questions are kept as demonstrations only)
        self.policy = self.supervised.starting_policy(self.policy)
        self._teachers = teachers if request.policy is not None else None  # the built-in policy has none
        self._ready = threading.Event()
        self._sink_lock = threading.Lock()
        self._thread = threading.Thread(target=self._run, name="tangy-game", daemon=True)
        #: The dead man's switch: pause when no page has been in contact for this long (None: off).
        self.contact_seconds = contact_seconds
        self._last_contact = time.monotonic()
        #: Why the game is paused when the app paused it (the page and the transcript say so).
        self.pause_reason: str | None = None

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
            if self._record is not None:
                self._record(event)
        if event["type"] == "behavior":
            decision = Decision.from_event(event)
            taught = (self._teachers or {}).get(self.activity.schema.key(decision.state), {})
            self.decision = ShownDecision(decision, self.labels.get(decision.behavior, decision.behavior),
                                          event.get("speech") or "", dict(taught))
        elif event["type"] == "end":
            self.outcome = event.get("message", "")

    def _picked(self, state: Mapping[str, str], behavior: str) -> None:
        session = self.session
        if self._save_pick is not None and session is not None:
            self._save_pick(state, behavior, session.clock.now())

    def _supervision(self) -> SupervisedGame:
        """The game's supervisor and learner (refits in the app's process pool). A game nobody
        supervises still has a caregiver at the page: it asks there about the situations nobody
        taught (and only those), rather than falling back silently."""
        request = self.request
        game = self._record.header.id if self._record is not None else time.strftime("%Y%m%d-%H%M%S")
        autonomy = request.autonomy if request.supervised_by else Autonomy.DONT_ASK
        return SupervisedGame(self.activity, self.answered_by(request), autonomy=autonomy, store=self._store,
                              basis=basis_of(request.policy, self.policy), game=game, submit=self._submit,
                              untaught_seconds=request.untaught_seconds, on_pick=self._picked,
                              supervising=bool(request.supervised_by))

    @staticmethod
    def answered_by(request: GameRequest) -> str:
        """Whose the picks are: the supervising caregiver's, else the name typed at the page."""
        return request.supervised_by or request.caregiver.strip() or AT_THE_PAGE

    def _run(self) -> None:
        supervised = self.supervised
        try:
            with Session(self.activity, self.policy, self.registry, self.settings, sinks=[self._sink],
                         review=supervised.review) as session:
                self.supervisor = supervised.attach(session)
                self.session = session
                if self._record is not None:
                    self._record.attach(session.parts)
                self.status = "running"
                self._ready.set()
                session.run()
        except Exception as exc:  # the page shows it; the app keeps serving
            self.outcome = f"{type(exc).__name__}: {exc}"
        finally:
            supervised.close()  # every verdict kept before the page says "over"
            if self._record is not None:  # sealed before the page says "over"
                self._record.close()
            self.status = "over"
            self._ready.set()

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


def robot_settings(activity: Activity, profile: Path | None, *, skip_motion: bool = False) -> dict[str, Any]:
    """A game's or a teaching session's settings on the facility's robot over ROS (every slot
    on its ``ros`` driver, its limits); nothing for the simulated room. ``skip_motion``: teaching
    with the arms off, so a robot profile without ``[gesture]`` still fits."""
    if profile is None:
        return {}
    from tangy_bt.ros.check import on_robot

    settings = on_robot(activity, profile, {"gesture": "none"} if skip_motion else None)
    settings.pop("realtime")
    return {**settings, "environment": "ros"}
