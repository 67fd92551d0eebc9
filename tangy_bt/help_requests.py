"""Help requests, the same in every activity: a player asks for help, the robot goes to their
seat, helps, and goes back to the front (the paper's help-request navigation, Sect. 3.2).

Every activity that lets players ask for help does it through this module, so a new activity
gets the whole path by using it, and the core's drivers, the study measures and the
transcript understand its requests. A request travels like this:

1. A sensor driver fills the percept :data:`HELP_PERCEPT` (``"help_requests"``):
   ``{player id: since when}``, in seconds of the game's clock. The core ships drivers for it
   (help buttons in the simulated room or over ROS, the infrared detector); list the percept in
   ``Activity.percepts``. In the simulated room a participant asks with
   ``room.press_help(player_id)`` and stops asking with ``room.clear_help(player_id)``
   (:class:`tangy_bt.sim.simulated_room.SimulatedRoom`).
2. The game copies it into each player's ``PlayerState.help_since`` (:meth:`HelpRequests.since`);
   ``WorldState.help_queue`` then lists who asks, the longest-waiting first.
3. :data:`HELP_FEATURE` in the schema, and :func:`robot_and_help_values` in
   ``Activity.features``, show the policy where the robot is and whether someone asks.
4. The two behaviors :data:`GO_TO_HELP` and :data:`BACK_TO_FRONT` (:func:`help_behaviors` makes
   their specs) are bound by :meth:`HelpRequests.bind`.
5. :meth:`HelpRequests.observe` emits one ``help`` event per new request; the core's transcript
   shows it, and ``tangy study`` counts how long each player waited.
6. A simulated player stops asking when the robot has done something for them at their seat:
   :func:`helped_player` says who that is.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from typing import Any

from tangy_bt.activity import NotApplicable, Player
from tangy_bt.behavior import BehaviorSpec, Command
from tangy_bt.events import EventLog
from tangy_bt.world import Feature, WorldState

#: The percept a help driver fills: ``{player id: since when}`` (seconds on the game's clock).
HELP_PERCEPT = "help_requests"
#: The behavior that goes to the player who has waited longest for help.
GO_TO_HELP = "navigate_to_player"
#: The behavior that takes the robot back to the front of the room.
BACK_TO_FRONT = "navigate_to_front"

#: s_h, a player asking for help, as a feature: at a seat, that player; at the front, anyone.
HELP_FEATURE = Feature("help", ("requested", "not_requested"),
                       "whether a player (at the front: any player) is asking for help",
                       labels={"requested": "someone is asking for help", "not_requested": "nobody is asking for help"})


def robot_and_help_values(world: WorldState) -> dict[str, str]:
    """The values of ``tangy_bt.world.robot_features`` and :data:`HELP_FEATURE` in ``world``:
    what the robot did last, where it is, and whether the player it is with (at the front:
    anyone) asks for help. Spread it into ``Activity.features``."""
    focus = world.focus
    asking = focus.help_requested if focus is not None else bool(world.help_queue)
    return {"robot_behavior": world.robot.behavior or "none",
            "robot_location": "at_user" if focus is not None else "front",
            "help": "requested" if asking else "not_requested"}


def help_behaviors(go_label: str = "Go to a player who asked for help",
                   back_label: str = "Go back to the front of the room") -> tuple[BehaviorSpec, BehaviorSpec]:
    """The specs of :data:`GO_TO_HELP` and :data:`BACK_TO_FRONT`, to add to an activity's
    behaviors; the labels are the teach buttons' words. They say nothing on their own: what
    the robot says at the seat is the activity's next behavior, chosen by the policy."""
    return (BehaviorSpec(GO_TO_HELP, go_label, location="user"),
            BehaviorSpec(BACK_TO_FRONT, back_label, location="front"))


def visit_next_asking_for_help(spec: BehaviorSpec, world: WorldState) -> Command:
    """Bind a behavior that goes to the player who has waited longest for help (not the one the
    robot is already with); :class:`NotApplicable` when nobody else asks."""
    focus = world.focus
    waiting = [u for u in world.help_queue if focus is None or u != focus.id]
    if not waiting:
        raise NotApplicable("nobody else is asking for help")
    target = world.player(waiting[0])
    return Command.from_spec(spec, destination=target.id, player=target.id, player_name=target.name)


def return_to_front(spec: BehaviorSpec, world: WorldState) -> Command:
    """Bind a behavior that takes the robot back to the front of the room; :class:`NotApplicable`
    when it is there already."""
    if world.robot.place == "front":
        raise NotApplicable("already at the front")
    return Command.from_spec(spec, destination="front")


def helped_player(command: Command, asking: Collection[str]) -> str | None:
    """The player ``command`` helped, if any: it was done for someone in ``asking`` (the ids
    asking for help) and was neither :data:`GO_TO_HELP` nor :data:`BACK_TO_FRONT` (arriving is
    not helping yet). A simulated participant then stops asking (``room.clear_help``)."""
    if command.player is None or command.behavior in (GO_TO_HELP, BACK_TO_FRONT) or command.player not in asking:
        return None
    return command.player


class HelpRequests:
    """A game's side of help requests: one per game, made in its ``__init__``.

    The game calls :meth:`since` in ``world_state``, :meth:`observe` in ``observe`` and
    :meth:`bind` first in ``bind``; nothing else about help needs writing.
    """

    def __init__(self, events: EventLog, players: Sequence[Player]) -> None:
        self._events = events
        self._seats = {p.id: p.seat for p in players}
        self._seen: frozenset[str] = frozenset()

    @staticmethod
    def since(percepts: Mapping[str, Any], player_id: str) -> float | None:
        """Since when ``player_id`` has been asking for help (None: not asking): the value for
        ``PlayerState.help_since``."""
        return percepts[HELP_PERCEPT].get(player_id)

    def observe(self, world: WorldState) -> None:
        """Emit a ``help`` event (user, name, seat) for each player who has started asking."""
        asking = frozenset(u.id for u in world.players if u.help_requested)
        for user in world.players:
            if user.id in asking - self._seen:
                self._events.emit(world.t, "help", user=user.id, name=user.name, seat=self._seats.get(user.id))
        self._seen = asking

    @staticmethod
    def bind(behavior: str, spec: BehaviorSpec, world: WorldState) -> Command | None:
        """The bound command for :data:`GO_TO_HELP` or :data:`BACK_TO_FRONT` (raising
        :class:`NotApplicable` when it cannot be done); None for any other behavior, which the
        game binds itself."""
        if behavior == GO_TO_HELP:
            return visit_next_asking_for_help(spec, world)
        if behavior == BACK_TO_FRONT:
            return return_to_front(spec, world)
        return None
