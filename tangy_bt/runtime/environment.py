"""The environment a session runs against: the simulated room, or a real room with a robot.

Like bullet3's ``robot_base.py`` for sim and real robots, the session only talks to this
interface. An environment knows who is in the room and where the named places are, and hears
what the robot does; its sensor and executor drivers (plugins) read and move the rest. A
hardware environment (a ROS bridge, say) registers with ``tangy_register_environments`` and is
chosen with ``tangy run ... --environment NAME``.

Stopping is part of the contract (:mod:`tangy_bt.runtime.stopping`): ``stop``, ``release``,
``pause`` and ``resume`` each return a :class:`~tangy_bt.runtime.stopping.Confirmation`. They
are called from another thread than the tree's (the app's stop endpoint) and must act at once
without waiting for a tick. An environment written before them still runs, but its stops are
reported as not confirmed: nobody is told the robot stopped when nothing said so.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from tangy_bt.activity import Activity, Game, Player
from tangy_bt.behavior import Command
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.world import Position

if TYPE_CHECKING:
    import numpy as np

    from tangy_bt.navigation.floor_plan import FloorPlan
    from tangy_bt.runtime.clock import Clock


@dataclass(frozen=True)
class EnvironmentRequest:
    """What a session asks of an environment factory."""

    activity: Activity
    players: int
    rng: np.random.Generator
    clock: Clock
    #: Participants act only when a teacher stages something (teaching in simulation).
    staged: bool = False
    #: Who takes part, by name and seat (the facility's residents); None: ``players`` unnamed ones.
    residents: Sequence[RosterEntry] | None = None
    #: The activity room (walls, tables, seats, front); None: the 2-D room model without furniture.
    room: FloorPlan | None = None
    #: The robot's profile for a hardware environment (``--robot FILE``: a path or a parsed profile).
    robot: Any = None
    #: The facility's folder (its own room file, for a robot's room); None: no facility.
    facility: Path | None = None


class Environment(Protocol):
    """One room for one session. ``tangy_bt.sim.simulated_room.SimulatedRoom`` is the simulated one."""

    def players(self) -> Sequence[Player]:
        """Who takes part, at which seat (a hardware room reads the facility's roster)."""
        ...

    def place(self, name: str) -> Position:
        """Where a named place is: ``"front"``, or beside the seat of the player ``name``."""
        ...

    def begin(self, game: Game) -> None:
        """The game has been set up in this room."""
        ...

    def robot_started(self, command: Command) -> None: ...

    def robot_completed(self, command: Command) -> None: ...

    def robot_interrupted(self, command: Command) -> None: ...

    def close(self) -> None:
        """Release what the room holds (connections, devices)."""
        ...

    def stop(self) -> Confirmation:
        """Emergency stop, now, from any thread: set the room's stop switch (the console percept
        the tree holds on) and, on hardware, engage what halts the robot (motor power, a stop
        relay). Confirmed only when the room has really stopped."""
        ...

    def release(self) -> Confirmation:
        """Undo :meth:`stop`: the robot may move again when the tree decides so."""
        ...

    def pause(self) -> Confirmation:
        """Hold the activity (the console's pause switch); the robot holds still meanwhile."""
        ...

    def resume(self) -> Confirmation:
        """Undo :meth:`pause`."""
        ...

