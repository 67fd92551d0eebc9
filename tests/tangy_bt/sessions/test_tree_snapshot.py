"""The behavior tree as JSON: the documented shape from a live tree, and a session record's
compact tree lines expanding back to exactly the snapshots the live tree gave."""

from __future__ import annotations

import numpy as np
import py_trees

from tangy_bt.nodes import STATE
from tangy_bt.nodes.stochastic_selector import StochasticSelector
from tangy_bt.runtime.session import Session, SessionSettings
from tangy_bt.sessions.tree_snapshot import TreeSnapshots, replay, snapshot


def test_a_snapshot_names_each_node_its_type_status_and_the_selectors_distribution():
    writer = py_trees.blackboard.Client(name="test")
    writer.register_key(key=STATE, access=py_trees.common.Access.WRITE)
    writer.set(STATE, {"x": "1"})
    selector = StochasticSelector("Choose", policy=lambda state: {"a": 0.0, "b": 1.0}, rng=np.random.default_rng(0),
                                  children=[py_trees.behaviours.Success("a"), py_trees.behaviours.Running("b")])
    root = py_trees.composites.Sequence("Root", memory=False, children=[py_trees.behaviours.Success("first"), selector])
    root.tick_once()
    assert snapshot(root) == {
        "name": "Root", "type": "Sequence", "status": "RUNNING", "children": [
            {"name": "first", "type": "Success", "status": "SUCCESS", "children": []},
            {"name": "Choose", "type": "StochasticSelector", "status": "RUNNING",
             "distribution": {"a": 0.0, "b": 1.0}, "current": "b", "children": [
                 {"name": "a", "type": "Success", "status": "INVALID", "children": []},
                 {"name": "b", "type": "Running", "status": "RUNNING", "children": []}]}]}


def test_recorded_tree_lines_replay_as_the_live_snapshots(bingo, registry, table3_policy):
    with Session(bingo, table3_policy, registry, SessionSettings(seed=4)) as session:
        shapes, changes, live = [], [], []

        def change(line):
            changes.append({"t": session.clock.now(), **line})
            live.append(snapshot(session.tree.root))

        session.tree.add_post_tick_handler(TreeSnapshots(shapes.append, change))
        session.run()
    replayed = [tree for _, tree in replay(shapes[0], changes)]
    assert len(shapes) == 1 and len(changes) > 50
    assert replayed == live
    assert all(a != b for a, b in zip(live, live[1:]))  # a line only when something changed
