"""Skeleton clips: timed 3-D positions of the joints retargeting needs, whatever the source.

A clip has ``hips``, ``neck``, and per side ``shoulder``, ``elbow`` and ``wrist`` positions per
frame (NaN where a joint was not seen). Sources are plugins (``tangy_register_skeleton_sources``);
the built-in ones read BVH files and our own two formats. JSON::

    {"fps": 30, "joints": {"neck": [[x, y, z], ...], "left_shoulder": [...], ...}}

with one [x, y, z] (or null) per frame for each of the eight joint names in :data:`JOINTS`; and
CSV, one row per frame, a ``t`` column (seconds) then ``<joint>_x, <joint>_y, <joint>_z`` for
each joint (empty cells where a joint was not seen).
Axes, units and handedness are the source's: retargeting only uses directions in the
demonstrator's own body frame.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tangy_bt import csv_cells, reading
from tangy_bt.atomic_files import atomic_writer, write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.motion.bounds import check_fps, check_frames, check_size
from tangy_bt.motion.bvh import BvhClip, read_bvh

JOINTS = ("hips", "neck", "left_shoulder", "left_elbow", "left_wrist", "right_shoulder", "right_elbow", "right_wrist")

#: BVH naming schemes: (hips, neck, shoulder, elbow, wrist) with {side} for Left / Right.
#: cgspeed's CMU conversion calls the upper arm "Shoulder" (its clavicle is "Collar");
#: MotionBuilder-style files call the clavicle "Shoulder" and the upper arm "Arm".
BVH_NAMES = (
    ("{side}Collar", ("Hips", "Neck", "{side}Shoulder", "{side}Elbow", "{side}Wrist")),
    ("{side}ForeArm", ("Hips", "Neck", "{side}Arm", "{side}ForeArm", "{side}Hand")),
)


@dataclass
class SkeletonClip:
    fps: float
    positions: dict[str, np.ndarray]  # joint -> frames x 3

    def __post_init__(self) -> None:
        """Every source's clip is checked here, whichever plugin read it."""
        check_fps(self.fps)
        if {len(v) for v in self.positions.values()} != {self.frames}:
            raise TangyError("every joint of the recording needs the same number of frames")
        check_frames(self.frames)
        if any(np.isinf(v).any() for v in self.positions.values()):
            raise TangyError("the recording holds an infinite position: it is damaged")

    @property
    def frames(self) -> int:
        return len(self.positions["neck"])

    def scaled(self, factor: float) -> SkeletonClip:
        return SkeletonClip(self.fps, {k: v * factor for k, v in self.positions.items()})


def from_bvh(clip: BvhClip, fps: float | None = None) -> SkeletonClip:
    names = {j.name for j in clip.joints}
    world = clip.positions()
    for marker, scheme in BVH_NAMES:
        if marker.format(side="Right") in names:
            hips, neck, shoulder, elbow, wrist = scheme
            picked = {"hips": hips, "neck": neck}
            for side in ("left", "right"):
                for joint, pattern in (("shoulder", shoulder), ("elbow", elbow), ("wrist", wrist)):
                    picked[f"{side}_{joint}"] = pattern.format(side=side.capitalize())
            try:
                positions = {k: world[:, clip.index(v)] for k, v in picked.items()}
            except KeyError as missing:
                raise TangyError(f"the BVH skeleton has no joint {missing}") from None
            return SkeletonClip(fps or 1.0 / clip.frame_time, positions)
    raise TangyError("the BVH skeleton's arm joints are not named in a way tangy knows "
                     "(LeftArm/LeftForeArm/LeftHand or LeftShoulder/LeftElbow/LeftWrist)")


def read_json(path: Path) -> SkeletonClip:
    try:
        document = reading.read_json(path, what="skeleton clip")
        fps = float(document["fps"])
        raw = document["joints"]
        positions = {}
        for joint in JOINTS:
            rows = [[np.nan] * 3 if p is None else [float(v) for v in p] for p in raw[joint]]
            positions[joint] = np.array(rows, dtype=float).reshape(-1, 3)
    except (ValueError, KeyError, TypeError) as exc:
        raise TangyError(f"{path} is not a skeleton clip: {exc!r} (see tangy_bt.motion.skeleton)") from None
    lengths = {len(v) for v in positions.values()}
    if len(lengths) != 1 or not math.isfinite(fps) or fps <= 0:
        raise TangyError(f"{path}: every joint needs the same number of frames, and fps must be positive")
    return SkeletonClip(fps, positions)


def write_json(clip: SkeletonClip, path: Path) -> None:
    joints = {k: [None if np.isnan(p).any() else [float(x) for x in p] for p in v] for k, v in clip.positions.items()}
    write_text_atomic(path, json.dumps({"fps": clip.fps, "joints": joints}))


def read_csv(path: Path) -> SkeletonClip:
    columns = ["t", *(f"{j}_{axis}" for j in JOINTS for axis in "xyz")]
    try:
        check_size(Path(path).stat().st_size, path)
        with open(path, newline="", encoding="utf-8") as handle:
            rows = list(csv.DictReader(handle))
    except OSError as exc:
        raise TangyError(f"cannot read {path}: {exc.strerror}") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise TangyError(f"{path} is not a UTF-8 CSV skeleton clip ({exc})") from None
    if not rows or any(c not in rows[0] for c in columns):
        missing = [c for c in columns if not rows or c not in rows[0]]
        raise TangyError(f"{path}: missing column(s) {', '.join(missing[:4])}{'...' if len(missing) > 4 else ''}")
    try:
        times = np.array([float(r["t"]) for r in rows])
        values = np.array([[float(r[c]) if r[c].strip() else np.nan for c in columns[1:]] for r in rows])
    except (ValueError, TypeError, AttributeError) as exc:  # a short row gives None cells
        raise TangyError(f"{path}: a cell is not a number ({exc})") from None
    steps = np.diff(times)
    if len(times) < 2 or not np.isfinite(times).all() or np.any(steps <= 0):
        raise TangyError(f"{path}: 't' must be seconds that increase from row to row")
    positions = {j: values[:, 3 * i:3 * i + 3] for i, j in enumerate(JOINTS)}
    try:
        return SkeletonClip(1.0 / float(np.median(steps)), positions)
    except TangyError as exc:
        raise TangyError(f"{path}: {exc}") from None


def write_csv(clip: SkeletonClip, path: Path) -> None:
    with atomic_writer(path, newline="") as handle:
        writer = csv_cells.writer(handle)
        writer.writerow(["t", *(f"{j}_{axis}" for j in JOINTS for axis in "xyz")])
        for i in range(clip.frames):
            cells = ["" if np.isnan(v) else f"{v:.6f}" for j in JOINTS for v in clip.positions[j][i]]
            writer.writerow([f"{i / clip.fps:.6f}", *cells])


def read_clip(path: Path, fps: float | None = None) -> SkeletonClip:
    """A clip from a .bvh, .json or .csv file; ``fps`` overrides a header that has it wrong."""
    path = Path(path)
    readers = {".bvh": lambda: from_bvh(read_bvh(path), fps), ".json": lambda: read_json(path),
               ".csv": lambda: read_csv(path)}
    if path.suffix.lower() not in readers:
        raise TangyError(f"{path}: skeleton clips are read from .bvh, .json or .csv files")
    return readers[path.suffix.lower()]()
