"""Tangy in 3-D in the page (NiceGUI's ``ui.scene``, three.js underneath): the URDF's shapes,
moved by the planned trajectory at its real speed, so what the caregiver sees is what the
robot will do, as slowly as it will do it."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
from nicegui import ui

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.motion.body import Body
from tangy_bt.motion.scene import Shape, place, shapes
from tangy_bt.motion.time_parameterisation import JointTrajectory

#: How often the page moves the arms (the trajectory is sampled at the wall clock's time).
FRAMES_PER_SECOND = 15
#: The URDF is y-up, facing +z; the scene is z-up: (x, y, z) → (x, -z, y).
_TO_SCENE = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
#: three.js cylinders run along their y axis, URDF ones along z.
_CYLINDER = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def _hex(color: tuple[float, float, float]) -> str:
    return "#" + "".join(f"{round(255 * c):02x}" for c in color)


class RobotView:
    """A scene with Tangy; :meth:`play` runs a trajectory in real time, :meth:`pose` holds one."""

    def __init__(self, body: Body, *, width: int = 440, height: int = 420) -> None:
        self.body = body
        self.parts: list[Shape] = shapes(body)
        self._timer: ui.timer | None = None
        with ui.scene(width=width, height=height, grid=False, background_color="#eef2f7",
                      camera=ui.scene.perspective_camera(fov=40)) as self.scene:
            self.objects = [self._make(part) for part in self.parts]
        self.scene.props('aria-label="Tangy in 3-D: drag to turn"')
        # a seated resident's view, once the browser has the scene (before that it has no camera)
        ui.timer(0.3, lambda: self.scene.move_camera(x=1.0, y=-2.6, z=1.15, look_at_x=0, look_at_y=0,
                                                     look_at_z=0.8, up_x=0, up_y=0, up_z=1, duration=0), once=True)
        self.pose(np.zeros(len(ARM_JOINTS)))

    def _make(self, part: Shape) -> ui.scene.object3d:
        if part.kind == "box":
            made = self.scene.box(*part.size)
        elif part.kind == "cylinder":
            made = self.scene.cylinder(part.size[1], part.size[1], part.size[0], 24)
        else:
            made = self.scene.sphere(part.size[0], 24, 16)
        return made.material(_hex(part.color))

    def pose(self, q: np.ndarray) -> None:
        for part, placed, made in zip(self.parts, place(self.body, self.parts, q), self.objects):
            rotation = np.array(placed.rotation) @ (_CYLINDER if part.kind == "cylinder" else np.eye(3))
            x, y, z = _TO_SCENE @ np.array(placed.position)
            made.move(float(x), float(y), float(z))
            made.rotate_R((_TO_SCENE @ rotation).tolist())  # the shape's own axes are three.js's

    @property
    def playing(self) -> bool:
        return self._timer is not None

    def play(self, trajectory: JointTrajectory, on_done: Callable[[], None] | None = None) -> None:
        """Move through ``trajectory`` as fast as the robot would: sample i at i × dt seconds."""
        self.stop()
        started = time.monotonic()

        def step() -> None:
            index = int((time.monotonic() - started) / trajectory.dt)
            self.pose(trajectory.positions[min(index, len(trajectory.positions) - 1)])
            if index >= len(trajectory.positions) - 1:
                self.stop()
                if on_done is not None:
                    on_done()

        self._timer = ui.timer(1.0 / FRAMES_PER_SECOND, step)

    def stop(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None
