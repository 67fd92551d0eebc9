"""Another address needs a passphrase: without it the app does not start; with it, a request
without the passphrase gets no page and no websocket."""

from __future__ import annotations

import socket
import subprocess
import sys
import urllib.error
import urllib.request

import pytest


def test_listening_beyond_this_computer_without_a_passphrase_is_refused(tmp_path):
    done = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "app", "--host", "0.0.0.0", "--no-browser",
                           "--store", str(tmp_path / "s.db")], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "--passphrase" in done.stderr and done.stderr.count("\n") == 1


def status(url: str, headers: dict[str, str] | None = None) -> int:
    try:
        with urllib.request.urlopen(urllib.request.Request(url, headers=headers or {}), timeout=10) as response:
            return response.status
    except urllib.error.HTTPError as error:
        return error.code


def websocket_handshake(port: int, cookie: str = "") -> bytes:
    """The first bytes the server answers a websocket upgrade with."""
    request = (f"GET /_nicegui_ws/socket.io/?EIO=4&transport=websocket HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
               "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
               f"Sec-WebSocket-Version: 13\r\n{cookie}\r\n")
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(request.encode())
        return s.recv(200)


@pytest.fixture
def guarded(app_factory):
    return app_factory("--host", "0.0.0.0", "--passphrase", "blue-teapot-42")


def test_with_a_passphrase_nothing_is_served_without_it(guarded):
    assert status(f"{guarded.url}/") == 401
    assert status(f"{guarded.url}/teach") == 401
    assert status(f"{guarded.url}/?key=wrong") == 401
    assert not websocket_handshake(guarded.port).startswith(b"HTTP/1.1 101")
    assert status(f"{guarded.url}/?key=blue-teapot-42") == 200
    assert status(f"{guarded.url}/teach", {"Cookie": "tangy_key=blue-teapot-42"}) == 200
    assert websocket_handshake(guarded.port, "Cookie: tangy_key=blue-teapot-42\r\n").startswith(b"HTTP/1.1 101")


def test_a_port_already_in_use_is_one_line_not_a_server_traceback(app, tmp_path):
    done = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "app", "--no-browser", "--port", str(app.port),
                           "--store", str(tmp_path / "other.db")], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "cannot listen on 127.0.0.1" in done.stderr and done.stderr.count("\n") == 1
