"""Starting a session's record: the one door the CLI and the app use.

Keeping a session must never cost a game: when the facility folder cannot be written (a
read-only share, a full disk) the game plays anyway and ``warn`` gets one line saying the
session is not kept and why. Retention is applied here, as each new session starts, so a
facility never has to remember to tidy up.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from tangy_bt.errors import TangyError
from tangy_bt.sessions.archive import SessionArchive
from tangy_bt.sessions.record import SUFFIX, SessionHeader, SessionRecorder, policy_identity, who_ran
from tangy_bt.sessions.retention import facility_retention

Warn = Callable[[str], None]
Observer = Callable[[dict[str, Any]], None]


def game_settings(settings: Any) -> dict[str, Any]:
    """What of a game's (or a teaching session's) settings belongs in its header, JSON-ready;
    a setting the kind of session has not got is left out."""
    room = getattr(settings, "room", None)
    residents = getattr(settings, "residents", None)
    chosen = getattr(settings, "chosen_drivers", None)  # a game's: with the navigation its room implies
    kept = {"players": len(residents) if residents else settings.players,
            "residents": [r.name for r in residents] if residents else None,
            "room": room.name if room is not None else None,
            "drivers": chosen() if chosen is not None else dict(settings.drivers)}
    optional = ("environment", "realtime", "max_minutes", "min_support", "speed_factor", "skip_motion")
    return {**kept, **{name: getattr(settings, name) for name in optional if hasattr(settings, name)}}


def start_recording(facility: Path, header: SessionHeader, warn: Warn,
                    observers: Sequence[Observer] = ()) -> SessionRecorder | None:
    """A recorder writing ``FACILITY/sessions/ID.jsonl``; if it cannot be written, one line to
    ``warn`` and a recorder only for the ``observers`` (None when there are none)."""
    archive = SessionArchive(facility)
    try:
        archive.folder.mkdir(parents=True, exist_ok=True)
        recorder = SessionRecorder(archive.folder / f"{header.id}{SUFFIX}", header, observers)
    except OSError as exc:
        warn(f"this session is not kept: cannot write to {archive.folder} ({exc.strerror or exc})")
        return SessionRecorder(None, header, observers) if observers else None
    try:
        retention = facility_retention(facility)
        archive.prune(keep_days=retention.keep_days, keep_sessions=retention.keep_sessions, spare=header.id)
    except TangyError as exc:
        warn(f"old sessions were not tidied up: {exc}")
    except OSError as exc:
        warn(f"old sessions were not tidied up: cannot delete in {archive.folder} ({exc.strerror or exc})")
    return recorder


def record_game(facility: Path, activity: str, settings: Any, *, policy_file: Path | None, policy: Any,
                who: str | None, warn: Warn, observers: Sequence[Observer] = ()) -> SessionRecorder | None:
    """Start keeping a facilitated game (``tangy run``, the app's Facilitate page)."""
    header = SessionHeader(kind="game", activity=activity, who=who_ran(who), named=bool(who), seed=settings.seed,
                           options=dict(settings.options), policy=policy_identity(policy_file, policy),
                           settings=game_settings(settings))
    return start_recording(facility, header, warn, observers)


def record_teaching(facility: Path, activity: str, settings: Any, *, teacher: str | None, warn: Warn,
                    observers: Sequence[Observer] = (), **details: Any) -> SessionRecorder | None:
    """Start keeping a teaching session (``tangy teach``, the app's Teach page; ``details`` such
    as the scripted teacher's model file and game number go into the header's settings)."""
    header = SessionHeader(kind="teaching", activity=activity, who=who_ran(teacher), named=bool(teacher),
                           seed=settings.seed, options=dict(settings.options),
                           settings={**game_settings(settings), **details})
    return start_recording(facility, header, warn, observers)
