"""Tangy's body in pybullet (DIRECT, no display): joint limits and self-collision checks.

Each :class:`Body` owns its own physics client, so several can live in one process (tests in
parallel, a preview beside a game) without sharing pybullet's global state. The robot is only
posed kinematically; nothing is simulated dynamically.

pybullet reuses client ids: once a client is disconnected, the next ``connect`` gets the same
id. So a Body disconnects only the client it still owns, exactly once — :meth:`close` (or
leaving a ``with`` block) forgets the id, and garbage collection of a closed Body touches
nothing. Planning needs no body per game: :func:`planning_body` is the process's one.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources

import numpy as np

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.motion.quiet import silenced_output

with silenced_output():
    import pybullet

ARM_LINKS = {"right": ("right_upper_arm", "right_forearm"), "left": ("left_upper_arm", "left_forearm")}
BODY_LINKS = ("base", "torso", "tablet", "head")
#: Closer than this (m) counts as touching: the arm covers would rub.
COLLISION_MARGIN = 0.005
#: Planning keeps this much clearance, so that a pose between two checked ones never touches.
PLANNING_MARGIN = 0.009


#: Arm angles in radians, in ARM_JOINTS order.
Pose = Sequence[float] | np.ndarray


def urdf_path() -> str:
    return str(resources.files("tangy_bt.robot_model") / "tangy.urdf")


@dataclass(frozen=True)
class JointLimit:
    lower: float
    upper: float


class Body:
    def __init__(self) -> None:
        self.client: int | None = None
        with silenced_output():
            self.client = pybullet.connect(pybullet.DIRECT)
        self.robot = pybullet.loadURDF(urdf_path(), useFixedBase=True, physicsClientId=self.client)
        self.joint_index: dict[str, int] = {}
        self.link_index: dict[str, int] = {"base": -1}
        self.limits: dict[str, JointLimit] = {}
        for j in range(pybullet.getNumJoints(self.robot, physicsClientId=self.client)):
            info = pybullet.getJointInfo(self.robot, j, physicsClientId=self.client)
            name, link = info[1].decode(), info[12].decode()
            self.joint_index[name] = j
            self.link_index[link] = j
            if info[2] == pybullet.JOINT_REVOLUTE:
                self.limits[name] = JointLimit(info[8], info[9])
        self.arm_lower = np.array([self.limits[j].lower for j in ARM_JOINTS])
        self.arm_upper = np.array([self.limits[j].upper for j in ARM_JOINTS])
        arm = [(side, link) for side, links in ARM_LINKS.items() for link in links]
        self._pairs = [(a, b) for (_, a), b in itertools.product(arm, BODY_LINKS)]
        self._pairs += [(a, b) for a in ARM_LINKS["right"] for b in ARM_LINKS["left"]]

    def close(self) -> None:
        client, self.client = self.client, None
        if client is not None and pybullet.isConnected(client):
            pybullet.disconnect(client)

    def __enter__(self) -> Body:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:  # a Body left open to the garbage collector still frees its own client
        try:
            self.close()
        except Exception:
            pass

    def set_arms(self, q: Pose) -> None:
        for name, value in zip(ARM_JOINTS, q):
            pybullet.resetJointState(self.robot, self.joint_index[name], float(value), physicsClientId=self.client)

    def within_limits(self, q: Pose, tolerance: float = 1e-9) -> bool:
        angles = np.asarray(q)
        return bool(np.all(angles >= self.arm_lower - tolerance) and np.all(angles <= self.arm_upper + tolerance))

    def clip(self, q: Pose) -> np.ndarray:
        return np.clip(np.asarray(q, dtype=float), self.arm_lower, self.arm_upper)

    def clearances(self, q: Pose) -> np.ndarray:
        """Distance (m) of every arm link from the body and the other arm, in pose q."""
        self.set_arms(q)
        out = []
        for a, b in self._pairs:
            points = pybullet.getClosestPoints(self.robot, self.robot, distance=0.05,
                                               linkIndexA=self.link_index[a], linkIndexB=self.link_index[b],
                                               physicsClientId=self.client)
            out.append(min((pt[8] for pt in points), default=0.05))
        return np.array(out)

    def collides(self, q: Pose, margin: float = COLLISION_MARGIN) -> bool:
        return bool(self.clearances(q).min() < margin)

    def link_position(self, link: str) -> np.ndarray:
        state = pybullet.getLinkState(self.robot, self.link_index[link], computeForwardKinematics=True,
                                      physicsClientId=self.client)
        return np.array(state[4])  # the link frame's origin (its joint), in the world

    def point_on_link(self, link: str, local: Sequence[float]) -> np.ndarray:
        state = pybullet.getLinkState(self.robot, self.link_index[link], computeForwardKinematics=True,
                                      physicsClientId=self.client)
        position, orientation = state[4], state[5]
        world, _ = pybullet.multiplyTransforms(position, orientation, local, (0, 0, 0, 1))
        return np.array(world)


_PLANNING_BODY: Body | None = None


def planning_body() -> Body:
    """The process's shared body for planning and checking gestures (never closed by users)."""
    global _PLANNING_BODY
    if _PLANNING_BODY is None or _PLANNING_BODY.client is None:
        _PLANNING_BODY = Body()
    return _PLANNING_BODY
