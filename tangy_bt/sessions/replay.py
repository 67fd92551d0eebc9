"""A kept session as it was at any moment: what the History page's replay draws.

:class:`Replay` indexes a session record once; :meth:`Replay.at` is then a pure function of the
time: the room (where the robot was and where it was going, who was asking for help), the
tablet, the transcript up to then, the last decision and why, and the tree. Nothing is
simulated again: everything comes from the record's lines, so a replay shows what happened even
after the activity, its policy or the app have changed.

Where the record says it (a room the base drove in), the robot is where its pose samples put it;
otherwise it stands at the place its last behavior went to, and is drawn moving in a straight
line while a behavior that goes somewhere runs (until the next behavior, or its arrival).
Someone asks for help from their ``help`` event until the robot attends to them (a behavior
for them that is not a drive).
"""

from __future__ import annotations

import bisect
import io
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from tangy_bt.activity import Player
from tangy_bt.events import Event, TranscriptSink
from tangy_bt.sessions.archive import SessionRecord
from tangy_bt.sessions.tree_snapshot import Selectors, Snapshot, carry, expand

Position = tuple[float, float]
FRONT = "front"
#: The moments a caregiver jumps to, by the kind of event that marks them.
HELP, SUPERVISION, EMERGENCY_STOP = "help", "supervision", "emergency_stop"


def clock(seconds: float | None) -> str:
    """Game time as ``m:ss`` (``h:mm:ss`` from an hour), ``-`` when unknown."""
    if seconds is None:
        return "-"
    whole = int(seconds)
    hours, rest = divmod(whole, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"


@dataclass(frozen=True)
class Mark:
    """A moment worth jumping to."""

    t: float
    kind: str  # HELP, SUPERVISION or EMERGENCY_STOP
    label: str


@dataclass(frozen=True)
class Frame:
    """The session at one moment."""

    t: float
    robot: Position
    #: Where the robot is in words: "at the front", "at Harold's seat", "on its way to Harold".
    robot_at: str
    #: The ids of those asking for help, in the order they asked.
    asking: tuple[str, ...]
    tablet: str
    transcript: tuple[str, ...]
    #: The last behavior event at or before ``t`` (the "why" panel), None before the first.
    decision: Event | None
    tree: Snapshot | None
    stopped: bool
    #: The last ``interrupted`` event at or before ``t``: what was stopped, and why.
    interrupted: Event | None = None


@dataclass(frozen=True)
class _Leg:
    """Where the robot goes during one behavior: from ``start`` at ``t0`` to ``place`` at ``t1``."""

    t0: float
    t1: float
    start: str
    place: str
    moving: bool


def _players(record: SessionRecord) -> list[Player]:
    people = (record.scene or {}).get("players", [])
    return [Player(id=p["id"], name=p["name"], seat=p["seat"], position=tuple(p["position"])) for p in people]


class Replay:
    """One session record, indexed for :meth:`at` (``formatter``: the activity's
    ``format_event``, so the transcript reads as it did live; None: the core's words only;
    ``labels``: its behaviors' labels, by name)."""

    def __init__(self, record: SessionRecord, formatter: Callable[[Event], str | None] | None = None,
                 labels: Mapping[str, str] | None = None) -> None:
        self.record = record
        self.players = _players(record)
        self._by_name = {p.name: p for p in self.players}
        #: Where the robot stands for each place; a record without them: the front at the origin,
        #: a seat's spot at the seat.
        self._places: dict[str, Position] = {"front": (0.0, 0.0), **{p.id: p.position for p in self.players},
                                             **{k: tuple(v) for k, v in (record.scene or {}).get("places", {}).items()}}
        events = record.events
        outcome = (record.outcome or {}).get("game_seconds")
        last = max([e["t"] for e in events] + [p["t"] for p in record.poses] + [0.0])
        self.duration: float = float(outcome) if outcome is not None else last
        self._lines = self._transcript(events, formatter, labels)
        self._line_times = [lt for lt, _ in self._lines]
        self._decisions = [e for e in events if e["type"] == "behavior"]
        self._decision_times = [e["t"] for e in self._decisions]
        self._legs = self._route(events)
        self._leg_times = [leg.t0 for leg in self._legs]
        self._events = events
        self._event_times = [e["t"] for e in events]
        self._poses = [(p["t"], p["truth"]) for p in record.poses if p.get("truth")]
        self._pose_times = [t for t, _ in self._poses]
        self._trees = self._tree_changes(record)
        self._tree_times = [t for t, _, _ in self._trees]
        self.marks: list[Mark] = self._marks(events, labels or {})

    # indexing, once --------------------------------------------------------------------------
    @staticmethod
    def _transcript(events: Sequence[Event], formatter: Any, labels: Mapping[str, str] | None
                    ) -> list[tuple[float, str]]:
        stream = io.StringIO()
        sink = TranscriptSink(stream, formatter=formatter, labels=labels)
        lines: list[tuple[float, str]] = []
        for event in events:
            stream.seek(0)
            stream.truncate()
            sink(event)
            lines += [(event["t"], line) for line in stream.getvalue().splitlines() if line]
        return lines

    def _place(self, event: Event) -> str | None:
        """Where a behavior sends the robot: a player's id or ``front`` (None: it stays)."""
        destination = event.get("destination")
        if destination is None:
            return None
        player = self._by_name.get(event.get("to") or "")
        return player.id if player is not None else FRONT

    def _route(self, events: Sequence[Event]) -> list[_Leg]:
        behaviors = [e for e in events if e["type"] == "behavior"]
        arrivals = [e["t"] for e in events if e["type"] == "navigation" and e.get("status") == "arrived"]
        legs, here = [], FRONT
        for i, event in enumerate(behaviors):
            ends = behaviors[i + 1]["t"] if i + 1 < len(behaviors) else self.duration
            place = self._place(event)
            if place is None or place == here:
                legs.append(_Leg(event["t"], ends, here, here, moving=False))
                continue
            arrived = next((t for t in arrivals if event["t"] <= t <= ends), ends)
            legs.append(_Leg(event["t"], arrived, here, place, moving=True))
            legs.append(_Leg(arrived, ends, place, place, moving=False))
            here = place
        return legs

    @staticmethod
    def _tree_changes(record: SessionRecord) -> list[tuple[float, str, Selectors]]:
        changes: list[tuple[float, str, Selectors]] = []
        carried: Selectors = {}
        for change in record.trees:
            carried = carry(carried, change["selectors"])
            changes.append((change["t"], change["status"], carried))
        return changes

    def _marks(self, events: Sequence[Event], labels: Mapping[str, str]) -> list[Mark]:
        def said(name: Any) -> str:
            return labels.get(name, str(name))

        found = []
        for event in events:
            if event["type"] == "help":
                found.append(Mark(event["t"], HELP, f"{event.get('name') or event.get('user')} asks for help"))
            elif event["type"] == "supervision":
                what = (f"{event.get('caregiver')} picked {said(event.get('picked'))} instead of "
                        f"{said(event.get('drawn'))}" if event.get("verdict") == "pick"
                        else f"{event.get('caregiver')} skipped {said(event.get('drawn'))}")
                found.append(Mark(event["t"], SUPERVISION, what))
            elif event["type"] == "console" and event.get("action") == "emergency_stop":
                found.append(Mark(event["t"], EMERGENCY_STOP, "The emergency stop was pressed"))
        return found

    # one moment ---------------------------------------------------------------------------------
    def at(self, t: float) -> Frame:
        """The session at ``t`` seconds of its game clock (clamped to the session)."""
        t = min(max(0.0, t), self.duration)
        upto = bisect.bisect_right(self._event_times, t)
        happened = self._events[:upto]
        decided = bisect.bisect_right(self._decision_times, t)
        decision = self._decisions[decided - 1] if decided else None
        asking, stopped, tablet = self._asking_and_stop(happened)
        robot, robot_at = self._robot(t)
        if stopped:
            tablet = ""
        lines = self._lines[:bisect.bisect_right(self._line_times, t)]
        interrupted = next((e for e in reversed(happened) if e["type"] == "interrupted"), None)
        return Frame(t, robot, robot_at, asking, tablet, tuple(line for _, line in lines), decision,
                     self._tree(t), stopped, interrupted)

    def _asking_and_stop(self, happened: Sequence[Event]) -> tuple[tuple[str, ...], bool, str]:
        asking: list[str] = []
        stopped, tablet = False, ""
        names = {p.id: p.name for p in self.players}
        for event in happened:
            kind = event["type"]
            if kind == "help" and event.get("user") not in asking:
                asking.append(event["user"])
            elif kind == "behavior":
                tablet = event.get("tablet") or ""
                attended = [u for u in asking if names.get(u) == event.get("to")]
                if attended and event.get("destination") is None:
                    asking.remove(attended[0])
            elif kind == "console" and event.get("action") in ("emergency_stop", "release_stop"):
                stopped = event["action"] == "emergency_stop"
        return tuple(asking), stopped, tablet

    def _spot(self, place: str) -> Position:
        return self._places[place]

    def _words(self, place: str) -> str:
        if place == FRONT:
            return "at the front"
        return f"at {next(p.name for p in self.players if p.id == place)}'s seat"

    def _robot(self, t: float) -> tuple[Position, str]:
        index = bisect.bisect_right(self._leg_times, t) - 1
        if index < 0:
            return self._posed(t) or self._spot(FRONT), "at the front"
        leg = self._legs[index]
        if leg.moving and t < leg.t1:
            going = "the front" if leg.place == FRONT else next(p.name for p in self.players if p.id == leg.place)
            share = (t - leg.t0) / (leg.t1 - leg.t0) if leg.t1 > leg.t0 else 1.0
            (x0, y0), (x1, y1) = self._spot(leg.start), self._spot(leg.place)
            drawn = (x0 + (x1 - x0) * share, y0 + (y1 - y0) * share)
            return self._posed(t) or drawn, f"on its way to {going}"
        return self._posed(t) or self._spot(leg.place), self._words(leg.place)

    def _posed(self, t: float) -> Position | None:
        """Where the base's pose samples put the robot at ``t``, between two samples linearly."""
        index = bisect.bisect_right(self._pose_times, t)
        if not self._poses:
            return None
        if index == 0:
            return tuple(self._poses[0][1][:2])  # type: ignore[return-value]
        if index == len(self._poses):
            return tuple(self._poses[-1][1][:2])  # type: ignore[return-value]
        (ta, a), (tb, b) = self._poses[index - 1], self._poses[index]
        share = (t - ta) / (tb - ta) if tb > ta else 1.0
        return (a[0] + (b[0] - a[0]) * share, a[1] + (b[1] - a[1]) * share)

    def _tree(self, t: float) -> Snapshot | None:
        index = bisect.bisect_right(self._tree_times, t) - 1
        if index < 0 or self.record.tree_shape is None:
            return None
        _, status, selectors = self._trees[index]
        return expand(self.record.tree_shape, status, selectors)
