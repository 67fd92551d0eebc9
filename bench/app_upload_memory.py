"""The app's memory while a client posts a gigabyte to an upload address.

Starts ``tangy app`` on a free loopback port, opens the Behaviors page in Chromium (Playwright)
to find its uploader's address as the browser uses it, then POSTs a multipart body of
``--megabytes`` zeros made on the fly (nothing is held in the client either), in 1 MiB chunks,
until the app answers or the body is sent. Prints the app's resident set size (and its peak) before and after,
how much was sent before the answer, the answer, and how long it took.

Run: python bench/app_upload_memory.py [--megabytes 1024]
"""

from __future__ import annotations

import argparse
import select
import socket
import tempfile
import time
from pathlib import Path

from app_latency import FLAGS, start_app
from playwright.sync_api import sync_playwright

MiB = 2**20
WAVE = Path(__file__).resolve().parents[1] / "tests" / "data" / "mocap" / "wave_hello.bvh"


def memory_mib(pid: int, field: str = "VmRSS") -> float:
    """The process's resident set size now (VmRSS) or at its peak so far (VmHWM)."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(f"{field}:"):
            return int(line.split()[1]) / 1024
    raise SystemExit(f"no {field} in /proc")


def upload_path(page, url: str) -> str:
    page.goto(f"{url}/behaviors")
    page.get_by_label("New behavior's name (its button says this)").fill("Sing a song")
    page.get_by_role("button", name="Create behavior").click()
    page.get_by_role("checkbox", name="Gesture (how Tangy moves its arms)").click()
    page.get_by_role("button", name="Next", exact=True).click()
    with page.expect_request(lambda request: request.method == "POST" and "/upload/" in request.url) as posted:
        page.locator("input[type=file]").set_input_files(str(WAVE))
    return posted.value.url.removeprefix(url)


def post_until_answered(port: int, path: str, megabytes: int) -> tuple[int, bytes]:
    """(MiB sent before the app answered, the answer's first line)."""
    boundary = "bench-boundary"
    head = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"file\"; filename=\"big.bvh\"\r\n"
            "Content-Type: application/octet-stream\r\n\r\nHIERARCHY\n").encode()
    piece = b"%x\r\n" % MiB + bytes(MiB) + b"\r\n"
    with socket.create_connection(("127.0.0.1", port), timeout=60) as sock:
        sock.sendall(f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nTransfer-Encoding: chunked\r\n"
                     f"Content-Type: multipart/form-data; boundary={boundary}\r\n\r\n".encode()
                     + b"%x\r\n" % len(head) + head + b"\r\n")
        sent = 0
        try:
            while sent < megabytes and not select.select([sock], [], [], 0)[0]:
                sock.sendall(piece)
                sent += 1
            if sent == megabytes:
                tail = f"\r\n--{boundary}--\r\n".encode()
                sock.sendall(b"%x\r\n" % len(tail) + tail + b"\r\n0\r\n\r\n")
        except (BrokenPipeError, ConnectionResetError):
            pass
        return sent, sock.recv(4096).split(b"\r\n", 1)[0]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--megabytes", type=int, default=1024, help="the body's size (default 1024: a gigabyte)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder, sync_playwright() as playwright:
        app, url = start_app(Path(folder))
        browser = playwright.chromium.launch(executable_path="/usr/bin/chromium", args=FLAGS)
        try:
            page = browser.new_page()
            path = upload_path(page, url)
            time.sleep(1)
            before, peak_before = memory_mib(app.pid), memory_mib(app.pid, "VmHWM")
            start = time.perf_counter()
            sent, answer = post_until_answered(int(url.rsplit(":", 1)[1]), path, args.megabytes)
            took = time.perf_counter() - start
            time.sleep(1)  # let the app finish what the upload set off
            after, peak = memory_mib(app.pid), memory_mib(app.pid, "VmHWM")
        finally:
            browser.close()
            app.terminate()
            app.wait(10)
    print(f"began posting {args.megabytes} MiB to {path.split('/upload/')[0]}/upload/...: the app answered "
          f"{answer.decode(errors='replace')!r} after {sent} MiB, in {took:.1f} s")
    print(f"app RSS: {before:.0f} MiB before, {after:.0f} MiB after ({after - before:+.0f} MiB); "
          f"peak {peak_before:.0f} MiB before, {peak:.0f} MiB after")


if __name__ == "__main__":
    main()
