from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tangy_bt.safety import SafetyLimits, SafetyViolation

coords = st.floats(-20, 20, allow_nan=False)


@given(coords, coords, coords, coords, st.floats(0.01, 1.0))
def test_a_base_step_never_exceeds_the_speed_limit_and_ends_on_target(x0, y0, x1, y1, dt):
    limits = SafetyLimits()
    position, steps = (x0, y0), 0
    while position != (x1, y1):
        after = limits.base_step(position, (x1, y1), dt)
        assert math.dist(after, position) / dt <= limits.max_base_speed + 1e-9
        position, steps = after, steps + 1
        assert steps < 100_000


def test_check_base_step_refuses_a_too_fast_step():
    with pytest.raises(SafetyViolation, match="exceeds 0.5 m/s"):
        SafetyLimits().check_base_step((0, 0), (0.1, 0), dt=0.1)


def test_joint_move_time_is_set_by_the_joint_that_moves_most():
    assert SafetyLimits().joint_move_time((0, 0), (30, -45)) == pytest.approx(3.0)


def test_teaching_speed_factor_scales_the_limits():
    fast = SafetyLimits(speed_factor=2.0)
    assert fast.max_base_speed == 1.0 and fast.max_joint_speed == 30.0
