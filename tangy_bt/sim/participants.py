"""Simulated participants: the people of a simulated room, provided by the activity.

They are part of the simulation, not of the activity API a real deployment needs: an
activity that can be simulated returns a :class:`SimulatedGroup` from
``Activity.simulated_group``; the simulated room seats it and tells it what the robot does,
and the activity's own simulated sensors read what it shows. A teacher stages scenarios on it.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from tangy_bt.activity import Game, Player
from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError

if TYPE_CHECKING:
    from tangy_bt.sim.room import SimRoom


class SimulatedGroup(abc.ABC):
    """Everyone in the simulated room for one game."""

    #: Scenarios a teacher can stage, by name, with what each does.
    scenarios: Mapping[str, str] = {}

    @abc.abstractmethod
    def take_seats(self, room: SimRoom) -> Sequence[Player]:
        """Make the simulated person for each of ``room.people`` (the facility's residents, or
        default names; ids, names, seats and positions); returns them as seated."""

    def join(self, game: Game) -> None:
        """The game has been set up (cards dealt, questions chosen)."""

    def robot_started(self, command: Command) -> None:
        """The robot began ``command`` (the residents hear the first words)."""

    def robot_completed(self, command: Command) -> None:
        """The robot finished ``command``: the residents react."""

    def robot_interrupted(self, command: Command) -> None:
        """The robot stopped during ``command``."""

    def stage(self, scenario: str, user: str | None = None) -> None:
        """Set up a teaching scenario (a player presses help, hides the card, ...)."""
        raise TangyError(f"this activity has no scenario {scenario!r} to stage")

    def check_scenario(self, scenario: str, user: str | None, players: Sequence[Player]) -> str:
        """The player a per-player scenario applies to, or a one-line error naming the choices."""
        if scenario not in self.scenarios:
            raise TangyError(f"no scenario {scenario!r}; scenarios: {', '.join(self.scenarios)}")
        ids = [p.id for p in players]
        if user is None or user not in ids:
            raise TangyError(f"scenario {scenario} needs a player: one of {', '.join(ids)}")
        return user
