"""The command line as a facilitator meets it: subprocesses, exit codes, one-line errors."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys

import pytest


def tangy(*args: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True,
                          timeout=300, cwd=cwd)


@pytest.mark.parametrize("args, says", [
    (["run", "bingo", "--players", "0"], "argument --players: must be a whole number from 1 to 12, not '0'"),
    (["run", "bingo", "--players", "lots"], "argument --players: must be a whole number from 1 to 12, not 'lots'"),
    (["run", "bingo", "--seed", "-5"], "argument --seed: must be a whole number (a seed) from 0 to 4294967295, not '-5'"),
    (["run", "bingo", "--option", "pattern=zigzag"], "unknown pattern 'zigzag'; choose one of: line, four_corners, x, blackout"),
    (["run", "bingo", "--option", "colour=red"], "Bingo has no option 'colour'; its options: pattern"),
    (["run", "bingo", "--pattern", "zigzag"], "unknown pattern 'zigzag'; choose one of: line, four_corners, x, blackout"),
    (["run", "bingo", "--policy", "/nonexistent/policy.json"], "cannot read policy file /nonexistent/policy.json"),
    (["run", "charades"], "no activity named 'charades'; installed activities: bingo, trivia"),
    (["run", "bingo", "--driver", "speech=loud"], "no executor driver 'loud' for speech; available: ros, sim"),
    (["run", "bingo", "--residents", "/nonexistent/residents.csv"], "cannot read residents file /nonexistent/residents.csv"),
    (["run", "trivia", "--questions", "0"], "error: number of questions must be a whole number from 1 to 50, not 0"),
    (["run", "trivia", "--option", "questions=many"],
     "error: number of questions must be a whole number from 1 to 50, not 'many'"),
    (["run", "trivia", "--seconds", "5"], "error: seconds a question stays open must be a whole number from 15 to 300"),
])
def test_bad_input_is_one_line_exit_2_and_no_traceback(args, says):
    result = tangy(*args)
    assert result.returncode == 2
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and says in lines[0]
    assert "Traceback" not in result.stderr


def test_an_unreadable_policy_file_is_one_line_exit_2(tmp_path):
    garbage = tmp_path / "policy.json"
    garbage.write_bytes(b"\x80\x04\x95 not a policy")
    result = tangy("run", "bingo", "--policy", str(garbage))
    assert result.returncode == 2
    assert result.stderr.strip() == f"tangy: error: {garbage} is not a tangy policy file (not JSON; pickles are never loaded)"


def test_a_game_writes_its_transcript_and_json_lines_events(tmp_path):
    events_file = tmp_path / "game.jsonl"
    result = tangy("run", "bingo", "--seed", "5", "--players", "4", "--events", str(events_file), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert 'Tangy to everyone: "Hi! My name is Tangy.' in result.stdout
    assert "The next number is: " in result.stdout
    events = [json.loads(line) for line in events_file.read_text().splitlines()]
    types = {e["type"] for e in events}
    assert {"behavior", "call", "help", "card", "win", "end"} <= types
    for e in events:
        assert isinstance(e["t"], (int, float))
        if e["type"] == "behavior":
            assert set(e["state"]) == {"robot_behavior", "robot_location", "help", "card"}
            assert sum(e["probabilities"].values()) == pytest.approx(1.0)
            assert e["probabilities"][e["name"]] > 0
        if e["type"] == "call":
            assert e["number"][0] in "BINGO" and e["number"][1] == "-"
        if e["type"] == "card":
            assert e["user"] and e["state"] in {"occluded", "bingo", "incorrectly_marked", "missing_numbers", "correct"}
    assert events[-1]["type"] == "end" and events[-1]["outcome"] == "win"
    assert [e["t"] for e in events] == sorted(e["t"] for e in events)


def test_schema_json_lists_features_values_and_behaviors():
    result = tangy("schema", "bingo", "--json")
    schema = json.loads(result.stdout)
    features = {f["name"]: f["values"] for f in schema["features"]}
    assert features["robot_location"] == ["front", "at_user"]
    assert features["help"] == ["requested", "not_requested"]
    assert features["card"] == ["occluded", "bingo", "incorrectly_marked", "missing_numbers", "correct"]
    assert features["robot_behavior"][0] == "none"
    assert set(schema["behaviors"]) == {
        "greet", "tell_joke", "call_number", "encourage", "ask_remove_markers", "ask_mark_missing",
        "celebrate", "ask_show_card", "navigate_to_player", "navigate_to_front", "say_goodbye"}


def test_tree_prints_the_tree_and_writes_dot(tmp_path):
    dot = tmp_path / "tree.dot"
    result = tangy("tree", "bingo", "--dot", str(dot))
    assert result.returncode == 0
    assert "Facilitate (learned policy)" in result.stdout and "Emergency stop" in result.stdout
    text = dot.read_text()
    assert text.startswith("digraph") and "say_goodbye" in text


def test_a_trained_policy_file_plays_the_same_game_as_the_default(tmp_path):
    policy = tmp_path / "bingo.policy.json"
    trained = tangy("train", "bingo", "--out", str(policy))
    assert trained.returncode == 0, trained.stderr
    with_file = tangy("run", "bingo", "--seed", "9", "--policy", str(policy))
    default = tangy("run", "bingo", "--seed", "9")
    assert with_file.returncode == default.returncode == 0
    assert with_file.stdout == default.stdout


def test_help_lists_the_commands():
    result = tangy("--help")
    for command in ("run", "plugins", "schema", "tree", "train"):
        assert command in result.stdout


def test_policy_show_query_and_tree(tmp_path):
    policy = tmp_path / "p.json"
    assert tangy("train", "bingo", "--out", str(policy)).returncode == 0
    shown = tangy("policy", "show", str(policy))
    assert ("[250] After calling a number · at the front · nobody is asking for help · the card can't be seen\n"
            "        -> Call out a Bingo number") in shown.stdout
    query = tangy("policy", "query", str(policy), "--state", "robot_behavior=navigate_to_player",
                  "robot_location=at_user", "help=requested", "card=bingo", "--json")
    answer = json.loads(query.stdout)
    assert answer["support"] == 5 and answer["probabilities"]["celebrate"] >= 0.9
    dot = tmp_path / "tree.dot"
    tree = tangy("policy", "show", str(policy), "--tree", "7", "--dot", str(dot))
    assert "class: " in tree.stdout and "<= 0.50" in tree.stdout
    assert dot.read_text().startswith("digraph Tree")
    bad = tangy("policy", "show", str(policy), "--tree", "100")
    assert bad.returncode == 2 and "trees 0 to 99" in bad.stderr


def test_behavior_show_json_gives_the_trajectory_at_the_control_rate():
    import math

    result = tangy("behavior", "show", "celebrate", "--json", "--activity", "bingo")
    shown = json.loads(result.stdout)
    trajectory = shown["trajectory"]
    assert trajectory["dt"] == pytest.approx(1 / 30)
    assert len(trajectory["joints"]) == 8 and "right_elbow" in trajectory["joints"]
    positions = trajectory["positions"]
    for before, after in zip(positions, positions[1:]):
        assert max(abs(b - a) for a, b in zip(before, after)) / trajectory["dt"] <= math.radians(15) + 1e-5


def test_gesture_learn_then_the_behavior_shows_it(tmp_path):
    from pathlib import Path

    clip = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap" / "111_37.bvh"
    learned = tangy("gesture", "learn", str(clip), "--behavior", "greet", "--activity", "bingo", "--facility", str(tmp_path))
    assert learned.returncode == 0, learned.stderr
    assert "within 15 deg/s" in learned.stdout
    listing = tangy("behavior", "list", "--activity", "bingo", "--facility", str(tmp_path))
    assert "* greet" in listing.stdout
    bad = tangy("gesture", "learn", str(tmp_path / "missing.bvh"), "--behavior", "greet", "--activity", "bingo")
    assert bad.returncode == 2 and "cannot read" in bad.stderr


def test_a_created_behavior_is_in_the_facilitys_schema_and_learns_a_gesture_of_the_length_asked(tmp_path):
    from pathlib import Path

    facility = ["--activity", "bingo", "--facility", str(tmp_path)]
    created = tangy("behavior", "create", "sing_a_song", "--label", "Sing a song", "--speech", "La la la, {name}!",
                    "--location", "player", *facility)
    assert created.returncode == 0, created.stderr
    schema = json.loads(tangy("schema", "bingo", "--json", "--facility", str(tmp_path)).stdout)
    assert schema["behaviors"][-1] == "sing_a_song" and "sing_a_song" in schema["features"][0]["values"]
    assert "sing_a_song" not in tangy("schema", "bingo", "--json", "--facility", str(tmp_path / "other")).stdout
    clip = next(p for p in Path(__file__).resolve().parents if p.name == "tests") / "data" / "mocap" / "wave_hello.bvh"
    learned = tangy("gesture", "learn", str(clip), "--behavior", "sing_a_song", "--max-seconds", "30", *facility)
    assert learned.returncode == 0, learned.stderr
    seconds = float(re.search(r"learned its gesture from wave_hello.bvh: ([\d.]+) s on Tangy for 7.0 s shown "
                              r"\(at most 30 s\)", learned.stdout).group(1))
    assert 14.0 < seconds <= 30.0
    assert "+ sing_a_song" in tangy("behavior", "list", *facility).stdout
    refused = tangy("behavior", "delete", "greet", *facility)
    assert refused.returncode == 2 and refused.stderr.strip().endswith("cannot be deleted, only reset to its default")
    assert tangy("behavior", "delete", "sing_a_song", *facility).returncode == 0
    assert "sing_a_song" not in tangy("behavior", "list", *facility).stdout


def test_behavior_preview_writes_an_animated_gif_of_the_gesture(tmp_path):
    from PIL import Image, ImageChops

    out = tmp_path / "celebrate.gif"
    result = tangy("behavior", "preview", "celebrate", "--activity", "bingo", "--out", str(out))
    assert result.returncode == 0, result.stderr
    gif = Image.open(out)
    assert gif.n_frames > 100
    first = gif.convert("RGB")
    gif.seek(gif.n_frames // 2)
    middle = gif.convert("RGB")
    assert ImageChops.difference(first, middle).getbbox() is not None, "the arms move"


def test_cards_make_and_read(tmp_path):
    players = tmp_path / "players.csv"
    players.write_text("name,seat\nMargaret,1\nHarold,2\n")
    made = tangy("cards", "make", "--players", str(players), "--out", str(tmp_path / "cards"))
    assert made.returncode == 0, made.stderr
    registry = json.loads((tmp_path / "cards" / "registry.json").read_text())
    assert [c["player"] for c in registry["cards"]] == ["Margaret", "Harold"]
    assert (tmp_path / "cards" / "card-1.png").exists()
    card = registry["cards"][1]
    called = [n for n in card["numbers"][0] if n]
    # the printed card itself, photographed straight on, with nothing marked yet
    read = tangy("cards", "read", str(tmp_path / "cards" / "card-1.png"), "--registry",
                 str(tmp_path / "cards" / "registry.json"), "--called", ",".join(map(str, called)), "--json")
    shown = json.loads(read.stdout)
    assert shown["card_id"] == 1 and shown["player"] == "Harold"
    assert shown["state"] == "missing_numbers" and len(shown["missing"]) == len(called)
    bad = tangy("cards", "read", str(tmp_path / "nope.png"), "--registry", str(tmp_path / "cards" / "registry.json"))
    assert bad.returncode == 2 and bad.stderr.strip() == f"tangy: error: cannot read {tmp_path / 'nope.png'}: no such file"


def test_run_with_vision_plays_a_whole_game():
    result = tangy("run", "bingo", "--vision", "--seed", "3", "--quiet")
    assert result.returncode == 0, result.stderr
    assert "the win was celebrated and goodbye said" in result.stdout


def test_a_game_plays_with_the_facility_residents(tmp_path):
    (tmp_path / "residents.csv").write_text("name,seat\nAda,3\nBert,8\nCleo,1\n")
    result = tangy("run", "trivia", "--questions", "2", "--residents", "facility", "--facility", str(tmp_path))
    assert result.returncode == 0, result.stderr
    said = result.stdout
    assert all(name in said for name in ("Ada", "Bert", "Cleo")) and "Margaret" not in said
    missing = tangy("run", "bingo", "--residents", "facility", "--facility", str(tmp_path / "new"))
    assert missing.returncode == 2 and "no residents saved for this facility yet" in missing.stderr


def test_a_game_in_the_default_room_unless_told_otherwise_writes_the_base_trace(tmp_path):
    trace = tmp_path / "trace.jsonl"
    result = tangy("run", "bingo", "--seed", "3", "--trace", str(trace))
    assert result.returncode == 0, result.stderr
    assert "arrives at" in result.stdout and "m in" in result.stdout  # "Tangy arrives at Harold (8.9 m in 19 s)"
    rows = [json.loads(line) for line in trace.read_text().splitlines()]
    assert rows and set(rows[0]) == {"t", "x", "y", "theta", "est_x", "est_y", "est_theta"}
    steps = [b["t"] - a["t"] for a, b in zip(rows, rows[1:])]
    assert min(steps) == pytest.approx(0.1, abs=1e-6)  # 10 Hz while the base moves
    unplaced = tangy("run", "bingo", "--room", "plain", "--trace", str(trace))
    assert unplaced.returncode == 2 and "give --room FILE or --room default, not plain" in unplaced.stderr


def test_a_full_disk_during_train_keeps_the_previous_policy_whole(small_disk):
    out = small_disk / "bingo.policy.json"
    out.write_bytes(b'{"format": "tangy_bt.learning.policy"} the previous policy')
    with open(small_disk / "ballast", "wb", buffering=0) as fill:  # fill the disk to the last byte
        with pytest.raises(OSError, match="No space left"):
            while True:
                fill.write(b"\0" * 4096)
    result = tangy("train", "bingo", "--out", str(out))
    assert result.returncode == 2
    assert result.stderr.strip() == f"tangy: error: cannot write {out}: the disk is full; the previous file, if any, is unchanged"
    assert out.read_bytes() == b'{"format": "tangy_bt.learning.policy"} the previous policy'
    assert sorted(p.name for p in small_disk.iterdir()) == ["ballast", "bingo.policy.json"]


def _sqlite_store(path):
    import sqlite3

    with sqlite3.connect(path) as db:
        db.execute("CREATE TABLE demonstrations (state TEXT, behavior TEXT)")
    db.close()
    return path.read_bytes()


@pytest.mark.parametrize("flag", ["--events", "--trace"])
def test_run_refuses_to_write_events_or_a_trace_over_a_store_or_a_policy(tmp_path, flag):
    store = tmp_path / "demonstrations.db"
    policy = tmp_path / "bingo.policy.json"
    kept = {store: _sqlite_store(store), policy: b'{\n "format": "tangy_bt.learning.policy"\n}'}
    policy.write_bytes(kept[policy])
    what = "events" if flag == "--events" else "the trace"
    says = {store: f"will not write over {store}: it is a SQLite database (a demonstrations store, say); give "
                   "another file name",
            policy: f"will not write {what} to {policy}: it exists and is not a tangy JSON Lines file (a "
                    "demonstrations store or a policy, say); give a new file name"}
    for target in (store, policy):
        result = tangy("run", "bingo", "--room", "default", "--quiet", flag, str(target))
        assert result.returncode == 2
        assert result.stderr.strip().splitlines() == [f"tangy: error: {says[target]}"]
        assert target.read_bytes() == kept[target]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bingo.policy.json", "demonstrations.db"]


@pytest.mark.parametrize("target, says", [
    ("/dev/full", "tangy: error: cannot write {target}: it is not a regular file (a device or a pipe)"),
    (None, "tangy run: error: argument --events: {target} is a folder; give the name of a file to write "
           "(see 'tangy run --help')")])
def test_run_refuses_a_device_or_a_folder_for_events(tmp_path, target, says):
    target = target or str(tmp_path)
    result = tangy("run", "bingo", "--quiet", "--events", target)
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [says.format(target=target)]
    assert list(tmp_path.iterdir()) == []


def test_run_replaces_an_earlier_events_file_of_its_own(tmp_path):
    events = tmp_path / "game.jsonl"
    assert tangy("run", "bingo", "--quiet", "--seed", "1", "--events", str(events)).returncode == 0
    first = events.read_text()
    assert tangy("run", "bingo", "--quiet", "--seed", "2", "--events", str(events)).returncode == 0
    assert events.read_text() != first and json.loads(events.read_text().splitlines()[0])["t"] == 0
    assert [p.name for p in tmp_path.iterdir()] == ["game.jsonl"]


def _kill_once_written(events, written) -> None:
    """Start a wall-clock game writing ``events``, kill it outright once ``written()`` is true."""
    import signal
    import time

    game = subprocess.Popen([sys.executable, "-m", "tangy_bt.cli", "run", "bingo", "--quiet", "--realtime",
                             "--events", str(events)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while not written() and time.monotonic() < deadline:
            time.sleep(0.1)
    finally:
        game.send_signal(signal.SIGKILL)
        game.wait(timeout=30)


def test_a_killed_game_keeps_its_record_and_never_takes_an_earlier_ones_place(tmp_path):
    events = tmp_path / "game.jsonl"
    _kill_once_written(events, lambda: events.exists() and events.stat().st_size > 0)
    earlier = events.read_bytes()  # a new file is written in place: followed live, kept when killed
    assert json.loads(earlier.splitlines()[0])["type"] == "behavior"
    assert [p.name for p in tmp_path.iterdir()] == ["game.jsonl"]

    def partial():
        return [p for p in tmp_path.glob(".game.jsonl.*.tmp") if p.stat().st_size]

    _kill_once_written(events, lambda: bool(partial()))
    assert events.read_bytes() == earlier
    assert json.loads(partial()[0].read_text().splitlines()[0])["type"] == "behavior"


def test_a_read_only_facility_plays_games_and_says_so_when_asked_to_change(tmp_path, make_read_only):
    facility = make_read_only(tmp_path / "facility")
    played = tangy("run", "bingo", "--quiet", "--seed", "1", "--facility", str(facility))
    assert played.returncode == 0, played.stderr
    changed = tangy("behavior", "set-speech", "call_number", "Number {number}", "--activity", "bingo",
                    "--facility", str(facility))
    assert changed.returncode == 2
    assert changed.stderr.strip().splitlines() == [
        f"tangy: error: the folder {facility} is read-only: {facility}/behaviors/bingo/call_number.json cannot be "
        "saved (Read-only file system)" if os.geteuid() == 0 else
        f"tangy: error: the folder {facility} is read-only: {facility}/behaviors/bingo/call_number.json cannot be "
        "saved (Permission denied)"]
    assert list(facility.iterdir()) == []


def test_no_output_flag_replaces_the_demonstrations_store(tmp_path):
    store = tmp_path / "demonstrations.db"
    kept = _sqlite_store(store)
    for args in (["train", "bingo", "--out", str(store)], ["tree", "bingo", "--dot", str(store)]):
        result = tangy(*args)
        assert result.returncode == 2 and "it is a SQLite database" in result.stderr, result.stderr
        assert store.read_bytes() == kept


def test_train_keeps_each_policy_in_the_facility_and_policy_list_shows_them(tmp_path):
    facility = tmp_path / "facility"
    first = tangy("train", "bingo", "--facility", str(facility), "--seed", "1")
    assert first.returncode == 0, first.stderr
    assert "kept in the facility as" in first.stdout and "now the current one" in first.stdout
    assert tangy("train", "bingo", "--facility", str(facility), "--seed", "2").returncode == 0
    kept = json.loads(tangy("policy", "list", "bingo", "--facility", str(facility), "--json").stdout)
    assert [(p["seed"], p["current"], p["source"]) for p in kept] == \
        [(2, True, "built-in demonstrations"), (1, False, "built-in demonstrations")]
    listed = tangy("policy", "list", "bingo", "--facility", str(facility)).stdout.splitlines()
    assert listed[0].startswith(f"* {kept[0]['file']}") and listed[1].startswith(f"  {kept[1]['file']}")
    assert "400 demonstrations in 17 situations (built-in demonstrations), seed 2" in listed[0]
    used = tangy("policy", "use", "bingo", kept[1]["file"], "--facility", str(facility))
    assert used.returncode == 0 and f"Bingo now plays {kept[1]['file']}" in used.stdout
    again = json.loads(tangy("policy", "list", "bingo", "--facility", str(facility), "--json").stdout)
    assert [p["current"] for p in again] == [False, True]
    played = tangy("run", "bingo", "--seed", "9", "--policy", "current", "--facility", str(facility), "--quiet")
    assert played.returncode == 0, played.stderr


def test_no_policy_trained_is_said_and_current_is_refused_in_one_line(tmp_path):
    facility = tmp_path / "facility"
    listed = tangy("policy", "list", "bingo", "--facility", str(facility))
    assert listed.returncode == 0 and "no Bingo policy trained in this facility yet" in listed.stdout
    refused = tangy("run", "bingo", "--policy", "current", "--facility", str(facility))
    assert refused.returncode == 2
    assert refused.stderr.strip() == "tangy: error: no bingo policy trained in this facility yet: " \
                                     "'tangy train bingo' first"


@pytest.mark.parametrize(("minutes", "says"), [("1", "stopped after 1 minute: "), ("2", "stopped after 2 minutes: ")])
def test_a_game_stopped_at_max_minutes_says_minute_or_minutes(tmp_path, minutes, says):
    result = tangy("run", "bingo", "--seed", "5", "--players", "4", "--max-minutes", minutes, "--quiet", cwd=tmp_path)
    assert result.returncode == 1 and says in result.stderr, result.stderr
