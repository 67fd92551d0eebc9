"""tangy teach / demos / coverage as a caregiver or researcher meets them."""

from __future__ import annotations

import subprocess
import sys
from importlib import resources

import pytest

DATA = resources.files("tangy_plugins.activities.bingo") / "data"


def tangy(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True,
                          timeout=300, input=stdin)


def test_teaching_at_the_prompt_saves_pairs_and_survives_mistakes(tmp_path):
    db = tmp_path / "home.db"
    script = "\n".join(["state", "do greet", "do celebrate", "do call_number", "stage press_help p1",
                        "stage fly p1", "do navigate_to_player", "taught", "undo 1", "quit"]) + "\n"
    result = tangy("teach", "bingo", "--store", str(db), "--teacher-id", "ann", stdin=script)
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "robot_behavior=none, robot_location=front, help=not_requested, card=occluded" in out
    assert "saved #1: greet" in out
    assert "! celebrate cannot be done now" in out
    assert "! no scenario 'fly'" in out
    assert "saved #3: navigate_to_player when robot_behavior=call_number" in out
    assert "removed #1 (greet)" in out
    listing = tangy("demos", "list", "bingo", "--store", str(db))
    assert "2 Bingo demonstrations by ann" in listing.stdout


def test_auto_teach_then_pool_and_see_disagreements_then_train(tmp_path):
    db = tmp_path / "home.db"
    auto = tangy("teach", "bingo", "--auto", "--teacher", "scripted", "--games", "2", "--store", str(db))
    assert auto.returncode == 0, auto.stderr
    assert tangy("demos", "import", "bingo", str(DATA / "table3.csv"), "--store", str(db)).returncode == 0
    disagree = tangy("demos", "disagreements", "bingo", "--store", str(db))
    assert "paper_caregivers (250)" in disagree.stdout and "scripted (" in disagree.stdout
    policy = tmp_path / "p.json"
    trained = tangy("train", "bingo", "--demos", str(db), "--teacher", "paper_caregivers", "--out", str(policy))
    assert "from 400 demonstrations" in trained.stdout
    default = tangy("train", "bingo", "--out", str(tmp_path / "default.json"))
    assert default.returncode == 0
    state = ["--state", "robot_behavior=call_number", "robot_location=front", "help=not_requested", "card=occluded"]
    assert tangy("policy", "query", str(policy), *state, "--json").stdout == \
        tangy("policy", "query", str(tmp_path / "default.json"), *state, "--json").stdout


def test_a_bad_import_is_one_line_and_changes_nothing(tmp_path):
    db = tmp_path / "home.db"
    bad = tmp_path / "bad.csv"
    bad.write_text("robot_behavior,robot_location,help,card,behavior,teacher,session,t\n"
                   "none,front,not_requested,occluded,greet,a,s,0\nnone,front,maybe,occluded,greet,a,s,1\n")
    result = tangy("demos", "import", "bingo", str(bad), "--store", str(db))
    assert result.returncode == 2
    assert result.stderr.strip().endswith("line 3, column 'help': feature 'help' has no value 'maybe'; "
                                          "allowed: requested, not_requested")
    assert "0 Bingo demonstrations" in tangy("demos", "list", "bingo", "--store", str(db)).stdout


def test_coverage_lists_what_to_teach_next():
    result = tangy("coverage", "bingo", "--games", "10")
    assert result.returncode == 0
    assert "Teach these next" in result.stdout
    assert "taught 0x: robot_behavior=navigate_to_front, robot_location=front, help=requested" in result.stdout


def _interrupt_on_game(monkeypatch, module: str, game: int) -> None:
    """Ctrl-C during the ``game``-th simulated game that ``module`` plays."""
    import importlib

    target = importlib.import_module(module)
    real = target.Session
    started = []

    class Interrupted(real):
        def run(self):
            started.append(1)
            if len(started) == game:
                raise KeyboardInterrupt
            return super().run()

    monkeypatch.setattr(target, "Session", Interrupted)


def test_ctrl_c_stops_coverage_with_what_the_finished_games_found(monkeypatch, capsys):
    from tangy_bt.cli.main import main

    _interrupt_on_game(monkeypatch, "tangy_bt.teaching.coverage", 3)
    assert main(["coverage", "bingo", "--games", "500"]) == 130
    captured = capsys.readouterr()
    assert captured.err.strip().splitlines()[-1] == "tangy: stopped after 2 of 500 games; what they found is below"
    assert "came up in 2 simulated games" in captured.out and "Teach these next" in captured.out


def test_ctrl_c_stops_teach_auto_keeping_the_finished_games(monkeypatch, tmp_path, capsys, bingo):
    from tangy_bt.cli.main import main
    from tangy_bt.learning.store import DemonstrationStore

    _interrupt_on_game(monkeypatch, "tangy_bt.teaching.scripted", 2)
    store = tmp_path / "demos.db"
    assert main(["teach", "bingo", "--auto", "--teacher", "scripted", "--games", "50", "--store", str(store)]) == 130
    last = capsys.readouterr().err.strip().splitlines()[-1]
    assert last.startswith("tangy: stopped after 1 of 50 games; their ") and str(store) in last
    kept = int(last.split("their ")[1].split(" pairs")[0])
    with DemonstrationStore(store) as reopened:
        assert kept > 0 and len(reopened.demonstrations(bingo.schema)) >= kept


@pytest.mark.parametrize("command", [["coverage", "bingo"], ["teach", "bingo", "--auto", "--store", "x.db"],
                                     ["demos", "starter", "bingo", "--out", "x.csv"]])
def test_games_have_a_documented_maximum(command, capsys):
    from tangy_bt.cli.main import main
    from tangy_bt.cli.teaching import MAX_GAMES

    with pytest.raises(SystemExit):
        main([*command, "--games", str(MAX_GAMES + 1)])
    assert f"argument --games: must be a whole number from 1 to {MAX_GAMES}" in capsys.readouterr().err


def test_a_long_run_says_how_far_it_is_every_few_seconds(capsys):
    from tangy_bt.cli.teaching import GameProgress

    now = [0.0]
    progress = GameProgress(500, every=5.0, clock=lambda: now[0])
    for game in range(1, 11):
        now[0] += 2.0  # two seconds a game
        progress(game)
    assert capsys.readouterr().err.splitlines() == ["game 3 of 500", "game 6 of 500", "game 9 of 500"]
    assert progress.done == 10


def test_without_store_teaching_goes_into_the_facility_and_training_says_whose_it_was(tmp_path):
    facility = tmp_path / "facility"
    taught = tangy("teach", "bingo", "--auto", "--teacher", "scripted", "--games", "1", "--teacher-id", "ann",
                   "--facility", str(facility))
    assert taught.returncode == 0, taught.stderr
    assert f"stored in {facility / 'demonstrations.db'}" in taught.stdout
    assert "Bingo demonstrations by ann" in tangy("demos", "list", "bingo", "--facility", str(facility)).stdout
    trained = tangy("train", "bingo", "--demos", str(facility / "demonstrations.db"), "--facility", str(facility))
    assert trained.returncode == 0, trained.stderr
    listed = tangy("policy", "list", "bingo", "--facility", str(facility)).stdout
    assert listed.startswith("* ") and "by ann, seed 0" in listed


def test_auto_teaching_without_teacher_uses_the_activitys_scripted_teacher(tmp_path):
    """It used to stop at "--auto needs --teacher FILE" although the activity ships one."""
    auto = tangy("teach", "trivia", "--auto", "--games", "1", "--questions", "1", "--store", str(tmp_path / "t.db"))
    assert auto.returncode == 0, auto.stderr
    assert "scripted demonstrated 1 game" in auto.stdout


def test_starter_demonstrations_are_written_from_the_scripted_teacher(tmp_path, capsys, bingo):
    """`demos starter` has no --store: it once asked for one and crashed (an author's first step)."""
    from tangy_bt.cli.main import main
    from tangy_bt.learning.files import read

    out = tmp_path / "starter.csv"
    assert main(["demos", "starter", "bingo", "--games", "2", "--out", str(out),
                 "--facility", str(tmp_path / "facility")]) == 0
    assert "demonstrated 2 games" in capsys.readouterr().out
    assert len(read(out, bingo.schema)) > 0
