"""One tree in the activity's words: the same tree scikit-learn fitted, phrased for caregivers."""

from __future__ import annotations

import re

from tangy_bt.learning.policy import ActivityPolicy
from tangy_bt.learning.tree_words import leaf_words, tree_dot_in_words


def test_choices_under_five_percent_are_one_rarely_line():
    assert leaf_words({"greet": 0.9, "joke": 0.06, "call": 0.03, "wave": 0.01, "none": 0.0},
                      {"greet": "Greet", "joke": "Tell a joke", "call": "Call", "wave": "Wave"}) == \
        ["Greet: 90%", "Tell a joke: 6%", "rarely: Call, Wave"]


def test_following_the_words_reaches_the_leaf_scikit_learn_reaches(bingo):
    policy = ActivityPolicy(bingo.schema).fit(bingo.default_demonstrations())
    labels = {b.name: b.label for b in bingo.behaviors()}
    dot = tree_dot_in_words(policy, 3, labels)
    assert "gini" not in dot and "<=" not in dot and "card=" not in dot
    nodes = dict(re.findall(r'^(\d+) \[label="((?:[^"\\]|\\.)*)"', dot, re.M))
    edges = {(a, answer): b for a, b, answer in re.findall(r'^(\d+) -> (\d+) \[label="(yes|no)"\]', dot, re.M)}
    tree = policy.forest_.estimators_[3]
    for state, _, _ in bingo.default_demonstrations().canonical():
        phrases = {f.label(state[f.name]).lower() for f in bingo.schema.features}
        node = "0"
        while (node, "yes") in edges:
            node = edges[(node, "yes" if nodes[node][:-1].lower() in phrases else "no")]
        assert int(node) == tree.apply(bingo.schema.encode([state]))[0]
