"""``tangy robot``: a real robot's profile (``template``) and whether the robot has what it names
(``check``); and what ``run`` and ``teach`` need for ``--environment ros --robot FILE``."""

from __future__ import annotations

import argparse
import sys
import threading
from pathlib import Path
from typing import Any

from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.cli.arguments import add_driver
from tangy_bt.cli.numbers import whole_number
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
    check.add_argument("--activity", help="also check the percepts this activity reads from the robot")
    add_driver(check)
    fake = actions.add_parser("fake", help="a simulated robot behind rosbridge on 127.0.0.1, and its profile: "
                                           "try the bridge without a robot (Ctrl-C ends it)")
    fake.add_argument("--port", type=whole_number(1, 65535), default=9090,
                      help="the rosbridge port on 127.0.0.1 (default 9090)")
    fake.add_argument("--ros", type=int, choices=(1, 2), default=2, help="speak ROS 1 or ROS 2 (default 2)")
    fake.add_argument("--profile-out", type=Path, required=True, metavar="FILE",
                      help="write the robot's profile here (never overwritten; "
                           "a file holding exactly this profile, from a fake started the same way, is reused)")
    fake.add_argument("--activity", help="the activity its simulated room is set for (default: the first installed)")
    fake.add_argument("--players", type=whole_number(1, 12), default=4,
                      help="residents in its simulated room (1-12, default 4)")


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
    if args.robot_command == "fake":
        return serve_fake_robot(args, registry)
    from tangy_bt.ros.check import check_file

    activity = registry.activity(args.activity) if args.activity else None
    found = check_file(args.profile, CHECK_TIMEOUT, activity=activity, chosen=dict(args.driver))
    for line in found:
        print(line)
    missing = [line for line in found if not line.startswith("ok")]
    summary = f"{len(found) - len(missing)} of {len(found)} found"
    print(summary + (f"; {len(missing)} missing or of the wrong type" if missing else ""))
    return EXIT_MISSING if missing else 0


def serve_fake_robot(args: argparse.Namespace, registry: PluginRegistry) -> int:
    """The test robot (:mod:`tangy_bt.ros.fake_robot`) on a port of 127.0.0.1 until Ctrl-C."""
    try:
        from tangy_bt.ros import fake_robot
    except ImportError as missing:
        raise TangyError(f"the fake robot needs the ros extra ({missing.name} is missing): "
                         "pip install '.[ros]'") from None
    names = registry.activity_names
    if not names:
        raise TangyError("no activity is installed for the fake robot's room")
    activity = registry.activity(args.activity or names[0])
    robot = fake_robot.SimulatedRobot(ros=args.ros)
    try:
        url = robot.start(args.port)
    except OSError as exc:
        raise TangyError(f"cannot serve on 127.0.0.1:{args.port}: {exc.strerror or exc}; try another --port") from None
    profile = robot.profile_toml()
    if not args.profile_out.exists():
        write_text_atomic(args.profile_out, profile)
    elif not _same_text(args.profile_out, profile):  # the same profile again (a restarted fake) is reused
        robot.close()
        raise TangyError(f"{args.profile_out} exists and is not this robot's profile; give another --profile-out "
                         "(nothing was overwritten)")
    robot.attach(fake_robot.standalone_room(activity, players=args.players))
    print(f"A fake ROS {args.ros} robot ({activity.title}'s room, {args.players} residents) serves rosbridge at "
          f"{url}; its profile is {args.profile_out}. Ctrl-C ends it.", flush=True)
    try:
        threading.Event().wait()
    except KeyboardInterrupt:
        pass
    finally:
        robot.close()
    return 0


def _same_text(path: Path, text: str) -> bool:
    try:
        return path.is_file() and path.read_text() == text
    except (OSError, UnicodeDecodeError):
        return False


def ros_session_settings(activity: Any, robot_file: Path | None, environment: str,
                         chosen: dict[str, str] | None = None) -> dict[str, Any]:
    """``--environment`` and ``--robot`` as a game's or teaching session's settings
    (:func:`tangy_bt.ros.check.on_robot`); nothing for the simulated room."""
    if environment != "ros":
        if robot_file is not None:
            raise TangyError("--robot goes with --environment ros")
        return {}
    if robot_file is None:
        raise TangyError("--environment ros needs the robot's profile: --robot FILE (see 'tangy robot template')")
    from tangy_bt.ros.check import on_robot

    return on_robot(activity, robot_file, chosen or {})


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
