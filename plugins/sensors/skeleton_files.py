"""Recorded demonstrations as skeleton sources: BVH motion capture and our JSON and CSV."""

from __future__ import annotations

from typing import Any

from tangy_bt.hookspecs import hookimpl
from tangy_bt.motion.skeleton import read_clip


@hookimpl
def tangy_register_skeleton_sources(register: Any) -> None:
    register(name="recording", suffixes=(".bvh", ".json", ".csv"), reader=read_clip)
