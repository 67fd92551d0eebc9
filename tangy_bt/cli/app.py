"""``tangy app``: start the caregivers' app (NiceGUI is imported only for this command)."""

from __future__ import annotations

import argparse
from pathlib import Path

from tangy_bt.cli import numbers
from tangy_bt.facility import FACILITY_HELP, Facility
from tangy_bt.registry import PluginRegistry
from tangy_bt.runtime.supervision import UNTAUGHT_SECONDS
from tangy_bt.sessions import LIVE_HOST, LIVE_PORT


def add_parser(sub: argparse._SubParsersAction) -> None:
    app = sub.add_parser("app", help="the caregivers' app in a browser: facilitate and teach")
    app.add_argument("--port", type=numbers.port, default=8080, help="the port to listen on (default 8080)")
    app.add_argument("--host", default="127.0.0.1",
                     help="the address to listen on (default 127.0.0.1: this computer only)")
    app.add_argument("--passphrase", help="needed with another --host: a passphrase, or 'generate'")
    app.add_argument("--store", type=Path,
                     help="the facility's demonstrations store (default FACILITY/demonstrations.db)")
    app.add_argument("--facility", type=Path, help=FACILITY_HELP)
    app.add_argument("--no-browser", action="store_true", help="do not open a browser")
    app.add_argument("--stop-port", type=numbers.whole_number(0, 65535), default=0,
                     help="the emergency stop's own port, served by a thread of its own (default: any free port, "
                          "printed at start)")
    app.add_argument("--contact-seconds", type=numbers.finite_float(0, 3600), default=5.0,
                     help="pause a running game when no page of the app has been in contact this long "
                          "(the dead man's switch; default 5; 0 turns it off)")
    app.add_argument("--untaught-seconds", type=numbers.finite_float(1, 600), default=UNTAUGHT_SECONDS,
                     help="how long Tangy waits at the page for an answer about a situation nobody taught, "
                          f"supervised or not, before it does the safe thing (default {UNTAUGHT_SECONDS:g})")
    app.add_argument("--foxglove-port", type=numbers.whole_number(0, 65535), default=LIVE_PORT,
                     help=f"where the Facilitate page's Foxglove switch serves a game live, on {LIVE_HOST} "
                          f"(default {LIVE_PORT}; 0: any free port, shown on the page)")


def cmd_app(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.app.security import new_passphrase
    from tangy_bt.app.server import check, serve
    from tangy_bt.app.state import AppSettings

    facility = Facility(args.facility, store=args.store)
    passphrase = new_passphrase() if args.passphrase == "generate" else args.passphrase
    settings = AppSettings(store=facility.store_path, facility=facility.root, host=args.host,
                           port=args.port, passphrase=passphrase, stop_port=args.stop_port,
                           contact_seconds=args.contact_seconds or None, untaught_seconds=args.untaught_seconds,
                           foxglove_port=args.foxglove_port)
    check(settings)
    serve(registry, settings, show=not args.no_browser)
    return 0
