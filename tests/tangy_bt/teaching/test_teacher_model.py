from __future__ import annotations

import json
from importlib import resources

import pytest

from tangy_bt.errors import TangyError
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.teaching.scripted import demonstrate_games
from tangy_bt.teaching.teacher_model import TeacherModel

SCRIPTED = resources.files("tangy_plugins.activities.bingo") / "data" / "scripted_teacher.json"
FRONT = {"robot_behavior": "call_number", "robot_location": "front", "help": "not_requested", "card": "occluded"}


def test_the_first_matching_rule_gives_the_distribution(bingo):
    model = TeacherModel.load(SCRIPTED, bingo.schema)
    assert model.distribution(FRONT)["encourage"] == pytest.approx(0.2)
    assert model({**FRONT, "help": "requested"})["navigate_to_player"] == pytest.approx(0.9)
    assert model(FRONT).source == "teacher"


def test_a_bad_rule_is_named(tmp_path, bingo):
    path = tmp_path / "t.json"
    path.write_text(json.dumps({"activity": "bingo", "rules": [{"when": {"card": "soggy"}, "do": {"greet": 1}}]}))
    with pytest.raises(TangyError, match="rule 1: feature 'card' has no value 'soggy'"):
        TeacherModel.load(path, bingo.schema)


def test_a_state_no_rule_covers_is_a_clear_error(tmp_path, bingo):
    path = tmp_path / "t.json"
    path.write_text(json.dumps({"activity": "bingo", "rules": [{"when": {"robot_behavior": "none"}, "do": {"greet": 1}}]}))
    with pytest.raises(TangyError, match="no rule for"):
        TeacherModel.load(path, bingo.schema).distribution(FRONT)


def test_scripted_games_are_recorded_as_that_teachers_pairs(tmp_path, bingo, registry):
    model = TeacherModel.load(SCRIPTED, bingo.schema)
    with DemonstrationStore(tmp_path / "home.db") as store:
        stored = demonstrate_games(bingo, registry, store, model, games=2, seed=4, teacher="robo")
        pairs = store.pairs("bingo")
    assert stored == len(pairs) > 40
    assert {p.teacher for p in pairs} == {"robo"}
    assert {p.session for p in pairs} == {"auto-4-0", "auto-4-1"}
    assert pairs[0].behavior == "greet"
    assert all(model.distribution(p.state)[p.behavior] > 0 for p in pairs)
