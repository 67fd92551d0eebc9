"""The behavior tree as JSON: what any viewer (the app's tree panel, a replay, a script) needs
to draw it, with no py_trees and no Qt. A snapshot (documented in docs/architecture.md, "Tree
snapshots") is nested nodes:

    {"name": "Act", "type": "Selector", "status": "RUNNING", "children": [...]}

and a stochastic selector also has ``"distribution"`` (behavior → probability, of its last
draw) and ``"current"`` (the child it runs). Statuses are py_trees' names (``INVALID``,
``RUNNING``, ``SUCCESS``, ``FAILURE``).

:func:`snapshot` gives one of a live tree. In a session record a full snapshot after every
change would outweigh the events eight times over, so :class:`TreeSnapshots` writes the
tree's shape once and then, only when something changed, one letter per node's status (nodes
in pre-order) and the stochastic selectors' current child (and distribution, when it changed);
:func:`expand` turns such a line back into a snapshot. It compares a cheap signature after each
tick and does nothing more when the tree is as it was (bench/sessions.py measures the cost).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from operator import attrgetter
from typing import Any

import py_trees

from tangy_bt.learning.decision import Decision
from tangy_bt.nodes import DECISION
from tangy_bt.nodes.stochastic_selector import StochasticSelector

Snapshot = dict[str, Any]
Node = py_trees.behaviour.Behaviour
LETTERS = {"INVALID": "I", "RUNNING": "R", "SUCCESS": "S", "FAILURE": "F"}
STATUSES = {letter: name for name, letter in LETTERS.items()}
_STATUS, _CURRENT = attrgetter("status"), attrgetter("current_child")


def _preorder(node: Node) -> Iterator[Node]:
    yield node
    for child in node.children:
        yield from _preorder(child)


def _decision_key(node: StochasticSelector) -> str:
    """Where the selector's client keeps its last draw on the (process-global) blackboard."""
    client = node.blackboard
    absolute = py_trees.blackboard.Blackboard.absolute_name(client.namespace, DECISION)
    return client.remappings.get(absolute, absolute)


def _decision(node: StochasticSelector, key: str | None = None) -> Decision | None:
    """The last draw, read from the blackboard's storage: a client's ``get`` costs more than a
    tick's worth of everything else here."""
    return py_trees.blackboard.Blackboard.storage.get(key or _decision_key(node))


def _distribution(decision: Decision | None) -> dict[str, float] | None:
    return dict(decision.distribution) if decision is not None and decision.distribution is not None else None


def _current(node: StochasticSelector) -> str | None:
    return node.current_child.name if node.current_child is not None else None


def snapshot(node: Node) -> Snapshot:
    """``node`` and everything under it, now."""
    found: Snapshot = {"name": node.name, "type": type(node).__name__, "status": node.status.name,
                       "children": [snapshot(child) for child in node.children]}
    if isinstance(node, StochasticSelector):
        found["distribution"] = _distribution(_decision(node))
        found["current"] = _current(node)
    return found


def shape(node: Node) -> Snapshot:
    """The tree's nodes without their state: written once per session."""
    return {"name": node.name, "type": type(node).__name__, "children": [shape(child) for child in node.children]}


def expand(tree_shape: Snapshot, status: str, selectors: dict[str, dict[str, Any]]) -> Snapshot:
    """A recorded change as a snapshot. ``selectors`` is keyed by the node's pre-order index and
    must carry each selector's distribution (a replay carries the last one forward)."""
    position = iter(range(len(status)))

    def build(node: Snapshot) -> Snapshot:
        index = next(position)
        found = {"name": node["name"], "type": node["type"], "status": STATUSES[status[index]]}
        found["children"] = [build(child) for child in node["children"]]
        if str(index) in selectors:
            found.update(selectors[str(index)])
        return found

    return build(tree_shape)


Selectors = dict[str, dict[str, Any]]


def carry(carried: Mapping[str, Mapping[str, Any]], selectors: Mapping[str, Mapping[str, Any]]) -> Selectors:
    """The selectors after a tree line: each one's distribution carried forward from the line
    that last gave it (a line gives it only when it changed). A new dict: ``carried`` is kept."""
    after = {index: dict(entry) for index, entry in carried.items()}
    for index, entry in selectors.items():
        after.setdefault(index, {"distribution": None}).update(entry)
    return after


def replay(tree_shape: Snapshot, changes: Iterable[Mapping[str, Any]]) -> Iterator[tuple[float, Snapshot]]:
    """A session record's tree lines as ``(t, snapshot)``: what a replay shows at each moment."""
    carried: Selectors = {}
    for change in changes:
        carried = carry(carried, change["selectors"])
        yield change["t"], expand(tree_shape, change["status"], carried)


class TreeSnapshots:
    """A post-tick handler: ``write_shape`` gets the shape on the first tick, ``write_change``
    the statuses and selectors each time they changed."""

    def __init__(self, write_shape: Callable[[Snapshot], None], write_change: Callable[[dict[str, Any]], None]) -> None:
        self.write_shape = write_shape
        self.write_change = write_change
        self._nodes: list[Node] | None = None
        self._selectors: list[tuple[int, StochasticSelector, str]] = []
        self._decisions: dict[int, dict[str, Any] | None] = {}
        self._last: tuple[Any, ...] | None = None
        self._distributions: dict[int, dict[str, float] | None] = {}

    def __call__(self, tree: py_trees.trees.BehaviourTree) -> None:
        if self._nodes is None:
            self._nodes = list(_preorder(tree.root))
            self._selectors = [(i, n, _decision_key(n)) for i, n in enumerate(self._nodes)
                               if isinstance(n, StochasticSelector)]
            self.write_shape(shape(tree.root))
        # map and attrgetter stay in C: this runs every tick, and the tree rarely changes
        signature = (*map(_STATUS, self._nodes), *(_CURRENT(node) for _, node, _ in self._selectors))
        if signature == self._last:
            return
        self._last = signature
        selectors: dict[str, dict[str, Any]] = {}
        for index, node, key in self._selectors:
            selectors[str(index)] = entry = {"current": _current(node)}
            decision = _decision(node, key)
            if decision is not self._decisions.get(index):  # a new draw: a new dict on the blackboard
                self._decisions[index] = decision
                distribution = _distribution(decision)
                if distribution != self._distributions.get(index):
                    self._distributions[index] = entry["distribution"] = distribution
        self.write_change({"status": "".join(LETTERS[node.status.name] for node in self._nodes),
                           "selectors": selectors})
