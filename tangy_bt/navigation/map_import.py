"""A facility's room from a robot's own map (``tangy room import-map``): the map a robot made of
the room (map_server's YAML and image, or its ``nav_msgs/OccupancyGrid``) becomes a room file
naming that map, with the robot's place at the front and the seats.

The map is written again beside the room file, as map_server's trinary PGM and YAML: the room
no longer depends on where the robot's files were, and a map that cannot be read is refused
before anything is written. The room is checked (the front and every seat on free floor of the
map) before the room file appears; nothing already there is overwritten.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.navigation.floor_plan import Seat, parse
from tangy_bt.navigation.grid import OccupancyGrid, write_ros


def map_stem(room_file: Path) -> Path:
    """Where a room file's own copy of its map goes: ``room.toml`` → ``room-map.pgm`` / ``.yaml``."""
    return room_file.with_name(f"{room_file.stem}-map")


def room_text(name: str, map_file: str, front: tuple[float, float, float], seats: Sequence[Seat]) -> str:
    lines = [
        "# An activity room on a robot's map (tangy room import-map). Metres in the map's frame;",
        "# headings in degrees. Add a [[seats]] entry per seat (number, at = [x, y]) and look at it",
        "# with: tangy room show THIS_FILE --out room.png",
        f"name = {_quoted(name)}",
        f"map = {_quoted(map_file)}",
        f"front = [{front[0]:g}, {front[1]:g}, {front[2]:g}]  # where the robot stands to lead the game",
    ]
    for seat in seats:
        lines += ["", "[[seats]]", f"number = {seat.number}", f"at = [{seat.at[0]:g}, {seat.at[1]:g}]"]
    return "\n".join(lines) + "\n"


def _quoted(text: str) -> str:
    import json

    return json.dumps(text)  # a JSON string is a TOML basic string


def import_map(grid: OccupancyGrid, room_file: Path, front: tuple[float, float, float],
               seats: Sequence[Seat] = (), name: str = "") -> tuple[Path, Path]:
    """Write ``room_file`` and its map beside it; returns (room file, map YAML)."""
    stem = map_stem(room_file)
    taken = [p for p in (room_file, stem.with_suffix(".pgm"), stem.with_suffix(".yaml")) if p.exists()]
    if taken:
        raise TangyError(f"{taken[0]} exists; give another --out (nothing was overwritten)")
    pgm, meta = write_ros(grid, stem)
    text = room_text(name or room_file.stem, meta.name, front, seats)
    try:
        import tomllib

        parse(tomllib.loads(text), str(room_file))
    except TangyError:
        pgm.unlink()
        meta.unlink()
        raise
    write_text_atomic(room_file, text)
    return room_file, meta
