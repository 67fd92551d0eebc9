"""``tangy room``: the facility's activity room as a file, a ROS map, and a picture."""

from __future__ import annotations

import argparse
from pathlib import Path

from tangy_bt.cli import numbers
from tangy_bt.cli.outputs import output_file
from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry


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
    show = actions.add_parser("show", help="draw the map, seats, approach poses, front and inflation")
    show.add_argument("room", type=Path, nargs="?",
                      help="a room file (.toml) or a ROS map (.yaml) (default: the simulation's room)")
    show.add_argument("--out", type=output_file, required=True, help="the .png to write")
    show.add_argument("--path-to", type=numbers.positive_int, metavar="SEAT", action="append", default=[],
                      help="also plan and draw the path from the front to this seat")


def cmd_room(args: argparse.Namespace, registry: PluginRegistry) -> int:
    from tangy_bt.navigation import grid as grids
    from tangy_bt.navigation import room as rooms

    if args.room_command == "template":
        if args.out.exists():
            raise TangyError(f"{args.out} exists; give another --out (nothing was overwritten)")
        write_text_atomic(args.out, rooms.default_room_text())
        print(f"Wrote {args.out}: edit it, then 'tangy room show {args.out} --out room.png'")
        return 0
    if args.room_command == "make":
        room = rooms.named(args.room)
        made = grids.from_room(room, args.resolution)
        pgm, meta = grids.write_ros(made, args.out)
        print(f"Wrote {pgm} and {meta}: {made.shape[1]} x {made.shape[0]} cells of {args.resolution} m")
        return 0
    from tangy_bt.navigation.drawing import draw
    from tangy_bt.navigation.planner import GlobalPlanner, approach_pose

    if args.room is not None and args.room.suffix in (".yaml", ".yml"):
        room, made = None, grids.read_ros(args.room)
    else:
        room = rooms.named(args.room)
        made = grids.from_room(room)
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
