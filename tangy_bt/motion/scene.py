"""Tangy's shapes for a 3-D view in the app: the URDF's own boxes, cylinders and spheres, placed
by pybullet's forward kinematics for any arm pose, so the preview shows exactly the body the
planner checked for collisions, not a drawing of it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tangy_bt.motion.body import Body, pybullet

KINDS = {pybullet.GEOM_BOX: "box", pybullet.GEOM_CYLINDER: "cylinder", pybullet.GEOM_SPHERE: "sphere"}


@dataclass(frozen=True)
class Shape:
    """One visual of the URDF: ``size`` is (x, y, z) for a box, (length, radius) for a cylinder
    (along its local z), (radius,) for a sphere; ``color`` is RGB, 0 to 1."""

    link: int
    kind: str
    size: tuple[float, ...]
    color: tuple[float, float, float]
    offset: tuple[float, float, float]
    turn: tuple[float, float, float, float]


@dataclass(frozen=True)
class Placed:
    position: tuple[float, float, float]
    rotation: list[list[float]]  # 3×3, row by row


def shapes(body: Body) -> list[Shape]:
    found = []
    for visual in pybullet.getVisualShapeData(body.robot, physicsClientId=body.client):
        kind = KINDS.get(visual[2])
        if kind is None:
            continue
        size = {"box": tuple(visual[3]), "cylinder": tuple(visual[3][:2]), "sphere": (visual[3][0],)}[kind]
        found.append(Shape(visual[1], kind, tuple(float(v) for v in size), tuple(float(c) for c in visual[7][:3]),
                           tuple(visual[5]), tuple(visual[6])))
    return found


def place(body: Body, parts: list[Shape], pose: np.ndarray) -> list[Placed]:
    """Where each shape is with the arms in ``pose`` (radians, ARM_JOINTS order), in the
    robot's frame (y up, as the URDF)."""
    body.set_arms(pose)
    frames: dict[int, tuple[tuple[float, ...], tuple[float, ...]]] = {-1: ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))}
    placed = []
    for part in parts:
        if part.link not in frames:
            state = pybullet.getLinkState(body.robot, part.link, computeForwardKinematics=True,
                                          physicsClientId=body.client)
            frames[part.link] = (state[4], state[5])
        position, orientation = pybullet.multiplyTransforms(*frames[part.link], part.offset, part.turn)
        matrix = np.array(pybullet.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        placed.append(Placed(tuple(round(float(v), 5) for v in position), np.round(matrix, 5).tolist()))
    return placed
