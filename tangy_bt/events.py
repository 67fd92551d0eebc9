"""What happened in a session, for people (a transcript) and for analysis (JSON Lines).

Every executed behavior and every game event goes through one :class:`EventLog`; sinks decide
the form. A JSON Lines file gets one object per line, flushed per event. A new file is written
in place, made exclusively (so it can be followed live, and a session killed outright still
leaves everything up to that moment on disk). An earlier record at the same path is kept whole
until the new one is complete: the events go to a temporary file beside it that replaces it when
the game ends (:mod:`tangy_bt.atomic_files`); a kill leaves that partial record as
``.NAME.*.tmp`` beside the earlier one, never in its place. A game stopped with Ctrl-C keeps
every event so far; a write that fails (a full disk) says so in one line and leaves the earlier
file as it was and nothing half-written.

An existing file is replaced only if it is one of the project's own JSON Lines records (its
first line an object with a ``t`` field, as every event and trace sample has) or empty: a
demonstrations store, a policy file, a folder or a device named by mistake is refused.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import IO, Any

from tangy_bt.atomic_files import AtomicFile, NewFile, WriteError, check_target, write_error
from tangy_bt.review import summary_line

Event = dict[str, Any]
Sink = Callable[[Event], None]

#: Why a running behavior was stopped (an ``interrupted`` event's short reason, which records
#: keep), as the transcript says it to the people in the room.
REASONS_IN_WORDS = {"preempted": "something more urgent came up", "the room changed": "the room changed",
                    "emergency stop": "the emergency stop is on", "paused": "the game is paused"}


def reason_in_words(reason: str) -> str:
    """The reason as the room hears it; a reason without words of its own is said as recorded."""
    return REASONS_IN_WORDS.get(reason, reason)


class EventLog:
    """Fans events out to sinks and keeps them for the caller to inspect."""

    def __init__(self, sinks: list[Sink] | None = None) -> None:
        self.sinks: list[Sink] = list(sinks or [])
        self.events: list[Event] = []

    def emit(self, t: float, type: str, **fields: Any) -> Event:
        event: Event = {"t": round(t, 3), "type": type, **fields}
        self.events.append(event)
        for sink in self.sinks:
            sink(event)
        return event

    def of_type(self, type: str) -> list[Event]:
        return [e for e in self.events if e["type"] == type]


#: How much of an existing file is read to recognise one of our records.
_FIRST_LINE = 64 * 1024


def is_replaceable_record(path: Path) -> bool:
    """Whether ``path`` is absent, empty, or a JSON Lines record this project wrote."""
    try:
        with open(path, "rb") as existing:
            first = existing.readline(_FIRST_LINE)
    except FileNotFoundError:
        return True
    except OSError:
        return False
    if not first:
        return True
    try:
        record = json.loads(first.decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError):
        return False
    return isinstance(record, dict) and "t" in record


def check_record_target(path: Path, what: str) -> Path:
    """The file a JSON Lines record may replace, or one line saying why not."""
    target = check_target(Path(path))
    if not is_replaceable_record(target):
        raise WriteError(f"will not write {what} to {path}: it exists and is not a tangy JSON Lines file "
                         f"(a demonstrations store or a policy, say); give a new file name")
    return target


class JsonLinesSink:
    """Writes each event as one JSON object per line (see the module's docstring for where).

    Also a context manager: closing keeps every event written so far (a game stopped with
    Ctrl-C or cut short by an error still leaves its record); a record with no event leaves the
    previous file as it was. A failed write discards the record and raises one line."""

    def __init__(self, path: Path, what: str = "events") -> None:
        target = check_record_target(path, what)
        self._out: AtomicFile | NewFile | None = AtomicFile(target, "w") if target.exists() else NewFile(target)
        self.path = self._out.target
        self._written = 0

    def __call__(self, event: Event) -> None:
        if self._out is None:
            return  # closed, or a failed write already said so
        try:
            self._out.file.write(json.dumps(event, sort_keys=False) + "\n")
            self._out.file.flush()
        except OSError as exc:
            self._out.discard()
            self._out = None
            raise write_error(self.path, exc) from None
        self._written += 1

    def close(self) -> None:
        out, self._out = self._out, None
        if out is None:
            return
        if self._written:
            out.commit()
        else:
            out.discard()

    def __enter__(self) -> JsonLinesSink:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _clock(t: float) -> str:
    seconds = int(t)
    return f"{seconds // 3600:02d}:{seconds % 3600 // 60:02d}:{seconds % 60:02d}"


EventFormatter = Callable[[Event], "str | None"]

#: Fields every event has, left out of the generic line.
_ENVELOPE = ("t", "type", "wall")


def generic_line(event: Event) -> str:
    """An event nobody formats is still shown: its type and its fields."""
    fields = ", ".join(f"{k}={v}" for k, v in event.items() if k not in _ENVELOPE)
    return f"{event['type']}" + (f": {fields}" if fields else "")


#: What the facilitator's console did, as the transcript says it (``console`` events).
CONSOLE_ACTIONS = {"pause": "pause", "resume": "resume", "emergency_stop": "EMERGENCY STOP",
                   "release_stop": "emergency stop released"}


def _console_line(event: Event) -> str:
    """Who pressed what, why (the app's dead man's switch says), and a stop the robot did not confirm."""
    line = f"{event.get('by') or 'The facilitator'}: {CONSOLE_ACTIONS.get(event['action'], event['action'])}"
    if event.get("reason"):
        line += f" ({event['reason']})"
    if event.get("confirmed") is False:
        line += " - NOT CONFIRMED: " + "; ".join(event.get("unconfirmed") or ["no answer"])
    return line


class TranscriptSink:
    """A readable live transcript: what the robot says and does, to whom, and what it sees.

    The core formats its own events (behavior, interrupted, behavior_failed, link, console, supervision,
    supervised, navigation, help, end), naming behaviors by ``labels`` (name to label, as the
    caregivers see them; a name without one as it is); ``formatter`` (the
    activity's ``format_event``) formats the activity's. An event neither formats, or whose
    formatter fails, is shown generically: never dropped, never a crash. A formatter that
    returns ``""`` hides its event on purpose (it repeats what a behavior line said).
    """

    def __init__(self, stream: IO[str], robot_name: str = "Tangy", formatter: EventFormatter | None = None,
                 labels: Mapping[str, str] | None = None) -> None:
        self.stream = stream
        self.robot = robot_name
        self.formatter = formatter
        self.labels = dict(labels or {})

    def _label(self, name: str) -> str:
        return self.labels.get(name, name)

    def __call__(self, event: Event) -> None:
        line = self.format(event)
        if line:
            self.say(event["t"], line)

    def say(self, t: float, line: str) -> None:
        """One transcript line at game time ``t``."""
        print(f"[{_clock(t)}] {line}", file=self.stream, flush=True)

    def format(self, event: Event) -> str:
        kind = event["type"]
        try:
            if kind == "behavior":
                return self._behavior(event)
            if kind == "interrupted":
                return f"{self.robot} stops {self._label(event['name'])}: {reason_in_words(event['reason'])}"
            if kind == "end":
                return f"Game over: {event['message']}"
            if kind == "help":  # tangy_bt.help_requests emits it for every activity
                seat = f" (seat {event['seat']})" if event.get("seat") is not None else ""
                return f"{event['name']}{seat} pressed the help button"
            if kind == "console":
                return _console_line(event)
            if kind == "navigation":
                if event["status"] == "arrived":  # a robot's own planner may not say how far it drove
                    length = f"{event['path_length']:.1f} m in " if "path_length" in event else ""
                    return f"{self.robot} arrives at {event['destination']} ({length}{event['seconds']:.0f} s)"
                if event["status"] == "waiting":
                    return f"{self.robot} waits for the way to {event['destination']} to clear ({event['reason']})"
                return f"{self.robot} cannot get to {event['destination']}: {event['reason']}"
            if kind == "behavior_failed":
                return f"{self.robot} could not carry out {self._label(event['name'])}: {event['reason']}"
            if kind in ("link", "sensor"):
                return f"The robot: {event['message']}"
            if kind == "supervised":
                return f"Supervised by {event.get('caregiver') or 'a caregiver'}: {summary_line(event)}"
            if kind == "supervision":
                did = f"picks {self._label(event['picked'])}" if event["verdict"] == "pick" else "skips it"
                return (f"{event.get('caregiver') or 'The caregiver'} stops {self._label(event['drawn'])} before it "
                        f"starts and {did}")
            line = self.formatter(event) if self.formatter is not None else None
        except Exception:  # a plugin's formatter or an odd event: show it as it is
            line = None
        return generic_line(event) if line is None else line

    def _behavior(self, event: Event) -> str:
        to = event.get("to") or "everyone"
        parts = []
        if event.get("speech"):
            parts.append(f'{self.robot} to {to}: "{event["speech"]}"')
        if event.get("destination"):
            parts.append(f"{self.robot} goes to {event['destination']}")
        if event.get("gesture"):
            parts.append(f"({event['gesture']})")
        if event.get("tablet"):
            parts.append(f"[tablet: {' / '.join(event['tablet'].splitlines())}]")  # one event, one line
        if event.get("wait") and not parts:
            return f"{self.robot} waits and watches the room ({self._label(event['name'])}, up to {event['wait']:g} s)"
        return " ".join(parts) or f"{self.robot}: {self._label(event['name'])}"
