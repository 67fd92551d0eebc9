"""Skeletons from a camera or a video with MediaPipe Pose, when the optional extra is installed
(``pip install 'tangy-bt[camera]'``); the reader is :mod:`tangy_plugins.sensors.mediapipe_pose`,
imported on first use."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any

from tangy_bt.hookspecs import hookimpl

VIDEO_SUFFIXES = (".mp4", ".avi", ".mov", ".mkv")


def read_video(path: Path, fps: float | None = None) -> Any:
    from tangy_plugins.sensors.mediapipe_pose import read_video as read

    return read(path, fps)


@hookimpl
def tangy_register_skeleton_sources(register: Any) -> None:
    if importlib.util.find_spec("mediapipe") is not None:
        register(name="mediapipe", suffixes=VIDEO_SUFFIXES, reader=read_video)
        register(name="mediapipe-camera", suffixes=(), reader=read_video)
