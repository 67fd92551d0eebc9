from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.errors import SchemaError
from tangy_bt.world import Feature, PlayerState, RobotState, Schema, WorldState

SCHEMA = Schema("toy", 1, (Feature("where", ("front", "at_user")), Feature("help", ("yes", "no"))), ("go", "stay"))


def test_validate_returns_the_state_in_schema_order():
    assert list(SCHEMA.validate({"help": "no", "where": "front"})) == ["where", "help"]


def test_unknown_feature_names_the_feature_and_the_known_ones():
    with pytest.raises(SchemaError, match="unknown feature 'mood' for toy; features are: where, help"):
        SCHEMA.validate({"where": "front", "help": "no", "mood": "happy"})


def test_unknown_value_names_the_feature_and_the_allowed_values():
    with pytest.raises(SchemaError, match="feature 'help' has no value 'maybe'; allowed: yes, no"):
        SCHEMA.validate({"where": "front", "help": "maybe"})


def test_missing_feature_is_named():
    with pytest.raises(SchemaError, match="lacks feature.*help"):
        SCHEMA.validate({"where": "front"})


def test_unknown_behavior_lists_the_behaviors():
    with pytest.raises(SchemaError, match="behaviors are: go, stay"):
        SCHEMA.check_behavior("dance")


def test_one_hot_encoding_sets_exactly_one_column_per_feature():
    X = SCHEMA.encode([{"where": "at_user", "help": "yes"}, {"where": "front", "help": "no"}])
    assert SCHEMA.onehot_names == ("where=front", "where=at_user", "help=yes", "help=no")
    np.testing.assert_array_equal(X, [[0, 1, 1, 0], [1, 0, 0, 1]])


def test_all_states_enumerates_the_product():
    assert len(list(SCHEMA.all_states())) == 4


def test_help_queue_puts_the_longest_waiting_first():
    users = (PlayerState("a", "A", None, 9.0, (0, 1)), PlayerState("b", "B", None, None, (1, 1)),
             PlayerState("c", "C", None, 3.0, (2, 1)))
    world = WorldState(10.0, RobotState(None, (0, 0)), users)
    assert world.help_queue == ("c", "a")
    assert world.player("b").help_requested is False


def test_a_state_reads_as_its_values_phrases_in_schema_order():
    schema = Schema("toy", 1, (Feature("where", ("front", "at_user"), labels={"at_user": "at a resident's seat"}),
                               Feature("help", ("not_requested", "requested"),
                                       labels={"requested": "someone is asking for help"})), ("go",))
    assert schema.sentence({"help": "requested", "where": "at_user"}) == \
        "At a resident's seat · someone is asking for help"
    assert schema.sentence({"where": "front", "help": "not_requested"}) == "Where: front · help: not requested"  # the fallback


def test_a_label_for_a_value_the_feature_lacks_is_refused():
    with pytest.raises(ValueError, match="feature 'help' labels value.* maybe"):
        Feature("help", ("yes", "no"), labels={"maybe": "perhaps"})


def test_labels_are_presentation_not_identity():
    assert Feature("help", ("yes", "no"), labels={"yes": "asking"}) == Feature("help", ("yes", "no"))
    assert "labels" not in str(SCHEMA.to_dict())


def test_every_value_of_the_shipped_activities_has_its_own_phrase(registry):
    for name in registry.activity_names:
        for feature in registry.activity(name).schema.features:
            assert set(feature.labels) == set(feature.values), f"{name}: {feature.name}"
