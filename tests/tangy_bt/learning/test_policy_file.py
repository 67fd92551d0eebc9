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


@pytest.mark.parametrize("count", ["2", 2.0, True, 1e10, None, [2]])
def test_a_count_that_is_not_a_json_whole_number_is_refused(saved, bingo, count):
    """The string "3000000" used to skip the pair limit and hang; 1e10 was a MemoryError."""
    document = json.loads(saved.read_text())
    document["demonstrations"][0]["count"] = count
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="'count' must be a whole number"):
        policy_file.load(saved, bingo.schema)


@pytest.mark.parametrize("setting, value", [("n_estimators", "100"), ("n_estimators", True),
                                            ("n_estimators", 100.0), ("random_state", 2**40)])
def test_forest_settings_must_be_json_whole_numbers_in_range(saved, bingo, setting, value):
    document = json.loads(saved.read_text())
    document["estimator"][setting] = value
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="bad forest settings"):
        policy_file.load(saved, bingo.schema)


def test_trees_times_pairs_is_bounded_before_training(saved, bingo):
    """Each limit alone held (10 000 trees, 900 000 pairs) and the rebuild ran for hours."""
    from tangy_bt.learning.demonstrations import Demonstrations

    document = json.loads(saved.read_text())
    document["estimator"]["n_estimators"] = policy_file.MAX_TREES
    record = document["demonstrations"][0]
    record["count"] = 900_000
    document["demonstrations"] = [record]
    document["training_hash"] = Demonstrations.from_pairs(
        bingo.schema, [(record["state"], record["behavior"], record["count"])]).digest()
    saved.write_text(json.dumps(document))
    with pytest.raises(PolicyError, match="trees × demonstrations"):
        policy_file.load(saved, bingo.schema)


@pytest.mark.parametrize("content, says", [
    (b"[" * 100_000 + b"]" * 100_000, "not a tangy policy file"),
    (b'{"format": "tangy_bt.learning.policy", "x": ' + b"[" * 200 + b"]" * 200 + b"}", "nests deeper"),
    (b'{"format": "tangy_bt.learning.policy", "activity": "bingo\xff"}', "not a tangy policy file"),
    (b'{"format": "tangy_bt.learning.policy", "format_version": ' + b"9" * 5000 + b"}", "not a tangy policy file"),
])
def test_deep_non_utf8_and_huge_number_files_are_one_line(tmp_path, bingo, content, says):
    path = tmp_path / "bad.policy.json"
    path.write_bytes(content)
    with pytest.raises(PolicyError, match=says) as refused:
        policy_file.load(path, bingo.schema)
    assert "\n" not in str(refused.value)


def test_a_file_larger_than_the_limit_is_refused_unread(saved, bingo, monkeypatch):
    monkeypatch.setattr(policy_file, "MAX_BYTES", 1000)
    with pytest.raises(PolicyError, match="larger than"):
        policy_file.load(saved, bingo.schema)


def test_a_device_is_not_read(bingo):
    """/dev/zero given as a policy read until memory ran out."""
    with pytest.raises(PolicyError, match="not a regular file"):
        policy_file.load("/dev/zero", bingo.schema)
