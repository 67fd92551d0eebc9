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
    assert labels == ["Act: running", "Choose &lt;b&gt;: running", "call: not ticked, drawn with 25%",
                      "joke: running, drawn with 75%", "Stop?: failed"]
    assert "75% chosen" in drawn and "25% chosen" not in drawn
    assert f'color:{COLOURS["FAILURE"]}">Stop?' in drawn and "<b>" not in drawn


def test_no_tree_yet_is_said():
    assert "has not ticked yet" in tree_html(None)


def test_the_last_interruption_is_said_with_its_reason():
    drawn = tree_html(TREE, {"t": 83.2, "type": "interrupted", "name": "tell_joke", "reason": "a <help> request"})
    assert "Last interrupted: tell_joke at 1:23 (a &lt;help&gt; request)" in drawn
