"""Objective measures from what the system already records (paper Sect. 5.4.2: "the total
number of robot behaviors and world states created", per caregiver).

From a demonstrations store, per teacher: pairs, teaching sessions and time, pairs per minute,
and behaviors customised (from the facility's behavior files). From events files, per game:
behaviors, help requests and how long each waited for the robot, redraws, safe fallbacks,
interruptions, and how many of each of the activity's own events (Bingo's numbers called,
Trivia's questions asked): the toolkit counts them by type without knowing any activity.
"""

from __future__ import annotations

import statistics
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from tangy_bt.learning.decision import DecisionSource
from tangy_bt.learning.store import Pair
from tangy_bt.reading import MB, parse_json, read_text
from tangy_bt.study.tables import StudyError

#: Picks made while supervising a game are demonstrations, but not teaching time.
SUPERVISING = "supervised-facilitation"
#: Events the runtime itself writes; every other type is the activity's own.
CORE_EVENTS = {"behavior", "interrupted", "help", "end", "console", "supervision", "supervised"}


@dataclass(frozen=True)
class TeacherMeasures:
    teacher: str
    pairs: int
    sessions: int
    teaching_minutes: float
    pairs_per_minute: float | None
    behaviors_customised: int
    supervised_picks: int

    @property
    def objective_workload(self) -> int:
        """The paper's objective workload: world-state/behavior pairs plus behaviors made."""
        return self.pairs + self.behaviors_customised


def teachers(pairs: Iterable[Pair], customised_by: Mapping[str, str] | None = None) -> list[TeacherMeasures]:
    """Per teacher. A session's teaching time runs from its first pair to its last."""
    by_teacher: dict[str, list[Pair]] = defaultdict(list)
    for pair in pairs:
        by_teacher[pair.teacher].append(pair)
    made: dict[str, int] = defaultdict(int)
    for who in (customised_by or {}).values():
        if who:
            made[who] += 1
    found = []
    for teacher in sorted(set(by_teacher) | set(made)):
        taught = [p for p in by_teacher.get(teacher, []) if p.session != SUPERVISING]
        sessions: dict[str, list[float]] = defaultdict(list)
        for pair in taught:
            sessions[pair.session].append(pair.recorded_at)
        minutes = sum(max(times) - min(times) for times in sessions.values()) / 60
        found.append(TeacherMeasures(
            teacher, len(taught), len(sessions), round(minutes, 2),
            round(len(taught) / minutes, 2) if minutes > 0 else None, made.get(teacher, 0),
            len(by_teacher.get(teacher, [])) - len(taught)))
    return found


@dataclass(frozen=True)
class GameMeasures:
    game: str
    outcome: str
    minutes: float
    behaviors: int
    #: The activity's own events by type, e.g. {"call": 21, "win": 1} for Bingo.
    activity_events: dict[str, int]
    help_requests: int
    help_wait_seconds: list[float]  # from each request to the robot's arrival at that player
    redraws: int
    safe_fallbacks: int
    interruptions: int

    def to_json(self) -> dict[str, Any]:
        found = asdict(self)
        waits = self.help_wait_seconds
        found["help_wait_median_seconds"] = statistics.median(waits) if waits else None
        return found


#: A whole day of games' events.
MAX_EVENTS_BYTES = 256 * MB


def read_events(path: Path) -> list[dict[str, Any]]:
    lines = read_text(path, what="events file", max_bytes=MAX_EVENTS_BYTES, error=StudyError).splitlines()
    events = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            event = parse_json(line, where=f"{path}, line {number}", error=StudyError)
        except StudyError:
            raise StudyError(f"{path}, line {number}: not a JSON event (an events file from tangy run --events)") \
                from None
        if not isinstance(event, dict) or "type" not in event or "t" not in event:
            raise StudyError(f"{path}, line {number}: an event needs 't' and 'type'")
        events.append(event)
    if not events:
        raise StudyError(f"{path} has no events")
    return events


def game(name: str, events: list[dict[str, Any]]) -> GameMeasures:
    """A help request is answered when the robot, having set off to that player, makes its
    next decision: decisions are taken the instant a behavior ends (the time model)."""
    behaviors = [e for e in events if e["type"] == "behavior"]
    waiting: dict[str, float] = {}
    waits: list[float] = []
    heading_to: str | None = None
    for event in events:
        if event["type"] == "help":
            waiting.setdefault(str(event.get("name", event.get("user"))), float(event["t"]))
        elif event["type"] == "behavior":
            if heading_to is not None and heading_to in waiting:
                waits.append(round(float(event["t"]) - waiting.pop(heading_to), 3))
            heading_to = event.get("destination") if event.get("destination") in waiting else None
    end = next((e for e in reversed(events) if e["type"] == "end"), {})
    return GameMeasures(
        name, str(end.get("outcome", "unfinished")), round(float(events[-1]["t"]) / 60, 2), len(behaviors),
        dict(Counter(e["type"] for e in events if e["type"] not in CORE_EVENTS)),
        sum(e["type"] == "help" for e in events), waits,
        sum(len(e.get("redrawn_after") or []) for e in behaviors),
        sum(e.get("source") == DecisionSource.SAFE_FALLBACK for e in behaviors),
        sum(e["type"] == "interrupted" for e in events))
