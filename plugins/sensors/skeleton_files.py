"""Recorded demonstrations as skeleton sources: BVH motion capture and our JSON and CSV."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tangy_bt.hookspecs import hookimpl


def read_recording(path: Path, fps: float | None = None) -> Any:
    from tangy_bt.motion.skeleton import read_clip  # numpy and the BVH parser, on first use

    return read_clip(path, fps)


@hookimpl
def tangy_register_skeleton_sources(register: Any) -> None:
    register(name="recording", suffixes=(".bvh", ".json", ".csv"), reader=read_recording)
