"""Policy files rebuild the same forest and refuse anything that is not one of ours."""

from __future__ import annotations

import json
import pickle

import pytest

from tangy_bt.errors import PolicyError
from tangy_bt.learning import policy_file
from tangy_bt.world import Feature, Schema


@pytest.fixture
def saved(tmp_path, table3_policy):
    path = tmp_path / "bingo.policy.json"
    policy_file.save(table3_policy, path)
    return path


def test_a_saved_policy_loads_with_identical_probabilities(saved, table3_policy, bingo):
    loaded = policy_file.load(saved, bingo.schema)
    states = list(bingo.schema.all_states())
    assert loaded.distributions(states) == table3_policy.distributions(states)


def test_the_file_names_activity_schema_behaviors_hash_and_versions(saved):
    document = json.loads(saved.read_text())
    assert document["activity"] == "bingo"
    assert document["schema"]["version"] == 1
    assert "celebrate" in document["schema"]["behaviors"]
    assert len(document["training_hash"]) == 64
    assert {"scikit-learn", "numpy", "tangy_bt"} <= set(document["versions"])


def test_a_pickle_is_refused_unread(tmp_path, bingo):
    path = tmp_path / "evil.policy"
    path.write_bytes(pickle.dumps({"format": "tangy_bt.learning.policy"}))
    with pytest.raises(PolicyError, match="not a tangy policy file.*pickles are never loaded"):
        policy_file.load(path, bingo.schema)


def test_a_truncated_file_is_refused(saved, bingo):
    saved.write_bytes(saved.read_bytes()[:500])
    with pytest.raises(PolicyError, match="not a tangy policy file"):
        policy_file.load(saved, bingo.schema)


def test_edited_training_data_is_refused(saved, bingo):
    document = json.loads(saved.read_text())
    document["demonstrations"][0]["count"] += 1
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="does not match its hash"):
        policy_file.load(saved, bingo.schema)


def test_a_bad_value_inside_is_named(saved, bingo):
    document = json.loads(saved.read_text())
    document["demonstrations"][0]["state"]["card"] = "soggy"
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="feature 'card' has no value 'soggy'"):
        policy_file.load(saved, bingo.schema)


def test_a_policy_for_another_activity_is_refused(saved):
    trivia = Schema("trivia", 1, (Feature("x", ("a",)),), ("ask",))
    with pytest.raises(PolicyError, match="is a policy for 'bingo', not 'trivia'"):
        policy_file.load(saved, trivia)


def test_a_policy_for_another_schema_version_is_refused(saved, bingo):
    newer = Schema("bingo", 2, bingo.schema.features, bingo.schema.behaviors)
    with pytest.raises(PolicyError, match="schema version 1; this install uses version 2"):
        policy_file.load(saved, newer)


def test_a_missing_file_is_named(tmp_path, bingo):
    with pytest.raises(PolicyError, match="cannot read policy file .*nope"):
        policy_file.load(tmp_path / "nope", bingo.schema)


def test_a_file_carrying_tree_arrays_is_refused(saved, bingo):
    document = json.loads(saved.read_text())
    document["estimators"] = [{"children_left": [5, -1], "children_right": [99, -1], "feature": [400, -2]}]
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="unexpected field.*estimators.*never trees or code"):
        policy_file.load(saved, bingo.schema)


def test_a_file_claiming_a_billion_pairs_is_refused_before_training(saved, bingo):
    document = json.loads(saved.read_text())
    document["demonstrations"][0]["count"] = 10**9
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="more than 1000000 demonstrations"):
        policy_file.load(saved, bingo.schema)


def test_a_rebuild_that_answers_differently_is_refused(saved, bingo):
    document = json.loads(saved.read_text())
    document["answers_hash"] = "0" * 64
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="rebuilds to a different forest here"):
        policy_file.load(saved, bingo.schema)
