"""The facility's kept sessions (``FACILITY/sessions/``): find, read, delete, and forget old ones.

Listing reads only each file's first line and its tail, so a facility with years of games
lists quickly; a session is read whole only when it is shown or exported. A file that is not
a session record (a stray download, a half-copied backup) is skipped, never an error.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

from tangy_bt.errors import TangyError
from tangy_bt.events import Event
from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.sessions.camera_frames import FRAME, frames_folder, remove_frames
from tangy_bt.sessions.record import FORMAT, HEADER, JOINTS, OUTCOME, POSE, SCENE, SUFFIX, TREE, TREE_SHAPE

_TAIL_BYTES = 64 * 1024
_STAMP = "%Y-%m-%dT%H%M%SZ"


def sessions_folder(facility: Path) -> Path:
    return FacilityFolder(facility).sessions


@dataclass(frozen=True)
class SessionSummary:
    """One line of ``tangy sessions list``: what a History page lists too."""

    id: str
    path: Path
    header: dict[str, Any]
    #: The outcome record, or None when the session was cut short (killed, crashed, still running).
    outcome: dict[str, Any] | None
    #: The game clock at the last line written: how long it ran.
    game_seconds: float | None

    @property
    def activity(self) -> str:
        return self.header.get("activity", "?")

    @property
    def started(self) -> str:
        return self.header.get("started", "")

    @property
    def result(self) -> str:
        return self.outcome["outcome"] if self.outcome is not None else "unfinished"

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "file": str(self.path), "kind": self.header.get("kind"), "activity": self.activity,
                "who": self.header.get("who"), "started": self.started, "seed": self.header.get("seed"),
                "outcome": self.result, "message": (self.outcome or {}).get("message", ""),
                "game_seconds": self.game_seconds}


@dataclass
class SessionRecord:
    """A whole session, read back: what ``show`` prints and ``export`` converts."""

    header: dict[str, Any]
    scene: dict[str, Any] | None = None
    events: list[Event] = field(default_factory=list)
    poses: list[dict[str, Any]] = field(default_factory=list)
    #: The arms' joint states, one line per gesture: ``{"t", "end", "dt", "positions", "after"}``.
    joints: list[dict[str, Any]] = field(default_factory=list)
    #: The tree's shape, and ``{"t", "status", "selectors"}`` each time it changed
    #: (:mod:`tangy_bt.sessions.tree_snapshot`).
    tree_shape: dict[str, Any] | None = None
    trees: list[dict[str, Any]] = field(default_factory=list)
    #: Each camera frame kept: ``{"t", "camera", "file", "width", "height", "caption", "found"}``
    #: (:mod:`tangy_bt.sessions.camera_frames`); the JPEGs are in ``frames_folder``.
    frames: list[dict[str, Any]] = field(default_factory=list)
    frames_folder: Path | None = None
    outcome: dict[str, Any] | None = None


#: A header is one short line; anything longer is not a session's.
MAX_HEADER_BYTES = 64 * 1024


def _header_of(path: Path) -> dict[str, Any] | None:
    try:
        if not path.is_file() or path.is_symlink():  # a record is a file the recorder made
            return None
        with open(path, encoding="utf-8") as file:
            first = json.loads(file.readline(MAX_HEADER_BYTES))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    if not isinstance(first, dict) or first.get("record") != HEADER or first.get("format") != FORMAT:
        return None
    return first


def _last_record(path: Path) -> dict[str, Any] | None:
    """The last complete line (a killed writer may leave half a line after it)."""
    with open(path, "rb") as file:
        file.seek(max(0, os.path.getsize(path) - _TAIL_BYTES))
        lines = file.read().splitlines()
    for raw in reversed(lines):
        try:
            record = json.loads(raw)
        except (json.JSONDecodeError, UnicodeDecodeError):
            continue
        if isinstance(record, dict):
            return record
    return None


def read_record(path: Path) -> SessionRecord:
    """Every line of a record; a torn last line (the writer was killed mid-line) is left out."""
    record: SessionRecord | None = None
    with open(path, encoding="utf-8") as file:
        for raw in file:
            try:
                line = json.loads(raw)
            except json.JSONDecodeError:
                continue
            kind = line.get("record")
            if record is None:
                if kind != HEADER:
                    break
                record = SessionRecord(header=line, frames_folder=frames_folder(path))
            elif kind == SCENE:
                record.scene = line
            elif kind == POSE:
                record.poses.append(line)
            elif kind == TREE:
                record.trees.append(line)
            elif kind == JOINTS:
                record.joints.append(line)
            elif kind == FRAME:
                record.frames.append(line)
            elif kind == TREE_SHAPE:
                record.tree_shape = line["tree"]
            elif kind == OUTCOME:
                record.outcome = line
            elif kind is None:
                record.events.append(line)
    if record is None:
        raise TangyError(f"{path} is not a tangy session record")
    return record


class SessionArchive:
    """The sessions kept in one facility folder."""

    def __init__(self, facility: Path) -> None:
        self.folder = sessions_folder(facility)

    def _files(self) -> Iterator[Path]:
        if self.folder.is_dir():
            yield from sorted(self.folder.glob(f"*{SUFFIX}"))

    def summaries(self, activity: str | None = None) -> list[SessionSummary]:
        """Oldest first (ids sort by start time)."""
        found = []
        for path in self._files():
            header = _header_of(path)
            if header is None or (activity is not None and header.get("activity") != activity):
                continue
            last = _last_record(path) or {}
            outcome = last if last.get("record") == OUTCOME else None
            seconds = outcome.get("game_seconds") if outcome is not None else last.get("t")
            found.append(SessionSummary(header["id"], path, header, outcome, seconds))
        return found

    def find(self, given: str) -> SessionSummary:
        """A session by its id, or by a prefix of its id or of its short id that only it has."""
        summaries = self.summaries()
        exact = [s for s in summaries if s.id == given]
        matches = exact or [s for s in summaries if given and (
            s.id.startswith(given) or str(s.header.get("short_id", "")).startswith(given))]
        if not matches:
            raise TangyError(f"no session {given!r} in {self.folder} ('tangy sessions list' shows them)")
        if len(matches) > 1:
            shown = ", ".join(s.id for s in matches[:3]) + (" ..." if len(matches) > 3 else "")
            raise TangyError(f"{given!r} matches {len(matches)} sessions ({shown}): give more of the id")
        return matches[0]

    def read(self, given: str) -> SessionRecord:
        return read_record(self.find(given).path)

    def delete(self, given: str) -> SessionSummary:
        summary = self.find(given)
        try:
            summary.path.unlink()
            remove_frames(summary.path)
        except OSError as exc:
            raise TangyError(f"cannot delete {exc.filename or summary.path}: {exc.strerror}") from None
        return summary

    def prune(self, *, keep_days: int | None = None, keep_sessions: int | None = None,
              now: datetime | None = None, spare: str | None = None) -> list[Path]:
        """Delete sessions older than ``keep_days`` and all but the newest ``keep_sessions``;
        ``spare`` (the session just starting) is never deleted. Returns what was deleted."""
        now = now or datetime.now(UTC)
        dated = [(path, _started(path)) for path in self._files()]
        dated = [(path, started) for path, started in dated if started is not None and path.stem != spare]
        doomed: set[Path] = set()
        if keep_days is not None:
            doomed |= {path for path, started in dated if now - started > timedelta(days=keep_days)}
        if keep_sessions is not None:
            newest_first = sorted(dated, key=lambda item: item[1], reverse=True)
            kept = max(0, keep_sessions - (1 if spare else 0))  # the new one counts among those kept
            doomed |= {path for path, _ in newest_first[kept:]}
        for path in sorted(doomed):
            path.unlink(missing_ok=True)
            remove_frames(path)
        return sorted(doomed)


def _started(path: Path) -> datetime | None:
    """When a session started, from its file name (no need to open it); None: not ours."""
    try:
        return datetime.strptime(path.stem[:18], _STAMP).replace(tzinfo=UTC)
    except ValueError:
        return None
