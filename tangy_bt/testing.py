"""Fixtures for an activity plugin's tests: a game engine on its own, a teaching session, a
demonstration store in the test's temporary folder — so a plugin's tests never assemble the
core's parts by hand.

tangy-bt installs this module as a **pytest plugin** (the ``pytest11`` entry point, as
pytest-datadir and pytest-httpserver do): once tangy-bt is installed, a test asks for
``tangy_game``, ``tangy_teaching``, ``tangy_store`` or ``tangy_registry`` by name, with no
``conftest.py`` and no import. A plugin rather than importable fixtures because an activity's
tests run in an environment where tangy-bt is installed anyway, and a fixture found by name
cannot be imported wrongly or shadowed by a star import. Every fixture here is named
``tangy_...`` and none is autouse, so the plugin changes nothing for a project that does not
ask for them. Outside pytest, :func:`game_for` and :func:`teaching_session_for` build the same.

::

    def test_a_round_opens(tangy_game):
        engine = tangy_game("charades")
        engine.do("start_round")
        assert engine.game.round_state == "open"

    def test_a_teacher_stages_a_hand(tangy_teaching):
        teaching = tangy_teaching("charades", players=3)
        teaching.command("greet")
        assert teaching.stage("raise_hand", "p1")["hands"] == "none"  # no round open yet
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import py_trees
import pytest

from tangy_bt.activity import Activity, Game, Player
from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.behavior import Command
from tangy_bt.events import EventLog
from tangy_bt.learning.store import DemonstrationStore
from tangy_bt.registry import PluginRegistry, load_plugins
from tangy_bt.runtime.clock import SimClock
from tangy_bt.sim.simulated_room import default_residents, seat_people
from tangy_bt.teaching.session import TeachingSession, TeachingSettings
from tangy_bt.world import RobotState, WorldState

#: Where the robot is in a game built by :func:`game_for` until a test says otherwise.
AT_FRONT = RobotState(behavior=None, position=(0.0, 0.0), place="front")


@dataclass
class EngineUnderTest:
    """An activity's ``Game`` with its event log and simulated clock, and the two steps every
    engine test repeats: perceive a world state, and carry a behavior out."""

    activity: Activity
    game: Game
    events: EventLog
    clock: SimClock
    players: list[Player]
    robot: RobotState = AT_FRONT
    percepts: dict[str, Any] = field(default_factory=dict)

    def world(self, percepts: Mapping[str, Any] | None = None, robot: RobotState | None = None) -> WorldState:
        """W for the given percepts (the rest as last given, each empty at first), at the clock's
        time, observed by the game as a tick would (so its events are emitted)."""
        self.percepts.update(percepts or {})
        self.robot = robot or self.robot
        world = self.game.world_state(self.clock.now(), self.robot, self.percepts)
        self.game.observe(world)
        return world

    def do(self, behavior: str, world: WorldState | None = None) -> Command:
        """Bind ``behavior`` (raising ``NotApplicable`` as the game does), start and complete it,
        and remember it as the robot's last behavior."""
        command = self.game.bind(behavior, world if world is not None else self.world())
        self.game.started(command)
        self.game.completed(command)
        if command.sets_robot_state:
            self.robot = RobotState(behavior=behavior, position=self.robot.position, player=self.robot.player,
                                    place=self.robot.place)
        return command


def game_for(activity: Activity, *, players: int = 4, seed: int = 0,
             options: Mapping[str, Any] | None = None, facility: Path | None = None) -> EngineUnderTest:
    """``activity``'s game with ``players`` default residents (ids ``p1`` ...), seeded, on a
    simulated clock, with the activity's own behaviors."""
    seated = seat_people(default_residents(activity.check_players(players)))
    events, clock = EventLog(), SimClock()
    game = activity.new_game(players=seated, rng=np.random.default_rng(seed), events=events, clock=clock,
                             options=activity.resolve_options(options or {}),
                             behaviors={b.name: b for b in activity.behaviors()}, facility=facility)
    return EngineUnderTest(activity, game, events, clock, seated,
                           percepts={name: {} for name in activity.percepts})


def teaching_session_for(activity: Activity, registry: PluginRegistry, store: DemonstrationStore, *,
                         teacher: str = "tester", players: int = 4, seed: int = 0,
                         **settings: Any) -> TeachingSession:
    """A teaching session in the simulated room, participants staged, gestures skipped (fast),
    recording into ``store``; ``settings`` are further ``TeachingSettings`` fields. Close it
    (or use it in ``with``)."""
    settings.setdefault("skip_motion", True)
    return TeachingSession(activity, registry, store, teacher=teacher,
                           settings=TeachingSettings(players=players, seed=seed, **settings))


def findable_without_pip(folder: Path, name: str, module: str) -> str:
    """Make the activity package in ``folder`` (module ``module``) findable by its ``tangy_bt``
    entry point ``name`` as ``pip install -e`` would, in milliseconds: a dist-info folder beside
    it. Returns the PYTHONPATH to run ``tangy`` with, for tests of the command line or the app."""
    dist = folder / f"{module}-0.0.dist-info"
    dist.mkdir(exist_ok=True)
    write_text_atomic(dist / "METADATA", f"Metadata-Version: 2.1\nName: {module}\nVersion: 0.0\n")
    write_text_atomic(dist / "entry_points.txt", f"[tangy_bt]\n{name} = {module}\n")
    return os.pathsep.join(p for p in (str(folder), os.environ.get("PYTHONPATH", "")) if p)


@pytest.fixture(scope="session")
def tangy_registry() -> PluginRegistry:
    """The installed plugins (every activity, sensor and tree), loaded once per test session."""
    return load_plugins()


@pytest.fixture
def tangy_store(tmp_path: Path) -> Iterator[DemonstrationStore]:
    """An empty demonstration store in the test's temporary folder."""
    with DemonstrationStore(tmp_path / "demonstrations.db") as store:
        yield store


@pytest.fixture
def tangy_game(tangy_registry: PluginRegistry) -> Callable[..., EngineUnderTest]:
    """``tangy_game(activity_name, players=4, seed=0, options=None)``: see :func:`game_for`."""
    def make(activity: str, **kwargs: Any) -> EngineUnderTest:
        return game_for(tangy_registry.activity(activity), **kwargs)

    return make


@pytest.fixture
def tangy_teaching(tangy_registry: PluginRegistry, tangy_store: DemonstrationStore) -> Iterator[
        Callable[..., TeachingSession]]:
    """``tangy_teaching(activity_name, players=4, seed=0, **settings)``: a teaching session
    recording into ``tangy_store`` (see :func:`teaching_session_for`), closed after the test.
    The behavior tree's blackboard is process-wide, so it is cleared before and after."""
    opened: list[TeachingSession] = []

    def make(activity: str, **kwargs: Any) -> TeachingSession:
        opened.append(teaching_session_for(tangy_registry.activity(activity), tangy_registry, tangy_store, **kwargs))
        return opened[-1]

    py_trees.blackboard.Blackboard.clear()
    yield make
    for session in opened:
        session.close()
    py_trees.blackboard.Blackboard.clear()
