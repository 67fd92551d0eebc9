"""``tangy run --supervise`` at the prompt: an untaught situation is asked about, answered by
number, and the answer is kept as a demonstration and a verdict."""

from __future__ import annotations

import sqlite3
import subprocess
import sys

import pytest

from tangy_bt.cli.main import main


def test_an_untaught_situation_is_asked_at_the_prompt_and_the_answer_is_kept(tmp_path):
    store = tmp_path / "store.db"
    game = subprocess.Popen(
        [sys.executable, "-m", "tangy_bt.cli", "run", "bingo", "--supervise", "Ann", "--autonomy", "dont-ask",
         "--min-support", "100000", "--max-minutes", "0.2", "--players", "3", "--store", str(store)],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        lines = []
        for line in game.stdout:  # answer the first question by its number
            lines.append(line)
            if line.startswith("  Type a number or a name"):
                game.stdin.write("3\n")
                game.stdin.flush()
                break
        out, err = game.communicate(timeout=120)
    finally:
        game.kill()
    text = "".join(lines) + out
    assert "Nobody has taught Tangy this situation: Before Tangy has done anything · at the front" in lines[0]
    assert "Saved as your demonstration: Call out a Bingo number" in text
    assert "Supervised by Ann: asked 1 time, 0 let go, 0 skipped, 0 replaced, 1 untaught answered" in text, text + err
    with sqlite3.connect(store) as db:
        assert db.execute("SELECT kind, picked FROM verdicts").fetchall() == [("pick", "call_number")]
        assert db.execute("SELECT behavior, teacher FROM pairs").fetchall() == [("call_number", "Ann")]


@pytest.mark.parametrize("args, says", [
    (["--autonomy", "dont-ask"], "--autonomy and --store are for a supervised game"),
    (["--supervise", "Ann", "--autonomy", "sometimes"], "autonomy 'sometimes': choose ask-all"),
    (["--supervise", "Ann", "--store", "x.csv"], "a demonstrations store is a .db file"),
    (["--supervise", "Ann", "--environment", "ros"], "supervise a robot's game from the app"),
])
def test_bad_supervision_flags_are_one_line_and_exit_2(args, says, capsys):
    with pytest.raises(SystemExit) as exit_:
        raise SystemExit(main(["run", "bingo", *args]))
    err = capsys.readouterr().err
    assert exit_.value.code == 2 and says in err and len(err.strip().splitlines()) == 1


def test_without_supervise_an_untaught_situation_falls_back_and_the_transcript_says_so(tmp_path, capsys):
    """Nobody is asked at a prompt without --supervise: the safe behavior runs, and one line says
    that nobody taught the situation and nobody was there to ask."""
    assert main(["run", "bingo", "--min-support", "100000", "--max-minutes", "1", "--players", "3",
                 "--facility", str(tmp_path / "facility")]) in (0, 1)
    lines = capsys.readouterr().out.splitlines()
    said = [line for line in lines if "Nobody has taught Tangy this situation" in line]
    assert said and said[0].startswith("[00:00:00] Nobody has taught Tangy this situation (Before Tangy has done "
                                       "anything · at the front")
    assert said[0].endswith("nobody supervises this game to ask: it does the safe thing, Call out a Bingo number "
                            "(--supervise NAME asks you)")
    assert lines.index(said[0]) == 1  # right under the behavior it explains
