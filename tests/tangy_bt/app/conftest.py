"""A real app process and a real browser (Debian's Chromium driven by Playwright)."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from tangy_bt.app.frame import STOP_BUTTON

CHROMIUM = Path("/usr/bin/chromium")
#: The flags that work on this kind of machine (../shared/FACTS.md): no sandbox, no GPU, and no
#: background networking, which otherwise keeps trying to reach hosts it cannot.
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync"]


class App:
    def __init__(self, tmp: Path, port: int, *extra: str) -> None:
        self.port = port
        self.store = tmp / "facility.db"
        self.facility = tmp / "facility"
        #: What the app printed: a file, not a pipe, which would block the app once full.
        self.log = tmp / f"app-{self.port}.log"
        self._log = open(self.log, "w")  # noqa: SIM115 - closed in close()
        self.process = subprocess.Popen(
            [sys.executable, "-m", "tangy_bt.cli", "app", "--no-browser", "--port", str(self.port),
             "--store", str(self.store), "--facility", str(self.facility), *extra],
            stdout=self._log, stderr=subprocess.STDOUT, text=True,
            # NiceGUI takes a process with PYTEST_CURRENT_TEST for its own test harness
            env={k: v for k, v in os.environ.items() if k != "PYTEST_CURRENT_TEST"})
        self.url = f"http://127.0.0.1:{self.port}"
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"the app exited: {self.log.read_text()}")
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=0.5):
                    return
            except OSError:
                time.sleep(0.2)
        raise RuntimeError("the app did not start listening")

    def assert_printed_no_stack(self) -> None:
        """Nothing the app printed so far is a traceback, or the stack NiceGUI prints when a page
        that is gone is still written to."""
        printed = self.log.read_text()
        assert "Traceback" not in printed and "Stack (most recent call last)" not in printed, printed

    def close(self) -> None:
        self.process.terminate()
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        self._log.close()


@pytest.fixture
def app_factory(tmp_path, free_port: Callable[[], int]):
    """Start apps with extra arguments; each is stopped after the test."""
    started: list[App] = []

    def start(*extra: str) -> App:
        started.append(App(tmp_path, free_port(), *extra))
        return started[-1]

    yield start
    for running in started:
        running.close()


@pytest.fixture
def app(app_factory) -> App:
    return app_factory()


@pytest.fixture(scope="session")
def browser():
    if not CHROMIUM.exists():
        pytest.fail("the browser tests need Debian's Chromium: apt-get install -y chromium (.ci/run does)")
    from playwright.sync_api import expect, sync_playwright

    expect.set_options(timeout=20_000)  # a busy CI machine: the default 5 s is a race, not a check
    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_FLAGS)
        yield launched
        launched.close()


@pytest.fixture
def page(browser):
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    opened = context.new_page()
    opened.set_default_timeout(20_000)
    yield opened
    context.close()


def wait_for_the_link(page) -> None:
    """Waits for the page's link to the app (NiceGUI's handshake). Until then each event waits on
    its own 10 ms timer, so a field's new value can reach the app after a later click: on a loaded
    machine a seat typed just after the page opened was saved as the old one."""
    page.wait_for_function("() => window.did_handshake === true")


@pytest.fixture
def connected():
    return wait_for_the_link


@pytest.fixture
def stop_in_another_tab(browser, app):
    """Press the emergency stop in a second tab (on the Facilitate page, opened first); returns
    once its answer is on that page (no game runs: "Nothing is moving")."""
    from playwright.sync_api import expect

    context = browser.new_context()
    tab = context.new_page()
    tab.goto(app.url)
    stop = tab.get_by_role("button", name=STOP_BUTTON)
    expect(stop).to_be_visible()

    def press() -> None:
        stop.click()
        expect(tab.get_by_text("Nothing is moving: no game is running").last).to_be_visible()

    yield press
    context.close()


@pytest.fixture
def start_teaching():
    """Open the Teach page and start a session as ``teacher``."""
    from playwright.sync_api import expect

    def start(page, app, teacher: str = "Ann", activity: str = "Bingo") -> None:
        page.goto(f"{app.url}/teach")
        wait_for_the_link(page)
        page.get_by_label("Your name (saved with every demonstration)").fill(teacher)
        if activity != "Bingo":
            page.get_by_label("Activity", exact=True).click()
            page.get_by_role("option", name=activity, exact=True).click()
        page.get_by_role("button", name="Start teaching").click()
        expect(page.get_by_text(f"Teaching {activity} as {teacher}")).to_be_visible()

    return start
