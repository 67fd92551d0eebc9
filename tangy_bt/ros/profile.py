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
#: A velocity with a header (Jazzy's diff_drive_controller, newer Nav2): the stop sends it stamped.
TWIST_STAMPED = ("geometry_msgs/TwistStamped", "geometry_msgs/msg/TwistStamped")
COMPRESSED_IMAGE = ("sensor_msgs/CompressedImage", "sensor_msgs/msg/CompressedImage")
IMAGES = (*COMPRESSED_IMAGE, "sensor_msgs/Image", "sensor_msgs/msg/Image")
LASER = ("sensor_msgs/LaserScan", "sensor_msgs/msg/LaserScan")
ODOMETRY = ("nav_msgs/Odometry", "nav_msgs/msg/Odometry")
JOINT_STATE = ("sensor_msgs/JointState", "sensor_msgs/msg/JointState")
#: Seconds a modality may take beyond what it should before its behavior fails.
DEFAULT_TIMEOUTS = {"speech": 60.0, "gesture": 60.0, "navigation": 180.0, "tablet": 5.0}
DEFAULT_FEEDBACK_STALL = 10.0
#: The tables a profile may have; anything else is a typo to name, not a table to skip.
TABLES = ("bridge", "speech", "gesture", "navigation", "tablet", "stop", "behavior_topic", "laser", "odometry",
          "joint_states", "percepts", "joints", "limits", "timeouts")
ENDPOINT_KEYS = ("topic", "action", "type")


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
    #: The robot's own range for the joint (its radians), when the profile gives one.
    lower: float = -math.inf
    upper: float = math.inf

    def to_robot(self, value: float) -> float:
        return self.sign * value + self.offset

    def to_tangy(self, value: float) -> float:
        """The robot's measured angle as Tangy's (the inverse of :meth:`to_robot`)."""
        return self.sign * (value - self.offset)

    def tangy_range(self) -> tuple[float, float]:
        """The robot's range for the joint in Tangy's angles."""
        return tuple(sorted((self.to_tangy(self.lower), self.to_tangy(self.upper))))  # type: ignore[return-value]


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
    gesture: Endpoint | None  # the one arm action, or the first of [gesture.left] / [gesture.right]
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
    #: The base's laser and wheel odometry, for localising on the laptop (``robot_location=laser``).
    laser: Endpoint | None = None
    odometry: Endpoint | None = None
    #: The arms' measured positions: each gesture starts where the arm is, not where Tangy rests.
    joint_states: Endpoint | None = None
    #: Without joint states, gestures are refused unless the profile says the arm starts at rest.
    arm_starts_at_rest: bool = False
    #: One action per arm (``left``, ``right``: Tangy's ``left_*`` / ``right_*`` joints each), or
    #: one for both arms (key ``""``).
    arms: Mapping[str, Endpoint] = field(default_factory=dict)

    def arm_joints(self, arm: str) -> tuple[JointMap, ...]:
        """The mapped joints an arm's action moves (all of them for the one action)."""
        return tuple(j for j in self.joints if j.tangy.startswith(f"{arm}_" if arm else ""))

    @property
    def stop_stamped(self) -> bool:
        """Whether the stop topic takes a ``TwistStamped`` (then the zero velocity has a header)."""
        return self.stop is not None and self.stop.type in TWIST_STAMPED

    def carries_images(self, percept: str) -> bool:
        """Whether the percept's topic brings camera images (Tangy reads them) rather than JSON."""
        endpoint = self.percepts.get(percept)
        return endpoint is not None and endpoint.type in IMAGES

    def endpoints(self) -> dict[str, Endpoint]:
        """Every endpoint the profile names, by the key it was given under (for ``tangy robot check``)."""
        found: dict[str, Endpoint | None] = {
            "speech": self.speech.say if self.speech else None,
            "speech.done": self.speech.done if self.speech else None,
            **({f"gesture.{arm}" if arm else "gesture": e for arm, e in self.arms.items()}
               or {"gesture": self.gesture}),
            "navigation": self.navigation, "tablet": self.tablet, "stop": self.stop,
            "behavior_topic": self.behavior_topic, "laser": self.laser, "odometry": self.odometry,
            "joint_states": self.joint_states,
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
    _known_keys(data, TABLES, "")
    bridge = _table(data, "bridge")
    _known_keys(bridge, ("url", "ros"), "bridge")
    url = _text(bridge, "url", "bridge")
    if not url.startswith(("ws://", "wss://")):
        raise TangyError(f"bridge.url must be a ws:// or wss:// address of rosbridge, not {url!r}")
    ros = bridge.get("ros")
    if ros not in ROS_VERSIONS:
        raise TangyError(f"bridge.ros must be 1 or 2, not {ros!r}")
    speech = None
    if "speech" in data:
        table = _table(data, "speech")
        say = _endpoint(table, "speech", extra=("text_field", "goal", "done"))
        done = _endpoint(_table(table, "done", "speech"), "speech.done", STRING) if "done" in table else None
        if say.kind == "topic" and say.type not in STRING:
            raise TangyError(f"speech: a say topic is a std_msgs/String, not {say.type}")
        speech = SpeechSetup(say, done, str(table.get("text_field", "text")), _table(table, "goal", "speech"))
    arms = _arms(data, ros)
    gesture = next(iter(arms.values()), None)
    navigation = _modality(data, "navigation", ros)
    tablet = _endpoint(_table(data, "tablet"), "tablet", STRING) if "tablet" in data else None
    stop = _endpoint(_table(data, "stop"), "stop", TWIST + TWIST_STAMPED) if "stop" in data else None
    behavior_topic, laser, odometry, joint_states = (
        _endpoint(_table(data, key), key, types) if key in data else None
        for key, types in (("behavior_topic", STRING), ("laser", LASER), ("odometry", ODOMETRY),
                           ("joint_states", JOINT_STATE)))
    at_rest = _table(data, "gesture").get("starts_at_rest", False)
    if not isinstance(at_rest, bool):
        raise TangyError(f"gesture.starts_at_rest must be true or false, not {at_rest!r}")
    percepts, seats = _percepts(data.get("percepts", {}))
    joints = _joints(data.get("joints", {}))
    if gesture is not None and not joints:
        raise TangyError("gesture: list how Tangy's arm joints map onto the robot's under [joints.NAME]")
    _known_keys(_table(data, "timeouts"), (*DEFAULT_TIMEOUTS, "feedback_stall"), "timeouts")
    for arm in arms:
        if arm and not any(j.tangy.startswith(f"{arm}_") for j in joints):
            raise TangyError(f"gesture.{arm}: map Tangy's {arm}_* joints onto the robot's under [joints.{arm}_...]")
    timeouts = {**DEFAULT_TIMEOUTS, **{k: _positive(v, f"timeouts.{k}") for k, v in _table(data, "timeouts").items()
                                       if k != "feedback_stall"}}
    stall = _positive(_table(data, "timeouts").get("feedback_stall", DEFAULT_FEEDBACK_STALL), "timeouts.feedback_stall")
    return RobotProfile(url=url, ros=ros, speech=speech, gesture=gesture, navigation=navigation, tablet=tablet,
                        stop=stop, frame=str(_table(data, "navigation").get("frame", "map")), joints=joints,
                        limits=_limits(_table(data, "limits"), joints), percepts=percepts, seat_topics=seats,
                        timeouts=timeouts, feedback_stall=stall, behavior_topic=behavior_topic, laser=laser,
                        odometry=odometry, joint_states=joint_states, arm_starts_at_rest=at_rest, arms=arms)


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


def _known_keys(table: Mapping[str, Any], known: tuple[str, ...], where: str) -> None:
    """A key the profile does not know is a typo (``[tablett]``, ``[speech] foo``): name it."""
    unknown = [key for key in table if key not in known]
    if unknown:
        what = "table" if not where else "key"
        place = f"{where}.{unknown[0]}" if where else f"[{unknown[0]}]"
        raise TangyError(f"{place}: no such {what} in a robot profile; {'tables' if not where else where + ' takes'}: "
                         f"{', '.join(known)}")


def _endpoint(table: Mapping[str, Any], where: str, types: tuple[str, ...] | None = None,
              extra: tuple[str, ...] = ()) -> Endpoint:
    _known_keys(table, (*ENDPOINT_KEYS, *extra), where)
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


ARMS = ("left", "right")


def _arms(data: Mapping[str, Any], ros: int) -> dict[str, Endpoint]:
    """``[gesture]``'s one action, or ``[gesture.left]`` and / or ``[gesture.right]``: a robot
    whose arms have a controller each gets each arm's part of the same timed trajectory."""
    table = _table(data, "gesture")
    sides = [arm for arm in ARMS if arm in table]
    if not sides:
        endpoint = _modality(data, "gesture", ros)
        return {"": endpoint} if endpoint is not None else {}
    if any(k in table for k in ("action", "topic")):
        raise TangyError("gesture: give one action for both arms, or [gesture.left] and [gesture.right], not both")
    _known_keys(table, (*ARMS, "starts_at_rest"), "gesture")
    return {arm: _modality(table, arm, ros, f"gesture.{arm}", "gesture") for arm in sides}  # type: ignore[misc]


def _modality(data: Mapping[str, Any], modality: str, ros: int, where: str = "",
              kind: str = "") -> Endpoint | None:
    if modality not in data:
        return None
    where = where or modality
    extra = ("frame",) if modality == "navigation" else ("starts_at_rest",) if modality == "gesture" else ()
    endpoint = _endpoint(_table(data, modality), where, ACTION_TYPES[kind or modality][ros], extra)
    if endpoint.kind != "action":
        raise TangyError(f"{where} is an action (action = \"/...\"), not a topic")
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
            _known_keys(table, ("seats",), where)
            for seat, seat_table in _table(table, "seats", where).items():
                if not seat.isdigit() or int(seat) < 1:
                    raise TangyError(f"{where}.seats: {seat!r} is not a seat number")
                seats.setdefault(name, {})[int(seat)] = _endpoint(seat_table, f"{where}.seats.{seat}", BOOL)
            continue
        # an activity's own percept: a reader node's JSON, or the camera images Tangy reads itself
        types = {"robot_location": POSE, "console": BOOL}.get(name, STRING + IMAGES)
        percepts[name] = _endpoint(table, where, types)
    return percepts, seats


def _joints(data: Any) -> tuple[JointMap, ...]:
    if not isinstance(data, Mapping):
        raise TangyError("joints must be a table ([joints.NAME])")
    known = urdf_joints()
    maps: list[JointMap] = []
    for tangy, table in data.items():
        where = f"joints.{tangy}"
        if tangy not in known:
            raise TangyError(f"{where}: Tangy's URDF has no joint {tangy!r}; its joints: {', '.join(sorted(known))}")
        if not isinstance(table, Mapping):
            raise TangyError(f"{where} must be a table with name, sign and offset")
        _known_keys(table, ("name", "sign", "offset", "lower", "upper"), where)
        sign = table.get("sign", 1)
        if sign not in (1, -1) or isinstance(sign, bool):
            raise TangyError(f"{where}.sign must be 1 or -1, not {sign!r}")
        offset = table.get("offset", 0.0)
        if isinstance(offset, bool) or not isinstance(offset, int | float) or not math.isfinite(offset):
            raise TangyError(f"{where}.offset must be a finite number of radians, not {offset!r}")
        if abs(offset) > 2 * math.pi:
            raise TangyError(f"{where}.offset = {offset:g} is beyond ±2π: offsets are radians "
                             f"({offset:g}° would be {math.radians(offset):.4f})")
        name = _text(table, "name", where)
        twin = next((m.tangy for m in maps if m.robot == name), None)
        if twin is not None:
            raise TangyError(f"{where}: joints.{twin} already maps onto the robot's joint {name!r}; "
                             "each robot joint takes one of Tangy's")
        lower, upper = (_radians(table.get(k, default), f"{where}.{k}") for k, default in
                        (("lower", -math.inf), ("upper", math.inf)))
        if lower >= upper:
            raise TangyError(f"{where}: lower ({lower:g}) must be below upper ({upper:g}), in the robot's radians")
        maps.append(JointMap(tangy, name, sign, float(offset), lower, upper))
    return tuple(maps)


def _radians(value: Any, where: str) -> float:
    if value in (-math.inf, math.inf):
        return value
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise TangyError(f"{where} must be a finite number of radians, not {value!r}")
    return float(value)


def _limits(table: Mapping[str, Any], joints: tuple[JointMap, ...] = ()) -> SafetyLimits:
    """The robot's own limits: any of them may be lower than Tangy's, none higher. The joints'
    own ranges only narrow Tangy's (the planner checks both), in Tangy's angles."""
    from tangy_bt.behavior import ARM_JOINTS

    ceiling = SafetyLimits()
    ranges = {j.tangy: j.tangy_range() for j in joints if math.isfinite(j.lower) or math.isfinite(j.upper)}
    given: dict[str, Any] = {"arm_ranges": tuple(ranges.get(j, (-math.inf, math.inf)) for j in ARM_JOINTS)
                             } if ranges else {}
    for key, value in table.items():
        if not hasattr(ceiling, key) or key in ("speed_factor", "arm_ranges"):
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
# tangy_msgs/action/Say is a PLACEHOLDER (no such package is published): put your robot's TTS
# action here, e.g. TIAGo's (see docs/robot.md).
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
# Each gesture starts where the arm is, read from [joint_states]; with no joint state heard,
# gestures are refused, unless the arm is known to start at Tangy's rest pose (mapped):
# starts_at_rest = true

[joint_states]
topic = "/joint_states"
type = "sensor_msgs/msg/JointState"

[navigation]
action = "/navigate_to_pose"
type = "nav2_msgs/action/NavigateToPose"            # ROS 1: /move_base, move_base_msgs/MoveBaseAction
frame = "map"

[tablet]
topic = "/tablet/text"
type = "std_msgs/String"

[stop]
# Gets a zero velocity when the emergency stop is pressed or the link comes back
# (geometry_msgs/TwistStamped for Jazzy's diff_drive_controller and newer Nav2).
topic = "/cmd_vel"
type = "geometry_msgs/Twist"

# Optional: a topic Tangy publishes on, saying which behavior it carries out and to whom
# (JSON), for logs. Only Tangy publishes it, so it is not on the robot before Tangy runs and
# 'tangy robot check' cannot find it; leave it out unless something on the robot listens.
# [behavior_topic]
# topic = "/tangy/behavior"
# type = "std_msgs/String"

[percepts.robot_location]
topic = "/amcl_pose"
type = "geometry_msgs/PoseWithCovarianceStamped"

# A robot without localisation of its own: Tangy localises it on the laptop against the room's
# map (--room FILE, --driver robot_location=laser) from its laser and its wheel odometry. The
# laser is taken to be at the base's centre, facing forward.
# [laser]
# topic = "/scan"
# type = "sensor_msgs/msg/LaserScan"
# [odometry]
# topic = "/odom"
# type = "nav_msgs/msg/Odometry"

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

# An activity's own percept: the camera's images, read by Tangy's own card or paddle reader
# (sensor_msgs/CompressedImage, or sensor_msgs/Image in bgr8, rgb8, mono8, bgra8 or rgba8) ...
# [percepts.user_view]
# topic = "/camera/color/image_raw/compressed"
# type = "sensor_msgs/msg/CompressedImage"
# ... or a perception node's reading on the robot, as JSON in a std_msgs/String:
# [percepts.paddles]
# topic = "/tangy/paddles"
# type = "std_msgs/msg/String"

# Tangy's arm joints (tangy_bt/robot_model/tangy.urdf) onto the joints [gesture]'s controller
# drives (here a one-arm /arm_controller with arm_1_joint ... arm_7_joint, as on TIAGo):
# robot = sign * tangy + offset, in radians; lower / upper: the robot's own range (radians),
# which narrows Tangy's. A ros2_control joint_trajectory_controller refuses goals that name
# fewer joints than it drives unless it runs with allow_partial_joints_goal: true.
[joints.right_shoulder_pitch]
name = "arm_1_joint"
sign = 1
offset = 0.0
[joints.right_elbow]
name = "arm_4_joint"
sign = -1
offset = 0.0
# lower = -2.3
# upper = 0.0
# A robot with a controller per arm names each one instead of [gesture]'s action:
# [gesture.left]
# action = "/arm_left_controller/follow_joint_trajectory"
# type = "control_msgs/action/FollowJointTrajectory"
# [gesture.right]
# action = "/arm_right_controller/follow_joint_trajectory"
# type = "control_msgs/action/FollowJointTrajectory"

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
