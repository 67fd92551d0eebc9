"""``tangy sessions``: the games and teaching sessions a facility kept, and how they are started.

A session is named by its id (``tangy sessions list``) or by any prefix of it, or of its short
id, that no other session shares.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tangy_bt.cli import numbers
from tangy_bt.cli.arguments import add_facility
from tangy_bt.errors import TangyError
from tangy_bt.events import EventFormatter, Sink
from tangy_bt.facility_folder import FacilityFolder
from tangy_bt.registry import PluginRegistry

if TYPE_CHECKING:
    from tangy_bt.activity import Activity
    from tangy_bt.sessions.archive import SessionRecord, SessionSummary
    from tangy_bt.sessions.record import SessionRecorder


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a whole number, 1 or more, not {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"a whole number, 1 or more, not {value}")
    return value


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    sessions = sub.add_parser("sessions", help="the games and teaching sessions kept in the facility folder")
    actions = sessions.add_subparsers(dest="sessions_command", required=True, parser_class=parser_class,
                                      metavar="ACTION")
    listing = actions.add_parser("list", help="every kept session, oldest first")
    listing.add_argument("--activity", help="only this activity's sessions")
    listing.add_argument("--json", action="store_true", help="as JSON")
    show = actions.add_parser("show", help="a session's header and its transcript")
    export = actions.add_parser("export", help="write a session as MCAP, for Foxglove or Lichtblick")
    export.add_argument("--mcap", type=Path, required=True, metavar="FILE", help="the .mcap file to write")
    delete = actions.add_parser("delete", help="delete a kept session")
    for action in (show, export, delete):
        action.add_argument("id", help="a session id, or a prefix of it no other session shares")
    prune = actions.add_parser("prune", help="delete old sessions now (by default as settings.toml says)")
    prune.add_argument("--keep-days", type=_positive, metavar="N", help="delete sessions older than N days")
    prune.add_argument("--keep-sessions", type=_positive, metavar="N", help="keep only the newest N sessions")
    for action in (listing, show, export, delete, prune):
        add_facility(action)


def _warn(line: str) -> None:
    print(f"tangy: {line}", file=sys.stderr)


def add_foxglove_argument(run: argparse.ArgumentParser) -> None:
    from tangy_bt.sessions import LIVE_HOST, LIVE_PORT

    run.add_argument("--foxglove", type=numbers.port, nargs="?", const=LIVE_PORT, metavar="PORT",
                     help=f"serve the game live to Foxglove or Lichtblick on ws://{LIVE_HOST}:PORT (default "
                          f"{LIVE_PORT}; needs the 'logs' extra; with --realtime to watch at the game's pace)")


def record_run(args: argparse.Namespace, activity: Activity, settings: Any, policy: Any,
               sinks: list[Sink]) -> SessionRecorder | None:
    """Keep ``tangy run``'s game (appended to ``sinks``), serving it live with ``--foxglove``;
    None when the facility cannot be written and nobody watches."""
    from tangy_bt.sessions.recording import record_game

    observers = []
    if args.foxglove is not None:
        from tangy_bt.sessions.foxglove_live import LiveServer

        try:
            server = LiveServer(args.foxglove, activity.format_event)
        except RuntimeError as exc:  # the SDK's error for a port in use
            raise TangyError(f"cannot serve Foxglove on port {args.foxglove}: {exc}") from None
        print(f"tangy: Foxglove: open {server.url} (Open connection > Foxglove WebSocket)", file=sys.stderr)
        observers.append(server)
    recorder = record_game(FacilityFolder.at(args.facility).root, activity.name, settings, policy_file=args.policy,
                           policy=policy, who=(getattr(args, "supervise", None) or "").strip() or None, warn=_warn,
                           observers=observers)
    if recorder is not None:
        sinks.append(recorder)
    return recorder


def record_teach(facility: Path, activity: str, settings: Any, teacher: str | None,
                 **details: Any) -> SessionRecorder | None:
    """Keep one ``tangy teach`` session (or one of ``--auto``'s games)."""
    from tangy_bt.sessions.recording import record_teaching

    return record_teaching(facility, activity, settings, teacher=teacher, warn=_warn, **details)


def _duration(seconds: float | None) -> str:
    if seconds is None:
        return "-"
    whole = int(seconds)
    return f"{whole // 60}:{whole % 60:02d}"


def _list(summaries: list[SessionSummary], as_json: bool) -> None:
    if as_json:
        print(json.dumps([s.to_json() for s in summaries], indent=2))
        return
    if not summaries:
        print("no sessions kept yet")
        return
    for s in summaries:
        print(f"{s.id}  {s.header.get('kind', '?'):8} {s.header.get('who', '?'):12} "
              f"{_duration(s.game_seconds):>6}  {s.result}")


def _words(registry: PluginRegistry, activity: str, facility: Path) -> tuple[EventFormatter | None, dict[str, str]]:
    """The activity's own transcript lines and its behaviors' labels; if its plugin is gone, its
    events are still shown, generically, and its behaviors by name."""
    from tangy_bt.behaviors.library import facility_activity

    try:
        found = facility_activity(registry, activity, facility)
    except TangyError:
        return None, {}
    return found.format_event, {b.name: b.label for b in found.behaviors()}


def _show(record: SessionRecord, registry: PluginRegistry, facility: Path) -> None:
    from tangy_bt.events import TranscriptSink

    header = record.header
    policy = header.get("policy") or {}
    played = f", policy {policy.get('file') or 'built-in'}" if header.get("kind") == "game" else ""
    print(f"{header['id']}: {header.get('activity')} {header.get('kind')} run by {header.get('who')}, "
          f"started {header.get('started')}, seed {header.get('seed')}{played}")
    formatter, labels = _words(registry, header["activity"], facility)
    transcript = TranscriptSink(sys.stdout, formatter=formatter, labels=labels)
    for event in record.events:
        transcript(event)
    if record.outcome is None:
        print("(the session was cut short: no outcome recorded)")


def cmd_sessions(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.sessions.archive import SessionArchive
    from tangy_bt.sessions.retention import facility_retention

    facility = FacilityFolder.at(args.facility).root
    archive = SessionArchive(facility)
    action = args.sessions_command
    if action == "list":
        _list(archive.summaries(activity=args.activity), args.json)
    elif action == "show":
        _show(archive.read(args.id), registry, facility)
    elif action == "export":
        from tangy_bt.sessions.mcap_export import export

        record = archive.read(args.id)
        counts = export(record, args.mcap, _words(registry, record.header["activity"], facility)[0])
        print(f"{record.header['id']}: {sum(counts.values())} messages on {len(counts)} channels written to "
              f"{args.mcap}")
    elif action == "delete":
        print(f"deleted {archive.delete(args.id).id}")
    else:
        configured = facility_retention(facility)
        keep_days = args.keep_days or configured.keep_days
        keep_sessions = args.keep_sessions or configured.keep_sessions
        if keep_days is None and keep_sessions is None:
            raise TangyError("nothing to prune by: give --keep-days or --keep-sessions, or set them in "
                             "the facility's settings.toml [sessions]")
        try:
            deleted = archive.prune(keep_days=keep_days, keep_sessions=keep_sessions)
        except OSError as exc:
            raise TangyError(f"cannot delete in {archive.folder}: {exc.strerror}") from None
        print(f"deleted {len(deleted)} sessions from {archive.folder}")
    return 0
