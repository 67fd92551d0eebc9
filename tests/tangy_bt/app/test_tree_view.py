"""The tree drawn for a page: every node's status in colour and in words, a stochastic
selector's draw on its children's edges, names escaped."""

from __future__ import annotations

import re

from tangy_bt.app.tree_view import COLOURS, tree_html

TREE = {"name": "Act", "type": "Selector", "status": "RUNNING", "children": [
    {"name": "Choose <b>", "type": "StochasticSelector", "status": "RUNNING", "current": "joke",
     "distribution": {"joke": 0.75, "call": 0.25}, "children": [
         {"name": "call", "type": "ExecuteBehavior", "status": "INVALID", "children": []},
         {"name": "joke", "type": "ExecuteBehavior", "status": "RUNNING", "children": []}]},
    {"name": "Stop?", "type": "Check", "status": "FAILURE", "children": []}]}


def test_each_node_says_its_status_and_a_draw_its_probability():
    drawn = tree_html(TREE)
    labels = re.findall(r'role="treeitem" aria-label="([^"]*)"', drawn)
    assert labels == ["Act: running", "Choose &lt;b&gt;: running", "call: waiting, drawn with 25%",
                      "joke: running, drawn with 75%", "Stop?: no"]
    assert "75% chosen" in drawn and "25% chosen" not in drawn
    assert f'color:{COLOURS["FAILURE"]}" title="Check">Stop?' in drawn and "<b>" not in drawn


def test_behaviors_are_named_by_their_labels_and_nothing_that_did_not_go_ahead_is_red_or_failed():
    """A caregiver read the emergency-stop branch, red and "failed" in a game nobody stopped, as a
    broken stop; and the panel spoke py_trees' class names and behavior ids."""
    guard = {"name": "Emergency stop", "type": "Sequence", "status": "FAILURE", "children": [
        {"name": "Emergency stop?", "type": "CheckBlackboardVariableValue", "status": "FAILURE", "children": []}]}
    drawn = tree_html({**TREE, "children": [*TREE["children"], guard]}, labels={"joke": "Tell a joke"})
    labels = re.findall(r'role="treeitem" aria-label="([^"]*)"', drawn)
    assert "Tell a joke: running, drawn with 75%" in labels
    assert "Emergency stop: not now" in labels and "Emergency stop?: no" in labels
    r, g, b = (int(COLOURS["FAILURE"][i:i + 2], 16) for i in (1, 3, 5))
    assert "failed" not in drawn and r - max(g, b) < 64  # not red
    assert ">CheckBlackboardVariableValue" not in drawn and 'title="CheckBlackboardVariableValue"' in drawn


def test_no_tree_yet_is_said():
    assert "has not ticked yet" in tree_html(None)


def test_the_last_interruption_is_said_with_its_reason():
    drawn = tree_html(TREE, {"t": 83.2, "type": "interrupted", "name": "tell_joke", "reason": "a <help> request"})
    assert "Last interrupted: tell_joke at 1:23 (a &lt;help&gt; request)" in drawn
    said = tree_html(TREE, {"t": 83.2, "type": "interrupted", "name": "tell_joke", "reason": "emergency stop"},
                     labels={"tell_joke": "Tell a joke"})
    assert "Last interrupted: Tell a joke at 1:23 (the emergency stop is on)" in said
