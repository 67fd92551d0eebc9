"""The caregivers' app, measured through a real browser (Chromium, Playwright) with a game
running at its tick rate:

- emergency stop: the click on the page → the stop applied (its ``console`` event) and the tree
  has preempted the running behavior (its ``interrupted`` event in the events file); every stop
  must be applied; goal: median at most 150 ms, worst at most 500 ms, in every case:

  ``idle``      two tabs open, nothing else;
  ``clients``   400 loopback HTTP clients fetching ``/`` for 40 s while a CPU-bound job runs;
  ``tabs``      20 open tabs of the Facilitate page;
  ``learned``   another tab opens the Learned page on a large (legal) policy file before each stop;
  ``gesture``   another tab is learning a gesture from a recording at each stop;
  ``training``  another tab is training a policy at each stop.

- world state → page (``idle`` only): the robot starts a behavior (its ``behavior`` event) → the
  line is on the page (a MutationObserver in the tab timestamps it; goal: median at most 250 ms).

The load generator, the CPU-bound job, the browser and the app all share this machine's cores
(2 here): the figures include that contention, as a caregiver's laptop would. Both sides read
the same wall clock (app events carry ``wall``; the page's ``Date.now()`` stamps the click).
Everything is bounded in count and time, on 127.0.0.1 only.

The caregiver's tab is opened, and its websocket connected, before any load starts, and is never
reloaded (a caregiver's page is already open when the room gets busy). The stop is clicked on it;
between stops the bench releases through the stop's own endpoint (``POST /release``): a release
over the websocket may wait on a loaded event loop. The load clients and the browser all come
from 127.0.0.1, so the app's per-address limits apply to both; the stop's endpoint is a server
of its own, behind none of them.

Measured 2026-12-15 (2 cores shared by the app, the browser, the load and other work: load
average 3-6), 12 stops per case, ms from the click::

    case      applied  preempted median  worst  click->applied median
    idle       12/12        59             75        5
    clients    12/12        71            159       16
    tabs       12/12        61             74        4
    learned    12/12        96            213        7
    gesture    12/12        66            129        7
    training   12/12        43            112        5

The clients case varies most from run to run. Five earlier runs of it (10-12 stops each, load
average 4-8) had worst preempted 946, 253, 135, 310 and 844 ms. The switch is set within tens of
ms every time; the tree's next tick then waits for the interpreter, which the event loop keeps
busy with the load's pages. In the first of those runs one click of ten was followed by no stop
event: the bench released through the endpoint, and the button's websocket message for the
previous stop, queued behind the load, set the switch again just before the click (later runs
showed this as a stop right after a release, which the bench now releases again).

Run: python bench/app_latency.py [--cases idle,tabs] [--stops 10] [--seconds 60] [--screenshots DIR]
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import re
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

from playwright.sync_api import Error as PlaywrightError
from playwright.sync_api import sync_playwright

from tangy_bt.app.frame import STOP_BUTTON

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
OBSERVE = """() => { window.seen = []; const log = document.querySelector('[aria-label="Transcript"]');
  new MutationObserver(ms => ms.forEach(m => m.addedNodes.forEach(n =>
    window.seen.push([Date.now(), n.textContent])))).observe(log, {childList: true, subtree: true}); }"""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_app(folder: Path) -> tuple[subprocess.Popen, str, int]:
    """The app, its URL and its emergency stop's own port."""
    port, stop_port = free_port(), free_port()
    env = {k: v for k, v in os.environ.items() if k != "PYTEST_CURRENT_TEST"}
    app = subprocess.Popen([sys.executable, "-m", "tangy_bt.cli", "app", "--no-browser", "--port", str(port),
                            "--stop-port", str(stop_port), "--store", str(folder / "s.db"),
                            "--facility", str(folder / "facility")], env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(300):
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            return app, f"http://127.0.0.1:{port}", stop_port
        except OSError:
            time.sleep(0.1)
    raise SystemExit("the app did not start")


def endpoint(stop_port: int, path: str) -> dict:
    """POST to the emergency stop's own endpoint (its own thread: no event loop, no client limits)."""
    connection = http.client.HTTPConnection("127.0.0.1", stop_port, timeout=10)
    try:
        connection.request("POST", path)
        return json.loads(connection.getresponse().read())
    finally:
        connection.close()


class EventLog:
    """The game's events, from its session record, read incrementally (the bench polls it every
    10 ms: re-reading the whole file each time would itself load the 2 cores being measured)."""

    def __init__(self, path: Path) -> None:
        self.path, self.offset, self.events = path, 0, []

    def read(self) -> list[dict]:
        with self.path.open("rb") as file:
            file.seek(self.offset)
            data = file.read()
        complete = data.rfind(b"\n") + 1
        self.offset += complete
        lines = (json.loads(line) for line in data[:complete].splitlines() if line.strip())
        self.events += [line for line in lines if "record" not in line]  # the record's other lines are not events
        return self.events


SIZES = (("desktop", (1280, 800)), ("tablet", (768, 1024)))


def teaching_screenshots(browser, url: str, out: Path) -> None:
    """The Teach page in use: a few demonstrations, a resident asking for help."""
    out.mkdir(parents=True, exist_ok=True)
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(url + "/teach")
    page.get_by_label("Your name (saved with every demonstration)").fill("Ann")
    page.get_by_role("checkbox", name="Use the cameras (vision)").click()
    page.get_by_role("button", name="Start teaching").click()
    for label in ("Greet players", "Call out a Bingo number", "Call out a Bingo number"):
        page.get_by_role("button", name=label, exact=True).click()
    page.get_by_role("button", name="Press help").click()
    page.wait_for_timeout(2500)  # the "saved" notes have faded
    for name, (width, height) in SIZES:
        page.set_viewport_size({"width": width, "height": height})
        page.wait_for_timeout(500)
        page.screenshot(path=str(out / f"teach-{name}.png"))
    page.set_viewport_size({"width": 1280, "height": 800})
    page.get_by_role("button", name="Navigate to a player who requires help", exact=True).click()
    page.get_by_role("img", name="Card camera").wait_for()
    page.wait_for_timeout(2500)
    page.get_by_text("What Tangy's cameras see").locator("..").screenshot(path=str(out / "teach-cameras.png"))
    page.get_by_role("button", name="End teaching").click()
    page.close()


def study_screenshots(browser, url: str, out: Path) -> None:
    """The Study page as a participant sees it: one question, large, on a tablet."""
    for name, (width, height) in SIZES:
        page = browser.new_page(viewport={"width": width, "height": height})
        page.goto(url + "/study")
        page.get_by_label("Participant id").fill("C1")
        page.get_by_role("button", name="Begin").click()
        page.get_by_role("radio", name="4: Agree").click()
        page.wait_for_timeout(500)
        page.screenshot(path=str(out / f"study-{name}.png"))
        page.close()


WAVE = Path(__file__).resolve().parents[1] / "tests" / "data" / "mocap" / "wave_hello.bvh"


def both_sizes(page, out: Path, name: str) -> None:
    for size, (width, height) in SIZES:
        page.set_viewport_size({"width": width, "height": height})
        page.evaluate("window.scrollTo(0, 0)")  # the header is fixed: a full-page shot taken scrolled shows it mid-page
        page.wait_for_timeout(700)
        page.screenshot(path=str(out / f"{name}-{size}.png"), full_page=True)
    page.set_viewport_size({"width": 1280, "height": 800})


def behaviors_screenshots(browser, url: str, out: Path) -> None:
    """The Behaviors page creating "Sing a song": the gesture learned from a recording, then the
    preview playing in 3-D."""
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(url + "/behaviors")
    page.get_by_label("New behavior's name (its button says this)").fill("Sing a song")
    page.get_by_role("button", name="Create behavior").click()
    page.get_by_role("checkbox", name="Gesture (how Tangy moves its arms)").click()
    page.get_by_role("button", name="Next", exact=True).click()
    page.locator("input[type=file]").set_input_files(str(WAVE))
    page.get_by_role("button", name="Learn the gesture").click()
    page.get_by_text("s on Tangy for").wait_for()
    page.wait_for_timeout(2500)
    both_sizes(page, out, "behaviors-gesture")
    page.get_by_role("button", name="Next", exact=True).click()
    page.get_by_label("What Tangy says").fill("Here is a song for you,")
    page.get_by_role("button", name="Insert {name}").click()
    page.get_by_role("button", name="Next: preview").click()
    page.get_by_role("button", name="Play preview").click()
    page.wait_for_timeout(4000)  # the arm is on its way up
    page.screenshot(path=str(out / "behaviors-preview-desktop.png"), full_page=True)
    page.get_by_role("button", name="Save behavior").click()
    page.close()


def learned_and_activity_screenshots(browser, url: str, out: Path) -> None:
    """Learned after training on the Teach screenshots' demonstrations; Cards with a photo read;
    Trivia's questions of one category."""
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(url + "/learned")
    page.get_by_role("button", name="Train from the demonstrations").click()
    page.get_by_text("Learned from").wait_for()
    page.get_by_role("img", name="Decision tree 0 of the forest").wait_for()
    both_sizes(page, out, "learned")
    page.goto(url + "/activity/bingo/cards")
    page.get_by_role("button", name="Make cards").click()
    page.get_by_text("Made 6 cards").wait_for()
    page.get_by_label("Numbers called so far (e.g. 5, 12, 33)").fill("5, 12, 33, 48, 61")
    cards = Path(page.get_by_text("6 cards in").inner_text().removeprefix("6 cards in "))
    page.locator("input[type=file]").set_input_files(str(cards / "card-0.png"))
    page.get_by_role("img", name="The photo with what was read drawn over it").first.wait_for()
    page.wait_for_timeout(2500)
    both_sizes(page, out, "cards")
    page.goto(url + "/activity/trivia/questions")
    page.get_by_label("Show a category's questions").click()
    page.get_by_role("option", name="Films").click()
    page.wait_for_timeout(1000)
    both_sizes(page, out, "questions")
    page.close()


def game_screenshots(browser, url: str, out: Path) -> None:
    for name, (width, height) in SIZES:
        page = browser.new_page(viewport={"width": width, "height": height})
        page.goto(url)
        page.wait_for_timeout(1500)
        page.screenshot(path=str(out / f"facilitate-{name}.png"))
        page.close()


def history_screenshots(browser, url: str, out: Path, facility: Path) -> None:
    """History with a simulated game kept (Bingo seed 3: Harold asks for help at 4:38), and its
    replay at the robot driving to him, the tree open; the Tree panel of a running game."""
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "run", "bingo", "--seed", "3", "--quiet", "--facility",
                    str(facility)], check=True)
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(url + "/history")
    page.get_by_role("button", name="Replay").first.wait_for()
    page.wait_for_timeout(500)
    page.screenshot(path=str(out / "history-desktop.png"))
    page.get_by_role("button", name=re.compile("-bingo-")).last.click()  # the oldest: the simulated game
    page.get_by_role("button", name="Harold asks for help (4:38)").click()
    page.get_by_role("button", name="Next decision").click()
    page.get_by_text("Tree: what Tangy's behavior tree was doing").click()
    page.evaluate("window.scrollTo(0, 0)")  # the header is fixed: a full-page shot taken scrolled shows it mid-page
    page.wait_for_timeout(1000)
    page.screenshot(path=str(out / "replay-desktop.png"), full_page=True)
    page.close()


def tree_panel_screenshot(browser, url: str, out: Path) -> None:
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(url)
    page.get_by_text("Tree: what Tangy's behavior tree is doing").click()
    page.get_by_role("treeitem").first.wait_for()
    page.wait_for_timeout(500)
    page.get_by_text("Tree: what Tangy's behavior tree is doing").locator("../../..").screenshot(
        path=str(out / "tree-panel.png"))
    page.close()


CASES = ("idle", "clients", "tabs", "learned", "gesture", "training")
CLIENTS = 400
TABS = 20
CPU_JOB = "import time\nend = time.time() + {seconds}\nwhile time.time() < end:\n    sum(i * i for i in range(1000))"


def prepare_facility(folder: Path, policy_trees: int) -> None:
    """What the loaded cases need before the app starts: demonstrations in the store to train on,
    and a large, legal policy file where the Learned page looks for it."""
    from tangy_bt.learning import policy_file
    from tangy_bt.learning.policy import train
    from tangy_bt.learning.store import DemonstrationStore
    from tangy_bt.registry import load_plugins

    bingo = load_plugins().activity("bingo")
    demos = bingo.default_demonstrations()
    store = DemonstrationStore(folder / "s.db")
    for state, behavior, count in demos.canonical():
        for _ in range(count):
            store.record(bingo.schema, dict(state), behavior, teacher="Bench", session="bench", t=0.0)
    store.close()
    (folder / "facility" / "policies").mkdir(parents=True, exist_ok=True)
    policy_file.save(train(demos, seed=0, n_estimators=policy_trees), folder / "facility" / "policies" / "bingo.json")


class Clients:
    """``count`` loopback HTTP clients fetching ``/`` over and over, until ``stop()`` or ``seconds``."""

    def __init__(self, url: str, count: int, seconds: float) -> None:
        self.host, self.port = url.removeprefix("http://").split(":")
        self.deadline = time.monotonic() + seconds
        self.done = threading.Event()
        self.requests = self.failures = 0
        self.statuses: Counter[int] = Counter()
        self.threads = [threading.Thread(target=self._client, daemon=True) for _ in range(count)]
        for thread in self.threads:
            thread.start()

    def _client(self) -> None:
        while not self.done.is_set() and time.monotonic() < self.deadline:
            try:
                connection = http.client.HTTPConnection(self.host, int(self.port), timeout=10)
                connection.request("GET", "/")
                answer = connection.getresponse()
                answer.read()
                connection.close()
                self.requests += 1
                self.statuses[answer.status] += 1
            except OSError:
                self.failures += 1
                time.sleep(0.05)

    def stop(self) -> None:
        self.done.set()
        for thread in self.threads:
            thread.join(12)


def settle(url: str, seconds: float = 180.0) -> None:
    """Wait until the app serves a page again within a second: after the clients case its loop is
    still working through the connections the load left queued."""
    host, port = url.removeprefix("http://").split(":")
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        started = time.monotonic()
        try:
            connection = http.client.HTTPConnection(host, int(port), timeout=30)
            connection.request("GET", "/")
            connection.getresponse().read()
            connection.close()
            if time.monotonic() - started < 1.0:
                return
        except OSError:
            pass
        time.sleep(1)
    raise SystemExit(f"the app did not serve a page within a second again in {seconds:.0f} s")


def wait_for_event(log: EventLog, since: int, kind: str, action: str | None = None,
                   seconds: float = 30.0) -> dict | None:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        for event in log.read()[since:]:
            if event["type"] == kind and (action is None or event.get("action") == action):
                return event
        time.sleep(0.01)
    return None


class Load:
    """One case's load: set up once, ``before_stop()`` just before each stop, ``close()`` at the end."""

    def __init__(self, case: str, browser, url: str, seconds: float) -> None:
        self.case, self.browser, self.url = case, browser, url
        self.pages: list = []
        self.clients: Clients | None = None
        self.cpu: subprocess.Popen | None = None
        if case == "clients":
            self.cpu = subprocess.Popen([sys.executable, "-c", CPU_JOB.format(seconds=seconds)])
            self.clients = Clients(url, CLIENTS, seconds)
        elif case == "tabs":
            for _ in range(TABS):
                page = browser.new_page(viewport={"width": 1280, "height": 800})
                page.goto(url, timeout=120_000)
                self.pages.append(page)
        elif case in ("learned", "gesture", "training"):
            self.pages.append(browser.new_page(viewport={"width": 1280, "height": 800}))
            if case == "gesture":
                self._open_gesture_step()
            elif case == "training":
                self.pages[0].goto(url + "/learned", timeout=120_000)

    def _open_gesture_step(self) -> None:
        page = self.pages[0]
        page.goto(self.url + "/behaviors")
        page.get_by_label("New behavior's name (its button says this)").fill("Sing a song")
        page.get_by_role("button", name="Create behavior").click()
        page.get_by_role("checkbox", name="Gesture (how Tangy moves its arms)").click()
        page.get_by_role("button", name="Next", exact=True).click()
        page.locator("input[type=file]").set_input_files(str(WAVE))
        page.get_by_role("button", name="Learn the gesture").wait_for()

    def before_stop(self) -> None:
        """Start the heavy thing in the other tab, without waiting for it."""
        if not self.pages or self.case == "tabs":
            return
        page = self.pages[0]
        if self.case == "learned":
            page.goto(self.url + "/learned", wait_until="commit", timeout=120_000)
        elif self.case == "gesture":
            page.get_by_role("button", name="Learn the gesture").click(no_wait_after=True)
        else:
            page.get_by_role("button", name="Train from the demonstrations").click(no_wait_after=True)
        page.wait_for_timeout(300)  # it is under way when the stop comes

    def close(self) -> str:
        note = ""
        if self.clients is not None:
            self.clients.stop()
            answers = ", ".join(f"{n} x {status}" for status, n in sorted(self.clients.statuses.items()))
            note = f"; {self.clients.requests} requests to / ({answers}; {self.clients.failures} failed to connect)"
        if self.cpu is not None:
            self.cpu.kill()
            self.cpu.wait()
        for page in self.pages:
            page.close()
        return note


def measure_stops(tab, log: EventLog, load: Load, stops: int, stop_port: int
                  ) -> tuple[list[float], list[float], int, int, list[str]]:
    """Click the Emergency stop ``stops`` times on the tab opened before the load began (never
    reloaded: a caregiver's page is already open when the room gets busy); returns (ms to applied,
    ms to preempted, applied, attempted, what went wrong). A click the page could not take is a
    stop attempted and not applied."""
    applied_ms, preempted_ms, applied, problems = [], [], 0, []
    attempted = 0
    for _ in range(stops):
        try:
            running_again(tab, log, stop_port)
        except (PlaywrightError, OSError, RuntimeError) as exc:
            problems.append(f"no stop tried: the game did not go on ({str(exc).splitlines()[0]})")
            continue
        attempted += 1
        try:
            load.before_stop()
            before = len(log.read())
            clicked = time.time()
            tab.get_by_role("button", name=STOP_BUTTON).click(no_wait_after=True, timeout=30_000)
            clicked = tab.evaluate("window.tangyStoppedAt || 0") / 1000 or clicked
        except PlaywrightError as exc:
            problems.append(f"the stop could not be clicked ({str(exc).splitlines()[0]})")
            continue
        stop = wait_for_event(log, before, "console", "emergency_stop")
        if stop is None:
            late = [e for e in log.read()[before - 20:] if e["type"] == "console"]
            problems.append(f"clicked, never applied (page's stop sent at {tab.evaluate('window.tangyStoppedAt')}, "
                            f"clicked {clicked:.3f}; stopped now: {stopped(stop_port)}; console events: {late})")
            continue
        applied += 1
        applied_ms.append(1000 * (stop["wall"] - clicked))
        preempted = wait_for_event(log, before, "interrupted", seconds=2.0)
        if preempted is not None:
            preempted_ms.append(1000 * (preempted["wall"] - clicked))
    return applied_ms, preempted_ms, applied, attempted, problems


def figures(name: str, values: list[float]) -> str:
    if not values:
        return f"{name}: none"
    return f"{name}: median {statistics.median(values):.0f} ms, worst {max(values):.0f} ms"


def case_line(case: str, applied: int, attempted: int, applied_ms: list[float], preempted_ms: list[float],
              note: str) -> str:
    return (f"{case:9} stops applied {applied}/{attempted} attempted; click -> {figures('applied', applied_ms)}; "
            f"{figures('behavior preempted', preempted_ms)} ({len(preempted_ms)} preempted; {note})")


def stopped(stop_port: int) -> bool:
    return endpoint(stop_port, "/contact")["stop"] is not None


def running_again(tab, log: EventLog, stop_port: int, tries: int = 3) -> None:
    """Each stop starts from a behavior under way. A stop left from before is released through the
    stop's own endpoint (over the websocket, a release may wait on a loaded event loop for
    minutes); a pause left by the dead man's switch is resumed on the page. The button's own
    websocket message for the last stop may arrive after that release (queued behind the load)
    and stop the game again: it is released again."""
    for _ in range(tries):
        since = len(log.read())
        if stopped(stop_port):
            endpoint(stop_port, "/release")
        resume = tab.get_by_role("button", name="Resume", exact=True)
        if resume.is_visible():
            resume.click(timeout=60_000)
        started = wait_for_event(log, since, "behavior", seconds=20)
        if started is None and not stopped(stop_port):
            started = wait_for_event(log, since, "behavior", seconds=40)
        if started is not None:
            time.sleep(0.5)  # the behavior is under way when the stop comes
            if not stopped(stop_port):
                return
        if started is None and not stopped(stop_port):
            recent = [(e["type"], e.get("action") or e.get("name")) for e in log.read()[since:]]
            raise RuntimeError(f"no behavior started within 60 s of a release (since: {recent[-12:]})")
    raise RuntimeError(f"stopped again {tries} times right after a release")


def page_latency(tab, log: EventLog, seconds: float) -> list[float]:
    tab.evaluate(OBSERVE)
    time.sleep(seconds)
    seen = tab.evaluate("window.seen")
    page_ms = []
    for event in (e for e in log.read() if e["type"] == "behavior" and e.get("speech")):
        stamp = time.strftime("[%H:%M:%S]", time.gmtime(int(event["t"])))  # the transcript's clock
        shown = [at for at, text in seen if text.startswith(stamp) and event["speech"] in text]
        if shown:
            page_ms.append(shown[0] - 1000 * event["wall"])
    return page_ms


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", default=",".join(CASES), help=f"which cases, comma-separated: {', '.join(CASES)}")
    parser.add_argument("--stops", type=int, default=10, help="emergency stops per case")
    parser.add_argument("--seconds", type=float, default=60, help="how long to watch the game for page latency")
    parser.add_argument("--load-seconds", type=float, default=40, help="how long the clients case's load lasts")
    parser.add_argument("--policy-trees", type=int, default=1000, help="trees of the large policy (learned case)")
    parser.add_argument("--screenshots", type=Path, help="also write screenshots of each page at two sizes here")
    args = parser.parse_args()
    cases = [c.strip() for c in args.cases.split(",") if c.strip()]
    unknown = set(cases) - set(CASES)
    if unknown or not 1 <= args.stops <= 100 or not 0 < args.load_seconds <= 120:
        raise SystemExit(f"--cases from {', '.join(CASES)}; --stops 1 to 100; --load-seconds up to 120")
    print(f"game ticking at 10 Hz, {os.cpu_count()} cores shared by the app, the browser and the load; "
          f"goal per case: every stop applied, median <= 150 ms, worst <= 500 ms", flush=True)
    with tempfile.TemporaryDirectory() as scratch, sync_playwright() as playwright:
        folder = Path(scratch)
        if {"learned", "training"} & set(cases):
            prepare_facility(folder, args.policy_trees)
        app, url, stop_port = start_app(folder)
        try:
            browser = playwright.chromium.launch(executable_path="/usr/bin/chromium", args=FLAGS)
            if args.screenshots:
                teaching_screenshots(browser, url, args.screenshots)
                behaviors_screenshots(browser, url, args.screenshots)
                learned_and_activity_screenshots(browser, url, args.screenshots)
                study_screenshots(browser, url, args.screenshots)
                history_screenshots(browser, url, args.screenshots, folder / "facility")
            tab, other = (browser.new_page(viewport={"width": 1280, "height": 800}) for _ in range(2))
            tab.goto(url)
            tab.get_by_role("button", name="Start game").click()
            tab.get_by_text("Bingo: running").wait_for()
            kept = sorted((folder / "facility" / "sessions").glob("*-bingo-*.jsonl"))
            log = EventLog(kept[-1])  # this game's record: the newest
            other.goto(url)
            if args.screenshots:
                time.sleep(12)
                game_screenshots(browser, url, args.screenshots)
                tree_panel_screenshot(browser, url, args.screenshots)
            page_ms = page_latency(tab, log, args.seconds) if "idle" in cases else []
            for case in cases:
                started = time.monotonic()
                load = Load(case, browser, url, args.load_seconds)
                try:
                    applied_ms, preempted_ms, applied, attempted, problems = measure_stops(
                        tab, log, load, args.stops, stop_port)
                finally:
                    note = load.close()
                problems = f"; {len(problems)} problems: {sorted(set(problems))}" if problems else ""
                print(case_line(case, applied, attempted, applied_ms, preempted_ms,
                                f"{time.monotonic() - started:.0f} s{note}{problems}"), flush=True)
                settle(url)  # the next case starts on an app that has caught up
            paused = [e for e in log.read() if e["type"] == "console" and e.get("by") == "The app"]
            browser.close()
        finally:
            app.terminate()
            app.wait(10)
    print(f"dead man's switch pauses (no page in contact): {len(paused)}")
    if page_ms:
        print(f"behavior started -> shown on the page: median {statistics.median(page_ms):.0f} ms "
              f"(min {min(page_ms):.0f}, max {max(page_ms):.0f}); goal <= 250 ms")


if __name__ == "__main__":
    main()
