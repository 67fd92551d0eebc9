"""A simulated activity room (paper Fig. 2): the robot at the front, residents at tables.

The room is the simulated :class:`~tangy_bt.runtime.environment.Environment`. It holds the
ground truth a real robot would have to sense — where the robot is, who sits where, which help
buttons are lit, what the tablet shows — which simulated sensor drivers read and simulated
executors change (the base only through the safety limits). The people in it come from the
activity (:class:`~tangy_bt.sim.players.SimulatedGroup`) and hear what the robot does.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

from tangy_bt.activity import Game, Player
from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.clock import Clock
from tangy_bt.runtime.environment import EnvironmentRequest
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.sim.players import SimulatedGroup
from tangy_bt.world import Console, Position

if TYPE_CHECKING:
    from tangy_bt.navigation.floor_plan import FloorPlan

FRONT: Position = (0.0, 0.0)
SEATS_PER_TABLE_ROW = 6
SEAT_SPACING = 1.2  # m between neighbours
FIRST_ROW = 2.5  # m from the front
ROW_SPACING = 1.6
APPROACH = 0.7  # the robot stops this far in front of a seat
AT_TOLERANCE = 0.15  # m: at a place (as far as a localised robot's estimate may be from the truth)

MAX_SEATS = 24  # four tables of six
#: Who sits in a simulated room when the facility has not listed its residents.
DEFAULT_NAMES = ("Margaret", "Harold", "Dorothy", "Walter", "Betty", "Frank",
                 "Joan", "Albert", "Irene", "George", "Edith", "Stanley")

MotionObserver = Callable[[float, Position, Position], None]


def seat_positions(count: int) -> list[Position]:
    """Seats in rows of six facing the front, each row centred on the robot's position."""
    seats = []
    for i in range(count):
        row, col = divmod(i, SEATS_PER_TABLE_ROW)
        in_row = min(SEATS_PER_TABLE_ROW, count - row * SEATS_PER_TABLE_ROW)
        x = (col - (in_row - 1) / 2) * SEAT_SPACING
        seats.append((round(x, 3), FIRST_ROW + row * ROW_SPACING))
    return seats


def default_residents(count: int) -> list[RosterEntry]:
    """``count`` residents with everyday names and seats 1, 2 ...: a facility that lists none
    still plays with people the transcript can name."""
    return [RosterEntry(DEFAULT_NAMES[i] if i < len(DEFAULT_NAMES) else f"Player {i + 1}", i + 1)
            for i in range(count)]


def seat_people(residents: Sequence[RosterEntry], plan: FloorPlan | None = None) -> list[Player]:
    """The people of the room in the roster's order (ids ``p1``, ``p2`` ...), each at the
    position of their seat number: the room file's seat, else rows of six from the front."""
    if plan is not None:
        return [Player(id=f"p{i + 1}", name=r.name, seat=r.seat, position=plan.seat(r.seat).at)
                for i, r in enumerate(residents)]
    highest = max(r.seat for r in residents)
    if highest > MAX_SEATS:
        raise TangyError(f"seat {highest}: the simulated room has seats 1 to {MAX_SEATS}")
    positions = seat_positions(highest)  # seats are unique, so there are at least as many as people
    return [Player(id=f"p{i + 1}", name=r.name, seat=r.seat, position=positions[r.seat - 1])
            for i, r in enumerate(residents)]


def place_pose(name: str, players: Sequence[Player], plan: FloorPlan | None = None) -> tuple[float, float, float]:
    """Where the robot stands for a place (``"front"`` or a player's id), and its heading there
    (radians): the room file's front and approach poses, else in front of the seat. A real room
    and the simulated one share it, so both send the robot to the same spots."""
    if name == "front":
        if plan is not None:
            return (*plan.front[:2], math.radians(plan.front[2]))
        return (*FRONT, math.radians(90.0))
    player = next((p for p in players if p.id == name), None)
    if player is None:
        raise KeyError(name)
    if plan is not None:
        from tangy_bt.navigation.planner import approach_pose

        x, y, heading = approach_pose(plan.seat(player.seat), plan)
        return (x, y, math.radians(heading))
    x, y = player.position
    return (x, y - APPROACH, math.radians(90.0))


def player_at(position: Position, players: Sequence[Player], plan: FloorPlan | None = None) -> Player | None:
    """Whose seat a robot at ``position`` stands at (within :data:`AT_TOLERANCE`)."""
    for p in players:
        if math.dist(place_pose(p.id, players, plan)[:2], position) <= AT_TOLERANCE:
            return p
    return None


def place_at(position: Position, plan: FloorPlan | None = None) -> str | None:
    """The named place at ``position`` (``"front"``), or None between places."""
    front = plan.front[:2] if plan is not None else FRONT
    return "front" if math.dist(front, position) <= AT_TOLERANCE else None


class SimulatedRoom:
    """``people`` are who the simulated group seats (``seats[i]`` is where ``people[i]`` sits):
    the facility's residents by name and seat, or default names in seats 1, 2, 3 ..."""

    #: What the simulation-only drivers look for (:func:`simulated_room_of`); a wrapper that
    #: forwards to this room has it too, a robot's environment does not.
    simulated = True

    def __init__(self, clock: Clock, people: Sequence[Player], group: SimulatedGroup,
                 plan: FloorPlan | None = None) -> None:
        self.clock = clock
        self.people = list(people)
        self.seats = [p.position for p in self.people]
        self.group = group
        #: The room's walls, tables and seats when a room file was given (``tangy run --room``).
        self.plan = plan
        self.front: Position = plan.front[:2] if plan is not None else FRONT
        self.robot_position: Position = self.front
        self.robot_heading = math.radians(plan.front[2]) if plan is not None else math.pi / 2
        #: Where the robot believes it is (x, y, heading) when a driver localises it; the robot's
        #: percept of its location comes from this, the cameras from where it really is.
        self.estimated_pose: tuple[float, float, float] | None = None
        #: Called with each base sample (``tangy run --trace``): t, true pose, estimated pose.
        self.trace: Callable[[float, tuple[float, float, float], tuple[float, float, float] | None], None] | None = None
        #: The laser's latest scan (a :class:`~tangy_bt.navigation.laser.Scan`), for the session record.
        self.last_scan: Any = None
        #: Who presses a help button, since when (the ``help_requests`` percept's drivers read it).
        self.help_since: dict[str, float] = {}
        self.tablet = ""
        self.console = Console()
        self.motion_observers: list[MotionObserver] = []
        #: People walking through the room (a test's scripted walker): ``position(t)`` or None.
        self.walkers: list[Any] = []
        self._players = list(group.take_seats(self))

    # the Environment interface --------------------------------------------------------
    def players(self) -> Sequence[Player]:
        return self._players

    def place(self, name: str) -> Position:
        return self.pose(name)[:2]

    def pose(self, name: str) -> tuple[float, float, float]:
        """Where the robot stands for a place, and its heading there (radians)."""
        return place_pose(name, self._players, self.plan)

    def begin(self, game: Game) -> None:
        self.group.join(game)

    def robot_started(self, command: Command) -> None:
        self.group.robot_started(command)

    def robot_completed(self, command: Command) -> None:
        self.group.robot_completed(command)

    def robot_interrupted(self, command: Command) -> None:
        self.group.robot_interrupted(command)

    def close(self) -> None:
        self.motion_observers.clear()

    # stopping: the simulated room's console switches are its ground truth, so setting one is
    # the room's whole part of a stop (the executors stop the motion and confirm their own)
    def stop(self) -> Confirmation:
        self.console.estop = True
        return Confirmation.yes()

    def release(self) -> Confirmation:
        self.console.estop = False
        return Confirmation.yes()

    def pause(self) -> Confirmation:
        self.console.paused = True
        return Confirmation.yes()

    def resume(self) -> Confirmation:
        self.console.paused = False
        return Confirmation.yes()

    # ground truth for the simulated drivers -------------------------------------------
    def player(self, user_id: str) -> Player:
        for p in self._players:
            if p.id == user_id:
                return p
        raise KeyError(user_id)

    def move_robot(self, position: Position) -> None:
        before = self.robot_position
        self.robot_position = position
        for observe in self.motion_observers:
            observe(self.clock.now(), before, position)

    def player_at_robot(self, position: Position | None = None) -> Player | None:
        """Whose seat the robot stands at: really (the default), or at ``position``."""
        return player_at(self.robot_position if position is None else position, self._players, self.plan)

    def place_at_robot(self, position: Position | None = None) -> str | None:
        return place_at(self.robot_position if position is None else position, self.plan)

    def localised_position(self) -> Position:
        """Where the robot's localisation puts it (the truth when nothing localises it)."""
        return self.estimated_pose[:2] if self.estimated_pose is not None else self.robot_position

    def walkers_at(self, t: float) -> list[Position]:
        """Where the walking people are at ``t`` (those in the room)."""
        return [p for p in (w.position(t) for w in self.walkers) if p is not None]

    def press_help(self, user_id: str) -> None:
        """A simulated player presses their help button (pressing again keeps the first time)."""
        self.help_since.setdefault(user_id, self.clock.now())

    def clear_help(self, user_id: str) -> None:
        """The player's help light goes off (they were helped, or changed their mind)."""
        self.help_since.pop(user_id, None)


def simulated_room(request: EnvironmentRequest) -> SimulatedRoom:
    """The simulated environment: the activity's simulated players, seated."""
    residents = request.residents or default_residents(request.players)
    people = seat_people(residents, request.room)
    group = request.activity.simulated_group(players=len(people), rng=request.rng, staged=request.staged)
    if group is None:
        raise TangyError(f"{request.activity.title} cannot be simulated: it provides no simulated players")
    return SimulatedRoom(request.clock, people, group, request.room)


@hookimpl
def tangy_register_environments(register: Callable[..., None]) -> None:
    """The simulated room is an environment plugin like any robot's (``--environment sim``)."""
    register(name="sim", factory=simulated_room)


def simulated_room_of(robot: Any, driver: str) -> Any:
    """The room a simulation-only driver (``driver``: ``SLOT=NAME``) reads or moves. Chosen on a
    robot (``--environment ros``) it would reach for what only the simulation has, mid-game; one
    line says so before the game starts instead."""
    if not getattr(robot.env, "simulated", False):
        raise TangyError(f"--driver {driver} works only in the simulated room (--environment sim): on a robot "
                         f"choose the slot's robot driver ({driver.partition('=')[0]}=ros) or another one "
                         "('tangy plugins' lists them)")
    return robot.env
