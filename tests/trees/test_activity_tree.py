from __future__ import annotations

import numpy as np
import py_trees
import pytest
from tangy_trees.activity_tree import create_facilitation_root

from tangy_bt.nodes.execute_behavior import ExecuteBehavior
from tangy_bt.nodes.stochastic_selector import StochasticSelector


def build(bingo):
    return create_facilitation_root(bingo, policy=lambda s: {"greet": 1.0}, rng=np.random.default_rng(0))


def test_the_tree_builds_and_renders_without_a_robot(bingo):
    text = py_trees.display.unicode_tree(build(bingo))
    assert text.index("Emergency stop") < text.index("Game over?") < text.index("Paused") < text.index("Facilitate")


def test_the_selector_has_one_leaf_per_schema_behavior(bingo):
    root = build(bingo)
    selectors = [n for n in root.iterate() if isinstance(n, StochasticSelector)]
    assert len(selectors) == 1
    leaves = selectors[0].children
    assert all(isinstance(leaf, ExecuteBehavior) for leaf in leaves)
    assert tuple(leaf.name for leaf in leaves) == bingo.schema.behaviors


def test_setup_without_the_robot_names_what_is_missing(bingo):
    tree = py_trees.trees.BehaviourTree(build(bingo))
    with pytest.raises(KeyError, match="needs tree.setup\\(robot=...\\)"):
        tree.setup(game=None, events=None)


def test_the_dot_drawing_names_the_root_plainly_and_draws_the_selector_as_a_selector(bingo):
    import pydot

    dot = py_trees.display.dot_tree(build(bingo)).to_string()
    graph = pydot.graph_from_dot_data(dot)[0]
    names = [n.get_name().strip('"') for n in graph.get_nodes()]
    assert "Tangy facilitates bingo" in names and not any(":" in n for n in names)  # no port syntax for Graphviz
    selector = next(n for n in graph.get_nodes() if n.get_name().strip('"') == "Facilitate (learned policy)")
    assert selector.get("shape") == "octagon"
    assert "function" not in (selector.get("label") or "")
