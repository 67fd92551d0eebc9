"""The ``ros`` environment: a real room with a robot reached over ROS (``tangy run ACTIVITY
--environment ros --robot robot.toml``).

The room is the facility's own (``FACILITY/room.toml``, its seats on the robot's map: ``tangy room
import-map``) or the one ``--room`` names; with neither the game is refused, since the built-in
room's points mean nothing on the robot's map. Its people are the facility's residents at its
seats, and the robot's goals are beside them and at the room's front. What the
robot does is announced on the profile's behavior topic. When the link drops the game pauses and
the transcript says so; when it returns, every goal that was running is cancelled and the base
gets a zero velocity, and the game stays paused until the caregiver resumes it.
"""

from __future__ import annotations

import dataclasses
import json
import threading
import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

from tangy_bt.activity import Game, Player
from tangy_bt.behavior import ARM_JOINTS, Command
from tangy_bt.errors import TangyError
from tangy_bt.hookspecs import hookimpl
from tangy_bt.ros.latest import Latest
from tangy_bt.ros.link import Link
from tangy_bt.ros.messages import planar_pose, zero_velocity
from tangy_bt.ros.profile import RobotProfile, load
from tangy_bt.ros.transport import LinkLost
from tangy_bt.runtime.clock import WallClock
from tangy_bt.runtime.environment import EnvironmentRequest
from tangy_bt.runtime.stopping import Confirmation
from tangy_bt.sim.simulated_room import default_residents, place_at, place_pose, player_at, seat_people
from tangy_bt.world import Position

if TYPE_CHECKING:
    from tangy_bt.navigation.floor_plan import FloorPlan
    from tangy_bt.ros.actions import GoalTracker
    from tangy_bt.ros.images import CameraFrames
    from tangy_bt.ros.profile import Endpoint
    from tangy_bt.ros.transport import Transport

CONNECT_TIMEOUT = 15.0  # s: a robot on a busy Wi-Fi, a loaded laptop
#: Seconds into a game after which a percept's topic that has sent nothing is named, once: a
#: camera or localisation that never started otherwise looks like residents not playing.
SILENCE_WARNING_AFTER = 10.0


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
        #: Told ``(news, up)`` as the link drops and returns, on the transport's thread (the
        #: teaching prompt prints it; the game's transcript has it from :meth:`link_news`).
        self.link_listeners: list[Callable[[str, bool], None]] = []
        self._link_up = True
        self.link.on_link(self._link_changed)
        where = profile.percepts.get("robot_location")
        #: The robot's pose as its localisation reports it (x, y, heading), None until heard.
        self.robot_pose = Latest(self.link, where, planar_pose) if where is not None else None
        #: Where the robot is, when the laptop localises it (``robot_location=laser``): a
        #: :class:`tangy_bt.ros.laser.LaserLocaliser`, used instead of the robot's own pose.
        self.localiser: Any = None
        #: The game being played (from :meth:`begin`): a camera reader reads against its state.
        self.game: Game | None = None
        self._began_at: float | None = None
        #: Percepts' topics not yet heard from, checked once SILENCE_WARNING_AFTER into the game:
        #: percept -> (its topic, what counts its messages: ``.heard``).
        self._watched: dict[str, tuple[Endpoint, Any]] = {}
        #: The robot's joints as /joint_states reports them (name -> radians), None until heard.
        self.joint_states = (Latest(self.link, profile.joint_states, _joint_positions)
                             if profile.joint_states is not None else None)

    # the Environment interface --------------------------------------------------------
    def players(self) -> Sequence[Player]:
        return self._players

    def place(self, name: str) -> Position:
        return self.pose(name)[:2]

    def pose(self, name: str) -> tuple[float, float, float]:
        return place_pose(name, self._players, self.plan)

    def player_at(self, position: Position) -> Player | None:
        return player_at(position, self._players, self.plan)

    def place_at(self, position: Position) -> str | None:
        return place_at(position, self.plan)

    def robot_position(self) -> Position | None:
        if self.localiser is not None:
            return self.localiser.pose()[:2]
        if self.robot_pose is None:
            return None
        if self._began_at is None or self.clock.now() - self._began_at < SILENCE_WARNING_AFTER:
            self._watched.setdefault("robot_location", (self.robot_pose.endpoint, self.robot_pose))
        pose = self.robot_pose.get()
        return pose[:2] if pose is not None else None

    def arm_angles(self) -> tuple[float, ...] | None:
        """Where the robot's arm is, as Tangy's angles (ARM_JOINTS order; a joint the profile
        does not map counts as at rest, since it is never sent). At rest when the profile says
        the arm starts there and no joint state has come; otherwise a robot that has not said
        where its arm is, or left a mapped joint out, is one line: a gesture is never sent from
        a guessed start."""
        heard = self.joint_states.get() if self.joint_states is not None else None
        if heard is None:
            if self.profile.arm_starts_at_rest:
                return tuple(0.0 for _ in ARM_JOINTS)
            where = (f"no joint state has come on {self.profile.joint_states.name}" if self.profile.joint_states
                     else "the profile has no [joint_states] topic")
            raise TangyError(f"{where}, so the arm's position is unknown and the gesture was not sent "
                             "(or set starts_at_rest = true under [gesture])")
        angles = dict.fromkeys(ARM_JOINTS, 0.0)
        for joint in self.profile.joints:
            if joint.robot not in heard:
                raise TangyError(f"{self.profile.joint_states.name} does not report {joint.robot} "
                                 f"(Tangy's {joint.tangy}), so the gesture was not sent")
            angles[joint.tangy] = joint.to_tangy(heard[joint.robot])
        return tuple(angles[j] for j in ARM_JOINTS)

    def begin(self, game: Game) -> None:
        self.game = game
        self._began_at = self.clock.now()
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
        """Cancel every running goal and send the base a zero velocity; say which was done."""
        cancelled = sum(tracker.cancel() for tracker in list(self.trackers))
        sent = self.zero_velocity(settle=True)
        if not self.link.connected:
            return reached(False, f"{LINK_DOWN} ({cancelled} goal(s) cancelled here, not confirmed by the robot)")
        if self.profile.stop is not None and not sent:
            return Confirmation.no("the robot did not take the zero velocity")
        goals = f"{cancelled} running goal(s) cancelled" if cancelled else "no goal was running"
        base = (f"a zero velocity sent on {self.profile.stop.name}" if self.profile.stop is not None
                else "no [stop] topic in the profile, so no zero velocity was sent")
        return Confirmation.yes(goals, base)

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
        for listener in list(self.link_listeners):
            listener(news, up)

    def sensor_news(self) -> list[str]:
        """Once, SILENCE_WARNING_AFTER into the game: a line for each percept's topic that has
        sent nothing yet (the console driver puts it in the transcript)."""
        if self._began_at is None or self.clock.now() - self._began_at < SILENCE_WARNING_AFTER:
            return []
        watched, self._watched = self._watched, {}
        return [f"nothing has come on {topic.name} ({topic.type}, for {percept}) in the game's first "
                f"{SILENCE_WARNING_AFTER:g} s: is it publishing? ('tangy robot check' lists the topics)"
                for percept, (topic, source) in watched.items() if source.heard == 0]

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
        zero = zero_velocity(self.profile.stop_stamped, self.profile.ros, time.time())
        if settle:
            return self.link.publish(self.profile.stop.name, self.profile.stop.type, zero)
        try:
            self.link.transport.publish(self.profile.stop.name, self.profile.stop.type, zero)
        except LinkLost:  # the link dropped again: its return stops the robot again
            return False
        return True

    def percept(self, name: str) -> JsonPercept:
        """A driver for an activity's own percept, as JSON on the profile's topic for it."""
        topic = self._percept_topic(name)
        if self.profile.carries_images(name):
            raise TangyError(f"percepts.{name} carries camera images ({topic.type}): the activity's camera reader "
                             "reads them, not a JSON driver")
        latest = Latest(self.link, topic, _json_data, {})
        self._watched[name] = (topic, latest)
        return JsonPercept(latest)

    def camera(self, name: str) -> CameraFrames | None:
        """The camera images on the percept's topic, or None when its topic carries a reader
        node's JSON instead (then :meth:`percept` is its driver)."""
        from tangy_bt.ros.images import CameraFrames

        topic = self._percept_topic(name)
        if not self.profile.carries_images(name):
            return None
        frames = CameraFrames(self.link, topic)
        self._watched[name] = (topic, frames)
        return frames

    def _percept_topic(self, name: str) -> Endpoint:
        topic = self.profile.percepts.get(name)
        if topic is None:
            raise TangyError(f"the robot profile maps no topic for the percept {name}: add [percepts.{name}]")
        return topic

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


def _joint_positions(msg: dict[str, Any]) -> dict[str, float]:
    return {str(n): float(v) for n, v in zip(msg.get("name", []), msg.get("position", []))}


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
    """Connect, check the robot has what the profile names, and make the environment (``kind``:
    a subclass, e.g. a simulator's that also seats its simulated residents). That the profile
    covers what the activity takes from the robot is checked before, with the drivers chosen
    (:func:`tangy_bt.ros.check.on_robot`)."""
    from tangy_bt.ros.check import fits, problems
    from tangy_bt.ros.rosbridge import RosbridgeTransport

    transport = RosbridgeTransport(profile.url)
    transport.connect(CONNECT_TIMEOUT)
    try:
        wrong = problems(fits(profile, transport))  # what 'tangy robot check' checks, joints and all
    except BaseException:
        transport.close()
        raise
    if wrong:  # before anything moves
        transport.close()
        more = f" (and {len(wrong) - 1} more)" if len(wrong) > 1 else ""
        raise TangyError(f"the robot does not fit its profile: {wrong[0]}{more}; see 'tangy robot check'")
    return (kind or RosEnvironment)(request, profile, transport, lockstep=lockstep)


def robot_room(request: EnvironmentRequest) -> FloorPlan:
    """The room the robot's goals come from: the one given (``--room``), else the facility's own."""
    if request.room is not None:
        return request.room
    from tangy_bt.facility_folder import FacilityFolder
    from tangy_bt.navigation.floor_plan import load as load_room

    own = FacilityFolder(request.facility).room if request.facility is not None else None
    if own is None or not own.is_file():
        raise TangyError(f"a robot drives to the seats of its facility's room, and there is no "
                         f"{own or 'FACILITY/room.toml'}: make it on the robot's map with 'tangy room import-map "
                         "--robot robot.toml --front X Y HEADING --seat N X Y ...' (or give --room FILE)")
    return load_room(own)


def ros_environment(request: EnvironmentRequest) -> RosEnvironment:
    robot = request.robot
    if robot is None:
        raise TangyError("--environment ros needs the robot's profile: --robot FILE (see 'tangy robot template')")
    if not isinstance(request.clock, WallClock):
        raise TangyError("a real robot runs on the wall clock: run with --realtime")
    room = robot_room(request)  # before anything connects
    return connect(dataclasses.replace(request, room=room), robot if isinstance(robot, RobotProfile) else load(robot))


@hookimpl
def tangy_register_environments(register: Callable[..., None]) -> None:
    register(name="ros", factory=ros_environment)


def of(robot: Any) -> RosEnvironment:
    """The ROS environment a ``ros`` driver works in, or one line saying it needs one."""
    env = robot.env
    if not isinstance(env, RosEnvironment):
        raise TangyError("the ros drivers work only with --environment ros --robot FILE")
    return env
