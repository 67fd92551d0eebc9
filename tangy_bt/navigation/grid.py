"""The room as an occupancy grid, in the ROS ``map_server`` format (a PGM image and a YAML
file: resolution, origin, thresholds), so a map made here loads in ROS tools and a map made by
a ROS robot (Gmapping, slam_toolbox) loads here. A room becomes a grid in
:mod:`tangy_bt.navigation.room_grid`; this module knows no room.

Cells hold 0 (free), 100 (occupied) or -1 (unknown), as a ROS ``OccupancyGrid``; row 0 is the
smallest y, so ``cells[row, col]`` is at ``origin + (col, row) * resolution``. The PGM is
written top row first (the largest y), as map_server expects.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from tangy_bt.atomic_files import write_image_atomic, write_text_atomic
from tangy_bt.errors import TangyError

FREE, OCCUPIED, UNKNOWN = 0, 100, -1
#: How far a seated resident reaches from the seat's centre (m): an obstacle to the robot.
RESIDENT_RADIUS = 0.3
DEFAULT_RESOLUTION = 0.05  # m per cell
#: map_server's defaults: darker than occupied_thresh is occupied, lighter than free_thresh free.
OCCUPIED_THRESH, FREE_THRESH = 0.65, 0.196


@dataclass(frozen=True)
class OccupancyGrid:
    cells: np.ndarray  # int8, rows = y
    resolution: float
    origin: tuple[float, float, float]  # x, y, yaw of cell (0, 0)'s corner

    @property
    def shape(self) -> tuple[int, int]:
        return self.cells.shape  # type: ignore[return-value]

    def cell(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of the cell holding the point."""
        return (int(math.floor((y - self.origin[1]) / self.resolution)),
                int(math.floor((x - self.origin[0]) / self.resolution)))

    def centre(self, row: int, col: int) -> tuple[float, float]:
        return (self.origin[0] + (col + 0.5) * self.resolution, self.origin[1] + (row + 0.5) * self.resolution)

    def contains(self, row: int, col: int) -> bool:
        return 0 <= row < self.shape[0] and 0 <= col < self.shape[1]

    def blocked(self) -> np.ndarray:
        """True where the robot must not be: occupied, and unknown (never drive into the unseen)."""
        return self.cells != FREE

    def with_circles(self, centres: list[tuple[float, float]], radius: float = RESIDENT_RADIUS) -> OccupancyGrid:
        """The same map with round obstacles added (seated residents, a person standing)."""
        cells = self.cells.copy()
        for x, y in centres:
            row, col = self.cell(x, y)
            cv2.circle(cells, (col, row), max(1, round(radius / self.resolution)), OCCUPIED, -1)
        return OccupancyGrid(cells, self.resolution, self.origin)

    def clearance(self) -> np.ndarray:
        """Each cell's distance (m) to the nearest blocked cell: inflation and the likelihood field."""
        free = (~self.blocked()).astype(np.uint8)
        return cv2.distanceTransform(free, cv2.DIST_L2, 5) * self.resolution


# the ROS map_server format ------------------------------------------------------------------
def write_ros(grid: OccupancyGrid, stem: Path) -> tuple[Path, Path]:
    """Write ``stem.pgm`` and ``stem.yaml`` (trinary mode: 0 occupied, 254 free, 205 unknown)."""
    import yaml

    stem = Path(stem)
    image = np.full(grid.shape, 205, dtype=np.uint8)
    image[grid.cells == FREE] = 254
    image[grid.cells == OCCUPIED] = 0
    pgm, meta = stem.with_suffix(".pgm"), stem.with_suffix(".yaml")
    write_image_atomic(pgm, np.flipud(image))
    write_text_atomic(meta, yaml.safe_dump({
        "image": pgm.name, "mode": "trinary", "resolution": grid.resolution,
        "origin": [float(v) for v in grid.origin], "negate": 0,
        "occupied_thresh": OCCUPIED_THRESH, "free_thresh": FREE_THRESH}, sort_keys=False))
    return pgm, meta


#: 4000 x 4000 cells: a 200 m hall at 5 cm. A map image's header claiming more is refused
#: before any memory is allocated for it.
MAX_MAP_CELLS = 16_000_000


def _number(document: dict, key: str, meta: Path, default: float | None = None) -> float:
    value = document.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TangyError(f"{meta}: '{key}' must be a number, not {value!r}")
    return float(value)


def _image_size(path: Path) -> tuple[int, int] | None:
    """Width and height from a PGM's header (P2 or P5), without reading its pixels."""
    try:
        with open(path, "rb") as handle:
            head = handle.read(512)
    except OSError:
        return None
    words = b" ".join(line.split(b"#")[0] for line in head.splitlines()).split()
    if len(words) < 3 or words[0] not in (b"P2", b"P5") or not (words[1].isdigit() and words[2].isdigit()):
        return None
    return int(words[1]), int(words[2])


def read_ros(meta: Path) -> OccupancyGrid:
    """A map_server map (YAML beside its image), thresholds and ``negate`` applied as ROS does."""
    import yaml

    meta = Path(meta)
    try:
        document = yaml.safe_load(meta.read_text(encoding="utf-8"))
    except OSError as exc:
        raise TangyError(f"cannot read map {meta}: {exc.strerror}") from None
    except (yaml.YAMLError, UnicodeDecodeError, RecursionError):
        raise TangyError(f"{meta} is not a map YAML file") from None
    if not isinstance(document, dict):
        raise TangyError(f"{meta} is not a map YAML file")
    for key in ("image", "resolution", "origin"):
        if key not in document:
            raise TangyError(f"{meta}: the map has no '{key}'")
    image_path = (meta.parent / str(document["image"])).resolve()
    size = _image_size(image_path)
    if size is not None and size[0] * size[1] > MAX_MAP_CELLS:
        raise TangyError(f"{meta}: its image {image_path.name} is {size[0]} x {size[1]} cells; a map may have at "
                         f"most {MAX_MAP_CELLS} cells")
    try:
        image = cv2.imread(str(image_path), cv2.IMREAD_GRAYSCALE)
    except cv2.error:  # OpenCV's own pixel limit, for formats whose header is not read above
        image = None
    if image is None:
        raise TangyError(f"{meta}: cannot read its image {image_path}")
    resolution = _number(document, "resolution", meta)
    origin = document["origin"]
    if not 0 < resolution <= 10:
        raise TangyError(f"{meta}: 'resolution' must be metres per cell above 0 (at most 10), not {resolution:g}")
    if not isinstance(origin, list) or len(origin) != 3:
        raise TangyError(f"{meta}: 'origin' must be [x, y, yaw], not {origin!r}")
    x, y, yaw = (_number({"origin": v}, "origin", meta) for v in origin)
    occupied, free = (_number(document, key, meta, default)
                      for key, default in (("occupied_thresh", OCCUPIED_THRESH), ("free_thresh", FREE_THRESH)))
    occupancy = image.astype(float) / 255.0 if document.get("negate", 0) else (255 - image.astype(float)) / 255.0
    cells = np.full(image.shape, UNKNOWN, dtype=np.int8)
    cells[occupancy > occupied] = OCCUPIED
    cells[occupancy < free] = FREE
    return OccupancyGrid(np.flipud(cells).copy(), resolution, (x, y, yaw))
