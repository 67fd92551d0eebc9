"""The Behaviors and Learned pages in a real browser: a caregiver creates "sing a song" with a
gesture learned from a recording, previews and saves it, teaches it, trains, sees it learned,
and a game plays it; bad uploads change nothing."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

from playwright.sync_api import expect

from tangy_bt.facility import Facility

DATA = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data"
WAVE = DATA / "mocap" / "wave_hello.bvh"


def upload(page, path: Path) -> None:
    page.locator("input[type=file]").set_input_files(str(path))


def behavior_file(app, name: str) -> Path:
    return app.facility / "behaviors" / "bingo" / f"{name}.json"


def create_sing_a_song(page, app) -> None:
    page.goto(f"{app.url}/behaviors")
    page.get_by_label("New behavior's name (its button says this)").fill("Sing a song")
    page.get_by_role("button", name="Create behavior").click()
    expect(page.get_by_text("Changing: Sing a song")).to_be_visible()


def test_a_caregiver_creates_teaches_and_plays_sing_a_song(page, app, start_teaching):
    create_sing_a_song(page, app)
    page.get_by_role("checkbox", name="Gesture (how Tangy moves its arms)").click()
    page.get_by_role("button", name="Next", exact=True).click()
    upload(page, WAVE)
    expect(page.get_by_text(re.compile(r"wave_hello\.bvh: 7\.\d s, \d+ frames"))).to_be_visible()
    page.get_by_role("button", name="Learn the gesture").click()
    learned = page.get_by_text(re.compile(r"s on Tangy for 7\.\d s shown \(at most 14 s\)"))
    expect(learned).to_be_visible()
    seconds = float(re.match(r"([\d.]+) s on Tangy", learned.inner_text()).group(1))
    assert 3.0 < seconds <= 14.0
    assert re.search(r"within \d+° of the demonstration on average, \d+° at worst", learned.inner_text())
    page.get_by_role("button", name="Show the demonstration on Tangy").click()
    expect(page.get_by_text("The demonstration, retargeted to Tangy's arms, at the person's speed")).to_be_visible()
    page.get_by_role("button", name="Next", exact=True).click()

    speech = page.get_by_label("What Tangy says")
    speech.fill("Here is a song for you {nmae}")
    expect(page.get_by_text(re.compile(r"\{nmae\} is not something sing_a_song can fill in"))).to_be_visible()
    speech.fill("Here is a song for you")
    expect(page.get_by_text("Ready.")).to_be_visible()
    page.get_by_role("button", name="Next: preview").click()
    page.get_by_role("button", name="Play preview").click()
    expect(page.get_by_text(re.compile(r"Tangy says: Here is a song for you \([\d.]+ s of gesture\)"))) \
        .to_be_visible()
    expect(page.get_by_text("The preview, at Tangy's real speed")).to_be_visible()
    expect(page.get_by_label("Tangy's speech")).to_have_attribute("src", re.compile(r"/speech/[0-9a-f]{20}\.wav"))
    page.get_by_role("button", name="Save behavior").click()
    expect(page.get_by_text("Saved Sing a song")).to_be_visible()
    saved = json.loads(behavior_file(app, "sing_a_song").read_text())
    assert saved["speech"] == "Here is a song for you" and len(saved["gesture"]["keyframes"]) >= 1

    # taught in two situations: after the greeting at the front, and at a player's seat
    start_teaching(page, app)
    page.get_by_role("button", name="Greet players", exact=True).click()
    page.get_by_role("button", name="Sing a song", exact=True).click()
    expect(page.get_by_text("#2: Sing a song", exact=True)).to_be_visible()
    page.get_by_role("button", name="Press help").click()
    page.get_by_role("button", name="Navigate to a player who requires help", exact=True).click()
    page.get_by_role("button", name="Sing a song", exact=True).click()
    expect(page.get_by_text("#4: Sing a song", exact=True)).to_be_visible()
    page.get_by_role("button", name="End teaching").click()

    page.goto(f"{app.url}/learned")
    page.get_by_role("button", name="Train from the demonstrations").click()
    expect(page.get_by_text(re.compile(r"Learned from 4 demonstrations in 4 situations"))).to_be_visible()
    current = Facility(app.facility).current_policy("bingo")
    assert (current.demonstrations, current.teachers) == (4, ("Ann",))
    expect(page.get_by_text(f"Tangy plays from it from now on ({current.in_words()})")).to_be_visible()
    table = page.locator("table.tangy-learned")
    sung = table.locator("tr", has=page.get_by_role("img", name=re.compile(r"^Sing a song: \d+%$")))
    expect(sung.first).to_be_visible()
    assert sung.count() >= 2  # the two situations it was taught in (the forest may spread it further)
    expect(table.get_by_text("Ann (1)").first).to_be_visible()
    expect(page.get_by_role("img", name="Decision tree 1 of 100")).to_be_visible()
    with page.expect_download() as download:
        page.get_by_role("button", name="Download the policy file").click()
    policy = json.loads(Path(download.value.path()).read_text())
    assert policy["schema"]["behaviors"][-1] == "sing_a_song"

    page.goto(app.url)
    page.get_by_label("What Tangy learned from").click()
    page.get_by_role("option", name=re.compile("^Trained ")).click()
    page.get_by_role("button", name="Start game").click()
    # at the front it sings to everyone: no name, and no comma left behind
    expect(page.get_by_text(re.compile(r'Tangy to everyone: "Here is a song for you"'))).to_be_visible(timeout=60_000)
    page.get_by_role("button", name="End game").click()
    page.get_by_role("button", name="Yes, end the game").click()


def test_reset_restores_a_customised_default(page, app):
    page.goto(f"{app.url}/behaviors")
    page.get_by_label("Behavior", exact=True).click()
    page.get_by_role("option", name="Tell a joke").click()
    page.get_by_role("button", name="Next: choose what to change").click()
    page.get_by_role("button", name="Next", exact=True).click()
    page.get_by_label("What Tangy says").fill("What do you call a sleeping dinosaur? A dino-snore!")
    page.get_by_role("button", name="Next: preview").click()
    page.get_by_role("button", name="Save behavior").click()
    expect(page.get_by_text("Saved Tell a joke")).to_be_visible()
    assert "dino-snore" in behavior_file(app, "tell_joke").read_text()
    page.get_by_label("Behavior", exact=True).click()
    page.get_by_role("option", name="Tell a joke (changed here)").click()
    expect(page.get_by_text(re.compile("Says: What do you call a sleeping dinosaur"))).to_be_visible()
    page.get_by_role("button", name="Reset to default").click()
    expect(page.get_by_text(re.compile("Says: Why wouldn't the shrimp share his treasure"))).to_be_visible()
    assert not behavior_file(app, "tell_joke").exists()


def test_a_huge_a_misnamed_and_a_damaged_recording_are_refused_and_change_nothing(page, app, tmp_path):
    create_sing_a_song(page, app)
    page.get_by_role("checkbox", name="Gesture (how Tangy moves its arms)").click()
    page.get_by_role("button", name="Next", exact=True).click()
    before = behavior_file(app, "sing_a_song").read_text()

    huge = tmp_path / "huge.bvh"
    with open(huge, "wb") as handle:
        handle.truncate(200 * 1024 * 1024)  # 200 MB, sparse: nothing is sent, the page refuses it first
    upload(page, huge)
    expect(page.get_by_text(re.compile("that file is larger than 25 MB"))).to_be_visible()

    misnamed = tmp_path / "wave.bvh"
    misnamed.write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(2000))
    upload(page, misnamed)
    expect(page.get_by_text("wave.bvh is not a .bvh file: it does not start with HIERARCHY, as a BVH file does")) \
        .to_be_visible()

    damaged = tmp_path / "damaged.bvh"
    lines = WAVE.read_text().splitlines()
    motion = lines.index("MOTION")
    lines[motion + 3] = " ".join(["nan"] + lines[motion + 3].split()[1:])
    damaged.write_text("\n".join(lines) + "\n")
    upload(page, damaged)
    expect(page.get_by_text(re.compile(r"damaged\.bvh is not a readable BVH file \(frame 1 holds a value that is "
                                       r"not a number"))).to_be_visible()
    expect(page.get_by_text("No recording yet")).to_be_visible()
    assert behavior_file(app, "sing_a_song").read_text() == before
    assert not list((app.facility / "uploads").glob("*"))  # nothing kept


def test_the_learned_page_shows_disagreements_untaught_situations_and_any_tree(page, app, tmp_path):
    import subprocess
    import sys

    demos = tmp_path / "two_teachers.csv"
    demos.write_text("robot_behavior,robot_location,help,card,behavior,teacher\n"
                     "none,front,not_requested,occluded,greet,Ann\n"
                     "greet,front,not_requested,occluded,call_number,Ann\n"
                     "greet,front,not_requested,occluded,tell_joke,Bob\n"
                     "none,front,not_requested,occluded,greet,Bob\n")
    subprocess.run([sys.executable, "-m", "tangy_bt.cli", "demos", "import", "bingo", str(demos), "--store",
                    str(app.store), "--facility", str(app.facility)], check=True, capture_output=True)
    page.goto(f"{app.url}/learned")
    expect(page.get_by_text("Nothing trained yet for this activity.")).to_be_visible()
    page.get_by_role("button", name="Train from the demonstrations").click()
    expect(page.get_by_text(re.compile(r"Learned from 4 demonstrations in 2 situations"))).to_be_visible()
    expect(page.get_by_text("After greeting the players · at the front · nobody is asking for help · the card can't be seen")
           .last).to_be_visible()
    expect(page.get_by_text("Ann (1):")).to_be_visible()
    expect(page.get_by_text("Bob (1):")).to_be_visible()
    expect(page.get_by_role("img", name="Tell a joke: 100%")).to_be_visible()  # Bob's choice, as a bar
    page.get_by_label("Which tree (1 to 100)").fill("7")
    page.get_by_role("button", name="Draw the tree").click()
    expect(page.get_by_role("img", name="Decision tree 7 of 100")).to_be_visible()
    page.get_by_role("button", name="Find untaught situations").click()
    expect(page.get_by_text(re.compile(r"^\d+% of decisions: [A-Z]")).first).to_be_visible(timeout=90_000)


def test_the_speech_step_names_a_format_spec_while_typing_and_keeps_nothing(page, app):
    """{number:d} was "Ready." and saved; every later game then exited 3."""
    page.goto(f"{app.url}/behaviors")
    page.get_by_label("Behavior", exact=True).click()
    page.get_by_role("option", name="Call out a Bingo number").click()
    page.get_by_role("button", name="Next: choose what to change").click()
    page.get_by_role("button", name="Next", exact=True).click()
    speech = page.get_by_label("What Tangy says")
    speech.fill("Number {number:d}!")
    expect(page.get_by_text("{number:d} has a format after ':'; write plain {number}")).to_be_visible()
    speech.fill("Number {number!r}!")
    expect(page.get_by_text(re.compile(r"\{number!r\.\.\.\} has a conversion"))).to_be_visible()
    page.get_by_role("button", name="Next: preview").click()
    expect(page.get_by_text("Play preview")).not_to_be_visible()
    assert not behavior_file(app, "call_number").exists()


def open_speech_step(page, label: str) -> None:
    page.get_by_label("Behavior", exact=True).click()
    page.get_by_role("option", name=label, exact=True).click()
    page.get_by_role("button", name="Next: choose what to change").click()
    page.get_by_role("button", name="Next", exact=True).click()
    expect(page.get_by_label("What Tangy says")).to_be_visible()


def test_the_speech_step_offers_a_name_only_where_the_game_always_has_one(page, app):
    """{name} was offered for Encourage, which the game may play to nobody in particular: the
    room then heard ", you are doing wonderfully!"."""
    page.goto(f"{app.url}/behaviors")
    open_speech_step(page, "Encourage a player")
    expect(page.get_by_role("button", name=re.compile(r"^Insert \{"))).to_have_count(0)
    page.goto(f"{app.url}/behaviors")
    open_speech_step(page, "Ask a player to show Bingo card")
    expect(page.get_by_role("button", name="Insert {name}")).to_be_visible()
    page.goto(f"{app.url}/behaviors")
    open_speech_step(page, "Call out a Bingo number")
    expect(page.get_by_role("button", name=re.compile(r"^Insert \{"))).to_have_text(["Insert {number}"])


def test_a_caregiver_changes_one_topics_move_and_the_game_plays_it(page, app_factory, tmp_path, monkeypatch):
    """A fresh activity from the template moves per topic when a round starts: the page lists
    each topic's move by name, one is changed to a move Tangy already makes, the file keeps only
    that, and a game then plays the new move for that topic and the old ones for the rest."""
    from tangy_bt.cli.new_activity import write_activity
    from tangy_bt.testing import findable_without_pip

    out = tmp_path / "tangy-chairs"
    write_activity("chairs", out, "Chairs")
    monkeypatch.setenv("PYTHONPATH", findable_without_pip(out, "chairs", "tangy_chairs"))
    app = app_factory()
    page.goto(f"{app.url}/behaviors")
    page.get_by_label("Activity", exact=True).click()
    page.get_by_role("option", name="Chairs", exact=True).click()
    page.get_by_label("Behavior", exact=True).click()
    page.get_by_role("option", name="Start the next round", exact=True).click()
    expect(page.get_by_text("Moves by topic:")).to_be_visible()
    for shown in ("songs: conduct the music", "gardens: dig with a spade",
                  "Any other topic (the usual move): open hand toward the group"):
        expect(page.get_by_text(shown, exact=True)).to_be_visible()
    page.get_by_role("button", name="Next: choose what to change").click()
    page.get_by_role("checkbox", name="Speech (what Tangy says)").click()  # on by default: the words stay
    page.get_by_role("checkbox", name="Gesture (how Tangy moves its arms)").click()
    page.get_by_label("Which topic's move", exact=True).click()
    page.get_by_role("option", name="songs", exact=True).click()
    page.get_by_role("button", name="Next", exact=True).click()
    expect(page.get_by_text("The move for songs", exact=True)).to_be_visible()
    page.get_by_label("A move Tangy already makes", exact=True).click()
    page.get_by_role("option", name="wave", exact=True).click()
    page.get_by_role("button", name="Use this move").click()
    expect(page.get_by_text("Using wave: 2 key poses", exact=True)).to_be_visible()
    page.locator(".q-stepper__step", has_text="Using wave").get_by_role("button", name="Next", exact=True).click()
    page.locator(".q-stepper__step", has_text="The speech stays as it is.") \
        .get_by_role("button", name="Next", exact=True).click()
    page.get_by_role("button", name="Play preview").click()
    expect(page.get_by_text(re.compile(r"Tangy says: Round .*: songs\. .*\([\d.]+ s of gesture\)"))) \
        .to_be_visible()
    page.get_by_role("button", name="Save behavior").click()
    expect(page.get_by_text("Saved Start the next round")).to_be_visible()

    stored = json.loads((app.facility / "behaviors" / "chairs" / "start_round.json").read_text())
    assert list(stored) == ["gestures"] and list(stored["gestures"]) == ["songs"]
    assert stored["gestures"]["songs"]["name"] == "wave"
    page.get_by_label("Activity", exact=True).click()
    page.get_by_role("option", name="Chairs", exact=True).click()
    page.get_by_label("Behavior", exact=True).click()
    page.get_by_role("option", name="Start the next round (changed here)", exact=True).click()
    expect(page.get_by_text("songs: wave", exact=True)).to_be_visible()
    expect(page.get_by_text("gardens: dig with a spade", exact=True)).to_be_visible()

    played: dict[str, set[str]] = {}
    for seed in range(3):
        events = tmp_path / f"game{seed}.jsonl"
        game = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "run", "chairs", "--facility", str(app.facility),
                               "--rounds", "5", "--seed", str(seed), "--quiet", "--events", str(events)],
                              capture_output=True, text=True, timeout=300, check=False)
        assert game.returncode == 0, game.stderr
        for line in events.read_text().splitlines():
            event = json.loads(line)
            if event.get("type") == "behavior" and event.get("name") == "start_round":
                topic = re.search(r": ([a-z ]+)\. ", event["speech"]).group(1)
                played.setdefault(topic, set()).add(event["gesture"])
    assert played["songs"] == {"wave"}
    assert played["gardens"] == {"dig with a spade"} and len(played) == 5
