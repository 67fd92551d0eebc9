"""``tangy app``: start the caregivers' app (NiceGUI is imported only for this command)."""

from __future__ import annotations

import argparse
from pathlib import Path

from tangy_bt.cli import numbers
from tangy_bt.facility import FACILITY_HELP, default_facility
from tangy_bt.registry import PluginRegistry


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


def cmd_app(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.app.security import new_passphrase
    from tangy_bt.app.server import check, serve
    from tangy_bt.app.state import AppSettings

    facility = args.facility or default_facility()
    passphrase = new_passphrase() if args.passphrase == "generate" else args.passphrase
    settings = AppSettings(store=args.store or facility / "demonstrations.db", facility=facility, host=args.host,
                           port=args.port, passphrase=passphrase, stop_port=args.stop_port,
                           contact_seconds=args.contact_seconds or None)
    check(settings)
    serve(registry, settings, show=not args.no_browser)
    return 0
