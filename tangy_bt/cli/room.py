"""``tangy room``: the facility's activity room as a file, a ROS map, and a picture."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.cli import numbers
from tangy_bt.cli.arguments import add_facility
from tangy_bt.cli.outputs import output_file, writing
from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry


def add_room_argument(parser: argparse.ArgumentParser) -> None:
    """``--room`` of ``tangy run`` and ``tangy teach``: which room a game or a teaching session is in."""
    parser.add_argument("--room", metavar="FILE",
                        help="the activity room: residents sit at its seats and the robot plans its way around "
                             "tables and people; a file from 'tangy room template', 'default' (two tables of six, "
                             "the default in the simulated room) or 'plain' (rows of seats, the base driving "
                             "straight)")


def game_room(given: str | None, environment: str) -> Any:
    """``--room`` as a loaded room: the default room unless named, except on a robot."""
    from tangy_bt.navigation.floor_plan import for_game

    return for_game(given, on_robot=environment != "sim")


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    room = sub.add_parser("room", help="the activity room: a room file, its ROS map, a picture of it")
    actions = room.add_subparsers(dest="room_command", required=True, parser_class=parser_class, metavar="ACTION")
    template = actions.add_parser("template", help="write the default room file (two tables of six) to edit")
    template.add_argument("--out", type=output_file, required=True, help="the .toml file to write")
    make = actions.add_parser("make", help="turn a room file into an occupancy grid (ROS map_server PGM + YAML)")
    make.add_argument("room", type=Path, nargs="?", help="the room file (default: the simulation's room)")
    make.add_argument("--out", type=Path, required=True, help="the map's name: writes NAME.pgm and NAME.yaml")
    make.add_argument("--resolution", type=numbers.finite_float(0.01, 0.5), default=0.05,
                      help="metres per cell (0.01 to 0.5, default 0.05)")
    imported = actions.add_parser("import-map", help="make the facility's room from a robot's map (map_server YAML "
                                  "and image): the front and seats added on it")
    imported.add_argument("map", type=Path, nargs="?",
                          help="the map's YAML (beside its .pgm), as map_server or map_saver wrote it")
    imported.add_argument("--robot", type=Path, metavar="FILE",
                          help="instead of a file: take the map the robot publishes (its profile: robot.toml)")
    imported.add_argument("--topic", default="/map", help="with --robot: the nav_msgs/OccupancyGrid topic (/map)")
    imported.add_argument("--front", type=numbers.finite_float(-360, 360), nargs=3, required=True,
                          metavar=("X", "Y", "HEADING"),
                          help="where the robot stands to lead the game on the map (m) and its heading (degrees)")
    imported.add_argument("--seat", type=numbers.finite_float(-100, 100), nargs=3, action="append", default=[],
                          metavar=("N", "X", "Y"), help="a seat: its number and where it is on the map (repeat)")
    imported.add_argument("--out", type=output_file, help="the room file to write (default: FACILITY/room.toml)")
    imported.add_argument("--name", default="", help="the room's name (default: the file's)")
    add_facility(imported)
    show = actions.add_parser("show", help="draw the map, seats, approach poses, front and inflation")
    show.add_argument("room", type=Path, nargs="?",
                      help="a room file (.toml) or a ROS map (.yaml) (default: the simulation's room)")
    show.add_argument("--out", type=output_file, required=True, help="the .png to write")
    show.add_argument("--path-to", type=numbers.positive_int, metavar="SEAT", action="append", default=[],
                      help="also plan and draw the path from the front to this seat")


def cmd_room(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.navigation import floor_plan as rooms
    from tangy_bt.navigation import grid as grids
    from tangy_bt.navigation.room_grid import from_room

    if args.room_command == "template":
        if args.out.exists():
            raise TangyError(f"{args.out} exists; give another --out (nothing was overwritten)")
        write_text_atomic(args.out, rooms.default_room_text())
        print(f"Wrote {args.out}: edit it, then 'tangy room show {args.out} --out room.png'")
        return 0
    if args.room_command == "make":
        room = rooms.named(args.room)
        made = from_room(room, args.resolution)
        pgm, meta = grids.write_ros(made, args.out)
        print(f"Wrote {pgm} and {meta}: {made.shape[1]} x {made.shape[0]} cells of {args.resolution} m")
        return 0
    if args.room_command == "import-map":
        return _import_map(args)
    from tangy_bt.navigation.drawing import draw
    from tangy_bt.navigation.planner import GlobalPlanner, approach_pose

    if args.room is not None and args.room.suffix in (".yaml", ".yml"):
        room, made = None, grids.read_ros(args.room)
    else:
        room = rooms.named(args.room)
        made = from_room(room)
    paths = []
    if args.path_to:
        if room is None:
            raise TangyError("--path-to needs a room file (a map alone has no seats)")
        planner = GlobalPlanner(made)
        people = [s.at for s in room.seats]
        paths = [planner.plan(room.front[:2], approach_pose(room.seat(n), room)[:2], people) for n in args.path_to]
    out = draw(made, room, args.out, paths)
    lengths = "".join(f"; path to seat {n}: {p.length:.2f} m" for n, p in zip(args.path_to, paths))
    print(f"Wrote {out}{lengths}")
    return 0


def _import_map(args: argparse.Namespace) -> int:
    from tangy_bt.facility_folder import FacilityFolder
    from tangy_bt.navigation.floor_plan import Seat
    from tangy_bt.navigation.grid import read_ros
    from tangy_bt.navigation.map_import import import_map

    if (args.map is None) == (args.robot is None):
        raise TangyError("import-map takes the map's YAML file or --robot FILE (the map the robot publishes), "
                         "one of them")
    grid = read_ros(args.map) if args.map is not None else _robots_map(args.robot, args.topic)
    seats = []
    for number, x, y in args.seat:
        if not number.is_integer() or number < 1:
            raise TangyError(f"--seat {number:g} {x:g} {y:g}: a seat's number is a whole number from 1")
        seats.append(Seat(int(number), (x, y)))
    out = args.out or FacilityFolder.at(args.facility).room
    with writing(out):
        out.parent.mkdir(parents=True, exist_ok=True)
        room_file, meta = import_map(grid, out, tuple(args.front), seats, args.name)
    print(f"Wrote {room_file} on the map {meta.name} ({grid.shape[1]} x {grid.shape[0]} cells of "
          f"{grid.resolution:g} m), {len(seats)} seat(s): look at it with 'tangy room show {room_file} --out room.png'")
    return 0


MAP_WAIT = 10.0  # s: map_server latches its map, so it comes at once or not at all


def _robots_map(profile_file: Path, topic: str) -> Any:
    """The ``nav_msgs/OccupancyGrid`` the robot publishes on ``topic``, as a map."""
    import threading

    from tangy_bt.ros import profile
    from tangy_bt.ros.environment import CONNECT_TIMEOUT
    from tangy_bt.ros.messages import occupancy_grid
    from tangy_bt.ros.rosbridge import RosbridgeTransport

    robot = profile.load(profile_file)
    transport = RosbridgeTransport(robot.url)
    transport.connect(CONNECT_TIMEOUT)
    heard: list[dict[str, Any]] = []
    came = threading.Event()
    try:
        transport.subscribe(topic, "nav_msgs/OccupancyGrid" if robot.ros == 1 else "nav_msgs/msg/OccupancyGrid",
                            lambda msg: (heard.append(msg), came.set()))
        if not came.wait(MAP_WAIT):
            raise TangyError(f"no map came on {topic} within {MAP_WAIT:g} s (is map_server or SLAM running on the "
                             "robot?)")
    finally:
        transport.close()
    return occupancy_grid(heard[0], topic)
