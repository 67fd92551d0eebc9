"""A preview of a behavior as an animated GIF: Tangy's body rendered by pybullet's CPU renderer,
so a caregiver sees the gesture before the residents do (Pillow writes the GIF)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from tangy_bt.atomic_files import atomic_writer
from tangy_bt.motion.body import Body, pybullet
from tangy_bt.motion.time_parameterisation import JointTrajectory

WIDTH, HEIGHT = 320, 360
FRAMES_PER_SECOND = 10


def render(body: Body, pose: np.ndarray) -> np.ndarray:
    """One RGB frame of the robot in ``pose``, seen from a seated resident's eyes."""
    body.set_arms(pose)
    view = pybullet.computeViewMatrix(cameraEyePosition=(0.9, 1.05, 2.4), cameraTargetPosition=(0, 0.85, 0),
                                      cameraUpVector=(0, 1, 0), physicsClientId=body.client)
    projection = pybullet.computeProjectionMatrixFOV(fov=42, aspect=WIDTH / HEIGHT, nearVal=0.1, farVal=10,
                                                     physicsClientId=body.client)
    _, _, rgba, _, _ = pybullet.getCameraImage(WIDTH, HEIGHT, view, projection, renderer=pybullet.ER_TINY_RENDERER,
                                               physicsClientId=body.client)
    return np.asarray(rgba, dtype=np.uint8).reshape(HEIGHT, WIDTH, 4)[:, :, :3]


def frames(body: Body, trajectory: JointTrajectory, fps: float = FRAMES_PER_SECOND) -> list[np.ndarray]:
    every = max(1, round(1.0 / (fps * trajectory.dt)))
    picks = list(range(0, len(trajectory.positions), every))
    if picks[-1] != len(trajectory.positions) - 1:
        picks.append(len(trajectory.positions) - 1)
    return [render(body, trajectory.positions[i]) for i in picks]


def write_gif(images: list[np.ndarray], path: Path, fps: float = FRAMES_PER_SECOND) -> None:
    pictures = [Image.fromarray(image) for image in images]
    with atomic_writer(path, "wb") as out:
        pictures[0].save(out, format="GIF", save_all=True, append_images=pictures[1:], duration=int(1000 / fps),
                         loop=0)
