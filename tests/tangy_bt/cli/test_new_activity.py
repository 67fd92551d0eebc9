"""``tangy new activity``: the package it writes loads as a plugin and plays whole games.

(CI also pip-installs a generated package into a fresh virtual environment and runs its own
tests and ``tangy run`` on it: ``.ci/run``.)
"""

from __future__ import annotations

import ast
import importlib
import json
import os
import subprocess
import sys
import tomllib

import pytest

from tangy_bt.cli.new_activity import write_activity
from tangy_bt.errors import TangyError
from tangy_bt.registry import load_plugins
from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.testing import findable_without_pip


@pytest.fixture
def generated(tmp_path, monkeypatch):
    out = tmp_path / "tangy-memory-lane"
    write_activity("memory_lane", out, "Memory lane")
    monkeypatch.syspath_prepend(str(out))
    yield out
    for name in [m for m in sys.modules if m.startswith("tangy_memory_lane")]:
        del sys.modules[name]


def test_the_package_has_an_entry_point_and_no_unfilled_fields(generated):
    project = tomllib.loads((generated / "pyproject.toml").read_text())
    assert project["project"]["entry-points"]["tangy_bt"] == {"memory_lane": "tangy_memory_lane"}
    files = [p for p in generated.rglob("*") if p.is_file()]
    assert {p.relative_to(generated).as_posix() for p in files} >= {
        "tangy_memory_lane/activity.py", "tangy_memory_lane/game.py", "tangy_memory_lane/players.py",
        "tangy_memory_lane/behaviors.py", "tangy_memory_lane/data/starter_demonstrations.csv",
        "tangy_memory_lane/data/scripted_teacher.json", "tests/test_activity.py", "README.md"}
    for path in files:
        text = path.read_text(encoding="utf-8")
        assert "{{" not in text and "TODO" not in text, path
        if path.suffix == ".py":
            ast.parse(text)


def test_the_generated_activity_loads_and_plays_whole_games_from_its_starter_data(generated):
    registry = load_plugins(extra=[("memory_lane", importlib.import_module("tangy_memory_lane"))])
    activity = registry.activity("memory_lane")
    assert activity.title == "Memory lane" and registry.failures == []
    policy = default_policy(activity)
    for seed in range(5):
        with Session(activity, policy, registry, SessionSettings(seed=seed)) as session:
            assert session.run(), session.game.outcome


@pytest.mark.parametrize(("name", "says"), [
    ("Charades", "use 2-31 lower-case letters"), ("class", "use 2-31 lower-case letters"),
    ("9lives", "use 2-31 lower-case letters"),
])
def test_a_bad_name_is_refused(tmp_path, name, says):
    with pytest.raises(TangyError, match=says):
        write_activity(name, tmp_path / "x")


def test_an_existing_folder_is_never_overwritten(tmp_path):
    (tmp_path / "keep.txt").write_text("mine")
    with pytest.raises(TangyError, match="already exists"):
        write_activity("charades", tmp_path)
    assert (tmp_path / "keep.txt").read_text() == "mine"


def test_the_command_refuses_an_installed_activitys_name_in_one_line(tmp_path):
    done = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "new", "activity", "bingo", "--out",
                           str(tmp_path / "b")], capture_output=True, text=True, check=False)
    assert done.returncode == 2 and "already installed" in done.stderr and done.stderr.count("\n") == 1
    assert not (tmp_path / "b").exists()


def test_vision_says_which_percepts_have_no_vision_driver_and_stay_simulated(generated):
    """The template's hands have no camera driver: --vision used to simulate them without a word."""
    env = {**os.environ, "PYTHONPATH": findable_without_pip(generated, "memory_lane", "tangy_memory_lane")}
    run = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "run", "memory_lane", "--vision", "--rounds", "1",
                          "--quiet"], capture_output=True, text=True, env=env, timeout=300, check=False)
    assert run.returncode == 0, run.stderr
    assert "--vision: no vision driver for memory_lane_hands; simulated instead" in run.stderr.splitlines()


def test_auto_teaching_an_activity_without_a_scripted_teacher_says_to_give_one(generated):
    (generated / "tangy_memory_lane" / "activity.py").write_text(
        (generated / "tangy_memory_lane" / "activity.py").read_text().replace(
            "    def scripted_teacher(self) -> Path:", "    def _unused(self) -> Path:"))
    env = {**os.environ, "PYTHONPATH": findable_without_pip(generated, "memory_lane", "tangy_memory_lane")}
    auto = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "teach", "memory_lane", "--auto", "--store",
                           str(generated / "t.db")], capture_output=True, text=True, env=env, timeout=300, check=False)
    assert auto.returncode == 2
    assert auto.stderr.strip().splitlines()[-1].endswith(
        "Memory lane ships no scripted teacher: give --auto one with --teacher FILE (a teacher model)")


def test_behavior_show_lists_the_templates_move_per_topic(generated):
    env = {**os.environ, "PYTHONPATH": findable_without_pip(generated, "memory_lane", "tangy_memory_lane")}
    run = [sys.executable, "-m", "tangy_bt.cli", "behavior", "show", "start_round", "--activity", "memory_lane",
           "--facility", str(generated / "facility")]
    shown = subprocess.run(run, capture_output=True, text=True, env=env, timeout=300, check=False)
    assert shown.returncode == 0, shown.stderr
    assert "  for topic 'songs': conduct the music, 2 key poses" in shown.stdout.splitlines()
    as_json = subprocess.run([*run, "--json"], capture_output=True, text=True, env=env, timeout=300, check=False)
    moves = json.loads(as_json.stdout)
    assert moves["gesture_by"] == "topic" and moves["gestures"]["gardens"] == "dig with a spade"
