"""The simulated room seats the facility's residents by name and seat."""

from __future__ import annotations

import numpy as np
import pytest

from tangy_bt.errors import TangyError
from tangy_bt.registry import load_plugins
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.clock import SimClock
from tangy_bt.runtime.environment import EnvironmentRequest
from tangy_bt.sim.simulated_room import DEFAULT_NAMES, seat_positions, simulated_room


def room(activity: str, residents=None, players: int = 6):
    chosen = load_plugins().activity(activity)
    return simulated_room(EnvironmentRequest(chosen, players, np.random.default_rng(0), SimClock(),
                                             residents=residents))


@pytest.mark.parametrize("activity", ["bingo", "trivia"])
def test_every_activity_seats_the_residents_given(activity):
    seated = room(activity, [RosterEntry("Ada", 3), RosterEntry("Bert", 8), RosterEntry("Cleo", 1)]).players()
    positions = seat_positions(8)
    assert [(p.id, p.name, p.seat) for p in seated] == [("p1", "Ada", 3), ("p2", "Bert", 8), ("p3", "Cleo", 1)]
    assert [p.position for p in seated] == [positions[2], positions[7], positions[0]]


def test_without_a_list_the_room_has_default_names_in_seats_one_on():
    seated = room("bingo", players=4).players()
    assert [(p.name, p.seat) for p in seated] == [(DEFAULT_NAMES[i], i + 1) for i in range(4)]


def test_a_seat_beyond_the_room_is_one_line():
    with pytest.raises(TangyError, match="seat 40: the simulated room has seats 1 to 24"):
        room("bingo", [RosterEntry("Ada", 40)])
