"""Another address needs a passphrase: without it the app does not start; with it, a request
without the passphrase gets no page and no websocket, the cookie holds a token derived from it,
and guesses are limited and logged. The app answers only to its own names (DNS rebinding), and
takes websockets and changes only from its own pages."""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import unicodedata
import urllib.error
import urllib.request
from urllib.parse import quote

import pytest

from tangy_bt.app.hosts import HostGuard
from tangy_bt.app.security import check_key, session_token

PASSPHRASE = "blue-teapot-42"


def tangy_app(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", "app", "--no-browser", *args], capture_output=True,
                          text=True, timeout=60)


def test_listening_beyond_this_computer_without_a_passphrase_is_refused(tmp_path):
    done = tangy_app("--host", "0.0.0.0", "--store", str(tmp_path / "s.db"))
    assert done.returncode == 2 and "--passphrase" in done.stderr and done.stderr.count("\n") == 1


@pytest.mark.parametrize("passphrase, letters", [("teapot-42", 9), (" " * 11 + "x", 1)])
def test_a_passphrase_short_enough_to_guess_is_refused_in_one_line(tmp_path, passphrase, letters):
    done = tangy_app("--host", "0.0.0.0", "--passphrase", passphrase, "--store", str(tmp_path / "s.db"))
    assert done.returncode == 2 and done.stderr.count("\n") == 1
    assert (f"the passphrase has {letters} characters besides spaces; give at least 12, or --passphrase generate"
            in done.stderr)


def answer(url: str, headers: dict[str, str] | None = None, data: bytes | None = None):
    """(status, headers) of a request; errors are answers too."""
    try:
        with urllib.request.urlopen(urllib.request.Request(url, headers=headers or {}, data=data), timeout=10) as got:
            return got.status, got.headers
    except urllib.error.HTTPError as error:
        return error.code, error.headers


def status(url: str, headers: dict[str, str] | None = None, data: bytes | None = None) -> int:
    return answer(url, headers, data)[0]


def websocket_handshake(port: int, cookie: str = "", host: str = "", origin: str = "") -> bytes:
    """The first bytes the server answers a websocket upgrade with."""
    host = host or f"127.0.0.1:{port}"
    origin = f"Origin: {origin}\r\n" if origin else ""
    request = (f"GET /_nicegui_ws/socket.io/?EIO=4&transport=websocket HTTP/1.1\r\nHost: {host}\r\n"
               "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
               f"Sec-WebSocket-Version: 13\r\n{origin}{cookie}\r\n")
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(request.encode())
        return s.recv(200)


def cookie_given(url: str) -> str:
    """The ``Cookie:`` value the app's Set-Cookie asks the browser to send back."""
    got, headers = answer(url)
    assert got == 200
    return headers["set-cookie"].split(";")[0]


@pytest.fixture
def guarded(app_factory):
    return app_factory("--host", "0.0.0.0", "--passphrase", PASSPHRASE)


def test_with_a_passphrase_nothing_is_served_without_it(guarded):
    assert status(f"{guarded.url}/") == 401
    assert status(f"{guarded.url}/teach") == 401
    assert status(f"{guarded.url}/?key=wrong") == 401
    assert not websocket_handshake(guarded.port).startswith(b"HTTP/1.1 101")
    cookie = cookie_given(f"{guarded.url}/?key={PASSPHRASE}")
    assert status(f"{guarded.url}/teach", {"Cookie": cookie}) == 200
    assert websocket_handshake(guarded.port, f"Cookie: {cookie}\r\n").startswith(b"HTTP/1.1 101")


def test_the_cookie_carries_a_session_token_never_the_passphrase(guarded):
    cookie = cookie_given(f"{guarded.url}/?key={PASSPHRASE}")
    assert cookie.startswith("tangy_key=") and PASSPHRASE not in cookie
    assert status(f"{guarded.url}/teach", {"Cookie": f"tangy_key={PASSPHRASE}"}) == 401
    assert not websocket_handshake(guarded.port, f"Cookie: tangy_key={PASSPHRASE}\r\n").startswith(b"HTTP/1.1 101")


def test_a_non_ascii_passphrase_works_and_a_non_ascii_guess_is_refused_not_an_error(app_factory):
    passphrase = "café-au-lait-42"
    guarded = app_factory("--host", "0.0.0.0", "--passphrase", passphrase)
    cookie = cookie_given(f"{guarded.url}/?key={quote(passphrase)}")
    assert status(f"{guarded.url}/teach", {"Cookie": cookie}) == 200
    assert websocket_handshake(guarded.port, f"Cookie: {cookie}\r\n").startswith(b"HTTP/1.1 101")
    decomposed = quote(unicodedata.normalize("NFD", passphrase))  # as a Mac keyboard may send it
    assert status(f"{guarded.url}/?key={decomposed}") == 200
    for guess in ("%C3%A9", "%E9%FF", quote(passphrase.upper())):
        assert status(f"{guarded.url}/?key={guess}") == 401, guess


def test_check_key_takes_the_key_or_the_session_token_and_nothing_else():
    assert check_key(b"key=caf%C3%A9-au-lait-42", b"", "café-au-lait-42")
    assert check_key(b"", f"other=1; tangy_key={session_token(PASSPHRASE)}".encode(), PASSPHRASE)
    assert not check_key(b"", f"tangy_key={PASSPHRASE}".encode(), PASSPHRASE)
    assert not check_key(b"key=%E9&key=blue", b"tangy_key=\xff", PASSPHRASE)


def test_wrong_passphrases_are_limited_per_address_and_logged_without_the_guess(guarded):
    for attempt in range(5):
        assert status(f"{guarded.url}/teach?key=guess-number-{attempt}") == 401
    refused, headers = answer(f"{guarded.url}/?key={PASSPHRASE}")  # even the right one, for a while
    assert refused == 429 and int(headers["retry-after"]) > 0
    log = guarded.log.read_text()
    assert len(re.findall(r"a wrong passphrase from 127\.0\.0\.1 for /teach\n", log)) == 5
    assert "guess-number" not in log


def test_a_port_already_in_use_is_one_line_not_a_server_traceback(app, tmp_path):
    done = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "app", "--no-browser", "--port", str(app.port),
                           "--store", str(tmp_path / "other.db")], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "cannot listen on 127.0.0.1" in done.stderr and done.stderr.count("\n") == 1


@pytest.mark.parametrize("name", ["evil.example", "127.0.0.1.evil.example", "localhost.evil.example"])
def test_the_app_answers_only_to_its_own_names(app, name):
    assert status(f"{app.url}/", {"Host": f"{name}:{app.port}"}) == 421
    assert not websocket_handshake(app.port, host=f"{name}:{app.port}").startswith(b"HTTP/1.1 101")
    assert status(f"{app.url}/", {"Host": f"localhost:{app.port}"}) == 200


def test_a_websocket_or_a_change_from_another_site_is_refused(app):
    own = f"http://127.0.0.1:{app.port}"
    assert websocket_handshake(app.port, origin=own).startswith(b"HTTP/1.1 101")
    assert not websocket_handshake(app.port, origin="http://evil.example").startswith(b"HTTP/1.1 101")
    assert not websocket_handshake(app.port, origin="null").startswith(b"HTTP/1.1 101")
    assert status(f"{app.url}/_nicegui/client/x/upload/1", {"Origin": "http://evil.example"}, data=b"x") == 403


def test_on_every_address_the_app_answers_to_ip_addresses_and_this_machines_names(guarded):
    key = f"/?key={PASSPHRASE}"
    for name in ("10.1.2.3", "[fe80::1]", socket.gethostname()):
        assert status(f"{guarded.url}{key}", {"Host": f"{name}:{guarded.port}"}) == 200, name
    assert status(f"{guarded.url}{key}", {"Host": f"evil.example:{guarded.port}"}) == 421


@pytest.mark.parametrize("listen, host, allowed", [
    ("127.0.0.1", "127.0.0.1:8080", True), ("127.0.0.1", "LOCALHOST:8080", True), ("127.0.0.1", "[::1]:8080", True),
    ("127.0.0.1", "10.1.2.3:8080", False),  # an IP address, but not one this app listens on
    ("127.0.0.1", "evil.example@127.0.0.1", False), ("127.0.0.1", "[::1", False), ("127.0.0.1", "", False),
    ("192.168.1.5", "192.168.1.5:8080", True), ("192.168.1.5", "tangy.evil.example", False),
    ("0.0.0.0", "[fe80::1%eth0]:8080", True), ("0.0.0.0", f"{socket.gethostname()}.local", True),
])
def test_the_names_an_app_answers_to_follow_its_listening_address(listen, host, allowed):
    assert HostGuard(lambda *_: None, listen_host=listen).host_allowed(host) is allowed
