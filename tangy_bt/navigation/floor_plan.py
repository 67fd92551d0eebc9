"""A facility's activity room, as an installer writes it down: a small TOML file of walls,
doors, tables, seats and the robot's place at the front (metres, x to the right as seen from
the front, y away from the front, headings in degrees with 90 facing the residents).

The outline of the room is always a wall; ``doors`` are gaps in it. Instead of drawing walls
and tables, a room file may name a ROS map (``map = "hall.yaml"``, made by a robot or by hand)
and add only the seats and the front. A mistake is one line naming what is wrong (a seat
inside a table, the front position in a wall).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from tangy_bt import reading
from tangy_bt.errors import TangyError
from tangy_bt.navigation.grid import RESIDENT_RADIUS, read_ros

Point = tuple[float, float]
#: No activity room is larger (m, either side); it bounds every length and the map made from it.
MAX_ROOM_METRES = 100.0
#: Seats are numbered 1 to this.
MAX_SEAT = 99
#: A room file is a few hundred bytes; refuse anything larger than this before parsing it.
MAX_ROOM_FILE_BYTES = 1_000_000


@dataclass(frozen=True)
class Rectangle:
    centre: Point
    size: Point

    def contains(self, point: Point, margin: float = 0.0) -> bool:
        return (abs(point[0] - self.centre[0]) <= self.size[0] / 2 + margin
                and abs(point[1] - self.centre[1]) <= self.size[1] / 2 + margin)


@dataclass(frozen=True)
class Door:
    at: Point  # the door's centre, on the outline
    width: float


@dataclass(frozen=True)
class Seat:
    number: int
    at: Point


@dataclass(frozen=True)
class FloorPlan:
    name: str
    origin: Point  # the corner with the smallest x and y
    size: Point  # width (x) and depth (y)
    front: tuple[float, float, float]  # x, y, heading (degrees)
    tables: tuple[Rectangle, ...] = ()
    walls: tuple[tuple[Point, Point], ...] = ()
    doors: tuple[Door, ...] = ()
    seats: tuple[Seat, ...] = field(default=())
    wall_thickness: float = 0.1
    #: A ROS map_server map (its YAML) holding the walls and furniture, instead of drawing them.
    map_file: Path | None = None

    def seat(self, number: int) -> Seat:
        for seat in self.seats:
            if seat.number == number:
                return seat
        raise TangyError(f"{self.name} has no seat {number}; seats: {', '.join(str(s.number) for s in self.seats)}")

    def inside(self, point: Point, margin: float = 0.0) -> bool:
        (x0, y0), (w, d) = self.origin, self.size
        return x0 + margin < point[0] < x0 + w - margin and y0 + margin < point[1] < y0 + d - margin


def _is_number(value: Any, limit: float) -> bool:
    return (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
            and abs(value) <= limit)


def _pair(value: Any, what: str) -> Point:
    if not isinstance(value, list) or len(value) != 2 or not all(_is_number(v, MAX_ROOM_METRES) for v in value):
        raise TangyError(f"{what} must be two numbers [x, y] in metres (at most {MAX_ROOM_METRES:g}), not {value!r}")
    return (float(value[0]), float(value[1]))


def _length(value: Any, what: str) -> float:
    if not _is_number(value, MAX_ROOM_METRES) or value <= 0:
        raise TangyError(f"{what} must be a number of metres above 0 and at most {MAX_ROOM_METRES:g}, not {value!r}")
    return float(value)


def _seat_number(value: Any) -> int:
    if not isinstance(value, int) or isinstance(value, bool) or not 1 <= value <= MAX_SEAT:
        raise TangyError(f"a seat number must be a whole number from 1 to {MAX_SEAT}, not {value!r}")
    return value


def _heading(value: Any) -> float:
    if not _is_number(value, 360.0):
        raise TangyError(f"the front's heading must be degrees from -360 to 360, not {value!r}")
    return float(value)


def parse(document: dict[str, Any], where: str) -> FloorPlan:
    """A room from its TOML document; every mistake names ``where`` and the entry."""
    map_file = None
    try:
        if "map" in document:
            map_file = (Path(where).parent / str(document["map"])).resolve()
            size, origin = _map_extent(map_file)
        else:
            size = _pair(document.get("size"), "size")
            if min(size) <= 0:
                raise TangyError(f"size must be positive, not {list(size)}")
            origin = _pair(document.get("origin", [-size[0] / 2, -1.0]), "origin")
        front_raw = document.get("front")
        if not isinstance(front_raw, list) or len(front_raw) != 3:
            raise TangyError("front must be [x, y, heading in degrees]")
        fx, fy = _pair(front_raw[:2], "front")
        front = (fx, fy, _heading(front_raw[2]))
        tables = tuple(Rectangle(_pair(t.get("centre"), f"table {i + 1} centre"),
                                 _pair(t.get("size"), f"table {i + 1} size"))
                       for i, t in enumerate(document.get("tables", [])))
        walls = tuple((_pair(w.get("from"), f"wall {i + 1} from"), _pair(w.get("to"), f"wall {i + 1} to"))
                      for i, w in enumerate(document.get("walls", [])))
        doors = tuple(Door(_pair(d.get("at"), f"door {i + 1} at"), _length(d.get("width", 0.9), f"door {i + 1} width"))
                      for i, d in enumerate(document.get("doors", [])))
        seats = tuple(Seat(_seat_number(s["number"]), _pair(s.get("at"), f"seat {s.get('number')} at"))
                      for s in document.get("seats", []))
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise TangyError(f"{where}: an entry is incomplete ({exc})") from None
    except TangyError as exc:
        raise TangyError(f"{where}: {exc}") from None
    room = FloorPlan(str(document.get("name", Path(where).stem)), origin, size, front, tables, walls, doors, seats,
                map_file=map_file)
    check(room, where)
    return room


def _map_extent(map_file: Path) -> tuple[Point, Point]:
    grid = read_ros(map_file)
    rows, cols = grid.shape
    return (cols * grid.resolution, rows * grid.resolution), (grid.origin[0], grid.origin[1])


def check(room: FloorPlan, where: str) -> None:
    """What would make the room unusable, refused before any map is made."""
    numbers = [s.number for s in room.seats]
    if len(set(numbers)) != len(numbers):
        raise TangyError(f"{where}: two seats share a number")
    for seat in room.seats:
        if not room.inside(seat.at, RESIDENT_RADIUS):
            raise TangyError(f"{where}: seat {seat.number} at {list(seat.at)} is outside the room or in a wall")
        for i, table in enumerate(room.tables):
            if table.contains(seat.at):
                raise TangyError(f"{where}: seat {seat.number} at {list(seat.at)} is inside table {i + 1}")
    front = room.front[:2]
    if room.map_file is not None:
        _check_on_map(room, where)
    if not room.inside(front, 0.3):
        raise TangyError(f"{where}: the front position {list(front)} is in a wall or outside the room")
    for i, table in enumerate(room.tables):
        if table.contains(front, 0.3):
            raise TangyError(f"{where}: the front position {list(front)} is in table {i + 1}")


def _check_on_map(room: FloorPlan, where: str) -> None:
    """A map's walls and furniture are cells: seats and the front must be on free ones."""
    assert room.map_file is not None
    grid = read_ros(room.map_file)
    places = [(f"seat {s.number} at", s.at) for s in room.seats] + [("the front position", room.front[:2])]
    for name, at in places:
        cell = grid.cell(*at)
        if not grid.contains(*cell) or grid.blocked()[cell]:
            raise TangyError(f"{where}: {name} {list(at)} is in a wall or furniture of {room.map_file.name}")


def load(path: Path) -> FloorPlan:
    text = reading.read_text(path, what="room file", max_bytes=MAX_ROOM_FILE_BYTES)
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise TangyError(f"{path} is not a room file (TOML): {exc}") from None
    except RecursionError:
        raise TangyError(f"{path} nests tables or lists too deeply to be a room file") from None
    return parse(document, str(path))


DEFAULT_ROOM = "default_room.toml"


def default_room_text() -> str:
    return (resources.files("tangy_bt.navigation") / DEFAULT_ROOM).read_text(encoding="utf-8")


def named(given: str | Path | None) -> FloorPlan:
    """The room a command names: a room file, or the default room for None or ``default``."""
    return default_room() if given is None or str(given) == "default" else load(Path(given))


#: The name that plays a game without a room file: the plain 2-D model, no furniture.
PLAIN = "plain"


def for_game(given: str | Path | None, *, on_robot: bool = False) -> FloorPlan | None:
    """The room a game is played in: the default room when none is named (``tangy run`` without
    ``--room``), a room file, or None for ``plain`` (residents in rows, the base driving straight).
    A robot plays in the room it is given (its facility's, on its own map), never in the
    simulation's by default: localising on a room that is not there would mislead its base."""
    if given is None and on_robot:
        return None
    if on_robot and str(given) == PLAIN:
        from tangy_bt.errors import TangyError

        raise TangyError("--room plain is the simulation's room without a map, not a robot's room: a robot drives "
                         "to the seats of its facility's room (FACILITY/room.toml, made with 'tangy room import-map') "
                         "or of the room file --room names")
    return None if given is not None and str(given) == PLAIN else named(given)


def default_room() -> FloorPlan:
    """The simulation's room: two tables of six, an aisle behind each row, a door at the back."""
    return parse(tomllib.loads(default_room_text()), DEFAULT_ROOM)
