"""What one client can take from the app is bounded: a body too large is refused while it
streams in, and a flood of requests, or too many at once, is turned away. Real servers on
loopback ports, since what a server reads off a socket is what is being checked."""

from __future__ import annotations

import asyncio
import http.client
import select
import socket
import threading
import time
from pathlib import Path

import pytest
import uvicorn
from playwright.sync_api import expect

from tangy_bt.app.limits import BodyLimit, ClientLimits
from tangy_bt.app.state import AppSettings

MiB = 2**20
CHUNK = 64 * 1024
BOUNDARY = "tangy-test-boundary"
WAVE = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap" / "wave_hello.bvh"


class Served:
    """An ASGI app served by uvicorn in a thread, on a loopback port of its own choosing."""

    def __init__(self, app, **options) -> None:
        config = uvicorn.Config(app, host="127.0.0.1", port=0, log_level="warning", lifespan="off", **options)
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self.server.run, daemon=True)
        self.thread.start()
        deadline = time.monotonic() + 20
        while not self.server.started:
            assert time.monotonic() < deadline, "uvicorn did not start"
            time.sleep(0.02)
        self.port = self.server.servers[0].sockets[0].getsockname()[1]

    def close(self) -> None:
        self.server.should_exit = True
        self.thread.join(10)


@pytest.fixture
def serve():
    started: list[Served] = []

    def start(app, **options) -> Served:
        started.append(Served(app, **options))
        return started[-1]

    yield start
    for served in started:
        served.close()


class Reader:
    """Reads the whole body, as NiceGUI's upload route does, and remembers how much it got."""

    def __init__(self) -> None:
        self.read = 0

    async def __call__(self, scope, receive, send) -> None:
        more = True
        while more:
            message = await receive()
            self.read += len(message.get("body", b""))
            more = message.get("more_body", False)
        await send({"type": "http.response.start", "status": 200, "headers": [(b"content-length", b"4")]})
        await send({"type": "http.response.body", "body": b"read"})


def answer_of(sock: socket.socket) -> tuple[int, bytes]:
    """The server's status and body."""
    sock.settimeout(10)
    response = http.client.HTTPResponse(sock)
    response.begin()
    return response.status, response.read()


def chunk(data: bytes) -> bytes:
    return b"%x\r\n" % len(data) + data + b"\r\n"


def stream_post(port: int, path: str, total: int) -> tuple[int, bytes, int]:
    """POST a file of ``total`` bytes made on the fly, as a browser's upload does (multipart, but
    in chunks), stopping as soon as the server answers: its status and body, and the bytes sent."""
    with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
        sock.sendall(f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nTransfer-Encoding: chunked\r\n"
                     f"Content-Type: multipart/form-data; boundary={BOUNDARY}\r\n\r\n".encode())
        sock.sendall(chunk(f"--{BOUNDARY}\r\nContent-Disposition: form-data; name=\"file\"; filename=\"big.bvh\"\r\n"
                           "Content-Type: application/octet-stream\r\n\r\n".encode()))
        block = chunk(b"HIERARCHY".ljust(CHUNK, b" "))
        sent = 0
        while sent < total and not select.select([sock], [], [], 0)[0]:
            try:
                sock.sendall(block)
            except (BrokenPipeError, ConnectionResetError):
                break
            sent += CHUNK
        else:
            if sent >= total:
                sock.sendall(chunk(f"\r\n--{BOUNDARY}--\r\n".encode()) + b"0\r\n\r\n")
        return (*answer_of(sock), sent)


@pytest.mark.parametrize("path, limit", [("/anything", 1 * MiB), ("/_nicegui/client/abc/upload/7", 4 * MiB)])
def test_a_streamed_body_is_refused_as_soon_as_it_passes_its_limit(serve, path, limit):
    reader = Reader()
    served = serve(BodyLimit(reader, max_bytes=1 * MiB, max_upload_bytes=4 * MiB))
    status, body, sent = stream_post(served.port, path, total=200 * MiB)
    assert status == 413 and body == b"Content Too Large"
    assert reader.read <= limit + 128 * 1024  # the app stopped reading at the limit
    assert sent < limit + 16 * MiB  # and so did the server: the client was answered long before 200 MB


def test_a_declared_length_over_the_limit_is_refused_before_a_byte_of_the_body(serve):
    reader = Reader()
    served = serve(BodyLimit(reader, max_bytes=1 * MiB, max_upload_bytes=4 * MiB))
    with socket.create_connection(("127.0.0.1", served.port), timeout=10) as sock:
        sock.sendall(f"POST /_nicegui/client/abc/upload/7 HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: {2**30}\r\n"
                     "Expect: 100-continue\r\n\r\n".encode())
        status, _ = answer_of(sock)
    assert status == 413 and reader.read == 0


def test_a_body_within_the_limit_reaches_the_app_whole(serve):
    reader = Reader()
    served = serve(BodyLimit(reader, max_bytes=1 * MiB, max_upload_bytes=4 * MiB))
    status, _, sent = stream_post(served.port, "/_nicegui/client/abc/upload/7", total=3 * MiB)
    assert status == 200 and sent == 3 * MiB < reader.read < sent + 1024


def rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise AssertionError("no VmRSS")


def test_a_huge_post_to_the_apps_real_upload_address_is_refused_while_it_streams(page, app):
    """The Behaviors page's uploader, found as the browser uses it; then 200 MB made on the fly."""
    page.goto(f"{app.url}/behaviors")
    page.get_by_label("New behavior's name (its button says this)").fill("Sing a song")
    page.get_by_role("button", name="Create behavior").click()
    page.get_by_role("checkbox", name="Gesture (how Tangy moves its arms)").click()
    page.get_by_role("button", name="Next", exact=True).click()
    with page.expect_request(lambda request: request.method == "POST" and "/upload/" in request.url) as posted:
        page.locator("input[type=file]").set_input_files(str(WAVE))
    expect(page.get_by_text("No recording yet")).to_be_hidden()  # the small one was taken
    path = posted.value.url.removeprefix(app.url)
    before = rss_mib(app.process.pid)
    status, body, sent = stream_post(app.port, path, total=200 * MiB)
    grew = rss_mib(app.process.pid) - before
    assert status == 413, body[:200]
    assert sent < 41 * MiB, f"{sent / MiB:.0f} MB sent before the refusal"  # the limit is 25 MB
    assert grew < 40, f"the app grew by {grew:.0f} MB"


def test_a_flood_of_requests_from_one_address_is_turned_away_then_let_in_again(app):
    connection = http.client.HTTPConnection("127.0.0.1", app.port, timeout=10)
    statuses = []
    for _ in range(300):
        connection.request("GET", "/speech/0.wav")
        response = connection.getresponse()
        response.read()
        statuses.append((response.status, response.getheader("retry-after")))
    assert all(status == 404 for status, _ in statuses[:40])  # a page's burst of assets passes
    refused = [retry for status, retry in statuses if status == 429]
    assert refused and all(retry and int(retry) >= 1 for retry in refused)
    time.sleep(2)
    connection.request("GET", "/speech/0.wav")
    assert connection.getresponse().status == 404
    connection.close()


class Blocker:
    """Answers once released: requests that stay in flight."""

    def __init__(self) -> None:
        self.release = threading.Event()

    async def __call__(self, scope, receive, send) -> None:
        while not self.release.is_set():
            await asyncio.sleep(0.01)
        await send({"type": "http.response.start", "status": 200, "headers": [(b"content-length", b"2")]})
        await send({"type": "http.response.body", "body": b"ok"})


def test_too_many_requests_at_once_from_one_address_are_refused_until_some_finish(serve):
    blocker = Blocker()
    served = serve(ClientLimits(blocker, request_rate="1000/second", max_in_flight=3))
    request = f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{served.port}\r\n\r\n".encode()
    socks = [socket.create_connection(("127.0.0.1", served.port), timeout=10) for _ in range(5)]
    try:
        for sock in socks[:3]:
            sock.sendall(request)
        time.sleep(0.3)  # the three are in flight
        for sock in socks[3:]:
            sock.sendall(request)
            assert answer_of(sock)[0] == 503
        blocker.release.set()
        assert [answer_of(sock)[0] for sock in socks[:3]] == [200, 200, 200]
        socks[3].sendall(request)  # and the address may ask again
        assert answer_of(socks[3])[0] == 200
    finally:
        for sock in socks:
            sock.close()


def test_past_the_servers_connections_every_client_waits_for_one_to_close(app):
    """500 open connections (AppSettings.max_connections): the next request is refused."""
    def status() -> int:
        connection = http.client.HTTPConnection("127.0.0.1", app.port, timeout=10)
        connection.request("GET", "/speech/0.wav")
        got = connection.getresponse().status
        connection.close()
        return got

    held = [socket.create_connection(("127.0.0.1", app.port), timeout=10)
            for _ in range(AppSettings.max_connections)]
    try:
        assert status() == 503
        for sock in held[:5]:
            sock.close()
        time.sleep(0.5)
        assert status() == 404
    finally:
        for sock in held:
            sock.close()
