"""The ``ros`` environment: a real room with a robot reached over ROS (``tangy run ACTIVITY
--environment ros --robot robot.toml``).

The room's people are the facility's residents at their seats (the room file's, else rows in
front of the robot); the places the robot goes are the same as in the simulated room. What the
robot does is announced on the profile's behavior topic. When the link drops the game pauses and
the transcript says so; when it returns, every goal that was running is cancelled and the base
gets a zero velocity, and the game stays paused until the caregiver resumes it.
"""

from __future__ import annotations

import dataclasses
import json
import threading
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.activity import Game, Player
from tangy_bt.behavior import Command
from tangy_bt.errors import TangyError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros.latest import Latest
from tangy_bt.ros.link import Link
from tangy_bt.ros.messages import planar_pose
from tangy_bt.ros.transport import LinkLost
from tangy_bt.ros.profile import RobotProfile, load
from tangy_bt.runtime.clock import WallClock
from tangy_bt.runtime.environment import EnvironmentRequest
from tangy_bt.sim.room import default_residents, place_at, place_pose, seat_people, user_at
from tangy_bt.world import Position

if TYPE_CHECKING:
    from tangy_bt.ros.actions import GoalTracker
    from tangy_bt.ros.transport import Transport

CONNECT_TIMEOUT = 15.0  # s: a robot on a busy Wi-Fi, a loaded laptop
ZERO_TWIST = {"linear": {"x": 0.0, "y": 0.0, "z": 0.0}, "angular": {"x": 0.0, "y": 0.0, "z": 0.0}}


LINK_DOWN = "the link to the robot is down"


def reached(ok: bool, why: str = LINK_DOWN) -> Confirmation:
    """The stop contract's answer for a command sent over the link: confirmed when it got there."""
    return Confirmation.yes() if ok else Confirmation.no(why)


class RosEnvironment:
    def __init__(self, request: EnvironmentRequest, profile: RobotProfile, transport: Transport, *,
                 lockstep: bool = False) -> None:
        self.profile = profile
        self.clock = request.clock
        self.plan = request.room
        self.link = Link(transport, request.clock, ros=profile.ros, lockstep=lockstep)
        residents = request.residents or default_residents(request.players)
        self._players = seat_people(residents, request.room)
        #: Goals the executors track: all cancelled on a stop and when the link returns.
        self.trackers: list[GoalTracker] = []
        #: The game holds still: the link dropped (until the caregiver resumes) or someone paused.
        self.held = False
        self._lock = threading.Lock()
        self._link_news: list[tuple[str, bool]] = []
        self._link_up = True
        self.link.on_link(self._link_changed)
        where = profile.percepts.get("robot_location")
        #: The robot's pose as its localisation reports it (x, y, heading), None until heard.
        self.robot_pose = Latest(self.link, where, planar_pose) if where is not None else None

    # the Environment interface --------------------------------------------------------
    def players(self) -> Sequence[Player]:
        return self._players

    def place(self, name: str) -> Position:
        return self.pose(name)[:2]

    def pose(self, name: str) -> tuple[float, float, float]:
        return place_pose(name, self._players, self.plan)

    def user_at(self, position: Position) -> Player | None:
        return user_at(position, self._players, self.plan)

    def place_at(self, position: Position) -> str | None:
        return place_at(position, self.plan)

    def robot_position(self) -> Position | None:
        pose = self.robot_pose.get() if self.robot_pose is not None else None
        return pose[:2] if pose is not None else None

    def begin(self, game: Game) -> None:
        self._announce("begin", None)

    def robot_started(self, command: Command) -> None:
        self._announce("started", command)

    def robot_completed(self, command: Command) -> None:
        self._announce("completed", command)

    def robot_interrupted(self, command: Command) -> None:
        self._announce("interrupted", command)

    def close(self) -> None:
        self.link.transport.close()

    # the stop contract ----------------------------------------------------------------
    def stop(self) -> Confirmation:
        """Cancel every running goal and send the base a zero velocity."""
        cancelled = sum(tracker.cancel() for tracker in list(self.trackers))
        sent = self.zero_velocity(settle=True)
        if not self.link.connected:
            return reached(False, f"{LINK_DOWN} ({cancelled} goal(s) cancelled here, not confirmed by the robot)")
        return reached(sent or self.profile.stop is None, "the robot did not take the zero velocity")

    def release(self) -> Confirmation:
        return Confirmation.yes()

    def pause(self) -> Confirmation:
        self.held = True
        return self.stop()

    def resume(self) -> Confirmation:
        """The caregiver lets the game go on (after a pause or a dropped link)."""
        if not self.link.connected:
            return reached(False, "the link to the robot is still down")
        self.held = False
        return Confirmation.yes()

    # the link ---------------------------------------------------------------------------
    def _link_changed(self, up: bool) -> None:
        """On the transport's thread: never block here (no settling, no service calls)."""
        with self._lock:
            if up == self._link_up:  # a failed reconnection attempt: still down
                return
            self._link_up = up
        if up:
            for tracker in list(self.trackers):
                tracker.abandon()
            self.zero_velocity()
            news = "the link to the robot is back: the robot was told to stop; resume when ready"
        else:
            self.held = True
            news = "the link to the robot dropped: the game is paused"
        with self._lock:
            self._link_news.append((news, up))

    def link_news(self) -> list[tuple[str, bool]]:
        """What happened to the link since the last call, and whether it was up after it (the
        console driver puts it in the transcript)."""
        with self._lock:
            news, self._link_news = self._link_news, []
        return news

    def zero_velocity(self, *, settle: bool = False) -> bool:
        """Publish a zero twist on the stop topic; without ``settle`` it never waits (safe on
        the transport's thread). False when there is no stop topic or the link is down."""
        if self.profile.stop is None:
            return False
        if settle:
            return self.link.publish(self.profile.stop.name, self.profile.stop.type, ZERO_TWIST)
        try:
            self.link.transport.publish(self.profile.stop.name, self.profile.stop.type, ZERO_TWIST)
        except LinkLost:  # the link dropped again: its return stops the robot again
            return False
        return True

    def percept(self, name: str) -> JsonPercept:
        """A driver for an activity's own percept, as JSON on the profile's topic for it."""
        topic = self.profile.percepts.get(name)
        if topic is None:
            raise TangyError(f"the robot profile maps no topic for the percept {name}: add [percepts.{name}]")
        return JsonPercept(Latest(self.link, topic, _json_data, {}))

    def _announce(self, event: str, command: Command | None) -> None:
        topic = self.profile.behavior_topic
        if topic is None:
            return
        payload: dict[str, Any] = {"event": event, "t": self.clock.now()}
        if command is not None:
            payload["command"] = command_json(command)
        self.link.publish(topic.name, topic.type, {"data": json.dumps(payload, default=_jsonable)})


class JsonPercept:
    """An activity's percept from a perception node on the robot (a card or paddle reader)."""

    def __init__(self, latest: Latest) -> None:
        self.latest = latest

    def read(self) -> Any:
        return self.latest.get()


def _json_data(msg: dict[str, Any]) -> Any:
    try:
        return json.loads(msg.get("data", ""))
    except ValueError:
        return {}


def command_json(command: Command) -> dict[str, Any]:
    """What a behavior topic carries: the command without its gesture's key poses."""
    fields = {f.name: getattr(command, f.name) for f in dataclasses.fields(command) if f.name != "gesture"}
    fields["gesture"] = command.gesture.name if command.gesture else None
    return fields


def _jsonable(value: Any) -> Any:
    if isinstance(value, set | frozenset | tuple):
        return list(value)
    if hasattr(value, "item"):  # numpy scalars
        return value.item()
    return str(value)


def connect(request: EnvironmentRequest, profile: RobotProfile, *, lockstep: bool = False,
            kind: type[RosEnvironment] | None = None) -> RosEnvironment:
    """Check the profile covers the activity's percepts, connect, and make the environment
    (``kind``: a subclass, e.g. a simulator's that also seats its simulated residents)."""
    from tangy_bt.nodes.sensing import all_percepts
    from tangy_bt.ros.check import check, problems
    from tangy_bt.ros.rosbridge import RosbridgeTransport

    unmapped = [p for p in all_percepts(request.activity) if p not in profile.percepts and p not in profile.seat_topics]
    if unmapped:
        raise TangyError(f"the robot profile maps no topic for {', '.join(unmapped)} "
                         f"({request.activity.title} needs it): add [percepts.NAME] to robot.toml")
    transport = RosbridgeTransport(profile.url)
    transport.connect(CONNECT_TIMEOUT)
    wrong = problems(check(profile, transport))
    if wrong:  # before anything moves
        transport.close()
        more = f" (and {len(wrong) - 1} more)" if len(wrong) > 1 else ""
        raise TangyError(f"the robot does not fit its profile: {wrong[0]}{more}; see 'tangy robot check'")
    return (kind or RosEnvironment)(request, profile, transport, lockstep=lockstep)


def ros_environment(request: EnvironmentRequest) -> RosEnvironment:
    robot = request.robot
    if robot is None:
        raise TangyError("--environment ros needs the robot's profile: --robot FILE (see 'tangy robot template')")
    if not isinstance(request.clock, WallClock):
        raise TangyError("a real robot runs on the wall clock: run with --realtime")
    return connect(request, robot if isinstance(robot, RobotProfile) else load(robot))


@hookimpl
def tangy_register_environments(register: Callable[..., None]) -> None:
    register(name="ros", factory=ros_environment)


def of(robot: Any) -> RosEnvironment:
    """The ROS environment a ``ros`` driver works in, or one line saying it needs one."""
    env = robot.env
    if not isinstance(env, RosEnvironment):
        raise TangyError("the ros drivers work only with --environment ros --robot FILE")
    return env
