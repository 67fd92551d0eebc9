"""Does the robot have what its profile names? Each topic with its type, each action server
(ROS 2: rosapi's list; ROS 1: its actionlib goal topic and type). ``tangy robot check`` prints
the lines; the ``ros`` environment refuses to start a game on a robot that lacks something."""

from __future__ import annotations

from tangy_bt.ros.profile import RobotProfile
from tangy_bt.ros.transport import Transport

TIMEOUT = 5.0


def _same_type(a: str, b: str) -> bool:
    """``std_msgs/String`` and ``std_msgs/msg/String`` name the same type."""
    return a.replace("/msg/", "/") == b.replace("/msg/", "/")


def check(robot: RobotProfile, transport: Transport) -> list[str]:
    """One line per endpoint of the profile: ``ok ...`` or what is missing or of the wrong type
    (rosapi's ``/rosapi/topics`` and, for ROS 2, ``/rosapi/action_servers``)."""
    listed = transport.call_service("/rosapi/topics", "rosapi/Topics", {}, TIMEOUT)
    topics = dict(zip(listed.get("topics", []), listed.get("types", [])))
    servers: list[str] = []
    if robot.ros == 2:
        servers = transport.call_service("/rosapi/action_servers", "rosapi/GetActionServers", {},
                                         TIMEOUT).get("action_servers", [])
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
        else:
            lines.append(f"ok {where}" if endpoint.name in servers
                         else f"missing {where}: the robot has no such action server")
    return lines


def problems(lines: list[str]) -> list[str]:
    return [line for line in lines if not line.startswith("ok")]
