"""Does the robot have what its profile names? Each topic with its type, each action server
(ROS 2: rosapi's list, and its type among the robot's interfaces where rosapi lists them; ROS 1:
its actionlib goal topic and type), the mapped joints among one ``/joint_states`` message's, and
— for an activity — a topic for every percept it reads from the robot. ``tangy robot check``
prints the lines; ``run`` and ``teach`` refuse to start a game on a robot that lacks something,
with the same lines (:func:`fits` for the robot, :func:`needs` for the game, both shared), so a
check with ``--activity`` that passes means the game starts, and one that fails means it does not."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from tangy_bt.errors import TangyError
from tangy_bt.ros.profile import RobotProfile, load
from tangy_bt.ros.transport import Transport

TIMEOUT = 5.0
JOINT_STATES = "/joint_states"
NO_ROSAPI = ("is rosapi running on the robot? Start it with 'ros2 run rosapi rosapi_node' (ROS 1: 'rosrun rosapi "
             "rosapi_node'); rosbridge's websocket launch file starts it too")


def _same_type(a: str, b: str) -> bool:
    """``std_msgs/String`` and ``std_msgs/msg/String`` name the same type."""
    return a.replace("/msg/", "/") == b.replace("/msg/", "/")


def check(robot: RobotProfile, transport: Transport, *, joints: bool = False) -> list[str]:
    """One line per endpoint of the profile: ``ok ...`` or what is missing or of the wrong type
    (rosapi's ``/rosapi/topics`` and, for ROS 2, ``/rosapi/action_servers``); with ``joints``
    the mapped joints against one ``/joint_states`` message (:func:`fits`)."""
    listed = _rosapi(transport, "/rosapi/topics", "rosapi/Topics")
    topics = dict(zip(listed.get("topics", []), listed.get("types", [])))
    servers: list[str] = []
    interfaces: set[str] | None = None
    if robot.ros == 2:
        servers = _rosapi(transport, "/rosapi/action_servers", "rosapi/GetActionServers").get("action_servers", [])
        interfaces = _interfaces(transport)
    lines = []
    for key, endpoint in robot.endpoints().items():
        where = f"{key}: {endpoint.kind} {endpoint.name} ({endpoint.type})"
        if endpoint.kind == "topic":
            have = topics.get(endpoint.name)
            if have is None:
                lines.append(f"missing {where}: the robot has no such topic")
            elif not _same_type(have, endpoint.type):
                lines.append(f"wrong type {where}: the robot's topic is a {have}")
            else:
                lines.append(f"ok {where}")
        elif robot.ros == 1:
            goal = f"{endpoint.name}/goal"
            want = endpoint.type.removesuffix("Action") + "ActionGoal"
            have = topics.get(goal)
            if have is None:
                lines.append(f"missing {where}: the robot has no actionlib server there ({goal})")
            elif not _same_type(have, want):
                lines.append(f"wrong type {where}: its goal topic is a {have}")
            else:
                lines.append(f"ok {where}")
        elif endpoint.name not in servers:
            lines.append(f"missing {where}: the robot has no such action server")
        elif interfaces is not None and endpoint.type not in interfaces:
            lines.append(f"wrong type {where}: the robot has no interface {endpoint.type} installed")
        else:
            lines.append(f"ok {where}")
    if joints and robot.joints and JOINT_STATES in topics:
        lines += joint_lines(robot, transport)
    return lines


def _rosapi(transport: Transport, service: str, srv_type: str) -> dict[str, Any]:
    try:
        return transport.call_service(service, srv_type, {}, TIMEOUT)
    except TangyError as exc:
        raise TangyError(f"{exc}: {NO_ROSAPI}") from None


def _interfaces(transport: Transport) -> set[str] | None:
    """The message, service and action types installed on the robot (rosapi's
    ``/rosapi/interfaces``, ROS 2 Humble on); None when this rosapi cannot tell."""
    try:
        return set(transport.call_service("/rosapi/interfaces", "rosapi/Interfaces", {}, TIMEOUT)["interfaces"])
    except (TangyError, KeyError, TypeError):
        return None


def joint_lines(robot: RobotProfile, transport: Transport) -> list[str]:
    """The profile's robot joints against the names in one ``/joint_states`` message."""
    import threading

    heard: list[dict[str, Any]] = []
    arrived = threading.Event()

    def take(msg: dict[str, Any]) -> None:
        if not heard:  # one message is enough (a game's link goes on carrying them)
            heard.append(msg)
        arrived.set()
    transport.subscribe(JOINT_STATES, "sensor_msgs/JointState" if robot.ros == 1 else "sensor_msgs/msg/JointState",
                        take)
    if not arrived.wait(TIMEOUT):
        return [f"unchecked joints: no message on {JOINT_STATES} within {TIMEOUT:g} s"]
    names = set(heard[0].get("name", []))
    wrong = [f"missing joints.{j.tangy}: the robot's {JOINT_STATES} has no joint {j.robot!r} "
             f"(it has {', '.join(sorted(names)) or 'none'})" for j in robot.joints if j.robot not in names]
    return wrong or [f"ok joints: {', '.join(j.robot for j in robot.joints)} are in the robot's {JOINT_STATES}"]


def uncovered(robot: RobotProfile, activity: Any, chosen: Mapping[str, str]) -> list[str]:
    """A line for each percept the activity reads from the robot (its driver is ``ros``, unless
    ``chosen`` swaps it) that the profile maps no topic for."""
    from tangy_bt.nodes.sensing import all_percepts

    return [f"missing percepts.{p}: {activity.title} reads it from the robot; add [percepts.{p}] to robot.toml, "
            f"or take it from elsewhere with --driver {p}=NAME" for p in all_percepts(activity)
            if chosen.get(p, "ros") == "ros" and p not in robot.percepts and p not in robot.seat_topics]


def unserved(robot: RobotProfile, activity: Any, chosen: Mapping[str, str]) -> list[str]:
    """A line for each of speech, gesture, tablet and navigation the game does on the robot (its
    driver is ``ros``, unless ``chosen`` swaps it) that the profile has no table for."""
    from tangy_bt.registry import BUILTIN_MODALITIES

    return [f"missing {m}: {activity.title} needs the robot's {m}; add [{m}] to robot.toml, or choose another "
            f"{m} driver with --driver {m}=NAME" for m in BUILTIN_MODALITIES
            if chosen.get(m, "ros") == "ros" and getattr(robot, m) is None]


def needs(robot: RobotProfile, activity: Any, chosen: Mapping[str, str] | None = None) -> list[str]:
    """Does the profile fit the game: a line for each modality and percept the activity takes
    from the robot that the profile does not map. ``tangy robot check --activity`` prints them;
    ``run`` and ``teach`` refuse on them (:func:`on_robot`), so the two always agree."""
    chosen = chosen or {}
    return unserved(robot, activity, chosen) + uncovered(robot, activity, chosen)


def fits(robot: RobotProfile, transport: Transport) -> list[str]:
    """Does the robot fit the profile: its topics, actions and mapped joints (:func:`check`).
    ``tangy robot check`` prints the lines; a game connecting (``tangy run``, ``teach``) refuses
    on the first problem, before anything moves."""
    return check(robot, transport, joints=True)


def problems(lines: list[str]) -> list[str]:
    return [line for line in lines if not line.startswith("ok")]


def check_file(path: Path, timeout: float, *, activity: Any = None,
               chosen: Mapping[str, str] | None = None) -> list[str]:
    """Read the profile, connect to its robot and :func:`check` it, and with ``activity`` its
    percepts (TangyError: a bad profile, or no rosbridge at its address)."""
    from tangy_bt.ros.rosbridge import RosbridgeTransport

    robot = load(path)
    transport = RosbridgeTransport(robot.url)
    transport.connect(timeout)
    try:
        found = fits(robot, transport)
    finally:
        transport.close()
    return found + (needs(robot, activity, chosen) if activity is not None else [])


def in_words(path: Path, timeout: float = TIMEOUT) -> tuple[bool, str]:
    """Whether the robot is ready for a game, and why, in the caregiver's words (the app's
    *Robot* choice): the first thing missing, or what stops it connecting."""
    try:
        lines = check_file(path, timeout)
    except TangyError as exc:
        return False, f"The robot cannot be used: {exc}."
    wrong = problems(lines)
    if not wrong:
        return True, f"The robot is ready: all {len(lines)} of the topics and actions its profile names are there."
    more = f" (and {len(wrong) - 1} more; 'tangy robot check' lists them)" if len(wrong) > 1 else ""
    return False, f"The robot is not ready: {wrong[0]}{more}."


def on_robot(activity: Any, path: Path, chosen: Mapping[str, str] | None = None) -> dict[str, Any]:
    """What a game or a teaching session on a ROS robot needs: the profile (checked, the
    activity's percepts covered, before anything connects or moves), the wall clock, the robot's
    limits, every slot on ``ros`` but those ``chosen`` swaps (``--driver SLOT=NAME``)."""
    from tangy_bt.nodes.sensing import all_percepts
    from tangy_bt.registry import BUILTIN_MODALITIES

    robot = load(path)
    chosen = dict(chosen or {})
    missing = needs(robot, activity, chosen)
    if missing:
        more = f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""
        raise TangyError(f"the robot profile does not cover the activity: {missing[0]}{more}")
    slots = [*BUILTIN_MODALITIES, *activity.modalities, *all_percepts(activity)]
    return {"robot": robot, "realtime": True, "limits": robot.limits,
            "drivers": {**{slot: "ros" for slot in slots}, **chosen}}
