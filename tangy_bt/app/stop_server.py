"""The emergency stop's own way in: a small HTTP endpoint served by a thread of its own.

The pages talk to the app over NiceGUI's websocket, handled on the web server's one event loop:
a loop busy with a large page, or a websocket that fell back to polling, delayed a stop by
seconds or lost it. So the Emergency-stop button and key also call this endpoint directly from
the page's JavaScript (``fetch``, ``sendBeacon`` if that fails), on a second port, served by the
standard library's ``ThreadingHTTPServer`` in daemon threads: it sets the session's stop switch
at once and answers with the robot's confirmation. Every open page also sends its heartbeat
here once a second, so a busy event loop never fakes a lost contact for the dead man's switch.

It guards itself as the app does: the Host must be a name the app listens on (127.0.0.1,
localhost, ::1, the ``--host`` given; any IP address when listening on all of them), which
defeats DNS rebinding; an ``Origin``, when a browser sends one, must be the app's own page; in
passphrase mode the request carries the key (:func:`tangy_bt.app.security.check_key`: the
page's cookie, sent because cookies do not depend on the port). Answers name the page's origin
in ``Access-Control-Allow-Origin`` with credentials allowed, and a preflight is answered, so
the page can read them. The pages send no body and no custom header, so they need no preflight.
"""

from __future__ import annotations

import json
import socket
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any
from urllib.parse import urlsplit

from tangy_bt.app.hosts import names_this_app
from tangy_bt.app.security import check_key
from tangy_bt.app.state import AppState, stop_message
from tangy_bt.errors import TangyError
from tangy_bt.runtime.stopping import Confirmation

#: A client that sends nothing is dropped after this long (it holds a thread meanwhile).
CLIENT_TIMEOUT_SECONDS = 5
#: The pages send no body; anything longer than this is not read.
MAX_BODY = 1024


def _host_and_port(text: str) -> tuple[str | None, int | None]:
    try:
        parts = urlsplit(f"//{text}")
        return parts.hostname, parts.port
    except ValueError:
        return None, None


def stop_answer(result: Confirmation | None) -> dict[str, Any]:
    """What the page shows after a stop: whether anything was stopped, whether it confirmed, and why not."""
    return {"stopped": result is not None, "confirmed": bool(result and result.confirmed),
            "unconfirmed": list(result.unconfirmed) if result is not None else [],
            "message": stop_message(result)}


class StopServer:
    """The endpoint (``POST /stop``, ``POST /release``, ``POST /contact``) on ``host:port``, for pages
    served on ``app_port``."""

    def __init__(self, state: AppState, *, host: str, port: int, app_port: int, passphrase: str | None) -> None:
        self.state = state
        self.host, self.app_port, self.passphrase = host, app_port, passphrase
        server_class = _Server6 if ":" in host else _Server
        try:
            self.server = server_class((host, port), _Handler)
        except OSError as exc:
            raise TangyError(f"cannot listen on {host}:{port} for the emergency stop ({exc.strerror}); choose "
                             "another with --stop-port") from None
        self.server.endpoint = self
        self.port = self.server.server_address[1]
        self._thread = threading.Thread(target=self.server.serve_forever, name="tangy-stop", daemon=True)

    def start(self) -> StopServer:
        self._thread.start()
        return self

    def close(self) -> None:
        self.server.shutdown()
        self.server.server_close()

    # what a request may do ----------------------------------------------------------------
    def refusal(self, headers: Any, query: str) -> tuple[int, str] | None:
        """Why a request is refused (status, reason), or None when it may act."""
        host, port = _host_and_port(headers.get("Host") or "")
        if not names_this_app(host, self.host) or port not in (None, self.port):
            return 403, "this address is not the Tangy app's"
        origin = headers.get("Origin")
        if origin is not None and not self.own_origin(origin):
            return 403, "requests from another site may not stop Tangy"
        if self.passphrase and not check_key(query.encode("latin-1"), (headers.get("Cookie") or "").encode("latin-1"),
                                             self.passphrase):
            return 401, "this Tangy app needs its passphrase"
        return None

    def own_origin(self, origin: str) -> bool:
        """The app's pages: http, a host the app answers to, the app's port."""
        parts = urlsplit(origin)
        try:
            port = parts.port
        except ValueError:
            return False
        return parts.scheme == "http" and names_this_app(parts.hostname, self.host) and port == self.app_port

    def act(self, path: str) -> dict[str, Any] | None:
        """Carry out a request; None for an unknown path."""
        if path == "/stop":
            self.state.contact()  # the page that stops is there
            return stop_answer(self.state.emergency_stop())
        if path == "/release":  # so a release does not wait on a busy event loop either
            self.state.contact()
            result = self.state.release_stop()
            return {"released": result is not None, "confirmed": bool(result and result.confirmed)}
        if path == "/contact":
            self.state.contact()
            game = self.state.game
            result = game.stop_result() if game is not None and game.running else None
            stopped = game is not None and game.running and bool(game.console() and game.console().estop)
            return {"stop": stop_answer(result) if stopped else None}
        return None


class _Server(ThreadingHTTPServer):
    daemon_threads = True
    endpoint: StopServer


class _Server6(_Server):
    address_family = socket.AF_INET6


class _Handler(BaseHTTPRequestHandler):
    server: _Server
    timeout = CLIENT_TIMEOUT_SECONDS
    server_version = "TangyStop"

    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 - the base class's name
        """Quiet: the app's console is for the caregiver (every stop is in the events)."""

    def _cors(self) -> list[tuple[str, str]]:
        origin = self.headers.get("Origin")
        if origin is None or not self.server.endpoint.own_origin(origin):
            return []
        return [("Access-Control-Allow-Origin", origin), ("Access-Control-Allow-Credentials", "true"),
                ("Vary", "Origin")]

    def _send(self, status: int, body: dict[str, Any], extra: list[tuple[str, str]] = ()) -> None:
        """Answer; a page gone before its answer (a tab closed) is not an error: what it asked
        for was already done."""
        data = json.dumps(body).encode() if status != 204 else b""
        try:
            self.send_response(status)
            for name, value in [("Content-Type", "application/json"), ("Cache-Control", "no-store"),
                                ("Content-Length", str(len(data))), *self._cors(), *extra]:
                self.send_header(name, value)
            self.end_headers()
            self.wfile.write(data)
        except (BrokenPipeError, ConnectionResetError):
            self.close_connection = True

    def do_OPTIONS(self) -> None:  # noqa: N802 - the base class's naming
        """A preflight (a client that adds a header): allowed for the app's own pages only."""
        refused = self.server.endpoint.refusal(self.headers, "")  # a preflight carries no cookie: 401 is fine
        if (refused is not None and refused[0] == 403) or not self._cors():
            self._send(403, {"error": "requests from another site may not stop Tangy"})
            return
        extra = [("Access-Control-Allow-Methods", "POST"), ("Access-Control-Allow-Headers", "Content-Type"),
                 ("Access-Control-Max-Age", "600")]
        if self.headers.get("Access-Control-Request-Private-Network"):
            extra.append(("Access-Control-Allow-Private-Network", "true"))
        self._send(204, {}, extra)

    def do_POST(self) -> None:  # noqa: N802
        path, _, query = self.path.partition("?")
        length = self.headers.get("Content-Length") or "0"
        if length.isdigit() and 0 < int(length) <= MAX_BODY:
            self.rfile.read(int(length))
        refused = self.server.endpoint.refusal(self.headers, query)
        if refused is not None:
            self._send(refused[0], {"error": refused[1]})
            return
        answer = self.server.endpoint.act(path)
        self._send(404, {"error": f"no {path} here"}) if answer is None else self._send(200, answer)

    def do_GET(self) -> None:  # noqa: N802
        self._send(405, {"error": "POST /stop stops Tangy, POST /release releases the stop; "
                                  "POST /contact is a page's heartbeat"}, [("Allow", "POST")])
