"""The 3-D view's shapes are the URDF's, placed by the same kinematics the planner checks."""

from __future__ import annotations

import math

import numpy as np

from tangy_bt.behavior import ARM_JOINTS
from tangy_bt.motion.body import planning_body
from tangy_bt.motion.scene import place, shapes


def test_every_visual_of_the_urdf_is_a_shape_and_raising_an_arm_moves_only_that_arm():
    body = planning_body()
    parts = shapes(body)
    assert {p.kind for p in parts} == {"box", "cylinder", "sphere"} and len(parts) == 12
    rest = place(body, parts, np.zeros(len(ARM_JOINTS)))
    raised = np.zeros(len(ARM_JOINTS))
    raised[ARM_JOINTS.index("right_shoulder_pitch")] = math.radians(170)
    up = place(body, parts, raised)
    right = body.link_index["right_forearm"]
    left = body.link_index["left_forearm"]
    hand = [i for i, p in enumerate(parts) if p.link == right and p.kind == "sphere"][0]
    other = [i for i, p in enumerate(parts) if p.link == left and p.kind == "sphere"][0]
    shoulder_height = body.link_position("right_upper_arm")[1]
    assert rest[hand].position[1] < shoulder_height < up[hand].position[1]  # y is up in the URDF
    assert up[other] == rest[other]
    for placed in up:
        rotation = np.array(placed.rotation)
        np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-4)
