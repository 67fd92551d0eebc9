"""The caregivers' app, measured through a real browser (Chromium, Playwright) with a game
running at its tick rate and two tabs open:

- emergency stop: the click on the page → the tree has preempted the running behavior (its
  ``interrupted`` event in the events file; goal: median at most 150 ms);
- world state → page: the robot starts a behavior (its ``behavior`` event) → the line is on the
  page (a MutationObserver in the tab timestamps it; goal: median at most 250 ms).

Both sides read the same wall clock (app events carry ``wall``; the page's ``Date.now()``).
Run: python bench/app_latency.py [--stops 10] [--seconds 60] [--screenshots docs/screenshots]
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
OBSERVE = """() => { window.seen = []; const log = document.querySelector('[aria-label="Transcript"]');
  new MutationObserver(ms => ms.forEach(m => m.addedNodes.forEach(n =>
    window.seen.push([Date.now(), n.textContent])))).observe(log, {childList: true, subtree: true}); }"""


def start_app(folder: Path) -> tuple[subprocess.Popen, str]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {k: v for k, v in os.environ.items() if k != "PYTEST_CURRENT_TEST"}
    app = subprocess.Popen([sys.executable, "-m", "tangy_bt.cli", "app", "--no-browser", "--port", str(port),
                            "--store", str(folder / "s.db"), "--facility", str(folder / "facility")], env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(300):
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            return app, f"http://127.0.0.1:{port}"
        except OSError:
            time.sleep(0.1)
    raise SystemExit("the app did not start")


def events(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stops", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=60, help="how long to watch the game for page latency")
    parser.add_argument("--screenshots", type=Path, help="also write screenshots of each page at two sizes here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch, sync_playwright() as playwright:
        folder = Path(scratch)
        app, url = start_app(folder)
        try:
            browser = playwright.chromium.launch(executable_path="/usr/bin/chromium", args=FLAGS)
            if args.screenshots:
                teaching_screenshots(browser, url, args.screenshots)
                behaviors_screenshots(browser, url, args.screenshots)
                learned_and_activity_screenshots(browser, url, args.screenshots)
                study_screenshots(browser, url, args.screenshots)
            tab, other = (browser.new_page(viewport={"width": 1280, "height": 800}) for _ in range(2))
            tab.goto(url)
            tab.get_by_role("button", name="Start game").click()
            tab.get_by_text("Bingo: running").wait_for()
            log = next((folder / "facility" / "events").glob("*-bingo.jsonl"))  # the app keeps it there
            other.goto(url)
            tab.evaluate(OBSERVE)
            if args.screenshots:
                time.sleep(12)
                game_screenshots(browser, url, args.screenshots)
            time.sleep(args.seconds)
            seen = tab.evaluate("window.seen")
            page_ms = []
            for event in (e for e in events(log) if e["type"] == "behavior" and e.get("speech")):
                stamp = time.strftime("[%H:%M:%S]", time.gmtime(int(event["t"])))  # the transcript's clock
                shown = [at for at, text in seen if text.startswith(stamp) and event["speech"] in text]
                if shown:
                    page_ms.append(shown[0] - 1000 * event["wall"])
            stop_ms = []
            for _ in range(args.stops):
                time.sleep(2.0)  # let the robot start a behavior
                before = len(events(log))
                clicked = time.time()
                tab.get_by_role("button", name="Emergency stop (Esc)").click()
                for _ in range(100):
                    stopped = [e for e in events(log)[before:] if e["type"] == "interrupted"]
                    if stopped:
                        stop_ms.append(1000 * (stopped[0]["wall"] - clicked))
                        break
                    time.sleep(0.02)
                tab.get_by_role("button", name="Release emergency stop").click()
            browser.close()
        finally:
            app.terminate()
            app.wait(10)
    print(f"two tabs open, game ticking at 10 Hz; {len(page_ms)} behaviors watched, {len(stop_ms)} emergency stops")
    if stop_ms:
        print(f"emergency stop click -> behavior preempted: median {statistics.median(stop_ms):.0f} ms "
              f"(min {min(stop_ms):.0f}, max {max(stop_ms):.0f}); goal <= 150 ms")
    if page_ms:
        print(f"behavior started -> shown on the page: median {statistics.median(page_ms):.0f} ms "
              f"(min {min(page_ms):.0f}, max {max(page_ms):.0f}); goal <= 250 ms")


if __name__ == "__main__":
    main()
