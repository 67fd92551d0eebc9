"""The simulated arms say what they went through in each gesture that ended, even when the
clock jumped past a whole gesture between two ticks (a simulated game's clock does)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from tangy_bt.behavior import BehaviorSpec, Command, Gesture
from tangy_bt.errors import TangyError
from tangy_bt.motion.time_parameterisation import JointTrajectory
from tangy_bt.runtime.clock import SimClock
from tangy_plugins.behaviors import pybullet_gesture
from tangy_plugins.behaviors.pybullet_gesture import REST, BodyGesture

WAVE = JointTrajectory(dt=0.1, positions=np.array([[i * 0.1] * 8 for i in range(11)]))  # 1 s, 0 to 1 rad


@pytest.fixture
def arms(monkeypatch):
    monkeypatch.setattr(pybullet_gesture, "planned", lambda gesture, limits: WAVE)
    clock = SimClock()
    return BodyGesture(SimpleNamespace(clock=clock, limits=None)), clock


def test_a_whole_gesture_between_two_ticks_is_kept_with_where_the_arms_ended(arms):
    body, clock = arms
    clock.skip(2.0)
    body.start(SimpleNamespace(gesture=object()))
    assert body.played() == []  # still playing
    clock.advance()  # to its end, 3 s
    [(start, end, dt, positions, after)] = body.played()
    assert (start, end, dt) == (2.0, 3.0, 0.1) and np.array_equal(positions, WAVE.positions)
    assert after == (1.0,) * 8 and body.played() == []


def test_a_stopped_gesture_keeps_what_was_played_and_leaves_the_arms_at_rest(arms):
    body, clock = arms
    body.start(SimpleNamespace(gesture=object()))
    clock.skip(0.45)
    body.cancel()
    [(start, end, _, positions, after)] = body.played()
    assert (start, end) == (0.0, 0.45) and np.array_equal(positions, WAVE.positions[:5]) and after == REST
    body.start(SimpleNamespace(gesture=object()))
    clock.skip(0.2)
    body.start(SimpleNamespace(gesture=object()))  # a new gesture stops the one playing
    assert [len(p) for _, _, _, p, _ in body.played()] == [3]


BEYOND = Gesture("elbow bent backwards", ({"right_shoulder_pitch": 30, "right_elbow": -40},))


@pytest.mark.parametrize("per_item", [False, True])
def test_a_key_pose_outside_a_joints_range_is_refused_for_a_plain_and_a_per_item_gesture_alike(per_item):
    """Both reach the arms as a command's gesture, planned and checked in one place. Before, the
    planner clamped the elbow to 0 without a word: the gesture did nothing and nobody knew."""
    ok = Gesture("open hand", ({"right_shoulder_pitch": 40},))
    spec = (BehaviorSpec("lead", "Lead", gesture=ok, gesture_by="exercise", gestures={"arm curls": BEYOND})
            if per_item else BehaviorSpec("lead", "Lead", gesture=BEYOND))
    command = Command.from_spec(spec, values={"exercise": "arm curls"})
    body = BodyGesture(SimpleNamespace(clock=SimClock(), limits=None))
    with pytest.raises(TangyError) as refused:
        body.start(command)
    assert str(refused.value) == ("gesture 'elbow bent backwards': key pose 1 puts right_elbow at -40°, outside its "
                                  "range 0° to 138° (docs/robot.md, \"Tangy's joints\")")
    assert not body.busy()
