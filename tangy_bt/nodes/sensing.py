"""Sense → W: sensor drivers fill the blackboard, then the game turns the percepts into W.

The core reads no percept itself except the robot's location (R) — each percept the
activity declares goes to its ``Game.world_state`` by name, so a percept the core has never
heard of (an answer buzzer, a microphone) reaches the world state like any other.
"""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.common import Access, Status

from tangy_bt.activity import CORE_PERCEPTS, Activity, Game
from tangy_bt.errors import PluginFault, SchemaError
from tangy_bt.nodes import STATE, WATCH, WORLD, percept_key
from tangy_bt.nodes.setup_args import require
from tangy_bt.world import RobotState


def all_percepts(activity: Activity) -> tuple[str, ...]:
    return tuple(dict.fromkeys([*CORE_PERCEPTS, *activity.percepts]))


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
        self.percepts = all_percepts(activity)
        self.blackboard = self.attach_blackboard_client(self.name)
        for percept in self.percepts:
            self.blackboard.register_key(key=percept_key(percept), access=Access.READ)
        for key in (WORLD, STATE, WATCH):
            self.blackboard.register_key(key=key, access=Access.WRITE)
        self.robot: Any = None
        self.game: Game | None = None

    def setup(self, **kwargs: Any) -> None:
        self.robot = require(kwargs, "robot", self.name)
        self.game = require(kwargs, "game", self.name)

    def update(self) -> Status:
        assert self.game is not None
        percepts = {p: self.blackboard.get(percept_key(p)) for p in self.percepts}
        location = percepts["robot_location"]
        robot = RobotState(self.robot.behavior, location["position"], location.get("user"), location.get("place"))
        world = self.game.world_state(self.robot.clock.now(), robot, percepts)
        self.game.observe(world)
        try:
            state = self.activity.schema.validate(self.activity.features(world))
        except SchemaError as exc:
            raise PluginFault(self.activity.name, f"its features() gave a world state outside its schema: {exc}") \
                from None
        self.blackboard.set(WORLD, world)
        self.blackboard.set(STATE, state)
        self.blackboard.set(WATCH, self.game.watch(world))
        return Status.SUCCESS
