"""Cleaning a skeleton stream: fill gaps, then a One-Euro filter (Casiez et al., CHI 2012).

Depth-camera skeletons jitter when the teacher stands still and lag if smoothed hard; the
One-Euro filter adapts its cut-off to the speed, smoothing slow motion and following fast
motion. Missing or NaN joints hold their last seen position so that one lost frame never
becomes a jump to the origin.
"""

from __future__ import annotations

import math

import numpy as np

from tangy_bt.errors import TangyError
from tangy_bt.motion.skeleton import SkeletonClip


def fill_gaps(track: np.ndarray, joint: str) -> np.ndarray:
    """Frames x 3 with NaNs → each NaN frame holds the last seen position (the first seen, before it)."""
    valid = ~np.isnan(track).any(axis=1)
    if not valid.any():
        raise TangyError(f"the clip never shows the {joint.replace('_', ' ')}")
    index = np.where(valid, np.arange(len(track)), -1)
    index = np.maximum.accumulate(index)
    index[index < 0] = int(np.argmax(valid))
    return track[index]


def _alpha(cutoff: float, dt: float) -> float:
    tau = 1.0 / (2 * math.pi * cutoff)
    return 1.0 / (1.0 + tau / dt)


def one_euro(track: np.ndarray, fps: float, *, min_cutoff: float = 1.5, beta: float = 0.3,
             d_cutoff: float = 1.0) -> np.ndarray:
    """Filter frames x dims; parameters in Hz as in the paper by Casiez et al."""
    dt = 1.0 / fps
    out = np.empty_like(track)
    out[0] = track[0]
    derivative = np.zeros(track.shape[1])
    a_d = _alpha(d_cutoff, dt)
    for i in range(1, len(track)):
        raw_derivative = (track[i] - out[i - 1]) / dt
        derivative = a_d * raw_derivative + (1 - a_d) * derivative
        cutoff = min_cutoff + beta * float(np.linalg.norm(derivative))
        a = _alpha(cutoff, dt)
        out[i] = a * track[i] + (1 - a) * out[i - 1]
    return out


def clean(clip: SkeletonClip, *, min_cutoff: float = 1.5, beta: float = 0.3) -> SkeletonClip:
    """Gaps filled and every joint filtered. ``beta`` is relative to the clip's own scale."""
    scale = float(np.nanmedian(np.linalg.norm(clip.positions["neck"] - clip.positions["hips"], axis=1)))
    if not math.isfinite(scale) or scale <= 0:
        raise TangyError("the clip's hips and neck are never both seen, or coincide")
    out = {}
    for joint, track in clip.positions.items():
        filled = fill_gaps(track, joint) / scale
        out[joint] = one_euro(filled, clip.fps, min_cutoff=min_cutoff, beta=beta) * scale
    return SkeletonClip(clip.fps, out)
