"""Teaching by demonstration (paper Sect. 3.1, 4.3.1, 5.4.1): the Python API the GUI drives.

A :class:`TeachingSession` runs the facilitation tree with a teleoperated selector in a
simulated room whose players do only what the teacher stages. The teacher sees the world state
exactly as the robot perceives it, commands a behavior, the robot carries it out, and the pair
(W, b) is stored with the teacher, the session and the time — on disk before ``command``
returns. Pairs can be undone (any of them), relabelled and listed by world state, which is the
paper's "information section".

On a real robot the tree holds still while the robot's emergency stop is on or the game is
paused, and a link to the robot that drops pauses it until the teacher resumes
(:meth:`TeachingSession.resume`, the prompt's ``resume``): a command is refused while the robot
holds, and one the hold interrupts is not saved.
"""

from __future__ import annotations

import uuid
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Status

from tangy_bt.activity import Activity
from tangy_bt.errors import TangyError
from tangy_bt.events import Event, Sink
from tangy_bt.learning.store import DemonstrationStore, Pair
from tangy_bt.learning.writer import DemonstrationWriter
from tangy_bt.names import check_name
from tangy_bt.nodes import CONSOLE, WORLD
from tangy_bt.nodes.execute_behavior import ExecuteBehavior
from tangy_bt.nodes.teleoperated_selector import TeleoperatedSelector
from tangy_bt.registry import PluginRegistry
from tangy_bt.roster import RosterEntry
from tangy_bt.runtime.parts import GameParts, GameSettings, default_game_room
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.safety import SafetyLimits
from tangy_bt.sim.players import Scenario, SimulatedGroup
from tangy_bt.world import WorldState

MAX_TEACHING_SPEED = 3.0  # the paper's caregivers asked for "faster", not for a different robot
MAX_TICKS_PER_COMMAND = 1_000_000
#: Why nothing can be staged on a robot.
NOT_STAGED = "scenarios are staged in simulation; in a real room, set the scene yourself"


class NotNow(TangyError):
    """A teacher's press the robot cannot carry out in the room as it is (nothing was saved):
    ``behavior`` and ``reason`` apart, so a page can name the behavior as its button does."""

    def __init__(self, behavior: str, reason: str) -> None:
        super().__init__(f"{behavior} cannot be done now: {reason}")
        self.behavior, self.reason = behavior, reason


class StoreRecorder:
    """An event sink that stores every executed behavior as a demonstration; ``situation``, when
    set, is the state the next one is stored in instead of the one the robot decided in (after
    an undo, the situation the teacher meant)."""

    def __init__(self, write: DemonstrationWriter) -> None:
        self.write = write
        self.last: Pair | None = None
        self.situation: dict[str, str] | None = None

    def __call__(self, event: Event) -> None:
        if event["type"] == "behavior":
            state, self.situation = self.situation or event["state"], None
            self.last = self.write(state, event["name"], event["t"])


@dataclass
class TeachingSettings:
    players: int = 4
    seed: int = 0
    options: Mapping[str, Any] = field(default_factory=dict)
    #: How much faster than with residents the robot moves while teaching (paper Sect. 5.4.1).
    speed_factor: float = 1.0
    #: Do not play arm gestures during demonstrations (speech, tablet and travel still happen).
    skip_motion: bool = False
    #: The facility's residents by name and seat (None: ``players`` with default names).
    residents: Sequence[RosterEntry] | None = None
    #: Drivers by slot, as for a game (the cameras: every percept's ``vision`` driver).
    drivers: Mapping[str, str] = field(default_factory=dict)
    #: The facility whose (customised and created) behaviors the robot performs.
    facility: Path | None = None
    #: Where the robot is (``sim``, or ``ros`` with ``robot`` its profile), on the wall clock or not.
    environment: str = "sim"
    robot: Any = None
    realtime: bool = False
    limits: SafetyLimits | None = None
    #: The room taught in, as a game's (:attr:`GameSettings.room`): the default room unless given.
    room: Any = field(default_factory=default_game_room)


class TeachingSession:
    def __init__(self, activity: Activity, registry: PluginRegistry, store: DemonstrationStore, *,
                 teacher: str, session: str | None = None, settings: TeachingSettings | None = None,
                 sinks: list[Sink] | None = None) -> None:
        settings = settings or TeachingSettings()
        if not 1.0 <= settings.speed_factor <= MAX_TEACHING_SPEED:
            raise TangyError(f"the teaching speed factor must be from 1 to {MAX_TEACHING_SPEED:g}")
        self.activity = activity
        self.store = store
        self.teacher = teacher = check_name(teacher, what="teacher's name")
        self.session_id = session or uuid.uuid4().hex[:12]
        self.recorder = StoreRecorder(DemonstrationWriter(store, activity.schema, teacher=teacher,
                                                          session=self.session_id))
        drivers = {**settings.drivers, **({"gesture": "none"} if settings.skip_motion else {})}
        self.parts = GameParts(activity, registry, GameSettings(
            players=settings.players, seed=settings.seed, options=settings.options, drivers=drivers,
            limits=settings.limits or SafetyLimits(speed_factor=settings.speed_factor), staged=True,
            residents=settings.residents, facility=settings.facility, environment=settings.environment,
            robot=settings.robot, realtime=settings.realtime, room=settings.room,
        ), sinks=[self.recorder, *(sinks or [])])
        self.selector: TeleoperatedSelector | None = None
        self.root = registry.trees().create_root(activity, self._selector)
        self.tree = self.parts.build_tree(self.root)
        self._view = py_trees.blackboard.Client(name="Teacher's view")
        self._view.register_key(key=WORLD, access=py_trees.common.Access.READ)
        self._view.register_key(key=CONSOLE, access=py_trees.common.Access.READ)
        #: After undoing the session's last pair: the situation it was taught in, and the room as
        #: the robot perceived it at the undo (a change there ends the taking back).
        self._undone: tuple[dict[str, str], dict[str, str]] | None = None
        self.tree.tick()  # perceive the room before the teacher's first look

    def _selector(self, children: list[py_trees.behaviour.Behaviour]) -> TeleoperatedSelector:
        self.selector = TeleoperatedSelector("Teacher's command", children=children)
        return self.selector

    # what the teacher sees --------------------------------------------------------------
    @property
    def world(self) -> WorldState:
        return self._view.get(WORLD)

    def perceived(self) -> dict[str, str]:
        """The world state exactly as the robot perceives it now."""
        return self.activity.schema.validate(self.activity.features(self.world))

    def state(self) -> dict[str, str]:
        """The situation the next demonstration is taught in: what the robot perceives, except
        right after the last pair was undone, while the room stays as it was: then the situation
        that pair was taught in (the robot still remembers doing it; the teacher took it back)."""
        perceived = self.perceived()
        if self._undone is not None and self._undone[1] == perceived:
            return dict(self._undone[0])
        self._undone = None
        return perceived

    def holding(self) -> str | None:
        """Why the robot holds still now, or None when it does not."""
        console = self._view.get(CONSOLE) if self._view.exists(CONSOLE) else None
        if console is None:
            return None
        if console.estop:
            return "the emergency stop is on"
        if console.paused:
            return "the robot is paused (the link to it dropped, or a pause); type 'resume' when ready"
        return None

    @property
    def scenarios(self) -> Mapping[str, Scenario]:
        return self.group.scenarios if self.group is not None else {}

    @property
    def players(self) -> list[tuple[str, str]]:
        return [(p.id, p.name) for p in self.parts.game.players]

    @property
    def group(self) -> SimulatedGroup | None:
        """The simulated people a teacher stages scenarios on (None on a real robot)."""
        return getattr(self.parts.env, "group", None)

    def on_link_news(self, callback: Callable[[str], None]) -> None:
        """``callback(news)`` as the link to a robot drops and comes back (at once, from the
        transport's thread: the teacher hears it at the prompt, not at the next command); never
        in the simulated room."""
        listeners = getattr(self.parts.env, "link_listeners", None)
        if listeners is not None:
            listeners.append(lambda news, up: callback(news))

    # what the teacher does ------------------------------------------------------------
    def stage(self, scenario: str, user: str | None = None) -> dict[str, str]:
        """Set up a scenario in the room; returns the state the robot now perceives. ``user`` is
        the player for a scenario that takes one, and must be None for a group scenario."""
        if self.group is None:
            raise TangyError(NOT_STAGED)
        self.group.stage(scenario, self.group.check_scenario(scenario, user, self.parts.game.players))
        self.tree.tick()
        return self.state()

    def asking_for_help(self) -> list[tuple[str, str]]:
        """Who is asking for help now, the longest-waiting first: whom a teacher can send the robot to."""
        world = self.world
        return [(u, world.player(u).name) for u in world.help_queue]

    def command(self, behavior: str, user: str | None = None) -> Pair:
        """Have the robot carry out ``behavior`` now and record (W, b). Durable on return.

        ``user`` chooses whom a behavior that goes to a player asking for help goes to (by
        default the one who has waited longest); the pair recorded is the same either way.
        """
        assert self.selector is not None
        if user is not None and user not in dict(self.asking_for_help()):
            asking = ", ".join(f"{u} {name}" for u, name in self.asking_for_help()) or "nobody"
            raise TangyError(f"{user} is not asking for help; asking now: {asking}")
        self.tree.tick()  # perceive the room as it is now: a link that dropped meanwhile holds the robot
        held = self.holding()
        if held is not None:
            raise NotNow(behavior, held)
        situation = self.state()
        self.selector.request(behavior, user)
        self.recorder.last = None
        self.recorder.situation = situation if self._undone is not None else None
        self._undone = None
        for _ in range(MAX_TICKS_PER_COMMAND):
            self.tree.tick()
            held = self.holding()
            if held is not None:  # the hold interrupted it: it must not run again on resume unasked
                self.selector.pending = None
                self._unfinished(situation)
                raise TangyError(f"{behavior} was interrupted and not saved: {held}")
            leaf = self._leaf(behavior)
            if leaf.status == Status.FAILURE:
                self.selector.pending = None
                self._unfinished(situation)
                why = leaf.not_applicable or leaf.feedback_message.removeprefix("failed: ")
                raise NotNow(behavior, why)
            if leaf.status == Status.SUCCESS:
                self.tree.tick()  # perceive the result
                assert self.recorder.last is not None
                return self.recorder.last
            self.parts.advance_if_waiting(self.root)
        raise TangyError(f"{behavior} did not finish")

    def _unfinished(self, situation: dict[str, str]) -> None:
        """A press that did not finish is not a demonstration: its pair (written as it started)
        leaves the store, and the next press is taught in the situation this one was asked in."""
        if self.recorder.last is not None:
            self.store.delete(self.activity.name, self.recorder.last.id)
            self.recorder.last = None
        self.recorder.situation = None
        self.tree.tick()  # perceive the room as the stop left it
        self._undone = (situation, self.perceived())

    def resume(self) -> Confirmation:
        """Go on after a pause: a dropped link's once it is back, whose robot was told to stop."""
        result = self.parts.robot.operate("resume")
        self.tree.tick()  # perceive the room as it is now
        return result

    def _leaf(self, behavior: str) -> ExecuteBehavior:
        assert self.selector is not None
        return next(c for c in self.selector.children if c.name == behavior)  # type: ignore[return-value]

    def undo(self, pair_id: int | None = None) -> Pair:
        """Remove any pair (None: this session's last); undoing the session's last one also takes
        its situation back, so the next demonstration is taught where the undone one was (unless
        the room changes first)."""
        mine = self.store.pairs(self.activity.name, session=self.session_id)
        if pair_id is None:
            if not mine:
                raise TangyError("nothing has been taught in this session yet: give a demonstration's number")
            pair_id = mine[-1].id
        pair = self.store.delete(self.activity.name, pair_id)
        if mine and mine[-1].id == pair_id:
            self._undone = (self.activity.schema.validate(dict(pair.state)), self.perceived())
        return pair

    def relabel(self, pair_id: int, behavior: str) -> Pair:
        return self.store.relabel(self.activity.schema, pair_id, behavior)

    def taught(self, *, this_session_only: bool = False) -> list[tuple[dict[str, str], Counter[str]]]:
        """Pairs taught so far grouped by world state, most taught first (the information section)."""
        pairs = self.store.pairs(self.activity.name, session=self.session_id if this_session_only else None)
        grouped: dict[tuple[str, ...], Counter[str]] = {}
        for p in pairs:
            grouped.setdefault(self.activity.schema.key(p.state), Counter())[p.behavior] += 1
        names = self.activity.schema.feature_names
        return sorted(((dict(zip(names, k)), c) for k, c in grouped.items()), key=lambda r: -sum(r[1].values()))

    def close(self) -> None:
        self.parts.close()

    def __enter__(self) -> TeachingSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
