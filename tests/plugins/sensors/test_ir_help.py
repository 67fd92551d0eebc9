from __future__ import annotations

import numpy as np
import pytest

from tangy_plugins.sensors.ir_help import find_triangles, render_ir, seats_requesting

DEVICES = {f"p{i}": (80.0 + 90 * i, 300.0 + 40 * (i % 2)) for i in range(6)}


@pytest.mark.parametrize("seed", range(25))
def test_revealed_triangles_are_mapped_to_their_seats_and_glints_are_ignored(seed):
    rng = np.random.default_rng(seed)
    lit = {u for u in DEVICES if rng.random() < 0.4}
    ir = render_ir(DEVICES, lit, rng, glints=4)
    assert seats_requesting(ir, DEVICES) == lit


def test_a_dark_room_has_no_requests():
    assert find_triangles(render_ir(DEVICES, set(), np.random.default_rng(0), glints=0)) == []


@pytest.mark.parametrize("bad", [None, np.zeros((0, 0), np.uint8), np.zeros((480, 640, 3), np.uint8),
                                 np.zeros((480, 640), np.float32)])
def test_bad_frames_give_no_requests(bad):
    assert find_triangles(bad) == []
