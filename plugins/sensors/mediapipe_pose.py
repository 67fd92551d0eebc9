"""Skeletons from a camera or a video with MediaPipe Pose (optional: ``pip install 'tangy-bt[camera]'``).

mediapipe 0.10.14 is pinned because it ships its pose models inside the wheel
(``pose_landmark_full.tflite``, ``pose_detection.tflite``) and its ``solutions.pose`` runs
offline; later releases download ``.task`` models at run time, which a care home's robot cannot
rely on. MediaPipe's world landmarks are metres around the hips, x right, y down, z away from
the camera (right-handed); the neck, which BlazePose lacks, is taken between the shoulders.
An arm landmark seen with visibility under 0.5 is a gap (NaN), which the filter then bridges
(the hips are the world frame's origin, so they are always known).

The plugin (``mediapipe_skeleton``) registers this reader only when mediapipe is installed.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from tangy_bt.errors import TangyError
from tangy_bt.motion.skeleton import JOINTS, SkeletonClip

LANDMARKS = {"left_shoulder": 11, "right_shoulder": 12, "left_elbow": 13, "right_elbow": 14,
             "left_wrist": 15, "right_wrist": 16, "left_hip": 23, "right_hip": 24}
VISIBLE = 0.5
VIDEO_SUFFIXES = (".mp4", ".avi", ".mov", ".mkv")
CAMERA_PREFIX = "camera:"
DEFAULT_CAMERA_SECONDS = 6.0


def _frame_joints(landmarks: Any) -> dict[str, np.ndarray]:
    points = {}
    for name, index in LANDMARKS.items():
        mark = landmarks.landmark[index]
        seen = mark.visibility >= VISIBLE or name.endswith("hip")  # world coordinates centre on the hips
        points[name] = np.array([mark.x, mark.y, mark.z]) if seen else np.full(3, np.nan)
    hips = (points.pop("left_hip") + points.pop("right_hip")) / 2
    return {"hips": hips, "neck": (points["left_shoulder"] + points["right_shoulder"]) / 2, **points}


def read_video(path: Path, fps: float | None = None) -> SkeletonClip:
    """Every frame of a video file, or ``camera:N`` for DEFAULT_CAMERA_SECONDS of camera N."""
    import cv2
    import mediapipe

    text = str(path)
    source: int | str = int(text[len(CAMERA_PREFIX):] or 0) if text.startswith(CAMERA_PREFIX) else text
    capture = cv2.VideoCapture(source)
    if not capture.isOpened():
        raise TangyError(f"cannot open {text} (a video file, or camera:N for a camera)")
    rate = fps or capture.get(cv2.CAP_PROP_FPS) or 30.0
    limit = int(DEFAULT_CAMERA_SECONDS * rate) if isinstance(source, int) else None
    tracks: dict[str, list[np.ndarray]] = {j: [] for j in JOINTS}
    with mediapipe.solutions.pose.Pose(static_image_mode=False, model_complexity=1) as pose:
        while limit is None or len(tracks["neck"]) < limit:
            ok, image = capture.read()
            if not ok:
                break
            found = pose.process(cv2.cvtColor(image, cv2.COLOR_BGR2RGB)).pose_world_landmarks
            joints = _frame_joints(found) if found else {j: np.full(3, np.nan) for j in JOINTS}
            for joint in JOINTS:
                tracks[joint].append(joints[joint])
    capture.release()
    if not tracks["neck"]:
        raise TangyError(f"{text} gave no frames")
    return SkeletonClip(float(rate), {j: np.array(v) for j, v in tracks.items()})
