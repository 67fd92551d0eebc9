"""``tangy app``: the caregivers' app, served by NiceGUI (FastAPI and Vue underneath, its own
assets bundled, so it works offline)."""

from __future__ import annotations

import errno
import ipaddress
import logging
import re
import socket
from urllib.parse import quote

from fastapi import Response
from nicegui import app, ui

from tangy_bt.app import (
    behaviors_page,
    facilitate_page,
    history_page,
    learned_page,
    plugin_pages,
    study_page,
    teach_page,
)
from tangy_bt.app.hosts import EVERY_ADDRESS
from tangy_bt.app.network import install_guards, server_options
from tangy_bt.app.security import LOCAL_HOSTS, check_passphrase
from tangy_bt.app.state import AppSettings, AppState
from tangy_bt.app.stop_server import StopServer
from tangy_bt.atomic_files import is_sqlite
from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry


def address(settings: AppSettings, host: str | None = None) -> str:
    host = host or ("127.0.0.1" if settings.host in EVERY_ADDRESS else settings.host)
    host = f"[{host}]" if ":" in host else host
    key = f"/?key={quote(settings.passphrase, safe='')}" if settings.passphrase else "/"
    return f"http://{host}:{settings.port}{key}"


def network_addresses(settings: AppSettings) -> list[str]:
    """Where a tablet on the home's network reaches an app listening on every address: this
    computer's own addresses (as its name resolves here; nothing is sent anywhere)."""
    if settings.host not in EVERY_ADDRESS:
        return []
    ips: list[str] = []
    try:
        ips += [info[4][0] for info in socket.getaddrinfo(socket.gethostname(), None, proto=socket.IPPROTO_TCP)]
    except OSError:
        pass
    try:  # the address the default route leaves from: a UDP "connect" looks the route up, sends nothing
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
            probe.connect(("192.0.2.1", 9))  # TEST-NET-1, never routed anywhere
            ips.append(probe.getsockname()[0])
    except OSError:
        pass
    return [address(settings, ip) for ip in dict.fromkeys(ips) if not ipaddress.ip_address(ip).is_loopback]


def check(settings: AppSettings) -> None:
    """Refuse, in one line, what would otherwise fail inside the web server."""
    if settings.host not in LOCAL_HOSTS and not settings.passphrase:
        raise TangyError(f"listening on {settings.host} lets other computers reach Tangy: give --passphrase TEXT, "
                         "or --passphrase generate")
    if settings.passphrase:
        check_passphrase(settings.passphrase)
    if settings.facility.exists() and not settings.facility.is_dir():
        raise TangyError(f"the facility folder {settings.facility} is a file, not a folder")
    if settings.store.exists() and not settings.store.is_file():
        raise TangyError(f"the store {settings.store} is not a file: give a .db file with --store")
    if settings.store.is_file() and settings.store.stat().st_size and not is_sqlite(settings.store):
        raise TangyError(f"{settings.store} is not a demonstrations store (a policy or another file?): give the "
                         "facility's .db file with --store")
    try:
        with socket.socket(socket.AF_INET6 if ":" in settings.host else socket.AF_INET) as probe:
            probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as the web server will
            probe.bind((settings.host, settings.port))
    except OSError as exc:
        hint = ("is the app already running there? Choose another with --port" if exc.errno == errno.EADDRINUSE
                else "check --host: it must be an address of this computer")
        raise TangyError(f"cannot listen on {settings.host}:{settings.port} ({exc.strerror}); {hint}") from None


def serve(registry: PluginRegistry, settings: AppSettings, *, show: bool) -> None:
    """Build the pages and serve until Ctrl-C."""
    check(settings)
    state = AppState(registry, settings)
    for page in (facilitate_page, teach_page, behaviors_page, learned_page, history_page, plugin_pages, study_page):
        page.register(state)

    @app.get("/speech/{name}")
    def speech(name: str) -> Response:
        """A preview's synthesised speech (only the app's own audio files, by their digest)."""
        from tangy_bt.speech_audio import audio_folder

        path = audio_folder() / name
        if not re.fullmatch(r"[0-9a-f]{20}\.wav", name) or not path.is_file():
            return Response(status_code=404)
        return Response(path.read_bytes(), media_type="audio/wav")

    @app.get("/camera/{percept}")
    def camera(percept: str) -> Response:
        """A camera's last frame (the page asks again when the frame's number changes)."""
        jpeg = state.camera_jpeg(percept)
        if jpeg is None:
            return Response(status_code=404)
        return Response(jpeg, media_type="image/jpeg", headers={"Cache-Control": "no-store"})
    install_guards(app, settings)
    logging.basicConfig(format="%(asctime)s %(message)s")  # the guards' refusals, one line each
    app.on_startup(state.workers.start)
    stop = StopServer(state, host=settings.host, port=settings.stop_port, app_port=settings.port,
                      passphrase=settings.passphrase).start()
    settings.stop_port = stop.port  # the pages call it there
    app.on_shutdown(stop.close)
    app.on_shutdown(state.close)
    for elsewhere in network_addresses(settings):
        print(f"From a tablet on this network: {elsewhere}", flush=True)
    print(f"Tangy's app is at {address(settings)} (Ctrl-C stops it); the emergency stop also listens on port "
          f"{stop.port}", flush=True)
    ui.run(host=settings.host, port=settings.port, title="Tangy", reload=False, show=show,
           show_welcome_message=False, favicon="🤖", uvicorn_logging_level="warning",
           **server_options(settings))
