"""What a recording and a gesture request may be. Checked here, in the motion layer, so the
command line, the Behaviors page and any skeleton source refuse the same things, before
anything is retargeted or planned and before the behavior file is touched.

Imports nothing heavy: the command line's argument types use these bounds too.
"""

from __future__ import annotations

import math

from tangy_bt.errors import TangyError

#: Motion capture runs at 24-240 frames per second; outside this a header is wrong (``Frame
#: Time: 1e-300``) and every time in the clip would be nonsense.
MIN_FPS, MAX_FPS = 1.0, 1000.0
#: Ten minutes at 60 frames per second: longer recordings are cut to the gesture first.
MAX_FRAMES = 36_000
#: Read no recording file larger than this (a BVH of MAX_FRAMES frames is well under it).
MAX_RECORDING_BYTES = 32 * 2**20
#: A gesture is learned from at most this much of a recording (a wave is a few seconds).
MAX_SEGMENT_SECONDS = 60.0
#: The robot's gesture may be asked to last from MIN to MAX seconds (the Behaviors page's field too).
MIN_GESTURE_SECONDS, MAX_GESTURE_SECONDS = 2.0, 120.0


def check_fps(fps: float) -> float:
    if not (math.isfinite(fps) and MIN_FPS <= fps <= MAX_FPS):
        raise TangyError(f"the recording's frame rate must be from {MIN_FPS:g} to {MAX_FPS:g} frames per second, "
                         f"not {fps:g} (give its real rate with --fps)")
    return fps


def check_frames(frames: int) -> int:
    if frames < 1:
        raise TangyError("the recording has no frames")
    if frames > MAX_FRAMES:
        raise TangyError(f"the recording has {frames} frames; at most {MAX_FRAMES} are read "
                         f"(ten minutes at 60 per second): cut it to the part with the gesture")
    return frames


def check_size(size: int, path: object) -> None:
    if size > MAX_RECORDING_BYTES:
        raise TangyError(f"{path} is {size / 2**20:.0f} MB; recordings of at most {MAX_RECORDING_BYTES // 2**20} MB "
                         "are read: cut it to the part with the gesture")


def check_segment(length: float, fps: float, start: float, end: float | None,
                  max_seconds: float | None) -> tuple[float, float]:
    """The part of a ``length``-second recording to learn from, as (start, end) seconds."""
    if length <= 0:
        raise TangyError("the recording has only one frame: a gesture is learned from movement")
    _finite("the start", start)
    if not 0 <= start < length:
        raise TangyError(f"the start ({start:g} s) must be within the recording, 0 to {length:.2f} s")
    if end is None:
        end = length
    _finite("the end", end)
    if not start < end <= length + 1.0 / fps:
        raise TangyError(f"the end ({end:g} s) must be after the start ({start:g} s) and within the recording "
                         f"(up to {length:.2f} s)")
    if end - start > MAX_SEGMENT_SECONDS:
        raise TangyError(f"a gesture is learned from at most {MAX_SEGMENT_SECONDS:g} s of a recording, not "
                         f"{end - start:.1f} s: choose the part with the gesture (start and end)")
    if max_seconds is not None:
        _finite("the longest time on Tangy", max_seconds)
        if not MIN_GESTURE_SECONDS <= max_seconds <= MAX_GESTURE_SECONDS:
            raise TangyError(f"the longest time on Tangy must be from {MIN_GESTURE_SECONDS:g} to "
                             f"{MAX_GESTURE_SECONDS:g} s, not {max_seconds:g}")
    return start, min(end, length)


def _finite(what: str, value: float) -> None:
    if not math.isfinite(value):
        raise TangyError(f"{what} must be a number of seconds, not {value}")
