"""BVH motion capture: parse the hierarchy and motion, and run forward kinematics.

Real files differ in channel order per joint, root channel layout, up axis, units and frame
rate; all of that is read from the file. Rotations compose in channel order (intrinsic), as
the format defines: ``CHANNELS 3 Zrotation Xrotation Yrotation`` means R = Rz · Rx · Ry.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from tangy_bt.errors import TangyError
from tangy_bt.motion.bounds import check_frames, check_size

#: The six channels BVH defines (any letter case).
CHANNELS = {f"{axis}{kind}" for axis in "xyz" for kind in ("position", "rotation")}


@dataclass
class BvhJoint:
    name: str
    parent: int | None
    offset: np.ndarray
    channels: list[str] = field(default_factory=list)
    first_channel: int = 0


@dataclass
class BvhClip:
    joints: list[BvhJoint]
    frame_time: float
    motion: np.ndarray  # frames x channels

    def index(self, name: str) -> int:
        for i, joint in enumerate(self.joints):
            if joint.name == name:
                return i
        raise KeyError(name)

    def positions(self) -> np.ndarray:
        """World position of every joint in every frame: frames x joints x 3."""
        frames = self.motion.shape[0]
        rotations: list[Rotation | None] = [None] * len(self.joints)
        out = np.zeros((frames, len(self.joints), 3))
        for i, joint in enumerate(self.joints):
            values = self.motion[:, joint.first_channel:joint.first_channel + len(joint.channels)]
            local_translation = np.broadcast_to(joint.offset, (frames, 3)).copy()
            axes = ""
            angles = []
            for k, channel in enumerate(joint.channels):
                if channel.endswith("position"):
                    local_translation[:, "XYZ".index(channel[0].upper())] += values[:, k]
                else:
                    axes += channel[0].upper()
                    angles.append(values[:, k])
            local = (Rotation.from_euler(axes, np.stack(angles, axis=1), degrees=True) if axes
                     else Rotation.identity(frames))
            if joint.parent is None:
                rotations[i] = local
                out[:, i] = local_translation
            else:
                parent_rotation = rotations[joint.parent]
                assert parent_rotation is not None
                out[:, i] = out[:, joint.parent] + parent_rotation.apply(local_translation)
                rotations[i] = parent_rotation * local
        return out


def read_bvh(path: Path) -> BvhClip:
    try:
        check_size(Path(path).stat().st_size, path)
        text = Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise TangyError(f"cannot read {path}: {exc.strerror}") from None
    try:
        return _parse(text.split())
    except (ValueError, IndexError, StopIteration) as exc:
        raise TangyError(f"{path} is not a readable BVH file ({exc})") from None
    except TangyError as exc:
        raise TangyError(f"{path}: {exc}") from None


def _parse(tokens: list[str]) -> BvhClip:
    it = iter(tokens)
    if next(it) != "HIERARCHY":
        raise ValueError("no HIERARCHY")
    joints: list[BvhJoint] = []
    stack: list[int] = []
    channel_count = 0
    pending_end = False
    for token in it:
        if token in ("ROOT", "JOINT"):
            name = next(it)
            joints.append(BvhJoint(name, stack[-1] if stack else None, np.zeros(3)))
            pending_end = False
        elif token == "End":
            next(it)  # "Site"
            pending_end = True
        elif token == "{":
            stack.append(-1 if pending_end else len(joints) - 1)
        elif token == "}":
            stack.pop()
            pending_end = False
            if not stack:
                break
        elif token == "OFFSET":
            offset = np.array([float(next(it)) for _ in range(3)])
            if not pending_end:
                joints[-1].offset = offset
        elif token == "CHANNELS":
            count = int(next(it))
            joints[-1].channels = [next(it) for _ in range(count)]
            unknown = [c for c in joints[-1].channels if c.lower() not in CHANNELS]
            if unknown:
                raise ValueError(f"unknown channel {unknown[0]!r} of joint {joints[-1].name!r}; BVH channels are "
                                 "Xposition ... Zrotation")
            joints[-1].first_channel = channel_count
            channel_count += count
    if next(it) != "MOTION":
        raise ValueError("no MOTION section")
    next(it)  # Frames:
    frames = check_frames(int(next(it)))
    next(it)
    next(it)  # Frame Time:
    frame_time = float(next(it))
    values = np.array([float(v) for v in it])
    if values.size != frames * channel_count:
        raise ValueError(f"{values.size} motion values for {frames} frames of {channel_count} channels")
    if not np.isfinite(values).all():
        bad = int(np.flatnonzero(~np.isfinite(values))[0]) // max(1, channel_count) + 1
        raise ValueError(f"frame {bad} holds a value that is not a number (NaN or infinite): the recording is damaged")
    if not (frame_time > 0 and np.isfinite(frame_time)):
        raise ValueError(f"the frame time must be a positive number of seconds, not {frame_time}")
    return BvhClip(joints, frame_time, values.reshape(frames, channel_count))
