"""What the two deciding composites (learned and teleoperated) share."""

from __future__ import annotations

import py_trees
from py_trees.common import Status


def start_fresh(composite: py_trees.composites.Composite) -> None:
    """A new choice: stale children from the last one are stopped and nothing is current."""
    for child in composite.children:
        if child.status != Status.INVALID:
            child.stop(Status.INVALID)
    composite.current_child = None


def room_changed(child: py_trees.behaviour.Behaviour | None) -> bool:
    """The running child is interruptible and something the game watches has changed."""
    check = getattr(child, "room_changed", None)
    return bool(child is not None and child.status == Status.RUNNING and check is not None and check())
