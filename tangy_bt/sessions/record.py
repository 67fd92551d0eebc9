"""One session's record: a JSON Lines file, written as the session goes.

The file is the record of truth, so it is append-only and every line is flushed as it is
written: a game killed half-way still leaves its header and every event up to that moment,
and nothing already written is ever rewritten (tree lines, written on most ticks, ride along
with the next flushed line, and pose lines are flushed once a second: a killed game may lose
its tree's last changes and its last second of driving, never an event).
Lines are told apart by one key:

- the first line has ``"record": "header"``: who ran what, how, with which policy, when;
- ``"record": "scene"``: the people, the room's tables and its map, once the session is built;
- ``"record": "pose"``: a base sample while it drives (true pose, estimate, the laser);
- ``"record": "joints"``: one per gesture that ended, the arms' angles through it (10 samples a
  second of game time, in the order of the scene's ``arm_joints``) and where they rested after;
- ``"record": "tree_shape"`` once, then ``"record": "tree"`` each time the behavior tree's
  statuses changed (:mod:`.tree_snapshot`);
- ``"record": "frame"``: a camera's new frame (a JPEG in ``ID.frames/``) and what its reader
  found in it (:mod:`.camera_frames`);
- ``"record": "outcome"``: the last line of a session that ended (a killed one has none);
- every other line is an event exactly as the :class:`~tangy_bt.events.EventLog` emitted it.

The layout is documented in docs/architecture.md ("The session record").
"""

from __future__ import annotations

import base64
import getpass
import hashlib
import json
import math
import threading
import uuid
import zlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from tangy_bt.atomic_files import NewFile
from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.events import Event
from tangy_bt.sessions.camera_frames import FrameKeeper, cameras, frames_folder, remove_frames

if TYPE_CHECKING:
    from tangy_bt.learning.policy import Policy

FORMAT = "tangy-session"
FORMAT_VERSION = 1
HEADER, SCENE, POSE, OUTCOME = "header", "scene", "pose", "outcome"
TREE_SHAPE, TREE = "tree_shape", "tree"
JOINTS = "joints"
#: The arms' joint states are sampled this often (seconds of game time), when they changed.
JOINTS_EVERY = 0.1
SUFFIX = ".jsonl"
#: Keep the laser scan of every second base sample (5 Hz while the base drives at 10 Hz).
SCAN_EVERY = 2


@dataclass
class SessionHeader:
    """What a session is, as far as is known when it starts."""

    kind: str  # "game" or "teaching"
    activity: str
    #: The teacher or supervising caregiver when known, else the account that ran it.
    who: str
    seed: int
    #: Whether ``who`` is a person someone named (False: the account; pages say "someone").
    named: bool = True
    options: Mapping[str, Any] = field(default_factory=dict)
    #: ``{"file": path or None, "sha256": ...}``: which policy played (None: a teaching session).
    policy: Mapping[str, Any] | None = None
    #: Everything else that shapes the session: players, room, drivers, vision, realtime ...
    settings: Mapping[str, Any] = field(default_factory=dict)
    started: datetime = field(default_factory=lambda: datetime.now(UTC))
    short_id: str = field(default_factory=lambda: uuid.uuid4().hex[:6])

    @property
    def id(self) -> str:
        """Sortable by time, readable, unique: ``2026-12-15T031500Z-bingo-1a2b3c``."""
        return f"{self.started.strftime('%Y-%m-%dT%H%M%SZ')}-{self.activity}-{self.short_id}"

    def to_record(self) -> dict[str, Any]:
        fields = asdict(self)
        fields["started"] = self.started.isoformat(timespec="seconds")
        return {"record": HEADER, "format": FORMAT, "version": FORMAT_VERSION, "id": self.id, **fields}


def who_ran(named: str | None) -> str:
    """The person named (teacher, supervising caregiver), else the operating system's user."""
    if named:
        return named
    try:
        return getpass.getuser()
    except (KeyError, OSError):  # no user name in this process's environment (a container)
        return "unknown"


def policy_identity(file: Path | None, policy: Policy | None) -> dict[str, Any]:
    """Which policy played: a file by its path and content hash; the built-in one by the hash
    of the demonstrations it was trained on (the same demonstrations give the same forest)."""
    if file is not None:
        return {"file": str(file.resolve()), "sha256": hashlib.sha256(file.read_bytes()).hexdigest()}
    demonstrations = policy.trained.demonstrations_ if policy is not None else None
    return {"file": None, "training_hash": demonstrations.digest() if demonstrations is not None else None}


_ENCODER = json.JSONEncoder(default=str)  # built once: a record line is written up to ten times a second


def _line(record: Mapping[str, Any]) -> str:
    return _ENCODER.encode(record) + "\n"


def _triple(pose: Sequence[float] | None) -> list[float] | None:
    return None if pose is None else [round(float(v), 4) for v in pose]


def encode_cells(cells: Any) -> str:
    """An occupancy grid's int8 cells, deflated and base64'd: a room's map in a few KB of JSON."""
    return base64.b64encode(zlib.compress(cells.astype("int8").tobytes())).decode("ascii")


def decode_cells(text: str) -> bytes:
    return zlib.decompress(base64.b64decode(text))


def encode_ranges(ranges: Any) -> str:
    """A laser scan's ranges as base64 of little-endian uint16 centimetres: the scan is written
    ten times a second while the base drives, and a list of floats in JSON would cost the game
    about a tenth of its time (bench/sessions.py)."""
    return base64.b64encode(np.round(np.asarray(ranges) * 100).astype("<u2").tobytes()).decode("ascii")


def decode_ranges(text: str) -> list[float]:
    """The ranges in metres."""
    return (np.frombuffer(base64.b64decode(text), dtype="<u2") / 100.0).tolist()


class SessionRecorder:
    """An event sink that writes one session's record (see the module docstring).

    Built by :func:`tangy_bt.sessions.recording.start_recording`, which also decides what to do
    when the facility folder cannot be written. :meth:`attach` adds what only the built session
    knows (its people, room and map) and samples the base while it drives.
    """

    def __init__(self, path: Path | None, header: SessionHeader,
                 observers: Sequence[Callable[[dict[str, Any]], None]] = ()) -> None:
        self.path = path
        self.header = header
        #: Also handed every line as it is written (the live Foxglove server), and closed with the
        #: record if they have a ``close``; ``path`` None: only they get the lines.
        self.observers = list(observers)
        #: Made exclusively and written in place, so a killed game keeps every line up to then.
        self._new = NewFile(path) if path is not None else None
        self._file: IO[str] | None = self._new.file if self._new is not None else None
        self._closed = False
        self._lock = threading.Lock()  # the app's console writes from another thread than the tree's
        self._last_end: Event | None = None
        self._frame_keepers: list[FrameKeeper] = []  # closed before the outcome: their frames come first
        self._events = 0
        self._write(header.to_record())

    def _write(self, record: dict[str, Any], flush: bool = True, observed: dict[str, Any] | None = None) -> None:
        """``observed``: what observers get instead of ``record`` (a frame line with its JPEG)."""
        line = _line(record) if self._file is not None else ""
        with self._lock:
            if self._closed:
                return  # an event after the end (a console click as the game closes): the record is sealed
            if self._file is not None:
                self._file.write(line)
                if flush:
                    self._file.flush()
            for observe in self.observers:
                observe(observed or record)

    def __call__(self, event: Event) -> None:
        self._events += 1
        if event["type"] == "end":
            self._last_end = event
        self._write(event)

    def attach(self, parts: Any) -> None:
        """Record what only the built session knows (``parts``: its
        :class:`~tangy_bt.runtime.parts.GameParts`): its people, room and map; then, in a room
        the robot drives in, the base's pose and laser; the tree each time it changes; and each
        camera's new frames."""
        env = parts.env
        scene: dict[str, Any] = {"record": SCENE, "players": [
            {"id": p.id, "name": p.name, "seat": p.seat, "position": list(p.position)} for p in parts.game.players]}
        gesture = getattr(parts.robot, "executors", {}).get("gesture")
        if hasattr(gesture, "played"):  # the arms' driver says what they went through (the simulated body does)
            scene["arm_joints"] = list(ARM_JOINTS)
        if hasattr(env, "place"):  # where the robot stands for each place: what a replay draws it at
            scene["places"] = {name: [round(float(v), 4) for v in env.place(name)[:2]]
                               for name in ("front", *(p.id for p in parts.game.players))}
        plan = getattr(env, "plan", None)
        if plan is not None:
            from tangy_bt.navigation.room_grid import from_room

            grid = from_room(plan)
            scene["room"] = {"name": plan.name, "origin": list(plan.origin), "size": list(plan.size),
                             "front": list(plan.front),
                             "tables": [{"centre": list(t.centre), "size": list(t.size)} for t in plan.tables]}
            scene["map"] = {"resolution": grid.resolution, "origin": list(grid.origin),
                            "rows": grid.shape[0], "cols": grid.shape[1], "cells": encode_cells(grid.cells)}
        self._write(scene)
        if hasattr(env, "trace"):
            self._sample_base(env)
        from tangy_bt.sessions.tree_snapshot import TreeSnapshots

        clock = parts.clock
        if "arm_joints" in scene:
            parts.tree.add_post_tick_handler(self._joints_sampler(gesture))
        parts.tree.add_post_tick_handler(TreeSnapshots(
            lambda shape: self._write({"record": TREE_SHAPE, "tree": shape}),
            lambda change: self._write({"record": TREE, "t": round(clock.now(), 3), **change}, flush=False)))
        if cameras(parts.robot):  # a game without vision pays nothing per tick for this
            parts.tree.add_post_tick_handler(self.frame_keeper(cameras(parts.robot), clock))

    def frame_keeper(self, cameras: dict[str, Any], clock: Any) -> FrameKeeper:
        """A post-tick handler keeping each new frame of the ``cameras`` (:mod:`.camera_frames`);
        frame lines ride along with the next flushed line, as tree lines do."""
        keeper = FrameKeeper(cameras, clock, frames_folder(self.path) if self.path is not None else None,
                             lambda line, observed: self._write(line, flush=False, observed=observed))
        self._frame_keepers.append(keeper)
        return keeper

    def _joints_sampler(self, gesture: Any) -> Callable[[Any], None]:
        """A post-tick handler writing one line per gesture that ended, its angles every
        ``JOINTS_EVERY`` of game time: a line per gesture, not per sample, costs a simulated
        game nothing it would notice (bench/sessions.py)."""

        def sample(_tree: Any) -> None:
            for start, end, dt, positions, after in gesture.played():
                step = max(1, round(JOINTS_EVERY / dt))
                self._write({"record": JOINTS, "t": round(start, 3), "end": round(end, 3), "dt": round(dt * step, 6),
                             "positions": np.round(positions[::step], 4).tolist(),
                             "after": [round(float(v), 4) for v in after]}, flush=False)

        return sample

    def _sample_base(self, env: Any) -> None:
        """Chain onto the room's base sampler (``tangy run --trace`` may already use it). Every
        sample's pose is kept, every ``SCAN_EVERY``-th its laser scan, and pose lines are
        flushed once a second of game time: a game's cost of keeping its session stays within
        5 % (bench/sessions.py), and a killed game loses at most its last second of driving."""
        before = env.trace
        count, flushed = 0, -math.inf

        def sample(t: float, truth: Sequence[float], estimate: Sequence[float] | None) -> None:
            nonlocal count, flushed
            record: dict[str, Any] = {"record": POSE, "t": round(t, 3), "truth": _triple(truth),
                                      "estimate": _triple(estimate)}
            scan = getattr(env, "last_scan", None)
            if scan is not None and count % SCAN_EVERY == 0:
                record["scan"] = {"from": round(float(scan.angles[0]), 5), "to": round(float(scan.angles[-1]), 5),
                                  "ranges_cm": encode_ranges(scan.ranges)}
            count += 1
            flush = t - flushed >= 1.0
            if flush:
                flushed = t
            self._write(record, flush=flush)
            if before is not None:
                before(t, truth, estimate)

        env.trace = sample

    def close(self) -> None:
        """Seal the record with its outcome; safe to call twice."""
        for keeper in self._frame_keepers:
            keeper.close()
        end = self._last_end or {}
        self._write({"record": OUTCOME, "outcome": end.get("outcome", "closed"),
                     "message": end.get("message", ""), "game_seconds": end.get("t"),
                     "ended": datetime.now(UTC).isoformat(timespec="seconds")})
        with self._lock:
            if self._closed:
                return
            self._closed = True
            if self._new is not None and self._events == 0:  # a session that never began leaves nothing
                self._new.discard()
                remove_frames(self._new.target)
            elif self._new is not None:
                self._new.commit()  # flushed and synced: the finished record survives a power cut too
        for observer in self.observers:  # observers end with the record (the live server stops)
            if hasattr(observer, "close"):
                observer.close()
