"""Body lifecycles: pybullet reuses client ids, so an old body must never disconnect a new one."""

from __future__ import annotations

import gc

import numpy as np

from tangy_bt.motion.body import Body, planning_body

REST = np.zeros(8)


def test_a_closed_body_collected_later_leaves_the_new_one_working():
    old = Body()
    old.close()
    new = Body()  # pybullet hands out the id the old body had
    del old
    gc.collect()  # the old body's finaliser runs now
    assert not new.collides(REST)
    assert new.clearances(REST).min() > 0
    new.close()


def test_a_body_used_as_a_context_manager_is_closed_once():
    with Body() as body:
        client = body.client
        assert not body.collides(REST)
    assert body.client is None
    body.close()  # a second close touches nothing
    with Body() as other:
        assert other.client == client  # the id was free to reuse, and reusing it is safe
        assert not other.collides(REST)


def test_planning_shares_one_body_per_process():
    assert planning_body() is planning_body()
    assert not planning_body().collides(REST)


def test_the_torso_stands_on_the_base():
    """Previews drew the torso floating above the base; the URDF now fills the gap."""
    import pybullet

    with Body() as body:
        shapes = pybullet.getVisualShapeData(body.robot, physicsClientId=body.client)
        torso = body.link_index["torso"]
        assert sum(1 for s in shapes if s[1] == torso) == 2  # the torso's box and the column below it
        base = next(s for s in shapes if s[1] == -1)
        base_top = base[5][1] + base[3][0] / 2  # a cylinder's dimensions are (length, radius)
        column = next(s for s in shapes if s[1] == torso and s[2] == pybullet.GEOM_CYLINDER)
        torso_box = next(s for s in shapes if s[1] == torso and s[2] == pybullet.GEOM_BOX)
        torso_y = body.link_position("torso")[1]
        assert abs(torso_y + column[5][1] - column[3][0] / 2 - base_top) < 0.005
        assert abs(torso_y + column[5][1] + column[3][0] / 2 - (torso_y - torso_box[3][1] / 2)) < 0.005
