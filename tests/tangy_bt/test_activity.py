"""Any activity, not only Bingo, plays through the core's seams with no change to the core.

The buzzer quiz (``quiz_activity.py``) brings its own percept, executor modality, events,
option and interruptible wait; here it plays whole games through ``tangy run`` as an installed
plugin, is taught through ``TeachingSession``, and trains.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tangy_bt.activity import Option
from tangy_bt.errors import TangyError
from tangy_bt.learning.policy import train
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.sim.players import Scenario
from tangy_bt.teaching.session import TeachingSession, TeachingSettings

HERE = Path(__file__).parent


def quiz_module():
    spec = importlib.util.spec_from_file_location("quiz_activity", HERE / "quiz_activity.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def quiz():
    module = quiz_module()
    registry = load_plugins(extra=[("quiz", module)])
    return registry, registry.activity("quiz"), module


@pytest.fixture
def installed(tmp_path: Path) -> Path:
    """The quiz laid down as pip installs a plugin: its module and a dist-info with the entry point."""
    site = tmp_path / "site"
    site.mkdir()
    (site / "quiz_activity.py").write_text((HERE / "quiz_activity.py").read_text(encoding="utf-8"), encoding="utf-8")
    info = site / "tangy_quiz-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: tangy-quiz\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[tangy_bt]\nquiz = quiz_activity\n")
    return site


def tangy(*args: str, site: Path, **extra_env: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")]), **extra_env}
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True, env=env,
                          timeout=300)


def test_the_quiz_plays_whole_games_through_tangy_run(installed, tmp_path):
    events_file = tmp_path / "quiz.jsonl"
    result = tangy("run", "quiz", "--option", "rounds=2", "--seed", "3", "--events", str(events_file), site=installed)
    assert result.returncode == 0, result.stderr
    assert "Quizzer" in result.stdout and "buzzes in" in result.stdout  # the activity's own transcript line
    assert "mystery: detail=42" in result.stdout  # an event nobody formats is shown, not dropped
    assert result.stdout.strip().splitlines()[-1].endswith("Game over: 2 of 2 questions asked")
    events = [json.loads(line) for line in events_file.read_text().splitlines()]
    assert [e["name"] for e in events if e["type"] == "behavior"].count("ask") == 2
    assert events[-1]["type"] == "end" and events[-1]["outcome"] == "succeeded"  # the quiz emits no end itself
    # the activity's option flag works like --option; a bad value is one line
    assert tangy("run", "quiz", "--rounds", "1", "--quiet", site=installed).returncode == 0
    bad = tangy("run", "quiz", "--rounds", "99", site=installed)
    assert bad.returncode == 2 and bad.stderr.strip() == "tangy: error: rounds must be a whole number from 1 to 10, not 99"
    unknown = tangy("run", "quiz", "--colour", "red", site=installed)
    assert unknown.returncode == 2 and "Buzzer quiz has no option 'colour'; its options: rounds" in unknown.stderr
    schema = tangy("schema", "quiz", site=installed)
    assert "percepts: robot_location, console, buzzer" in schema.stdout and "option --rounds" in schema.stdout


def test_a_buzz_ends_the_wait_at_once_and_lights_are_commanded(quiz):
    registry, activity, module = quiz
    module.BuzzerLight.shown.clear()
    with Session(activity, default_policy(activity), registry, SessionSettings(players=3, seed=1,
                                                                               options={"rounds": 3})) as session:
        assert session.run()
        events = session.events.events
    buzzes = [e for e in events if e["type"] == "buzz"]
    cut_short = [e for e in events if e["type"] == "interrupted"]
    assert len(buzzes) == 3 and len(cut_short) == 3
    for buzz, cut in zip(buzzes, cut_short):
        assert cut["name"] == "wait" and cut["reason"] == "the room changed"
        assert cut["t"] == buzz["t"]  # reacted in the same tick, not when the 30 s wait ran out
    waits = [e for e in events if e["type"] == "behavior" and e["name"] == "wait"]
    assert all(e["wait"] == 30.0 for e in waits)
    assert module.BuzzerLight.shown == ["on", "off"] * 3  # the plugin's own modality was driven


def test_the_quiz_is_taught_and_trains(quiz, tmp_path):
    registry, activity, _ = quiz
    with DemonstrationStore(tmp_path / "quiz.db") as store:
        settings = TeachingSettings(players=2, options={"rounds": 1})
        with TeachingSession(activity, registry, store, teacher="ann", settings=settings) as teaching:
            assert teaching.scenarios == {"buzz": Scenario("the player presses the buzzer")}
            teaching.command("ask")
            assert teaching.state() == {"asked": "yes", "buzzed": "no", "rounds_left": "none"}
            assert teaching.stage("buzz", "q2")["buzzed"] == "yes"
            teaching.command("praise")
            teaching.command("goodbye")
            assert teaching.parts.game.succeeded
        demos = store.demonstrations(activity.schema)
    assert len(demos) == 3
    policy = train(demos, seed=0)
    assert policy.distribution({"asked": "yes", "buzzed": "yes", "rounds_left": "none"})["praise"] > 0.5


def test_options_are_checked_by_kind_and_range():
    rounds = Option("rounds", "questions", default=3, kind="int", minimum=1, maximum=10)
    assert rounds.parse("4") == 4
    with pytest.raises(TangyError, match="rounds must be a whole number from 1 to 10, not 'four'"):
        rounds.parse("four")
    topics = Option("topics", "which", default=("music",), choices=("music", "films"), many=True)
    assert topics.parse("music, films") == ("music", "films")
    with pytest.raises(TangyError, match="unknown topics 'cars'; choose one of: music, films"):
        topics.parse("music,cars")


@pytest.mark.parametrize("text", ["nan", "inf", "-inf", "1e400"])
def test_a_number_option_is_never_nan_or_infinite(text):
    """``nan < minimum`` is False: NaN slipped past every bound."""
    seconds = Option("seconds", "how long", default=4.0, kind="float", minimum=1, maximum=60)
    with pytest.raises(TangyError, match=f"seconds must be a number from 1 to 60, not {text}"):
        seconds.parse(text)


def test_a_plugin_that_breaks_its_own_schema_is_named_not_blamed_on_the_user(installed):
    result = tangy("run", "quiz", site=installed, QUIZ_BREAKS_ITS_SCHEMA="1")
    assert result.returncode == 3
    line = result.stderr.strip().splitlines()[-1]
    assert line.startswith("tangy: plugin 'quiz' (quiz_activity (tangy-quiz 0.1)) is at fault, not your input:")
    assert "feature 'asked' has no value 'maybe'" in line and "Traceback" not in result.stderr


def test_a_bug_in_a_plugins_code_names_the_plugin_and_where_not_the_core(installed):
    """An author's ``assert`` in ``bind`` was reported as tangy's own "internal error"."""
    result = tangy("run", "quiz", site=installed, QUIZ_HAS_A_BUG="1")
    assert result.returncode == 3
    line = result.stderr.strip().splitlines()[-1]
    assert line.startswith("tangy: plugin 'quiz' (quiz_activity (tangy-quiz 0.1)) failed at quiz_activity.py:"), line
    assert ", in bind: AssertionError: a bug in bind; please report it to the plugin's authors" in line
    assert "internal error" not in result.stderr and "Traceback" not in result.stderr
