"""A simulated activity room (paper Fig. 2): the robot at the front, residents at tables.

The room holds ground truth the real robot would have to sense: where the robot is, who sits
where, which help buttons are lit, what a card looks like up close. Simulated sensor drivers
read it; simulated executors change it, moving the base only through the safety limits.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from tangy_bt.activity import Participant
from tangy_bt.clock import Clock
from tangy_bt.world import Position

FRONT: Position = (0.0, 0.0)
SEATS_PER_TABLE_ROW = 6
SEAT_SPACING = 1.2  # m between neighbours
FIRST_ROW = 2.5  # m from the front
ROW_SPACING = 1.6
APPROACH = 0.7  # the robot stops this far in front of a seat
AT_TOLERANCE = 0.05

MotionObserver = Callable[[float, Position, Position], None]


@dataclass
class Console:
    """The facilitator's controls: an emergency stop and a pause."""

    estop: bool = False
    paused: bool = False


def seat_positions(count: int) -> list[Position]:
    """Seats in rows of six facing the front, each row centred on the robot's position."""
    seats = []
    for i in range(count):
        row, col = divmod(i, SEATS_PER_TABLE_ROW)
        in_row = min(SEATS_PER_TABLE_ROW, count - row * SEATS_PER_TABLE_ROW)
        x = (col - (in_row - 1) / 2) * SEAT_SPACING
        seats.append((round(x, 3), FIRST_ROW + row * ROW_SPACING))
    return seats


class SimRoom:
    def __init__(self, clock: Clock, seats: int) -> None:
        self.clock = clock
        self.seats = seat_positions(seats)
        self.participants: list[Participant] = []
        self.robot_position: Position = FRONT
        self.help_since: dict[str, float] = {}
        self.tablet = ""
        self.console = Console()
        self.motion_observers: list[MotionObserver] = []

    def seat(self, participant: Participant) -> None:
        self.participants.append(participant)

    def participant(self, user_id: str) -> Participant:
        for p in self.participants:
            if p.id == user_id:
                return p
        raise KeyError(user_id)

    def approach_point(self, user_id: str) -> Position:
        x, y = self.participant(user_id).position
        return (x, y - APPROACH)

    def move_robot(self, position: Position) -> None:
        before = self.robot_position
        self.robot_position = position
        for observe in self.motion_observers:
            observe(self.clock.now(), before, position)

    def user_at_robot(self) -> Participant | None:
        for p in self.participants:
            if math.dist(self.approach_point(p.id), self.robot_position) <= AT_TOLERANCE:
                return p
        return None

    def press_help(self, user_id: str) -> None:
        self.help_since.setdefault(user_id, self.clock.now())

    def clear_help(self, user_id: str) -> None:
        self.help_since.pop(user_id, None)
