"""Guards for the higher-priority branches that preempt facilitation."""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.common import Status

from tangy_bt.nodes.setup_args import require


class GameFinished(py_trees.behaviour.Behaviour):
    """SUCCESS once the activity is over, which ends the tree."""

    def __init__(self, name: str = "Game over?") -> None:
        super().__init__(name=name)
        self.game: Any = None

    def setup(self, **kwargs: Any) -> None:
        self.game = require(kwargs, "game", self.name)

    def update(self) -> Status:
        return Status.SUCCESS if self.game.finished else Status.FAILURE
