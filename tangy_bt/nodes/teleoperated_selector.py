"""The teacher's selector: ticks the behavior the teacher commanded (paper Sect. 3.1.1).

It replaces the StochasticSelector in the same tree, so the robot perceives, builds W and
executes behaviors exactly as when it facilitates. With no command pending it stays RUNNING,
waiting for the teacher.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import py_trees
from py_trees.common import Access, Status

from tangy_bt.errors import TangyError
from tangy_bt.learning.decision import Decision, DecisionSource
from tangy_bt.nodes import DECISION, STATE
from tangy_bt.nodes.choosing import start_fresh


class TeleoperatedSelector(py_trees.composites.Composite):
    def __init__(self, name: str, *, children: Sequence[py_trees.behaviour.Behaviour] | None = None,
                 state_key: str = STATE) -> None:
        super().__init__(name, children)
        self.state_key = state_key
        self.blackboard = self.attach_blackboard_client(name)
        self.blackboard.register_key(key=state_key, access=Access.READ)
        self.blackboard.register_key(key=DECISION, access=Access.WRITE)
        self.pending: str | None = None
        self.pending_user: str | None = None

    def request(self, behavior: str, user: str | None = None) -> None:
        """The teacher's command, and for a behavior that goes to a player whom (else the one
        who has waited longest); carried out from the next tick."""
        names = [c.name for c in self.children]
        if behavior not in names:
            raise TangyError(f"the robot has no behavior {behavior!r}; behaviors: {', '.join(names)}")
        self.pending, self.pending_user = behavior, user

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            start_fresh(self)
            self.initialise()
        if self.current_child is None:
            if self.pending is None:
                self.status = Status.RUNNING  # waiting for the teacher
                yield self
                return
            self.current_child = next(c for c in self.children if c.name == self.pending)
            self.pending = None
            self.blackboard.set(DECISION, Decision(self.current_child.name, self.blackboard.get(self.state_key),
                                                   None, DecisionSource.TEACHER, to=self.pending_user))
            self.pending_user = None
        child = self.current_child
        yield from child.tick()
        if child.status == Status.RUNNING:
            self.status = Status.RUNNING
        else:
            self.stop(child.status)
        yield self
