"""Simulated players: the people of a simulated room, provided by the activity.

They are part of the simulation, not of the activity API a real deployment needs: an
activity that can be simulated returns a :class:`SimulatedGroup` from
``Activity.simulated_group``; the simulated room seats it and tells it what the robot does,
and the activity's own simulated sensors read what it shows. A teacher stages scenarios on it.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from tangy_bt.activity import Game, Player
from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError

if TYPE_CHECKING:
    from tangy_bt.sim.simulated_room import SimulatedRoom


@dataclass(frozen=True)
class Scenario:
    """A situation a teacher can stage: what it does, in words the teacher reads, and whether
    it is about one player (``stage raise_hand p1``) or the whole group (``stage nobody_answers``).

    The teaching prompt and the app's Teach page ask for a player only for a scenario that
    takes one, and :meth:`SimulatedGroup.check_scenario` refuses a player given to a group
    scenario, so a group scenario never has to ignore one.
    """

    description: str
    takes_player: bool = True
    label: str = ""
    """The words on the Teach page's button for it (empty: the name's own words, "press_help" →
    "Press help"), for a name that reads as code ("mark_uncalled") or says too little."""

    def title(self, name: str) -> str:
        """The Teach button's words and the prompt's: ``label``, else the scenario's name in words."""
        return self.label or name.replace("_", " ").capitalize()


class SimulatedGroup(abc.ABC):
    """Everyone in the simulated room for one game."""

    #: Scenarios a teacher can stage, by name.
    scenarios: Mapping[str, Scenario] = {}

    @abc.abstractmethod
    def take_seats(self, room: SimulatedRoom) -> Sequence[Player]:
        """Make the simulated person for each of ``room.people`` (the facility's residents, or
        default names; ids, names, seats and positions); returns them as seated."""

    def join(self, game: Game) -> None:
        """The game has been set up (cards dealt, questions chosen), in a game and in a teaching
        session alike."""

    def robot_started(self, command: Command) -> None:
        """The robot began ``command`` (the residents hear the first words)."""

    def robot_completed(self, command: Command) -> None:
        """The robot finished ``command``: the residents react."""

    def robot_interrupted(self, command: Command) -> None:
        """The robot stopped during ``command``."""

    def stage(self, scenario: str, user: str | None = None) -> None:
        """Set up a teaching scenario (a player presses help, hides the card, ...).

        The teaching session has checked both with :meth:`check_scenario` first: ``scenario``
        is one of :attr:`scenarios`, and ``user`` is a seated player's id when the scenario
        takes a player, else None. Raise :class:`TangyError` when the game is not in a state
        the scenario can be staged in ("ask a question first").
        """
        raise TangyError(f"this activity has no scenario {scenario!r} to stage")

    def check_scenario(self, scenario: str, user: str | None, players: Sequence[Player]) -> str | None:
        """The player a scenario applies to (None for a group scenario), or a one-line error
        naming the choices: an unknown scenario, a missing or unknown player, or a player given
        to a scenario for the whole group."""
        if scenario not in self.scenarios:
            raise TangyError(f"no scenario {scenario!r}; scenarios: {', '.join(self.scenarios)}")
        if not self.scenarios[scenario].takes_player:
            if user is not None:
                raise TangyError(f"scenario {scenario} is for the whole group: stage it without a player")
            return None
        ids = [p.id for p in players]
        if user is None or user not in ids:
            raise TangyError(f"scenario {scenario} needs a player: one of {', '.join(ids)}")
        return user
