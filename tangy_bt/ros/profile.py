"""The robot profile (``FACILITY/robot.toml``): where Tangy's commands and percepts live on one
robot's ROS graph, how Tangy's arm joints map onto the robot's, and the robot's own speed limits.

Everything is checked when the profile is read, before a connection is made or anything moves:
a joint Tangy's URDF lacks, a sign other than ±1, a limit above :class:`SafetyLimits`, a type
that does not fit its modality is one line naming the key.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from tangy_bt import reading
from tangy_bt.errors import TangyError
from tangy_bt.safety import SafetyLimits

PROFILE_FILE = "robot.toml"
ROS_VERSIONS = (1, 2)
#: The message types each endpoint may have, for ROS 1 and ROS 2 spellings.
ACTION_TYPES = {
    "gesture": {1: ("control_msgs/FollowJointTrajectoryAction",), 2: ("control_msgs/action/FollowJointTrajectory",)},
    "navigation": {1: ("move_base_msgs/MoveBaseAction",), 2: ("nav2_msgs/action/NavigateToPose",)},
}
STRING = ("std_msgs/String", "std_msgs/msg/String")
BOOL = ("std_msgs/Bool", "std_msgs/msg/Bool")
POSE = ("geometry_msgs/PoseWithCovarianceStamped", "geometry_msgs/msg/PoseWithCovarianceStamped")
TWIST = ("geometry_msgs/Twist", "geometry_msgs/msg/Twist")
#: Seconds a modality may take beyond what it should before its behavior fails.
DEFAULT_TIMEOUTS = {"speech": 60.0, "gesture": 60.0, "navigation": 180.0, "tablet": 5.0}
DEFAULT_FEEDBACK_STALL = 10.0


@dataclass(frozen=True)
class Endpoint:
    """A topic, service or action on the robot, with its ROS type."""

    name: str
    type: str
    kind: str  # "topic" or "action"


@dataclass(frozen=True)
class JointMap:
    """Tangy's joint ``tangy`` is the robot's ``robot``: robot = sign * tangy + offset (radians)."""

    tangy: str
    robot: str
    sign: int = 1
    offset: float = 0.0

    def to_robot(self, value: float) -> float:
        return self.sign * value + self.offset


@dataclass(frozen=True)
class SpeechSetup:
    """A TTS action, or a say topic with an optional done topic (without one, espeak-ng's
    duration of the text, or an estimate, says when the robot has finished)."""

    say: Endpoint
    done: Endpoint | None = None
    #: Where the text goes in the action's goal: a field, or a dotted path (``rawtext.text``).
    text_field: str = "text"
    #: The rest of the goal, as the robot's TTS wants it (``{rawtext = {lang_id = "en_GB"}}``).
    goal: Mapping[str, Any] = field(default_factory=dict)

    def goal_for(self, text: str) -> dict[str, Any]:
        goal = copy.deepcopy(dict(self.goal))
        *path, last = self.text_field.split(".")
        inner = goal
        for part in path:
            inner = inner.setdefault(part, {})
        inner[last] = text
        return goal


@dataclass(frozen=True)
class RobotProfile:
    url: str
    ros: int
    speech: SpeechSetup | None
    gesture: Endpoint | None
    navigation: Endpoint | None
    tablet: Endpoint | None
    stop: Endpoint | None  # velocity topic that gets a zero twist on stop
    frame: str
    joints: tuple[JointMap, ...]
    limits: SafetyLimits
    #: Percept name -> its topic; a percept may also be one topic per seat (help buttons):
    #: ``seat_topics[percept][seat]``.
    percepts: Mapping[str, Endpoint] = field(default_factory=dict)
    seat_topics: Mapping[str, Mapping[int, Endpoint]] = field(default_factory=dict)
    timeouts: Mapping[str, float] = field(default_factory=lambda: dict(DEFAULT_TIMEOUTS))
    feedback_stall: float = DEFAULT_FEEDBACK_STALL
    #: Where the robot says what it does (behavior, to whom): for logs and a simulator's residents.
    behavior_topic: Endpoint | None = None

    def endpoints(self) -> dict[str, Endpoint]:
        """Every endpoint the profile names, by the key it was given under (for ``tangy robot check``)."""
        found: dict[str, Endpoint | None] = {
            "speech": self.speech.say if self.speech else None,
            "speech.done": self.speech.done if self.speech else None,
            "gesture": self.gesture, "navigation": self.navigation, "tablet": self.tablet, "stop": self.stop,
            "behavior_topic": self.behavior_topic,
            **{f"percepts.{k}": v for k, v in self.percepts.items()},
            **{f"percepts.{name}.seats.{k}": v for name, seats in self.seat_topics.items() for k, v in seats.items()},
        }
        return {k: v for k, v in found.items() if v is not None}


def urdf_joints() -> set[str]:
    """Tangy's movable joints, from its URDF."""
    from xml.etree import ElementTree  # imported where used: loading plugins must stay quick

    urdf = ElementTree.fromstring((resources.files("tangy_bt.robot_model") / "tangy.urdf").read_text())
    return {j.get("name") for j in urdf.iter("joint") if j.get("type") != "fixed"}


#: A profile is a page of TOML; anything this large is not one.
MAX_PROFILE_BYTES = 2**20


def load(path: Path) -> RobotProfile:
    import tomllib

    if not path.exists():
        raise TangyError(f"no robot profile at {path} (write one with 'tangy robot template --out {path}')")
    text = reading.read_text(path, what="robot profile", max_bytes=MAX_PROFILE_BYTES)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise TangyError(f"{path}: not valid TOML: {exc}") from None
    try:
        return parse(data)
    except TangyError as exc:
        raise TangyError(f"{path}: {exc}") from None


def parse(data: Mapping[str, Any]) -> RobotProfile:
    bridge = _table(data, "bridge")
    url = _text(bridge, "url", "bridge")
    if not url.startswith(("ws://", "wss://")):
        raise TangyError(f"bridge.url must be a ws:// or wss:// address of rosbridge, not {url!r}")
    ros = bridge.get("ros")
    if ros not in ROS_VERSIONS:
        raise TangyError(f"bridge.ros must be 1 or 2, not {ros!r}")
    speech = None
    if "speech" in data:
        table = _table(data, "speech")
        say = _endpoint(table, "speech")
        done = _endpoint(_table(table, "done", "speech"), "speech.done", STRING) if "done" in table else None
        if say.kind == "topic" and say.type not in STRING:
            raise TangyError(f"speech: a say topic is a std_msgs/String, not {say.type}")
        speech = SpeechSetup(say, done, str(table.get("text_field", "text")), _table(table, "goal", "speech"))
    gesture = _modality(data, "gesture", ros)
    navigation = _modality(data, "navigation", ros)
    tablet = _endpoint(_table(data, "tablet"), "tablet", STRING) if "tablet" in data else None
    stop = _endpoint(_table(data, "stop"), "stop", TWIST) if "stop" in data else None
    behavior_topic = (_endpoint(_table(data, "behavior_topic"), "behavior_topic", STRING)
                      if "behavior_topic" in data else None)
    percepts, seats = _percepts(data.get("percepts", {}))
    joints = _joints(data.get("joints", {}))
    if gesture is not None and not joints:
        raise TangyError("gesture: list how Tangy's arm joints map onto the robot's under [joints.NAME]")
    timeouts = {**DEFAULT_TIMEOUTS, **{k: _positive(v, f"timeouts.{k}") for k, v in _table(data, "timeouts").items()
                                       if k != "feedback_stall"}}
    stall = _positive(_table(data, "timeouts").get("feedback_stall", DEFAULT_FEEDBACK_STALL), "timeouts.feedback_stall")
    return RobotProfile(url=url, ros=ros, speech=speech, gesture=gesture, navigation=navigation, tablet=tablet,
                        stop=stop, frame=str(_table(data, "navigation").get("frame", "map")), joints=joints,
                        limits=_limits(_table(data, "limits")), percepts=percepts, seat_topics=seats,
                        timeouts=timeouts, feedback_stall=stall, behavior_topic=behavior_topic)


def _table(data: Mapping[str, Any], key: str, where: str = "") -> Mapping[str, Any]:
    value = data.get(key, {})
    if not isinstance(value, Mapping):
        raise TangyError(f"{where + '.' if where else ''}{key} must be a table ([{key}])")
    return value


def _text(table: Mapping[str, Any], key: str, where: str) -> str:
    value = table.get(key)
    if not isinstance(value, str) or not value:
        raise TangyError(f"{where}.{key} must be given as text")
    return value


def _endpoint(table: Mapping[str, Any], where: str, types: tuple[str, ...] | None = None) -> Endpoint:
    kinds = [k for k in ("topic", "action") if k in table]
    if len(kinds) != 1:
        raise TangyError(f"{where} names its topic = \"/...\" or its action = \"/...\", exactly one")
    name = _text(table, kinds[0], where)
    if not name.startswith("/"):
        raise TangyError(f"{where}.{kinds[0]} must be an absolute ROS name starting with '/', not {name!r}")
    kind_type = _text(table, "type", where)
    if types is not None and kind_type not in types:
        raise TangyError(f"{where}.type must be {' or '.join(types)}, not {kind_type}")
    return Endpoint(name, kind_type, kinds[0])


def _modality(data: Mapping[str, Any], modality: str, ros: int) -> Endpoint | None:
    if modality not in data:
        return None
    endpoint = _endpoint(_table(data, modality), modality, ACTION_TYPES[modality][ros])
    if endpoint.kind != "action":
        raise TangyError(f"{modality} is an action (action = \"/...\"), not a topic")
    return endpoint


def _percepts(data: Any) -> tuple[dict[str, Endpoint], dict[str, dict[int, Endpoint]]]:
    if not isinstance(data, Mapping):
        raise TangyError("percepts must be a table ([percepts.NAME])")
    percepts: dict[str, Endpoint] = {}
    seats: dict[str, dict[int, Endpoint]] = {}
    for name, table in data.items():
        where = f"percepts.{name}"
        if not isinstance(table, Mapping):
            raise TangyError(f"{where} must be a table")
        if "seats" in table:  # one std_msgs/Bool per seat (help buttons)
            for seat, seat_table in _table(table, "seats", where).items():
                if not seat.isdigit() or int(seat) < 1:
                    raise TangyError(f"{where}.seats: {seat!r} is not a seat number")
                seats.setdefault(name, {})[int(seat)] = _endpoint(seat_table, f"{where}.seats.{seat}", BOOL)
            continue
        types = {"robot_location": POSE, "console": BOOL}.get(name, STRING)
        percepts[name] = _endpoint(table, where, types)
    return percepts, seats


def _joints(data: Any) -> tuple[JointMap, ...]:
    if not isinstance(data, Mapping):
        raise TangyError("joints must be a table ([joints.NAME])")
    known = urdf_joints()
    maps = []
    for tangy, table in data.items():
        where = f"joints.{tangy}"
        if tangy not in known:
            raise TangyError(f"{where}: Tangy's URDF has no joint {tangy!r}; its joints: {', '.join(sorted(known))}")
        if not isinstance(table, Mapping):
            raise TangyError(f"{where} must be a table with name, sign and offset")
        sign = table.get("sign", 1)
        if sign not in (1, -1) or isinstance(sign, bool):
            raise TangyError(f"{where}.sign must be 1 or -1, not {sign!r}")
        offset = table.get("offset", 0.0)
        if isinstance(offset, bool) or not isinstance(offset, int | float) or not math.isfinite(offset):
            raise TangyError(f"{where}.offset must be a finite number of radians, not {offset!r}")
        maps.append(JointMap(tangy, _text(table, "name", where), sign, float(offset)))
    return tuple(maps)


def _limits(table: Mapping[str, Any]) -> SafetyLimits:
    """The robot's own limits: any of them may be lower than Tangy's, none higher."""
    ceiling = SafetyLimits()
    given = {}
    for key, value in table.items():
        if not hasattr(ceiling, key) or key == "speed_factor":
            raise TangyError(f"limits.{key}: no such limit; limits: base_speed, joint_speed, base_acceleration, "
                             "base_turn_rate")
        value = _positive(value, f"limits.{key}")
        if value > getattr(ceiling, key):
            raise TangyError(f"limits.{key} = {value:g} is above Tangy's safety limit {getattr(ceiling, key):g}")
        given[key] = value
    return SafetyLimits(**given)


def _positive(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value) or value <= 0:
        raise TangyError(f"{where} must be a positive number, not {value!r}")
    return float(value)


TEMPLATE = '''\
# A robot profile for tangy (FACILITY/robot.toml): where Tangy's commands and percepts live on
# this robot's ROS graph. Check it against the robot with: tangy robot check robot.toml

[bridge]
# rosbridge_suite on the robot (ROS 1: roslaunch rosbridge_server rosbridge_websocket.launch;
# ROS 2: ros2 launch rosbridge_server rosbridge_websocket_launch.xml; actions need rosbridge >= 2.0)
url = "ws://robot.local:9090"
ros = 2                       # 1 or 2

[speech]
# A text-to-speech action (the text goes in the goal's text_field, a dotted path for a nested
# field; [speech.goal] holds the rest of the goal, e.g. TIAGo's /tts: text_field = "rawtext.text"
# and [speech.goal.rawtext] lang_id = "en_GB") ...
action = "/say"
type = "tangy_msgs/action/Say"
text_field = "text"
# ... or a std_msgs/String say topic, with a done topic if the robot has one (without it, the
# behavior lasts as long as espeak-ng takes to say the text):
# topic = "/speech"
# type = "std_msgs/String"
# [speech.done]
# topic = "/speech_done"
# type = "std_msgs/String"

[gesture]
action = "/arm_controller/follow_joint_trajectory"
type = "control_msgs/action/FollowJointTrajectory"   # ROS 1: control_msgs/FollowJointTrajectoryAction

[navigation]
action = "/navigate_to_pose"
type = "nav2_msgs/action/NavigateToPose"            # ROS 1: /move_base, move_base_msgs/MoveBaseAction
frame = "map"

[tablet]
topic = "/tablet/text"
type = "std_msgs/String"

[stop]
# Gets a zero velocity when the emergency stop is pressed or the link comes back.
topic = "/cmd_vel"
type = "geometry_msgs/Twist"

[behavior_topic]
# Where the robot says which behavior it carries out, and to whom (JSON), for logs.
topic = "/tangy/behavior"
type = "std_msgs/String"

[percepts.robot_location]
topic = "/amcl_pose"
type = "geometry_msgs/PoseWithCovarianceStamped"

[percepts.console]
# The robot's own emergency stop or bumper (true: stop).
topic = "/estop"
type = "std_msgs/Bool"

# Help buttons: one std_msgs/Bool topic per seat ...
[percepts.help_requests.seats.1]
topic = "/seat_1/help"
type = "std_msgs/Bool"
# ... or one std_msgs/String topic whose messages are JSON {"seat": 3, "pressed": true}:
# [percepts.help_requests]
# topic = "/help_buttons"
# type = "std_msgs/String"

# An activity's own percept from a perception node on the robot, as JSON in a std_msgs/String:
# [percepts.user_view]
# topic = "/tangy/user_view"
# type = "std_msgs/String"

# Tangy's arm joints (tangy_bt/robot_model/tangy.urdf) onto the robot's: robot = sign * tangy + offset.
[joints.right_shoulder_pitch]
name = "arm_right_1_joint"
sign = 1
offset = 0.0
[joints.right_elbow]
name = "arm_right_4_joint"
sign = -1
offset = 0.0

[limits]
# The robot's own limits, never above Tangy's (base 0.5 m/s, joints 15 deg/s).
base_speed = 0.4
joint_speed = 15

[timeouts]
# Seconds a modality may take before its behavior fails; feedback_stall: seconds without feedback.
speech = 60
gesture = 60
navigation = 180
feedback_stall = 10
'''
