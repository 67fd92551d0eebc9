"""Sense → W: sensor drivers fill the blackboard, then W and its features are built from it."""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.common import Access, Status

from tangy_bt.activity import Activity, Game
from tangy_bt.nodes import STATE, WORLD, percept_key
from tangy_bt.nodes.setup_args import require
from tangy_bt.world import RobotState, UserState, WorldState


class SensorToBlackboard(py_trees.behaviour.Behaviour):
    """Copies one sensor driver's latest reading to ``/tangy/percepts/<percept>``."""

    def __init__(self, percept: str) -> None:
        super().__init__(name=f"Sense {percept}")
        self.percept = percept
        self.key = percept_key(percept)
        self.blackboard = self.attach_blackboard_client(self.name)
        self.blackboard.register_key(key=self.key, access=Access.WRITE)
        self.sensor: Any = None

    def setup(self, **kwargs: Any) -> None:
        robot = require(kwargs, "robot", self.name)
        self.sensor = robot.sensors[self.percept]

    def update(self) -> Status:
        self.blackboard.set(self.key, self.sensor.read())
        return Status.SUCCESS


class BuildWorldState(py_trees.behaviour.Behaviour):
    """Identification of world-state parameters (Sect. 3.2.1): percepts → W → features."""

    def __init__(self, activity: Activity) -> None:
        super().__init__(name="Build world state")
        self.activity = activity
        self.blackboard = self.attach_blackboard_client(self.name)
        for percept in ("robot_location", "help_requests", "user_view"):
            self.blackboard.register_key(key=percept_key(percept), access=Access.READ)
        self.blackboard.register_key(key=WORLD, access=Access.WRITE)
        self.blackboard.register_key(key=STATE, access=Access.WRITE)
        self.robot: Any = None
        self.game: Game | None = None

    def setup(self, **kwargs: Any) -> None:
        self.robot = require(kwargs, "robot", self.name)
        self.game = require(kwargs, "game", self.name)

    def update(self) -> Status:
        assert self.game is not None
        location = self.blackboard.get(percept_key("robot_location"))
        help_since = self.blackboard.get(percept_key("help_requests"))
        in_view = self.blackboard.get(percept_key("user_view"))
        users = []
        for p in self.game.participants:
            seen = in_view.get(p.id)
            users.append(UserState(
                id=p.id, name=p.name,
                activity_state=seen[0] if seen else None,
                help_since=help_since.get(p.id),
                position=p.position,
                details=seen[1] if seen else {},
            ))
        world = WorldState(
            t=self.robot.clock.now(),
            robot=RobotState(self.robot.behavior, location["position"], location["user"]),
            users=tuple(users),
            activity=self.game.activity_state(),
        )
        self.game.observe(world)
        self.blackboard.set(WORLD, world)
        self.blackboard.set(STATE, self.activity.schema.validate(self.activity.features(world)))
        return Status.SUCCESS
