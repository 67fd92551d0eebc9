"""Conditions for the higher-priority branches that preempt facilitation."""

from __future__ import annotations

import operator
from typing import Any

import py_trees
from py_trees.common import ComparisonExpression, Status

from tangy_bt.nodes import percept_key
from tangy_bt.nodes.setup_args import require


def console_flag(name: str, flag: str) -> py_trees.behaviour.Behaviour:
    """SUCCESS while the facilitator's console has ``flag`` (``estop`` or ``paused``) set."""
    return py_trees.behaviours.CheckBlackboardVariableValue(
        name=name,
        check=ComparisonExpression(variable=f"{percept_key('console')}.{flag}", value=True, operator=operator.eq),
    )


class GameFinished(py_trees.behaviour.Behaviour):
    """SUCCESS once the activity is over, which ends the tree."""

    def __init__(self, name: str = "Game over?") -> None:
        super().__init__(name=name)
        self.game: Any = None

    def setup(self, **kwargs: Any) -> None:
        self.game = require(kwargs, "game", self.name)

    def update(self) -> Status:
        return Status.SUCCESS if self.game.finished else Status.FAILURE
