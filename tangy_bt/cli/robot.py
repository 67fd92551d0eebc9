"""``tangy robot``: a real robot's profile (``template``) and whether the robot has what it names
(``check``); and what ``run`` and ``teach`` need for ``--environment ros --robot FILE``."""

from __future__ import annotations

import argparse
import sys
import threading
from pathlib import Path
from typing import Any

from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry

CHECK_TIMEOUT = 5.0
EXIT_MISSING = 1


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    robot = sub.add_parser("robot", help="a real robot over ROS: write its profile, check the robot against it")
    actions = robot.add_subparsers(dest="robot_command", required=True, parser_class=parser_class, metavar="ACTION")
    template = actions.add_parser("template", help="write a commented robot profile (robot.toml) to edit")
    template.add_argument("--out", type=Path, required=True, help="the .toml file to write")
    check = actions.add_parser("check", help="connect, and list which of the profile's topics and actions the "
                                             "robot has with the right types")
    check.add_argument("profile", type=Path)


def add_robot_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robot", type=Path, metavar="FILE",
                        help="with --environment ros: the robot's profile (see 'tangy robot template')")


def cmd_robot(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.ros import profile

    if args.robot_command == "template":
        if args.out.exists():
            raise TangyError(f"{args.out} exists; give another --out (nothing was overwritten)")
        write_text_atomic(args.out, profile.TEMPLATE)
        print(f"Wrote {args.out}: edit it for your robot, then 'tangy robot check {args.out}'")
        return 0
    from tangy_bt.ros.check import check
    from tangy_bt.ros.rosbridge import RosbridgeTransport

    robot = profile.load(args.profile)
    transport = RosbridgeTransport(robot.url)
    transport.connect(CHECK_TIMEOUT)
    try:
        found = check(robot, transport)
    finally:
        transport.close()
    for line in found:
        print(line)
    missing = [line for line in found if not line.startswith("ok")]
    summary = f"{len(found) - len(missing)} of {len(found)} found"
    print(summary + (f"; {len(missing)} missing or of the wrong type" if missing else ""))
    return EXIT_MISSING if missing else 0


def ros_session_settings(activity: Any, robot_file: Path | None, environment: str) -> dict[str, Any]:
    """What a game or a teaching session on a ROS robot needs: the profile (checked, before
    anything connects or moves), the wall clock, the robot's limits, every slot on ``ros``."""
    if environment != "ros":
        if robot_file is not None:
            raise TangyError("--robot goes with --environment ros")
        return {}
    if robot_file is None:
        raise TangyError("--environment ros needs the robot's profile: --robot FILE (see 'tangy robot template')")
    from tangy_bt.nodes.sensing import all_percepts
    from tangy_bt.registry import BUILTIN_MODALITIES
    from tangy_bt.ros import profile

    robot = profile.load(robot_file)
    slots = [*BUILTIN_MODALITIES, *activity.modalities, *all_percepts(activity)]
    return {"robot": robot, "realtime": True, "limits": robot.limits, "drivers": {slot: "ros" for slot in slots}}


def console_controls(session: Any) -> None:
    """The caregiver's console on the command line while a game runs on a robot: type ``stop``,
    ``release``, ``pause`` or ``resume`` (and Enter). The game pauses by itself when the link
    drops and goes on only on ``resume``. Each word acts through the session's stop contract
    and says whether every part of the robot confirmed it."""
    actions = {"stop": session.emergency_stop, "release": session.release_stop,
               "pause": lambda: session.pause(by="the console"), "resume": session.resume}

    def listen() -> None:
        for line in sys.stdin:
            word = line.strip().lower()
            action = actions.get(word)
            if action is None:
                print(f"tangy: type {', '.join(actions)}", file=sys.stderr)
                continue
            print(f"tangy: {word}: {action().words()}", file=sys.stderr)
    threading.Thread(target=listen, daemon=True, name="tangy console").start()
